// The stability lab as a student uses it, in real headless Chromium: the poles follow α, the
// map marks the present point and computes its nonlinear cells without stopping the page, and
// the explorer's bad values are refused by name. Screenshots: artifacts/browser/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, launch, openPage, shot, ARTIFACTS, ROOT } from './harness.mjs';

let server;
let browser;
before(async () => { server = await startServer({ slot: 2 }); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

const panelData = (page) => page.evaluate(() => ({ ...document.getElementById('stability-panel').dataset }));

// Sets the stability lab's α slider with the keyboard from its present value, then waits for
// the panel to show that α.
async function alphaTo(page, target) {
  const now = Number(await page.inputValue('#stab-alpha'));
  await page.focus('#stab-alpha');
  const steps = Math.round((target - now) / 0.01);
  for (let i = 0; i < Math.abs(steps); i += 1) await page.keyboard.press(steps > 0 ? 'ArrowRight' : 'ArrowLeft');
  await page.waitForFunction((a) => Math.abs(JSON.parse(window.__lab.stability_json()).alpha - a) < 1e-9
    && document.getElementById('stab-damping').textContent !== '–', target);
  await page.waitForTimeout(300); // the panel redraws 80 ms after the last change
}

test('raising α moves the slow pair towards the stability boundary', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.locator('#stability-panel').scrollIntoViewIfNeeded();
  const damping = [];
  for (const a of [0.5, 0.8, 0.9, 0.95]) {
    await alphaTo(page, a);
    const d = await panelData(page);
    // At 0.9 the loop settles by the ringing rule, but swings 40 % past its final speed (the
    // word "settles" alone contradicted the run beside it); at 0.5 it does not swing past.
    if (a === 0.5) assert.equal(await page.textContent('#stab-rings'), 'settles');
    if (a === 0.9) assert.match(await page.textContent('#stab-rings'), /^settles after swinging 40 % past its final speed$/);
    damping.push(Number(d.damping));
    // The mirror drives the assist law's own slider: one setting, two places to move it.
    assert.equal(Number(await page.inputValue('#alpha')), a);
    assert.equal(Number(await page.textContent('#stab-damping')).toFixed(3), Number(d.damping).toFixed(3));
  }
  for (let i = 1; i < damping.length; i += 1) assert.ok(damping[i] < damping[i - 1], `damping ratio falls: ${damping}`);
  assert.match(await page.textContent('#stab-limit'), /^1\.0\d at 1\.\d\d Hz$/);
  assert.equal((await panelData(page)).state, 'rings', 'α = 0.95 rings');
  assert.equal(await page.textContent('#stab-rings'), 'rings, then settles');
  // Past the limit the page says the swing grows, not that it rings.
  await alphaTo(page, 1.1);
  assert.equal((await panelData(page)).state, 'hunts');
  assert.match(await page.textContent('#stability-note'), /hunts: its swing at 1\.\d\d Hz grows/);
  await alphaTo(page, 0.95);
  await shot(page, '30-stability-poles');
  assert.deepEqual(errors, []);
  await context.close();
});

// Issue 27's frequency response beside the poles: the Bode plots are drawn, and the margins
// read what the stability lab says: at β = 0 the gain margin takes α to its limit
// (α · 10^(GM/20), docs/frequency-response.md), the phase margin is none below α ≈ 1.01 and
// changes sign at the limit.
test('the Bode plots follow α, and their margins meet the stability lab at its α limit', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.locator('#bode-loop-plot').scrollIntoViewIfNeeded();
  await page.focus('#stab-beta');
  for (let i = 0; i < 130 && Number(await page.inputValue('#stab-beta')) > 0; i += 1) await page.keyboard.press('ArrowLeft');
  const margins = [];
  for (const a of [0.5, 0.85, 0.95]) {
    await alphaTo(page, a);
    const d = await panelData(page);
    const limit = await page.evaluate(() => JSON.parse(window.__lab.stability_json()).alpha_limit);
    const reached = a * 10 ** (Number(d.gainMargin) / 20);
    assert.ok(Math.abs(reached / limit - 1) < 1e-4, `α = ${a}: GM ${d.gainMargin} dB reaches ${reached}, limit ${limit}`);
    assert.equal(d.phaseMargin, '', `α = ${a}: no phase margin below α ≈ 1.01`);
    assert.match(await page.textContent('#bode-pm'), /^∞ \(none to read\): \|L\| stays below 1/);
    margins.push(Number(d.gainMargin));
  }
  assert.ok(margins[0] > margins[1] && margins[1] > margins[2], `the gain margin shrinks: ${margins}`);
  // The same crate in wasm as natively: the page's margin is `power-assist bode`'s, to the bit
  // (the page's rig carries no auxiliary weight).
  const cli = process.env.POWER_ASSIST_CLI;
  const args = ['bode', '--alpha', '0.95', '--beta', '0', '--aux-mass-kg', '0', '--json'];
  const native = JSON.parse(cli
    ? execFileSync(cli, args, { cwd: ROOT, encoding: 'utf8' })
    : execFileSync('cargo', ['run', '--release', '-q', '-p', 'power-assist-cli', '--', ...args], { cwd: ROOT, encoding: 'utf8' }));
  const now = await panelData(page);
  assert.equal(Number(now.gainMargin), native.gain_margin_db);
  assert.equal(Number(now.modulusMargin), native.modulus_margin);
  // The page's rig carries no auxiliary weight: 0.69 dB at 1.56 Hz at α = 0.95 (the CLI's
  // default, with the 0.1 kg weight, reads 0.67 dB at 1.51 Hz).
  assert.match(await page.textContent('#bode-gm'), /^0\.69 dB at 1\.56 Hz$/);
  // Each chart is drawn (not blank) and named for a screen reader.
  for (const id of ['bode-admittance-plot', 'bode-loop-plot']) {
    const inked = await page.evaluate((c) => {
      const el = /** @type {HTMLCanvasElement} */ (document.getElementById(c));
      const px = el.getContext('2d').getImageData(0, 0, el.width, el.height).data;
      let n = 0;
      for (let k = 0; k < px.length; k += 4) if (px[k] < 200 && px[k + 2] > 120) n += 1; // the blue or orange curves' pixels
      return n;
    }, id);
    assert.ok(inked > 500, `${id}: ${inked} coloured pixels`);
    assert.ok((await page.getAttribute(`#${id}`, 'aria-label')).startsWith('Bode plot'));
  }
  // Just below and above the limit the phase margin is a number, and changes sign.
  await alphaTo(page, 1.02);
  assert.ok(Number((await panelData(page)).phaseMargin) > 0, 'α = 1.02: phase margin above 0');
  await alphaTo(page, 1.05);
  assert.ok(Number((await panelData(page)).phaseMargin) < 0, 'α = 1.05: phase margin below 0');
  assert.ok(Number((await panelData(page)).gainMargin) < 0, 'α = 1.05: gain margin below 0');
  await alphaTo(page, 0.95);
  await page.locator('#bode-title').scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(ARTIFACTS, '33-bode-1280x720.png') });
  // Ideal sensors leave no linear picture: no chart from the settings before stays drawn.
  await page.evaluate(() => { const d = document.getElementById('ideal-sensors').closest('details'); if (d) d.open = true; });
  await page.check('#ideal-sensors');
  // (The lab redraws when it is on screen: the box is far above it.)
  await page.locator('#bode-title').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('bode-gm').textContent === '–');
  const left = await page.evaluate(() => {
    const el = /** @type {HTMLCanvasElement} */ (document.getElementById('bode-loop-plot'));
    return el.getContext('2d').getImageData(0, 0, el.width, el.height).data.some((v, k) => k % 4 === 3 && v > 0);
  });
  assert.equal(left, false, 'the loop gain chart is cleared');
  assert.equal((await panelData(page)).gainMargin, undefined);
  await page.uncheck('#ideal-sensors');
  assert.deepEqual(errors, []);
  await context.close();
});

