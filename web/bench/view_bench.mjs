// Benchmark (not a test) of the replay page at a swarm's size in headless Chromium: how long the
// page takes to open (navigation to the first frame drawn) and the frame rate while it plays.
//   node web/bench/view_bench.mjs RUN_DIR [REPETITIONS=5] [SECONDS=3]
// RUN_DIR/view.html is written by `polyform run` (docs/rendering.md, The replay page).
import { join, resolve } from 'node:path';
import { launch } from '../test/browser.mjs';

const [dir, reps = '5', seconds = '3'] = process.argv.slice(2);
if (!dir) {
  console.error('usage: node web/bench/view_bench.mjs RUN_DIR [REPETITIONS] [SECONDS]');
  process.exit(2);
}
const url = `file://${join(resolve(dir), 'view.html')}`;
const browser = await launch();
const opens = [];
const fpsRuns = [];
const drawMs = [];
for (let r = 0; r < Number(reps); r++) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const start = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.polyformView && window.polyformView.state().drawn > 0, null, { polling: 'raf' });
  opens.push((Date.now() - start) / 1000);
  const s0 = await page.evaluate(() => {
    window.polyformView.setSpeed(1);
    window.polyformView.play();
    return window.polyformView.state();
  });
  const t0 = Date.now();
  await page.waitForTimeout(Number(seconds) * 1000);
  const s1 = await page.evaluate(() => window.polyformView.state());
  const wall = (Date.now() - t0) / 1000;
  fpsRuns.push((s1.drawn - s0.drawn) / wall);
  drawMs.push((s1.drawMs - s0.drawMs) / Math.max(1, s1.drawn - s0.drawn));
  if (errors.length) console.error(`page errors: ${errors.join('; ')}`);
  await page.close();
}
await browser.close();
const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const mid = s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  return { median: +mid.toFixed(3), min: +s[0].toFixed(3), max: +s[s.length - 1].toFixed(3) };
};
console.log(JSON.stringify({ url, repetitions: Number(reps), open_s: stats(opens), fps: stats(fpsRuns), draw_ms: stats(drawMs) }, null, 1));
