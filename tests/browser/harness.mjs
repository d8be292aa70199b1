// Shared set-up of the end-to-end tests: the project's own server (`cargo xtask serve`) and
// Debian's headless Chromium driven by playwright-core. Screenshots go to artifacts/browser/.
import { spawn } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import { chromium } from 'playwright-core';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const ARTIFACTS = path.join(ROOT, 'artifacts', 'browser');

/**
 * A wasm module of web/ (`pkg` or `pkg-on-demand`) as the page starts it: initialised, and
 * its texts from the English catalog (the page hands each module its language's).
 */
export async function loadWasm(dir) {
  const name = dir === 'pkg' ? 'power_assist_web_main' : 'power_assist_web_on_demand';
  const m = await import(path.join(ROOT, 'web', dir, `${name}.js`));
  await m.default({ module_or_path: readFileSync(path.join(ROOT, 'web', dir, `${name}_bg.wasm`)) });
  m.set_catalog(readFileSync(path.join(ROOT, 'web/i18n/en.json'), 'utf8'));
  return m;
}
mkdirSync(ARTIFACTS, { recursive: true });

// The project's server over dist/ (or `dir`); `slot` keeps two servers of one file apart.
export async function startServer({ dir = null, slot = 0 } = {}) {
  const port = 18000 + ((process.pid * 4 + slot) % 8000);
  const args = ['run', '-q', '-p', 'xtask', '--', 'serve', '--no-build', '--port', String(port)];
  if (dir) args.push('--dir', dir);
  const proc = spawn('cargo', args, {
    cwd: ROOT, stdio: ['ignore', 'pipe', 'inherit'],
  });
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('server did not start in 120 s')), 120_000);
    proc.stdout.on('data', (d) => {
      const m = String(d).match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) { clearTimeout(timer); resolve(m[0]); }
    });
    proc.on('exit', (code) => reject(new Error(`server exited with ${code}`)));
  });
  return { url, stop: () => proc.kill() };
}

// The two sizes a page is judged at: a projector and a touch phone.
export const JUDGED_SIZES = [['1280x720', { width: 1280, height: 720 }, false], ['390x844', { width: 390, height: 844 }, true]];

// A page of the server at one of JUDGED_SIZES, ready (for the screenshot scripts).
export async function readyPageAt(browser, url, viewport, touch) {
  const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]');
  return { context, page };
}

export async function launch() {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

// A page with its console errors collected; resolves once the wasm module is running.
export async function openPage(browser, url, { viewport = { width: 1600, height: 1000 }, screen = 'winch', touch = false } = {}) {
  const context = await browser.newContext({ viewport, acceptDownloads: true, ...(touch ? { hasTouch: true, isMobile: true } : {}) });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  // A first visit opens on the Intro; most tests work on the Lab.
  if (screen !== 'intro') await page.click(`#tab-${screen}`);
  // The Arm screen's model comes with the on-demand module, loaded when the screen first opens.
  if (screen === 'arm') await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
  return { page, errors, context };
}

// Runs the Fig. 7(a) preset's protocol to the end; resolves with the frozen table's rows.
export async function runFig7a(page) {
  await page.selectOption('#preset', 'fig7a');
  await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 30_000 });
  return page.evaluate(() => JSON.parse(window.__lab.preset_report()).rows);
}

export async function shot(page, name) {
  // A full-page screenshot scrolls the page (on a phone it left the weight 630 px above the
  // screen for the drag after it): the student's scroll position is put back.
  const y = await page.evaluate(() => window.scrollY);
  await page.screenshot({ path: path.join(ARTIFACTS, `${name}.png`), fullPage: true });
  await page.evaluate((top) => window.scrollTo(0, top), y);
}

export const simTime = (page) => page.evaluate(() => window.__lab.time_s());

// Waits until the simulation has run `seconds` of simulated time since now.
export async function runFor(page, seconds) {
  const t0 = await simTime(page);
  await page.waitForFunction((t) => window.__lab.time_s() >= t, t0 + seconds, { timeout: 60_000, polling: 100 });
}

// Mean of true and detected manual torque over the last `seconds` of the recorded run.
export const meanTorques = (page, seconds) => page.evaluate((w) => {
  const rows = window.__lab.csv().trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
  const end = rows[rows.length - 1][0];
  const tail = rows.filter((r) => r[0] >= end - w);
  const mean = (i) => tail.reduce((s, r) => s + r[i], 0) / tail.length;
  return { true: mean(6), detected: mean(7), n: tail.length };
}, seconds);

// Presses the mouse on the winch's weight (scrolled into view); returns where, in page px, the
// scene's box and its scale in px per metre, for a drag to move from there.
export async function grabWeight(page) {
  const scene = page.locator('#scene');
  await scene.scrollIntoViewIfNeeded();
  const box = await scene.boundingBox();
  const x = box.x + Number(await scene.getAttribute('data-weight-x'));
  const y = box.y + Number(await scene.getAttribute('data-weight-y'));
  const pxPerM = await page.evaluate(() => JSON.parse(window.__lab.readouts()).px_per_m);
  await page.mouse.move(x, y);
  await page.mouse.down();
  return { x, y, box, pxPerM };
}

// axe-core into the page. Evaluated through the DevTools protocol, not added as a script tag:
// the page's Content-Security-Policy allows its own scripts only, and rightly refuses a tag.
export async function injectAxe(page) {
  await page.evaluate(readFileSync(path.join(ROOT, 'tests/browser/node_modules/axe-core/axe.min.js'), 'utf8'));
}

// Counts the page's Content-Security-Policy violations from now on (window.__cspViolations).
export async function countCspViolations(page) {
  await page.evaluate(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(`${e.violatedDirective}: ${e.blockedURI}`));
  });
}
