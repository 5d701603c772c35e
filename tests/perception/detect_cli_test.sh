#!/usr/bin/env bash
# `lander detect`: bad input -> one message naming the problem, exit status 2, nothing written;
# an image without valid depth -> no sites, and it says so; good images -> every output.
set -u
lander=$1
make_image=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

for kind in plane16:plane.png planef:plane.tiff planef:plane.exr nan:nan.tiff gray8:gray.png rgb:rgb.png; do
  "$make_image" "${kind%%:*}" "$work/${kind#*:}" || fail "make_depth_image $kind"
done
echo "not an image" >"$work/text.png"
k=207.8461,207.8461,159.5,119.5

expect_rejected() {  # text-the-error-must-contain args...
  local name=$1
  shift
  local out="$work/out" status
  "$lander" detect "$@" --out "$out" >"$work/stdout" 2>"$work/stderr"
  status=$?
  if [ "$status" -ne 2 ]; then
    fail "'$*' exited $status, want 2"; cat "$work/stderr"
  elif ! grep -q -- "$name" "$work/stderr"; then
    fail "'$*' error does not name $name:"; cat "$work/stderr"
  elif [ "$(wc -l <"$work/stderr")" -gt 2 ]; then
    fail "'$*' printed more than the error and a hint:"; cat "$work/stderr"
  elif [ -e "$out" ]; then
    fail "'$*' wrote $out"
  else
    echo "ok: '$*' -> $(head -1 "$work/stderr")"
  fi
}

expect_rejected --depth --depth "$work/missing.png" --intrinsics $k
expect_rejected "cannot read" --depth "$work/text.png" --intrinsics $k
expect_rejected "pixel type" --depth "$work/gray.png" --intrinsics $k
expect_rejected "pixel type" --depth "$work/rgb.png" --intrinsics $k
expect_rejected --intrinsics --depth "$work/plane.png" --intrinsics 1,2,3
expect_rejected --intrinsics --depth "$work/plane.png" --intrinsics 200,nan,160,120
expect_rejected --intrinsics --depth "$work/plane.png" --intrinsics -200,200,160,120
expect_rejected --intrinsics --depth "$work/plane.png" --intrinsics a,b,c,d
expect_rejected --intrinsics --depth "$work/plane.png"
expect_rejected --pose --depth "$work/plane.png" --intrinsics $k --pose 0,0,10,1,0,0
expect_rejected --pose --depth "$work/plane.png" --intrinsics $k --pose 0,0,10,0,0,0,0
expect_rejected --pose --depth "$work/plane.png" --intrinsics $k --pose 0,0,inf,1,0,0,0
expect_rejected --footprint --depth "$work/plane.png" --intrinsics $k --footprint -0.5
expect_rejected --footprint --depth "$work/plane.png" --intrinsics $k --footprint zero
expect_rejected --preset --depth "$work/plane.png" --intrinsics $k --preset moon
expect_rejected --detector --depth "$work/plane.png" --intrinsics $k --detector sift

# --out is required
"$lander" detect --depth "$work/plane.png" --intrinsics $k >/dev/null 2>"$work/stderr"
status=$?
if [ "$status" -ne 2 ] || ! grep -q -- "--out" "$work/stderr"; then
  fail "missing --out exited $status"; cat "$work/stderr"
fi

# help explains every option and exits 0
for opt in --depth --intrinsics --pose --preset --detector --footprint --out; do
  "$lander" detect --help | grep -q -- "$opt" || fail "detect --help lacks $opt"
done

# no valid depth: exit 0, no sites, and it says so
"$lander" detect --depth "$work/nan.tiff" --intrinsics $k --out "$work/nan" >"$work/stdout" 2>&1 ||
  fail "all-NaN image exited $?"
grep -q "no valid depth" "$work/stdout" || { fail "all-NaN image does not say so:"; cat "$work/stdout"; }
grep -q '"sites": \[\]' "$work/nan/sites.json" || fail "all-NaN image has sites"

# good images in each format, both detectors, both presets
run_good() {  # name args...
  local name=$1
  shift
  "$lander" detect "$@" --out "$work/$name" >"$work/stdout" 2>&1 || { fail "$name exited $?"; cat "$work/stdout"; return; }
  for f in sites.json sites.png; do [ -s "$work/$name/$f" ] || fail "$name: $f missing"; done
  [ -z "$(ls "$work/$name" | grep partial)" ] || fail "$name: partial file left"
  grep -q "total" "$work/stdout" || fail "$name: no timing table"
  echo "ok: $name -> $(tail -1 "$work/stdout")"
}
run_good png --depth "$work/plane.png" --intrinsics $k --pose 0,0,10,0,1,0,0
for f in depth_accuracy flatness steepness energy decision candidates; do
  [ -s "$work/png/$f.png" ] || fail "png: $f.png missing"
done
grep -q '"id"' "$work/png/sites.json" || fail "png: no site on a plane"
grep -q '"timing_ms"' "$work/png/sites.json" || fail "png: no timing in sites.json"
run_good tiff --depth "$work/plane.tiff" --intrinsics $k --preset real
if [ -s "$work/plane.exr" ]; then
  run_good exr --depth "$work/plane.exr" --intrinsics $k --footprint 0.4
else
  fail "OpenCV wrote no EXR (OPENCV_IO_ENABLE_OPENEXR)"
fi
run_good px4 --depth "$work/plane.png" --intrinsics $k --detector px4
[ -s "$work/px4/can_land.png" ] || fail "px4: can_land.png missing"

echo "$failures failures"
[ "$failures" -eq 0 ]
