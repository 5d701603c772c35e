#!/usr/bin/env bash
# bad command-line options: one clear message naming the option, exit status 2, nothing written.
set -u
lander=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

expect_rejected() {  # option-name args...
  local name=$1
  shift
  local out="$work/out" status
  "$lander" "$@" --out "$out" >"$work/stdout" 2>"$work/stderr"
  status=$?
  if [ "$status" -ne 2 ]; then
    echo "FAIL: '$*' exited $status, want 2"; failures=$((failures + 1))
  elif ! grep -q -- "$name" "$work/stderr"; then
    echo "FAIL: '$*' error does not name $name:"; cat "$work/stderr"; failures=$((failures + 1))
  elif [ "$(wc -l <"$work/stderr")" -gt 2 ]; then
    echo "FAIL: '$*' printed more than the error and a hint:"; cat "$work/stderr"; failures=$((failures + 1))
  elif [ -e "$out" ]; then
    echo "FAIL: '$*' wrote $out"; failures=$((failures + 1))
  else
    echo "ok: '$*' -> $(head -1 "$work/stderr")"
  fi
}

expect_rejected --goto fly --goto 1,nan,2
expect_rejected --goto fly --goto 1,2
expect_rejected --goto fly --goto 1,2,3,4
expect_rejected --goto fly --goto a,b,c
expect_rejected --goto fly --goto
expect_rejected --wind fly --wind 1,inf,0
expect_rejected --duration fly --duration nan
expect_rejected --duration fly --duration -5
expect_rejected --duration fly --duration ten
expect_rejected --seed fly --seed x
expect_rejected --bogus fly --bogus 3

# --out is required
"$lander" fly --duration 1 >/dev/null 2>"$work/stderr"
status=$?
if [ "$status" -ne 2 ] || ! grep -q -- "--out" "$work/stderr"; then
  echo "FAIL: missing --out exited $status"; cat "$work/stderr"; failures=$((failures + 1))
fi

# help explains every option and exits 0
for opt in --seed --duration --takeoff-altitude --goto --wind --out; do
  "$lander" fly --help | grep -q -- "$opt" || { echo "FAIL: fly --help lacks $opt"; failures=$((failures + 1)); }
done
"$lander" --help | grep -q fly || { echo "FAIL: --help lacks fly"; failures=$((failures + 1)); }

# a good run writes both files and nothing partial
"$lander" fly --duration 2 --goto 1,0,2 --out "$work/good" >/dev/null || { echo "FAIL: good run"; failures=$((failures + 1)); }
for f in trajectory.csv summary.json; do
  [ -s "$work/good/$f" ] || { echo "FAIL: $f missing"; failures=$((failures + 1)); }
done
[ -z "$(ls "$work/good" | grep partial)" ] || { echo "FAIL: partial file left"; failures=$((failures + 1)); }

echo "$failures failures"
[ "$failures" -eq 0 ]
