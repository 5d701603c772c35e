#!/usr/bin/env bash
# `lander run` on bad input: exit status 2, FILE:LINE:COLUMN diagnostics, nothing written.
# usage: run_cli_test.sh LANDER SCENARIOS_DIR
set -u
lander=$1
scenarios=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect_bad PATTERN ARGS...: exit 2, stderr matches PATTERN (grep -E), no output directory
expect_bad() {
  local pattern=$1
  shift
  local out="$work/out" status
  rm -rf "$out"
  "$lander" run "$@" --out "$out" >"$work/stdout" 2>"$work/stderr"
  status=$?
  if [ "$status" -ne 2 ]; then
    echo "FAIL: 'run $*' exited $status, want 2"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qE -- "$pattern" "$work/stderr"; then
    echo "FAIL: 'run $*' stderr does not match '$pattern':"; cat "$work/stderr"
    failures=$((failures + 1))
  elif [ -e "$out" ] || [ -e "$out.partial" ]; then
    echo "FAIL: 'run $*' wrote $out"; failures=$((failures + 1))
  else
    echo "ok: 'run $*' -> $(head -1 "$work/stderr")"
  fi
}

good="$scenarios/collapsed_block_sim.yaml"

# a missing scenario file
expect_bad "no_such\.yaml" "$work/no_such.yaml"
# an unknown key in the file, at its line and column, with a did-you-mean
printf 'name: broken\nworld:\n  preset: collapsed_block\nmision:\n  survey:\n    altitude: 10\n' \
  >"$work/typo.yaml"
expect_bad "typo\.yaml:4:1: .*mission" "$work/typo.yaml"
# a wrong type, at its line and column
printf 'name: broken\nworld:\n  preset: collapsed_block\nsuccess:\n  time_limit: soon\n' \
  >"$work/type.yaml"
expect_bad "type\.yaml:5:[0-9]+: " "$work/type.yaml"
# not YAML at all
printf 'name: [unclosed\n' >"$work/syntax.yaml"
expect_bad "syntax\.yaml:[0-9]+:[0-9]+: " "$work/syntax.yaml"
# a bad --set: unknown key, out-of-range value
expect_bad "--set #1:[0-9]+:[0-9]+: .*did you mean" "$good" --set success.time_limt=5
expect_bad "--set #1:[0-9]+:[0-9]+: .*time_limit" "$good" --set success.time_limit=-5
# a bad --seed is the command line's error
expect_bad "--seed" "$good" --seed minus-one
# a page format that does not exist
expect_bad "--report" "$good" --report pdf
# the page without gnuplot: said before the flight, with the way out (PATH holds only the tools
# this script uses)
mkdir -p "$work/bin"
for tool in grep cat head rm; do ln -sf "$(command -v "$tool")" "$work/bin/$tool"; done
PATH="$work/bin" expect_bad "gnuplot.*--report none" "$good"
# a world mesh that is not a mesh
printf 'not a mesh\n' >"$work/broken.obj"
printf 'name: broken\nworld:\n  mesh:\n    file: broken.obj\n' >"$work/mesh.yaml"
expect_bad "broken\.obj" "$work/mesh.yaml"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all bad inputs rejected"
