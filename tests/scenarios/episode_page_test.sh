#!/usr/bin/env bash
# the episode page of `lander run` in a real browser: a short flight writes report.html; headless
# Chromium (driven by playwright-core, tests/browser) loads it offline and checks it (no console
# errors, every image decodes, the criteria table equals result.json's) and takes a screenshot;
# the same seed gives the same page outside its timing block; --report none writes none.
# usage: episode_page_test.sh LANDER SCENARIO BROWSER_DIR OUT_DIR SEED
set -u
lander=$1
scenario=$2
browser=$3
out=$4
seed=$5
fail() { echo "FAIL: $*"; exit 1; }

command -v node >/dev/null || fail "node is not installed (tools/setup.sh installs it)"
[ -d "$browser/node_modules/playwright-core" ] ||
  fail "$browser/node_modules/playwright-core is missing: run tools/setup.sh (npm ci there)"
rm -rf "$out"
mkdir -p "$out"

for run in a b; do
  "$lander" run "$scenario" --seed "$seed" --out "$out/$run" >"$out/$run.log" 2>&1 ||
    { cat "$out/$run.log"; fail "lander run ($run) exited non-zero"; }
  [ -s "$out/$run/report.html" ] || fail "run $run wrote no report.html"
  grep -q '"report_s":' "$out/$run/result.json" || fail "result.json lacks timing.report_s"
done
grep -E "episode page .* built in" "$out/a.log" || fail "lander run did not print the page's time"

# the page in Chromium: its checks print one line each and a closing count
NODE_PATH="$browser/node_modules" node "$browser/check_page.mjs" "$out/a/report.html" \
  "$out/a/result.json" "$out/report.png" || fail "the page failed in the browser"
[ -s "$out/report.png" ] || fail "no screenshot"

# wall-clock figures live only between the timing comments
strip() { sed '/^<!-- timing -->$/,/^<!-- \/timing -->$/d' "$1"; }
cmp <(strip "$out/a/report.html") <(strip "$out/b/report.html") ||
  fail "the same seed gave two different pages outside the timing block"
[ "$(strip "$out/a/report.html" | grep -c 'wall_s')" = 0 ] || fail "wall time outside the block"

# --report none: no page, and the one an earlier run left there is gone
"$lander" run "$scenario" --seed "$seed" --out "$out/a" --report none >"$out/none.log" 2>&1 ||
  { cat "$out/none.log"; fail "--report none exited non-zero"; }
[ -e "$out/a/report.html" ] && fail "--report none left a report.html"
grep -q '"report_s":' "$out/a/result.json" && fail "--report none still timed a page"
echo "ok: episode page checked in Chromium; screenshot $out/report.png"
