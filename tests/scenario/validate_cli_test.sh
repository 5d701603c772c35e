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
for f in "$root"/scenarios/*.yaml; do
  out=$("$lander" validate "$f" --set wind.speed=2 --set detector=px4) ||
    { echo "$f: does not validate"; exit 1; }
  case "$out" in *": OK ("*) ;; *) echo "$f: no OK line: $out"; exit 1 ;; esac
done
echo "validate cli ok"
