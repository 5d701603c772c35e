#!/usr/bin/env bash
# same scenario + same seed => the same result.json (all but "timing"), the same telemetry.csv and
# the same report.html (all but its timing block), byte for byte; a run into an existing directory keeps the caller's files there.
# usage: run_determinism_test.sh LANDER SCENARIO [--set k=v]...
set -u
lander=$1
scenario=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mkdir -p "$work/b"
echo "the caller's log" >"$work/b/log.txt"
for run in a b; do
  if ! "$lander" run "$scenario" --seed 7 --out "$work/$run" "$@" >"$work/$run.stdout" 2>&1; then
    echo "FAIL: run $run exited non-zero:"; cat "$work/$run.stdout"; exit 1
  fi
done
for run in a b; do
  for f in result.json telemetry.csv map.png report.html; do
    [ -s "$work/$run/$f" ] || { echo "FAIL: run $run wrote no $f"; exit 1; }
  done
  [ -e "$work/$run.partial" ] && { echo "FAIL: $run.partial left behind"; exit 1; }
  # "timing" is the last member of result.json: everything before it must match
  sed '/^  "timing": {/,$d' "$work/$run/result.json" >"$work/$run.result"
done
grep -q '"seed": 7' "$work/a.result" || { echo "FAIL: result.json lacks the seed"; exit 1; }
[ "$(cat "$work/b/log.txt")" = "the caller's log" ] || { echo "FAIL: the caller's file is gone"; exit 1; }
if ! cmp "$work/a.result" "$work/b.result"; then
  diff "$work/a.result" "$work/b.result" | head -20; echo "FAIL: result.json differs"; exit 1
fi
if ! cmp "$work/a/telemetry.csv" "$work/b/telemetry.csv"; then
  echo "FAIL: telemetry.csv differs"; exit 1
fi
strip_timing() { sed '/^<!-- timing -->$/,/^<!-- \/timing -->$/d' "$1"; }
if ! cmp <(strip_timing "$work/a/report.html") <(strip_timing "$work/b/report.html"); then
  echo "FAIL: report.html differs outside its timing block"; exit 1
fi
echo "ok: identical result.json (without timing), report.html (without timing) and telemetry.csv over $(wc -l <"$work/a/telemetry.csv") rows"
