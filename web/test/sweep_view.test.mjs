// The page of a sweep in headless Chromium (ctest: ViewBrowser.Sweep): a sweep of four 3-second
// point-mass runs made by the freshly built polyform, then `polyform view SWEEP_DIR`, which writes
// the runs' replay pages; the table sorts and filters, the chart follows, the run ids link.
import { writeFileSync, readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { suite, launch, newPage, tempDir, runPolyform, check, sourceDir } from './browser.mjs';

const dir = tempDir('view-sweep');
writeFileSync(join(dir, 'sweep.json'), JSON.stringify({
  name: 'view_sweep', base: join(sourceDir, 'configs/hexagon.json'),
  overrides: { '/sim/model': 'point-mass', '/sim/duration': 3 }, seeds: { from: 1, to: 4 },
}));
runPolyform(['sweep', 'sweep.json', '--out', 'sweep', '--jobs', '2', '--quiet'], dir);
const out = runPolyform(['view', 'sweep'], dir);
check(/4 runs, 4 run pages written now/.test(out), `polyform view: ${out}`);
for (const id of ['0000', '0001', '0002', '0003']) {
  check(existsSync(join(dir, 'sweep', 'runs', id, 'view.html')), `runs/${id}/view.html was not written`);
}
const summary = readFileSync(join(dir, 'sweep', 'summary.csv'), 'utf8').trim().split('\n').map((l) => l.split(','));
const col = summary[0].indexOf('energy_initial');
const byEnergy = summary.slice(1).sort((a, b) => Number(a[col]) - Number(b[col])).map((r) => r[0]);

const browser = await launch();
const errors = [];
const { test, finish } = suite();
const page = await newPage(browser, errors);
await page.goto(`file://${join(dir, 'sweep', 'view.html')}`);
await page.waitForFunction(() => window.polyformSweep && window.polyformSweep.chart());
const rows = () => page.evaluate(() => window.polyformSweep.rows());

await test('the table lists every run of summary.csv, with every column', async () => {
  check(JSON.stringify(await rows()) === JSON.stringify(['0000', '0001', '0002', '0003']), `rows ${await rows()}`);
  const titles = await page.locator('.tabulator-col-title').allTextContents();
  for (const c of summary[0]) check(titles.includes(c), `no column ${c} (${titles})`);
  await page.screenshot({ path: join(dir, 'sweep.png') });
});

await test('clicking a column title sorts by it, again the other way', async () => {
  const title = page.locator('.tabulator-col[tabulator-field="energy_initial"] .tabulator-col-title');
  await title.click();
  const up = await rows();
  await title.click();
  const down = await rows();
  const asc = JSON.stringify(up) === JSON.stringify(byEnergy);
  const desc = JSON.stringify(down) === JSON.stringify([...byEnergy].reverse());
  check(asc && desc || (JSON.stringify(down) === JSON.stringify(byEnergy) && JSON.stringify(up) === JSON.stringify([...byEnergy].reverse())),
    `sorted by energy_initial: ${up} then ${down}; summary.csv's order ${byEnergy}`);
});

await test('a filter keeps the rows that match, and the chart shows them', async () => {
  const filter = page.locator('.tabulator-col[tabulator-field="seed"] input');
  await filter.pressSequentially('>2');
  await page.waitForFunction(() => window.polyformSweep.rows().length === 2);
  check(JSON.stringify((await rows()).sort()) === JSON.stringify(['0002', '0003']), `seed > 2 keeps ${await rows()}`);
  check((await page.evaluate(() => window.polyformSweep.chart().points)) === 2, 'the chart shows the two rows kept');
  await page.selectOption('#chart-kind', 'scatter');
  const chart = await page.evaluate(() => window.polyformSweep.chart());
  check(chart.kind === 'scatter' && chart.points === 2, `scatter of the kept rows: ${JSON.stringify(chart)}`);
  await filter.fill('');
  await filter.press('Backspace');
  await page.waitForFunction(() => window.polyformSweep.rows().length === 4);
});

await test('a run id opens that run\'s replay page', async () => {
  const link = page.locator('.tabulator-cell[tabulator-field="run_id"] a', { hasText: '0002' });
  check((await link.getAttribute('href')) === 'runs/0002/view.html', `link ${await link.getAttribute('href')}`);
  await link.click();
  await page.waitForFunction(() => window.polyformView !== undefined);
  check(page.url().endsWith('/sweep/runs/0002/view.html'), `opened ${page.url()}`);
  const s = await page.evaluate(() => window.polyformView.state());
  check(s.robots.length === 6, `the replay shows ${s.robots.length} robots`);
});

await test('no console errors', async () => {
  check(errors.length === 0, errors.join('\n'));
});

await browser.close();
finish();
