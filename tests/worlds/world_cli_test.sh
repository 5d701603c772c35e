#!/usr/bin/env bash
# lander world: bad input is one message naming the problem, exit 2, nothing written; a good run
# writes the whole folder.
set -u
lander=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

expect_rejected() {  # what-the-message-names args...
  local name=$1
  shift
  "$lander" world "$@" --out "$work/out" >/dev/null 2>"$work/stderr"
  local status=$?
  if [ "$status" -ne 2 ] || ! grep -q -- "$name" "$work/stderr" || [ -e "$work/out" ] || [ -e "$work/out.partial" ]; then
    echo "FAIL: 'world $*' exited $status, wrote $(ls "$work")"; cat "$work/stderr"; failures=$((failures + 1))
  else
    echo "ok: 'world $*' -> $(head -1 "$work/stderr")"
  fi
}

expect_rejected rubble_fild --preset rubble_fild
expect_rejected building_cont --set building_cont=3
expect_rejected building_count --set building_count=abc
expect_rejected --camera-pose --camera-pose 1,2
expect_rejected --camera-pose --camera-pose 1,2,nan
expect_rejected no_such_file --mesh "$work/no_such_file.obj"
printf 'this is not a mesh\n' >"$work/garbage.obj"
expect_rejected garbage.obj --mesh "$work/garbage.obj"
# too big to hold: the estimate and the keys that set it
expect_rejected "size_x = 400: with size_y = 400 and ground_cell = 0.1 the world needs about" \
  --set size_x=400 --set size_y=400 --set ground_cell=0.1

"$lander" world --preset flat_control --seed 1 --camera-pose 0,0,8,0.5 --out "$work/good" >/dev/null ||
  { echo "FAIL: good run"; failures=$((failures + 1)); }
for f in world.xml gt_height.tiff gt_height.json gt_safety.png gt_structures.json preview.png left.png right.png \
  depth_gt.tiff depth_stereo.tiff depth_gt.png depth_stereo.png; do
  [ -s "$work/good/$f" ] || { echo "FAIL: $f missing"; failures=$((failures + 1)); }
done
[ ! -e "$work/good.partial" ] || { echo "FAIL: partial folder left"; failures=$((failures + 1)); }
# the structures the generator placed (flat_control keeps its cars, trees and poles), by id
grep -q '"kind": "car"' "$work/good/gt_structures.json" &&
  grep -q '"footprint"' "$work/good/gt_structures.json" &&
  grep -q '"id": 0,' "$work/good/gt_structures.json" ||
  { echo "FAIL: gt_structures.json lacks the structures"; failures=$((failures + 1)); }

# a city block: 200 m x 200 m at 0.1 m, its ground in 625 tiles of 8 m, its ground truth at 5 cm
"$lander" world --preset collapsed_block --set size_x=200 --set size_y=200 --set ground_cell=0.1 \
  --out "$work/city" >/dev/null || { echo "FAIL: city run"; failures=$((failures + 1)); }
tiles=$(ls "$work/city" | grep -c '^ground_.*\.bin$')
[ "$tiles" -eq 625 ] || { echo "FAIL: $tiles ground tiles, not 625"; failures=$((failures + 1)); }
grep -q '"rows": 4000,' "$work/city/gt_height.json" && grep -q '"cols": 4000,' "$work/city/gt_height.json" ||
  { echo "FAIL: the city's ground truth is not 4000 x 4000 cells"; failures=$((failures + 1)); }

echo "$failures failures"
[ "$failures" -eq 0 ]
