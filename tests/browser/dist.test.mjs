// The classroom builds, in real headless Chromium: dist/ under a sub-path of a host, offline
// after the first visit, an update that replaces the old build whole, a page and a wasm of two
// builds refused, and the single HTML file from file:// with no network at all.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdirSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { startServer, launch, runFig7a, shot, countCspViolations, ARTIFACTS, ROOT } from './harness.mjs';

const VERSION = readFileSync(path.join(ROOT, 'Cargo.toml'), 'utf8').match(/^version = "([^"]+)"/m)[1];
const WORK = path.join(ARTIFACTS, 'dist-work');
const SITE = path.join(WORK, 'site'); // served; the page lives at /course/lab/
const LAB = path.join(SITE, 'course', 'lab');
const build = (name) => path.join(WORK, name);

// Two builds of the same sources that differ only by their label (--stamp), so every
// content-hashed name differs too.
function dist(name) {
  execFileSync('cargo', ['run', '-q', '-p', 'xtask', '--', 'dist', '--no-build', '--out', build(name), '--stamp', name],
    { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
}

function install(name) {
  rmSync(LAB, { recursive: true, force: true });
  mkdirSync(LAB, { recursive: true });
  cpSync(build(name), LAB, { recursive: true });
}

let server;
let browser;
before(async () => {
  rmSync(WORK, { recursive: true, force: true });
  dist('build-a');
  dist('build-b');
  install('build-a');
  server = await startServer({ dir: SITE, slot: 1 });
  browser = await launch();
});
after(async () => { await browser?.close(); server?.stop(); });

const labUrl = () => `${server.url}course/lab/`;
const footer = (page) => page.textContent('#build-label');

async function open(context, url, { screen = 'winch' } = {}) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  if (screen !== 'intro') await page.click(`#tab-${screen}`);
  return { page, errors };
}

function assertFig7a(rows) {
  const rate = rows.find((r) => r.quantity === 'initial rate');
  const vel = rows.find((r) => r.quantity === 'final velocity');
  // The native run's nominal values are 61.0 and 28.0; 5 % is the page tests' tolerance.
  assert.ok(Math.abs(rate.live - 61) < 0.05 * 61, `initial rate ${rate.live}`);
  assert.ok(Math.abs(vel.live - 28) < 0.05 * 28, `final velocity ${vel.live}`);
}

// The α-β map runs on the page's Web Workers (issue 26): all of its cells, none between frames.
async function mapOnWorkers(page) {
  await page.locator('#stability-panel').scrollIntoViewIfNeeded();
  await page.waitForSelector('#stability-panel[data-loaded=true]', { timeout: 20_000 });
  await page.click('#map-run');
  await page.waitForFunction(() => document.getElementById('stability-panel').dataset.mapDone === 'true', null, { timeout: 60_000 });
  assert.equal(await page.getAttribute('#stability-panel', 'data-map-workers'), 'done');
  assert.match(await page.textContent('#map-progress'), /Simulated all 299 runs/);
}

// The first visit's worker has cached the build, activated and taken control of the page.
const controlled = (page) => page.waitForFunction(async () => {
  const reg = await navigator.serviceWorker.getRegistration();
  return navigator.serviceWorker.controller !== null && reg?.active?.state === 'activated';
}, null, { timeout: 20_000, polling: 100 });
const cacheNames = (page) => page.evaluate(() => caches.keys());

test('dist/ served from a sub-path runs, shows its version and goes on offline', async () => {
  install('build-a');
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const { headers } = await fetch(labUrl());
  assert.match(headers.get('content-security-policy'), /^default-src 'self'; script-src 'self' 'wasm-unsafe-eval';/);
  const { page, errors } = await open(context, labUrl());
  await countCspViolations(page);
  assert.match(await footer(page), new RegExp(`Power Assist Lab ${VERSION.replaceAll('.', '\\.')}\\+[0-9a-f]{12}(\\.dirty)?-build-a`));
  assertFig7a(await runFig7a(page));
  // The hosted page runs under its policy (the server's header and its own meta) with no
  // violation: its scripts, wasm, stylesheet and service worker are all its own.
  assert.deepEqual(await page.evaluate(() => window.__cspViolations), []);
  await controlled(page);
  assert.equal((await cacheNames(page)).length, 1);

  await context.setOffline(true);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  // The page says it is offline. Debian's Chromium 148.0.7778.167 with playwright-core 1.64.1
  // starts a document reloaded under the emulated offline network with navigator.onLine still
  // true (156.0.8078.149 did not); the emulation switched on the live page fires the page's
  // 'offline' event and sets onLine, so the message is checked after that.
  if (await page.evaluate(() => navigator.onLine)) {
    await context.setOffline(false);
    await context.setOffline(true);
    await page.waitForFunction(() => !navigator.onLine, null, { timeout: 5_000 });
  }
  assert.match(await page.textContent('#net-state'), /Offline/);
  await page.click('#tab-winch');
  assertFig7a(await runFig7a(page));
  // The estimator module was not part of the first load, but the worker keeps it for offline use.
  await page.locator('#estimators-panel').scrollIntoViewIfNeeded();
  await page.waitForSelector('#estimators-panel[data-loaded=true]', { timeout: 20_000 });
  // The map's workers start offline too: their script is in the cache.
  await mapOnWorkers(page);
  await shot(page, '20-dist-offline');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a new build waits until the student reloads, then replaces the old cache whole', async () => {
  install('build-a');
  // The student's browser asks for reduced motion: the page stays still until Play. Measured
  // on Debian's headless Chromium 156.0.8078.149 and not understood: while the simulation
  // plays, registration.update() called from the page never settles (nor one asked by the
  // worker), and the same call from an idle page of the origin, or from this page paused,
  // finds the new build at once. Chromium .73 settled it after 3 s on the Intro. The update
  // itself is what this test checks, so the page is kept still.
  const context = await browser.newContext({ reducedMotion: 'reduce' });
  // A first visit opens on the Intro, and this one stays there: after a first visit that
  // had switched to the Lab screen, or lasted under about 3 s after the worker activated,
  // update() never settled either (the same with Python's http.server).
  const { page, errors } = await open(context, labUrl(), { screen: 'intro' });
  await controlled(page);
  await page.waitForTimeout(3000);
  const requests = [];
  page.on('request', (r) => requests.push(new URL(r.url()).pathname));

  // The host now has build B only: build A's files are gone from it.
  install('build-b');
  await page.reload();
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  // Still build A, whole, from its cache: a page of A with a model of B would have been refused.
  assert.match(await footer(page), /-build-a/);
  await page.waitForSelector('#update-ready:not([hidden])', { timeout: 20_000 });
  assert.equal(await page.evaluate(() => document.querySelector('#panic').hidden), true);
  // Files whose content is the same in both builds (the stylesheet) share their name.
  const aNames = readdirSync(build('build-a'));
  const bNames = readdirSync(build('build-b')).filter((n) => !aNames.includes(n));
  assert.ok(requests.some((p) => p.endsWith('.wasm')), 'the page asked for its wasm');
  for (const p of requests.filter((q) => /\.[0-9a-f]{16}\./.test(q))) {
    assert.ok(!bNames.includes(path.basename(p)), `build A's page asked for build B's ${p}`);
  }

  await Promise.all([page.waitForEvent('load'), page.click('#update-ready')]);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  assert.match(await footer(page), /-build-b/);
  await page.waitForFunction(() => caches.keys().then((k) => k.length === 1), null, { timeout: 10_000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('a page and a wasm from different builds are refused with a message, not run', async () => {
  install('build-a');
  // A host that mixed the two builds: A's page and names, B's wasm bytes.
  const pageWasm = (f) => /^power_assist_web_main_bg\.[0-9a-f]{16}\.wasm$/.test(f);
  const wasmA = readdirSync(LAB).find(pageWasm);
  const wasmB = readdirSync(build('build-b')).find(pageWasm);
  for (const ext of ['', '.gz', '.br']) cpSync(path.join(build('build-b'), wasmB + ext), path.join(LAB, wasmA + ext));
  const context = await browser.newContext({ serviceWorkers: 'block' });
  const page = await context.newPage();
  await page.goto(labUrl());
  await page.waitForSelector('#panic:not([hidden])', { timeout: 20_000 });
  assert.match(await page.textContent('#panic'), /build-a.*build-b.*different builds/);
  assert.equal(await page.evaluate(() => document.body.dataset.ready), undefined);
  await context.close();
  install('build-a');
});

test('the single HTML file runs from file:// with no network request', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const network = [];
  context.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) network.push(r.url()); });
  const file = pathToFileURL(path.join(build('build-a'), 'power-assist-lab.html')).href;
  const { page, errors } = await open(context, file);
  // Its own Content-Security-Policy (the inline module and stylesheet by hash, no network)
  // is in force and nothing the page does violates it.
  const policy = await page.locator('meta[http-equiv=Content-Security-Policy]').getAttribute('content');
  assert.match(policy, /default-src 'none'; script-src 'sha256-[A-Za-z0-9+/=]+' 'wasm-unsafe-eval' blob:; style-src 'sha256-/);
  await countCspViolations(page);
  assert.match(await footer(page), /Power Assist Lab .*-build-a/);
  assertFig7a(await runFig7a(page));
  // The estimator module comes from the file too (its glue as a blob, its wasm as base64).
  await page.locator('#estimators-panel').scrollIntoViewIfNeeded();
  await page.waitForSelector('#estimators-panel[data-loaded=true]', { timeout: 20_000 });
  // The map's workers from the file: their script and the glue from blobs, under the policy.
  await mapOnWorkers(page);
  await shot(page, '21-single-file');
  assert.deepEqual(await page.evaluate(() => window.__cspViolations), []);
  assert.deepEqual(network, []);
  assert.deepEqual(errors, []);
  await context.close();
});

// Two labs on one host, in two folders (two course pages, two projects' GitHub Pages), each
// keep their own offline copy: a build's worker once deleted every other lab's cache.
test('two labs served from two folders of one host keep each other\'s offline copies', async () => {
  install('build-a');
  const other = path.join(SITE, 'course', 'other');
  rmSync(other, { recursive: true, force: true });
  mkdirSync(other, { recursive: true });
  cpSync(build('build-b'), other, { recursive: true });
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const { page, errors } = await open(context, labUrl(), { screen: 'intro' });
  await controlled(page);
  await page.goto(`${server.url}course/other/`);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  await controlled(page);
  assert.match(await footer(page), /-build-b/);
  assert.equal((await cacheNames(page)).length, 2);
  await context.setOffline(true);
  await page.goto(labUrl());
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  assert.match(await footer(page), /-build-a/);
  assert.deepEqual(errors, []);
  await context.close();
  rmSync(other, { recursive: true, force: true });
});