// The margins' readouts are sentences: on a phone they wrap, and the page stays 390 px wide
// (one that did not widened the page to 853 px, and a finger's tap on Check met the sliders).
test('on a phone the Bode plots and their margins fit the screen\'s width', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 390, height: 844 }, touch: true });
  await page.locator('#bode-margins').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('stability-panel').dataset.loaded === 'true', null, { timeout: 20_000 });
  await page.waitForFunction(() => document.getElementById('bode-pm').textContent !== '–');
  const widths = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, screen: innerWidth, pm: document.getElementById('bode-pm').getBoundingClientRect().right }));
  assert.ok(widths.page <= 390 && widths.screen === 390 && widths.pm <= 390, JSON.stringify(widths));
  await page.locator('#bode-title').scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(ARTIFACTS, '33-bode-390x844.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the map marks the present point and computes its cells while the page keeps running', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  const map = page.locator('#map-plot');
  await map.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('map-plot').hasAttribute('data-present-x'));
  const at = async () => [Number(await map.getAttribute('data-present-x')), Number(await map.getAttribute('data-present-y'))];
  const [x0, y0] = await at();
  const box = await map.boundingBox();
  assert.ok(x0 > 0 && x0 < box.width && y0 > 0 && y0 < box.height, `present point inside the map: ${x0}, ${y0}`);
  await alphaTo(page, 0.3);
  const [x1] = await at();
  assert.ok(x1 > x0 + 20, `the present point moves right with α: ${x0} → ${x1}`);

  // Simulate the map while the winch runs; count the frames and the simulated time meanwhile.
  await page.evaluate(() => { window.__perf.samples.length = 0; window.__perf.frames = 0; window.__perf.workMs = 0; window.__perf.maxMs = 0; });
  const frameLog = page.evaluate(() => new Promise((resolve) => {
    const intervals = [];
    let last = performance.now();
    const t0 = last;
    const simT0 = window.__lab.time_s();
    const step = (now) => {
      intervals.push(now - last);
      last = now;
      if (now - t0 < 3000) requestAnimationFrame(step);
      else resolve({ gaps: intervals, sim_s: window.__lab.time_s() - simT0, wall_s: (now - t0) / 1000 });
    };
    requestAnimationFrame(step);
  }));
  await page.click('#map-run');
  const frames = await frameLog;
  await page.waitForFunction(() => document.getElementById('stability-panel').dataset.mapDone === 'true', null, { timeout: 120_000 });
  const progress = await page.textContent('#map-progress');
  assert.match(progress, /Simulated all 299 runs in \d+\.\d s/);
  // On the page's Web Workers, one per core (at least 2), not between frames.
  assert.equal(await page.getAttribute('#stability-panel', 'data-map-workers'), 'done');
  const gaps = frames.gaps.slice(1).sort((a, b) => a - b);
  const report = {
    frames: gaps.length,
    mean_frame_ms: gaps.reduce((s, g) => s + g, 0) / gaps.length,
    p95_frame_ms: gaps[Math.floor(0.95 * gaps.length)],
    max_frame_ms: gaps[gaps.length - 1],
    simulated_s_per_wall_s: frames.sim_s / frames.wall_s,
    map: progress,
    map_s: Number(await page.getAttribute('#stability-panel', 'data-map-ms')) / 1000,
    workers: await page.evaluate(() => Math.max(2, navigator.hardwareConcurrency || 2)),
  };
  writeFileSync(path.join(ARTIFACTS, 'perf-stability-map.json'), JSON.stringify(report, null, 2));
  // Reported, not asserted as timings: the page kept animating and the winch kept running.
  assert.ok(frames.sim_s > 0.5 * frames.wall_s, `the winch ran on: ${JSON.stringify(report)}`);
  assert.ok(gaps.length > 30, `frames went on: ${JSON.stringify(report)}`);
  await shot(page, '31-stability-map');
  // A simulated map is kept when the hardware changes; it says it is for earlier settings.
  await page.focus('#rolloff');
  for (let i = 0; i < 5; i += 1) await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /earlier settings/.test(document.getElementById('map-progress').textContent));
  assert.deepEqual(errors, []);
  await context.close();
});

