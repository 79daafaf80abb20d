// The replay page of a run in headless Chromium (ctest: ViewBrowser.Run). Two short runs made by
// the freshly built polyform: six point masses (4 s), and six Bullet robots (4 s, robot 0 fails
// at 1.5 s: an event, and ideal agents on the virtual feed). Each page is opened from file://.
import { writeFileSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { suite, launch, newPage, tempDir, runPolyform, readCsv, check, settled, sourceDir } from './browser.mjs';

const dir = tempDir('view-run');
const config = JSON.parse(readFileSync(join(sourceDir, 'configs/failure.json'), 'utf8'));
config.events[0].time = 1.5;
config.sim.duration = 4;
writeFileSync(join(dir, 'failure.json'), JSON.stringify(config));
runPolyform(['run', '--model', 'point-mass', '--duration', '4', '--no-render', '--quiet', '--out', 'points'], dir);
runPolyform(['run', 'failure.json', '--no-render', '--quiet', '--out', 'bullet'], dir);

const browser = await launch();
const errors = [];
const { test, finish } = suite();

function angleGap(a, b) { return Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b))); }
const robotRgb = (id) => [[31, 119, 180], [255, 127, 14], [44, 160, 44], [214, 39, 40], [148, 103, 189], [23, 190, 207]][id];

async function open(run) {
  const page = await newPage(browser, errors);
  await page.goto(`file://${join(dir, run, 'view.html')}`);
  await page.waitForFunction(() => window.polyformView !== undefined);
  await settled(page);
  return page;
}

async function seek(page, t) {
  await page.evaluate((time) => window.polyformView.seek(time), t);
  await settled(page);
  return page.evaluate(() => window.polyformView.state());
}

// Pixels of the scene canvas where each robot is drawn: on its chassis' centre line, a quarter of
// its length behind the centre (the heading mark runs from the axle forward).
async function drawnColours(page, robots) {
  return page.evaluate((rs) => {
    const c = document.getElementById('scene');
    const ctx = c.getContext('2d');
    const dpr = window.devicePixelRatio || 1;
    const { drawPpm, body } = window.polyformView.state();
    return rs.map((r) => {
      const along = (body.offset - body.length / 4) * drawPpm;  // screen y points down
      const x = r.px + Math.cos(r.theta) * along, y = r.py - Math.sin(r.theta) * along;
      return Array.from(ctx.getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data.slice(0, 3));
    });
  }, robots);
}

async function checkPoses(page, run, t) {
  const rows = readCsv(join(dir, run, 'trajectory.csv')).filter((r) => Math.abs(r.t - t) < 1e-9);
  check(rows.length === 6, `${run}: trajectory.csv has ${rows.length} rows at t = ${t}`);
  const s = await seek(page, t);
  check(Math.abs(s.t - t) < 1e-9, `${run}: the page is at t = ${s.t}, not ${t}`);
  check(s.robots.length === rows.length, `${run}: ${s.robots.length} robots drawn, ${rows.length} in trajectory.csv`);
  for (const row of rows) {
    const r = s.robots.find((q) => q.id === row.robot);
    check(r, `${run}: robot ${row.robot} not drawn at t = ${t}`);
    const err = Math.hypot(r.x - row.x, r.y - row.y);
    check(err < 1e-4, `${run}: robot ${row.robot} drawn at (${r.x}, ${r.y}), trajectory.csv (${row.x}, ${row.y}) at t = ${t}`);
    check(angleGap(r.theta, row.theta) < 1e-4, `${run}: robot ${row.robot} heading ${r.theta}, trajectory.csv ${row.theta}`);
    check(r.active === (row.active === 1), `${run}: robot ${row.robot} active ${r.active}, trajectory.csv ${row.active}`);
  }
  const colours = await drawnColours(page, s.robots);
  s.robots.forEach((r, i) => {
    const want = r.active ? robotRgb(r.id) : [128, 128, 128];
    const gap = Math.max(...want.map((v, j) => Math.abs(v - colours[i][j])));
    check(gap <= 40, `${run}: at robot ${r.id}'s pose the canvas is rgb(${colours[i]}), its colour is rgb(${want})`);
  });
  return s;
}

function checkCursors(s, t, run) {
  check(s.plots.length >= 3, `${run}: ${s.plots.length} plots`);
  for (const p of s.plots) {
    check(p.cursorT !== null && Math.abs(p.cursorT - t) < 0.05, `${run}: the cursor of plot ${p.name} is at ${p.cursorT}, not ${t}`);
  }
}

