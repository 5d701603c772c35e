#!/bin/sh
# lander validate: a broken file gives FILE:LINE:COLUMN lines and exit 2; a good one exit 0 and OK
set -u
lander="$1"
root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'wind:\n  sped: 3\ncamera:\n  width: 8\n' > "$tmp/broken.yaml"
"$lander" validate "$tmp/broken.yaml" 2> "$tmp/err"
status=$?
[ "$status" -eq 2 ] || { echo "broken file: exit $status, expected 2"; exit 1; }
grep -q "^$tmp/broken.yaml:2:3: unknown key 'wind.sped' (did you mean wind.speed?)$" "$tmp/err" ||
  { echo "no unknown-key line:"; cat "$tmp/err"; exit 1; }
grep -q "^$tmp/broken.yaml:4:10: out of range: camera.width = 8" "$tmp/err" ||
  { echo "no out-of-range line:"; cat "$tmp/err"; exit 1; }
"$lander" validate "$root/scenarios/windy.yaml" --set wind.sped=4 2> "$tmp/err"
[ $? -eq 2 ] && grep -q "^--set #1:1:6: unknown key 'wind.sped' (did you mean wind.speed?)$" "$tmp/err" ||
  { echo "bad --set not reported:"; cat "$tmp/err"; exit 1; }
# a broken world file: the mjcf at its own line (the element's first column), the mesh where the
# scenario names it; lander run says the same, and writes nothing
printf '<mujoco>\n  <worldbody>\n    <geom type="plane" size="10 10 1"/>\n    <geom type="box" size="1 1 1" bogus="3"/>\n  </worldbody>\n</mujoco>\n' > "$tmp/bad.xml"
printf 'world:\n  mjcf:\n    file: bad.xml\n' > "$tmp/mjcf.yaml"
printf 'solid x\nendsolid\n' > "$tmp/bad.stl"
printf 'world:\n  mesh:\n    file: bad.stl\n' > "$tmp/mesh.yaml"
for command in validate "run --out $tmp/out"; do
  "$lander" $command "$tmp/mjcf.yaml" 2> "$tmp/err" > /dev/null
  status=$?
  [ "$status" -eq 2 ] && grep -q "^$tmp/bad.xml:4:5: .*unrecognized attribute: 'bogus'" "$tmp/err" ||
    { echo "$command, broken mjcf: exit $status"; cat "$tmp/err"; exit 1; }
  "$lander" $command "$tmp/mesh.yaml" 2> "$tmp/err" > /dev/null
  status=$?
  [ "$status" -eq 2 ] && grep -q "^$tmp/mesh.yaml:3:11: world.mesh.file: .*bad.stl" "$tmp/err" ||
    { echo "$command, broken mesh: exit $status"; cat "$tmp/err"; exit 1; }
  [ ! -e "$tmp/out" ] || { echo "$command wrote $tmp/out for a broken world"; exit 1; }
done
# a designated structure the world does not have: at its key, exit 2, for validate and run alike
printf 'mission:\n  trigger:\n    target:\n      kind: building\n      index: 99\n' > "$tmp/target.yaml"
rm -rf "$tmp/out"
for command in validate "run --out $tmp/out"; do
  "$lander" $command "$tmp/target.yaml" 2> "$tmp/err" > /dev/null
  status=$?
  [ "$status" -eq 2 ] && grep -q "^$tmp/target.yaml:5:14: bad target: .*index = 99: past the last building" "$tmp/err" ||
    { echo "$command, target past the last building: exit $status"; cat "$tmp/err"; exit 1; }
  [ ! -e "$tmp/out" ] && [ ! -e "$tmp/out.partial" ] ||
    { echo "$command wrote $tmp/out for a bad target"; exit 1; }
done
printf 'world:\n  mesh:\n    file: bad.stl\nmission:\n  trigger:\n    target: {kind: pile, nearest: [0, 0]}\n' > "$tmp/mesh_target.yaml"
printf 'solid x\nendsolid x\n' > "$tmp/bad.stl"
"$lander" validate "$tmp/mesh_target.yaml" 2> "$tmp/err" > /dev/null
status=$?
[ "$status" -eq 2 ] && grep -q "mesh_target.yaml:6:.*the world has no structures" "$tmp/err" ||
  { echo "validate, target in a mesh world: exit $status"; cat "$tmp/err"; exit 1; }
for f in "$root"/scenarios/*.yaml "$root"/scenarios/hard/*.yaml; do
  out=$("$lander" validate "$f" --set wind.speed=2 --set detector=px4) ||
    { echo "$f: does not validate"; exit 1; }
  case "$out" in *": OK ("*) ;; *) echo "$f: no OK line: $out"; exit 1 ;; esac
done
echo "validate cli ok"
