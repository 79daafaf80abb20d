// What the browser tests share: headless Debian Chromium through playwright-core, a page that
// records its console errors, polyform runs made with the freshly built binary, trajectory.csv.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

export const polyform = process.env.POLYFORM_BINARY;
export const sourceDir = process.env.POLYFORM_SOURCE_DIR;
if (!polyform || !sourceDir) throw new Error('set POLYFORM_BINARY and POLYFORM_SOURCE_DIR (ctest does)');

/** Debian's chromium (scripts/install-deps.sh), or $CHROMIUM. */
export function chromiumPath() {
  for (const p of [process.env.CHROMIUM, '/usr/bin/chromium', '/usr/bin/chromium-browser']) {
    if (p && existsSync(p)) return p;
  }
  return null;
}

export async function launch() {
  const executablePath = chromiumPath();
  if (!executablePath) {
    console.log('SKIP: no chromium (scripts/install-deps.sh installs it)');
    process.exit(77);  // ctest SKIP_RETURN_CODE
  }
  // --no-sandbox: CI runs as root, where Chromium's sandbox cannot start.
  return chromium.launch({ executablePath, headless: true, args: ['--no-sandbox', '--allow-file-access-from-files'] });
}

/** A page of `browser` that collects console errors and uncaught exceptions in `errors`. */
export async function newPage(browser, errors, viewport = { width: 1280, height: 800 }) {
  const page = await browser.newPage({ viewport });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  return page;
}

export function tempDir(name) { return mkdtempSync(join(tmpdir(), `polyform-${name}-`)); }

/** Runs the polyform binary; returns stdout; throws with its output on a non-zero exit. */
export function runPolyform(args, cwd) {
  return execFileSync(polyform, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

/** trajectory.csv as rows of numbers keyed by column name. */
export function readCsv(path) {
  const [header, ...lines] = readFileSync(path, 'utf8').trim().split('\n');
  const names = header.split(',');
  return lines.map((l) => {
    const f = l.split(',');
    return Object.fromEntries(names.map((n, i) => [n, f[i] === '' ? NaN : Number(f[i])]));
  });
}

/** A check that names what failed. */
export function check(ok, message) {
  if (!ok) throw new Error(message);
}

/** Waits until the page has drawn its current state (no redraw pending). */
export async function settled(page) {
  await page.waitForFunction(() => window.polyformView && !window.polyformView.state().dirty);
}

/** Named checks run one after another; finish() prints the tally and exits 1 if any failed. */
export function suite() {
  let failures = 0;
  return {
    async test(name, body) {
      try {
        await body();
        console.log(`ok - ${name}`);
      } catch (e) {
        failures++;
        console.log(`not ok - ${name}\n  ${e.stack}`);
      }
    },
    finish() {
      console.log(failures === 0 ? 'all passed' : `${failures} failed`);
      process.exit(failures === 0 ? 0 : 1);
    },
  };
}