await test('point masses: poses at a seeked time match trajectory.csv, drawn in their colours', async () => {
  const page = await open('points');
  const before = await page.locator('#scene').screenshot();
  const start = await page.evaluate(() => window.polyformView.state());
  check(start.t === 0 && start.robots.length === 6, `opens at t = ${start.t} with ${start.robots.length} robots`);
  const s = await checkPoses(page, 'points', 2.5);
  checkCursors(s, 2.5, 'points');
  const after = await page.locator('#scene').screenshot({ path: join(dir, 'points-2.5s.png') });
  check(!before.equals(after), 'the scene looks the same at t = 0 and t = 2.5');
  const inked = await page.evaluate(() => {
    const c = document.getElementById('scene');
    const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    let coloured = 0;
    for (let i = 0; i < px.length; i += 4) {
      seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
      if (Math.max(px[i], px[i + 1], px[i + 2]) - Math.min(px[i], px[i + 1], px[i + 2]) > 60) coloured++;
    }
    return { colours: seen.size, coloured };
  });
  check(inked.colours > 20 && inked.coloured > 100, `the scene is blank: ${JSON.stringify(inked)}`);
  check(s.polygon === 6, `the polygon of 6 robots is drawn (${s.polygon})`);
  const noTracking = await page.locator('#no-tracking').count();
  check(noTracking === 1, 'point masses: the page says there is no tracking error');
  await page.close();
});

await test('bullet: a failure event, poses and colours (a failed robot grey), agents and tracking error', async () => {
  const page = await open('bullet');
  let s = await checkPoses(page, 'bullet', 1.0);
  s = await checkPoses(page, 'bullet', 3.0);
  check(s.events === 1, `one failure event on the timeline (${s.events})`);
  check(!s.robots.find((r) => r.id === 0).active, 'robot 0 has failed at 3 s');
  checkCursors(s, 3.0, 'bullet');
  await page.close();
});

await test('clicking a robot selects it: its path, its agent and its tracking error', async () => {
  const page = await open('bullet');
  const s = await seek(page, 1.0);
  const r = s.robots.find((q) => q.id === 2);
  const at = await page.evaluate(([x, y]) => window.polyformView.toPage(x, y), [r.x, r.y]);
  await page.mouse.click(at.x, at.y);
  await settled(page);
  const sel = await page.evaluate(() => window.polyformView.state());
  check(sel.selected === 2, `clicked robot 2, selected ${sel.selected}`);
  check(sel.selectedPath && sel.selectedPath.robot === 2, 'robot 2 path is selected');
  check(sel.agent !== null, 'robot 2 ideal agent is drawn');
  check(sel.trackingSelected > 30, `robot 2 tracking error is plotted (${sel.trackingSelected} points)`);
  const rows = readCsv(join(dir, 'bullet', 'agents.csv')).filter((q) => Math.abs(q.t - 1.0) < 1e-9 && q.robot === 2);
  check(Math.hypot(sel.agent.x - rows[0].x, sel.agent.y - rows[0].y) < 1e-4, `agent drawn at ${JSON.stringify(sel.agent)}, agents.csv (${rows[0].x}, ${rows[0].y})`);
  // clicking empty ground clears the selection
  await page.mouse.click(at.x + 300, at.y - 300);
  await settled(page);
  check((await page.evaluate(() => window.polyformView.state())).selected === -1, 'clicking the ground clears the selection');
  await page.close();
});

await test('clicking a plot seeks there; the scrubber and play move time; the cursor follows', async () => {
  const page = await open('bullet');
  const over = page.locator('.plot[data-plot="energy"] .u-over');
  const box = await over.boundingBox();
  await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
  await settled(page);
  let s = await page.evaluate(() => window.polyformView.state());
  check(Math.abs(s.t - 3.0) < 0.05, `clicked the energy plot at 3/4 of 0..4 s, the time is ${s.t}`);
  checkCursors(s, s.t, 'bullet after a plot click');
  await page.locator('#scrubber').fill('1');
  await settled(page);
  s = await page.evaluate(() => window.polyformView.state());
  check(Math.abs(s.t - 1) < 1e-9, `the scrubber set 1 s, the time is ${s.t}`);
  await page.locator('#play').click();
  await page.waitForTimeout(600);
  s = await page.evaluate(() => window.polyformView.state());
  check(s.playing && s.t > 1.2 && s.t < 2.5, `playing at 1x for 0.6 s from 1 s: t = ${s.t}`);
  await page.locator('#play').click();
  checkCursors(await seek(page, s.t), s.t, 'bullet while playing');
  await page.close();
});

await test('no console errors', async () => {
  check(errors.length === 0, errors.join('\n'));
});

await browser.close();
finish();