// Stop ends every worker: no cell arrives after it, and Simulate starts the map again.
test('Stop stops the map\'s workers, and the map can run again', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.locator('#map-plot').scrollIntoViewIfNeeded();
  await page.waitForSelector('#stability-panel[data-loaded=true]');
  await page.click('#map-run');
  await page.waitForFunction(() => /Simulated \d+ of 299/.test(document.getElementById('map-progress').textContent), null, { timeout: 20_000 });
  await page.click('#map-stop');
  assert.equal(await page.getAttribute('#stability-panel', 'data-map-workers'), 'stopped');
  const stopped = await page.textContent('#map-progress');
  await page.waitForTimeout(800);
  assert.equal(await page.textContent('#map-progress'), stopped, 'nothing arrives after Stop');
  assert.equal(await page.getAttribute('#stability-panel', 'data-map-done'), null);
  assert.equal(await page.isDisabled('#map-run'), false);
  await page.click('#map-run');
  await page.waitForFunction(() => document.getElementById('stability-panel').dataset.mapDone === 'true', null, { timeout: 60_000 });
  assert.equal(await page.getAttribute('#stability-panel', 'data-map-workers'), 'done');
  // The workers stay after a finished map: the next one runs on them.
  await page.click('#map-run');
  await page.waitForFunction(() => document.getElementById('stability-panel').dataset.mapDone === 'true', null, { timeout: 60_000 });
  assert.equal(await page.getAttribute('#stability-panel', 'data-map-workers'), 'done');
  assert.match(await page.textContent('#map-progress'), /Simulated all 299 runs/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('explorer values are refused by name with their range, and sliders read their value', async () => {
  const { page, context } = await openPage(browser, `${server.url}?filter_order=3`);
  assert.match(await page.textContent('#message'), /filter_order/);
  await page.goto(`${server.url}?delay_samples=2.5`);
  await page.waitForSelector('body[data-ready=true]');
  assert.match(await page.textContent('#message'), /delay_samples must be a whole number in \[0, 40\], got 2\.5/);
  // An old saved state without the new settings still loads (their defaults).
  const old = JSON.parse(await page.evaluate(() => window.__lab.settings_json()));
  for (const k of ['filter_order', 'rolloff_hz', 'delay_samples', 'hand_mass_kg', 'hand_stiffness', 'hand_damping']) delete old[k];
  old.alpha = 0.42;
  await page.evaluate((s) => localStorage.setItem('power-assist-lab.settings', JSON.stringify(s)), old);
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(JSON.parse(await page.evaluate(() => window.__lab.settings_json())).alpha, 0.42, 'a saved state from before is kept');
  // The defect this guards against: "300" was shown as "3" (trailing zeros stripped).
  await page.click('#tab-winch');
  assert.equal(await page.textContent('output[for=hand-stiffness]'), '300');
  await context.close();
});
