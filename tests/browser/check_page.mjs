// renders an episode page (report.html of `lander run`) in Debian's headless Chromium and checks
// what a reader relies on: it loads without console errors or page errors, fetches nothing from a
// network, every image decodes, and the criteria table, the verdict and the seed match
// result.json. writes a full-page screenshot.
// usage: node check_page.mjs REPORT_HTML RESULT_JSON SCREENSHOT_PNG
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [reportPath, resultPath, screenshotPath] = process.argv.slice(2);
if (!reportPath || !resultPath || !screenshotPath) {
  console.error('usage: node check_page.mjs REPORT_HTML RESULT_JSON SCREENSHOT_PNG');
  process.exit(2);
}
const result = JSON.parse(readFileSync(resultPath, 'utf8'));
let failures = 0;
let passes = 0;
function check(ok, what, detail = '') {
  if (ok) {
    passes++;
    console.log(`ok: ${what}`);
  } else {
    failures++;
    console.log(`FAIL: ${what}${detail ? ': ' + detail : ''}`);
  }
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  const fetched = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  // the page must open offline: anything but the file itself and data: URIs is a failure
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
    fetched.push(url);
    return route.abort();
  });
  await page.goto(pathToFileURL(reportPath).href, { waitUntil: 'load' });

  const images = await page.evaluate(async () => {
    const out = [];
    for (const img of Array.from(document.images)) {
      let decoded = true;
      try { await img.decode(); } catch { decoded = false; }
      out.push({ alt: img.alt, decoded, width: img.naturalWidth,
                 inline: img.src.startsWith('data:') });
    }
    return out;
  });
  check(images.length >= 2, `the page has its images (${images.length})`);
  const broken = images.filter((i) => !i.decoded || i.width === 0).map((i) => i.alt);
  check(broken.length === 0, 'every image decodes', broken.join(', '));
  check(images.every((i) => i.inline), 'every image is a data URI');

  const rows = await page.$$eval('#criteria tr[data-name]', (trs) => trs.map((tr) => ({
    name: tr.dataset.name,
    measured: JSON.parse(tr.querySelector('td.measured').dataset.value),
    measuredText: tr.querySelector('td.measured').textContent,
    threshold: JSON.parse(tr.querySelector('td.threshold').dataset.value),
    passed: tr.querySelector('td.verdict').dataset.passed === 'true',
  })));
  const criteria = result.criteria || [];
  check(rows.length === criteria.length && rows.length > 0,
        `the criteria table has result.json's ${criteria.length} rows`, `page has ${rows.length}`);
  for (let i = 0; i < Math.min(rows.length, criteria.length); i++) {
    const r = rows[i], c = criteria[i];
    const same = r.name === c.name && r.passed === c.passed &&
                 JSON.stringify(r.measured) === JSON.stringify(c.measured) &&
                 JSON.stringify(r.threshold) === JSON.stringify(c.threshold);
    // what a reader sees: the rounded figure of the same value
    let shown = true;
    if (typeof c.measured === 'number') {
      const x = parseFloat(r.measuredText);
      shown = Math.abs(x - c.measured) <= 1e-3 * Math.max(Math.abs(c.measured), 1e-12);
    } else if (typeof c.measured === 'boolean') {
      shown = r.measuredText === (c.measured ? 'yes' : 'no');
    }
    check(same && shown, `criterion ${i + 1} ${c.name} matches result.json`,
          JSON.stringify({ page: r, file: c }));
  }

  const verdict = await page.textContent('#verdict');
  const want = result.success ? 'SUCCESS' : result.status === 'error' ? 'ERROR' : 'FAILED';
  check(verdict.startsWith(want), `the verdict reads ${want}`, verdict);
  if (!result.success) {
    const reason = await page.getAttribute('#failure-reason', 'data-reason');
    check(reason === result.failure_reason, 'the failure reason is result.json\'s', reason);
  }
  check(Number(await page.textContent('#seed')) === result.seed, 'the seed is result.json\'s');
  const scenario = await page.textContent('#scenario');
  check(scenario.includes(`seed: ${result.seed}`) || !scenario.includes('randomize: drawn'),
        'the scenario as run carries the seed it drew from');

  // the figure 5 of the choosing frame when a site was landed on, and one per rejected attempt
  const choosing = await page.$$('#choosing-frame img');
  const chosen = result.landing && result.landing.chosen_site_id !== null;
  check(chosen ? choosing.length >= 3 : choosing.length === 0,
        `the choosing frame is shown ${chosen ? 'with its costmaps' : 'not (no site chosen)'}`,
        `${choosing.length} images`);
  const failedSites = new Set((result.mission.decisions || [])
    .filter((d) => d.site >= 0 && d.reason.includes(' failed'))
    .map((d) => d.site));
  const rejected = await page.$$eval('div[id^="rejected-"]', (divs) => divs.length);
  check(rejected >= failedSites.size,
        `a frame for each of the ${failedSites.size} sites whose plan failed`, `${rejected} shown`);

  check(fetched.length === 0, 'nothing was fetched from a network', fetched.join(', '));
  check(errors.length === 0, 'no console or page errors', errors.join(' | '));
  await page.screenshot({ path: screenshotPath, fullPage: true });
  console.log(`screenshot: ${screenshotPath}`);
} finally {
  await browser.close();
}
console.log(`${passes} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
