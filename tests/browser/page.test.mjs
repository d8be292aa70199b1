// The page as a student uses it, in real headless Chromium: load, drag, keys, toggles,
// presets, sharing, export, bad input, keyboard reach. Screenshots: artifacts/browser/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { startServer, launch, openPage, shot, runFor, meanTorques, grabWeight, runFig7a, injectAxe, ARTIFACTS, ROOT } from './harness.mjs';

let server;
let browser;
before(async () => { server = await startServer(); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

test('the page loads with no console errors and shows scene, plots and equations', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await runFor(page, 1.0);
  for (const id of ['scene', 'velocity-plot', 'accel-plot', 'torque-plot', 'motor-plot']) {
    const box = await page.locator(`#${id}`).boundingBox();
    assert.ok(box.width > 100 && box.height > 100, `${id} is visible`);
  }
  assert.match(await page.innerHTML('#equations'), /<math/);
  await shot(page, '01-loaded');
  assert.deepEqual(errors, []);
  await context.close();
});

test('dragging the weight down gives a positive manual torque that the detector follows', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  // Pull steadily, as a hand does: 4.6 mm every 20 ms of simulated time (0.23 m/s), 2.5 s, in
  // metres whatever the scene's scale. The run is paused and advanced by the test, 20 ms a
  // step, so that a busy machine cannot slow the hand against the simulation.
  await page.click('#pause');
  const { x, y, box, pxPerM } = await grabWeight(page);
  const tops = new Set();
  for (let i = 1; i <= 125; i += 1) {
    await page.mouse.move(x, y + 0.0046 * pxPerM * i);
    await page.evaluate(() => window.__lab.advance(0.02));
    await page.waitForTimeout(5);
    if (i % 5 === 0) tops.add((await page.locator('#scene').boundingBox()).y);
  }
  // The scene stays put under the pointer (a readout that wrapped to a second line once moved
  // it 34 px, and the weight with it: a 22 N jerk every half second).
  assert.deepEqual([...tops], [box.y], 'the scene does not move while dragged');
  const m = await meanTorques(page, 1.5);
  await shot(page, '02-drag');
  await page.mouse.up();
  assert.ok(m.true > 1e-3, `positive manual torque, got ${m.true}`);
  // Once the 10 Hz filter has settled the detector's mean is within 15 % of the truth: the
  // pointer's force steps with each mouse event, and the filter lags those steps.
  assert.ok(Math.abs(m.detected - m.true) < 0.15 * m.true, `detected ${m.detected} vs true ${m.true}`);
  assert.deepEqual(errors, []);
  await context.close();
});

async function steadyVelocityWithKey(page) {
  await page.focus('#scene');
  await page.keyboard.down('ArrowDown');
  await runFor(page, 3.0);
  const v = await page.evaluate(() => JSON.parse(window.__lab.readouts()).velocity_rad_s);
  await page.keyboard.up('ArrowDown');
  return v;
}

test('viscous compensation: a constant push reaches a higher steady velocity with β on', async () => {
  const { page, context } = await openPage(browser, server.url);
  // Default: α = 0, β = 0, γ = δ = 1; the key pushes 1 N (0.01 N m): θ̇ = 0.01/F_b = 28.2 rad/s.
  await page.click('#reset');
  const off = await steadyVelocityWithKey(page);
  await page.fill('#beta', '0.5');
  await page.dispatchEvent('#beta', 'input');
  await page.click('#reset');
  const on = await steadyVelocityWithKey(page);
  await shot(page, '03-beta-on');
  // Eq. (25): halving (1 − β) F_b doubles the velocity; within 10 % (filter lag, D/A steps).
  assert.ok(Math.abs(off - 28.2) < 0.1 * 28.2, `β off: ${off}`);
  assert.ok(Math.abs(on / off - 2) < 0.2, `β on: ${on} vs ${off}`);
  await context.close();
});

test('Coulomb compensation: without γ a 1 N push cannot break the static friction', async () => {
  const { page, context } = await openPage(browser, server.url);
  await page.uncheck('#gamma-on');
  await page.click('#reset');
  const v = await steadyVelocityWithKey(page);
  assert.ok(Math.abs(v) < 0.05, `weight stays: ${v}`);
  await page.check('#gamma-on');
  await page.click('#reset');
  const moving = await steadyVelocityWithKey(page);
  assert.ok(moving > 20, `with γ the push moves it: ${moving}`);
  await context.close();
});

test('the Fig. 7(a) preset shows 61 rad/s² and 28 rad/s within the native tolerance', async () => {
  const { page, context } = await openPage(browser, server.url);
  // The 4 s protocol runs, then the page pauses and the table freezes.
  const rows = await runFig7a(page);
  await page.waitForTimeout(600); // the report refreshes every 30 frames
  await shot(page, '04-fig7a');
  const rate = rows.find((r) => r.quantity === 'initial rate');
  const vel = rows.find((r) => r.quantity === 'final velocity');
  assert.equal(rate.paper, 61);
  assert.ok(Math.abs(rate.live - 61) < 0.05 * 61, `initial rate ${rate.live}`);
  assert.ok(Math.abs(vel.live - 28) < 0.05 * 28, `final velocity ${vel.live}`);
  const cells = await page.locator('#preset-report tbody tr').first().locator('td').allTextContents();
  assert.match(cells[1], /^61.*\(calibration\)/);
  // Fig. 7(a) calibrates J and F_b; its D/A band, calibrated again at each offset, holds the paper's numbers, as reproduce's does.
  assert.equal(rate.role, 'input');
  assert.ok(rate.band[0] <= 61 && 61 <= rate.band[1], `band ${rate.band}`);
  assert.ok(vel.band[0] <= 28 && 28 <= vel.band[1], `band ${vel.band}`);
  await context.close();
});

test('every preset loads and runs with no error', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  const ids = await page.$$eval('#preset option', (os) => os.map((o) => o.value).filter((v) => v !== 'custom'));
  assert.equal(ids.length, 14);
  for (const id of ids) {
    await page.selectOption('#preset', id);
    await runFor(page, 0.3);
    if (id === 'fig9c' || id === 'free-handling') await shot(page, `05-preset-${id}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a copied link restores the settings, and a reload keeps them', async () => {
  const { page, context } = await openPage(browser, server.url);
  await page.focus('#alpha');
  for (let i = 0; i < 30; i += 1) await page.keyboard.press('ArrowRight');
  await page.uncheck('#delta-on');
  const link = await page.inputValue('#share-url');
  assert.match(link, /alpha=0\.3/);
  const other = await openPage(browser, link);
  assert.equal(await other.page.inputValue('#alpha'), '0.3');
  assert.equal(await other.page.isChecked('#delta-on'), false);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.inputValue('#alpha'), '0.3');
  await other.context.close();
  await context.close();
});

test('CSV export contains the run with the CLI columns', async () => {
  const { page, context } = await openPage(browser, server.url);
  await runFor(page, 0.5);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const file = path.join(ARTIFACTS, 'run.csv');
  await download.saveAs(file);
  const lines = readFileSync(file, 'utf8').trim().split('\n');
  // The first line names the build that made the run (a comment line for pandas or R).
  const label = await page.getAttribute('meta[name="power-assist-build"]', 'content');
  assert.match(label, /^\d+\.\d+\.\d+\+[0-9a-f]{12}/);
  assert.equal(lines[0], `# Power Assist Lab ${label}`);
  // The second, the settings that made it, as the settings file holds them (issue 24).
  assert.ok(lines[1].startsWith('# settings: '), lines[1]);
  assert.deepEqual(JSON.parse(lines[1].slice('# settings: '.length)), JSON.parse(await page.evaluate(() => window.__lab.settings_json())));
  assert.equal(lines[2], 't_s,theta_rad,omega_rad_s,omega_meas_rad_s,accel_meas_rad_s2,motor_torque_nm,manual_torque_nm,detected_manual_torque_nm');
  // At least 0.5 s of 0.26 ms control periods.
  assert.ok(lines.length > 1900, `${lines.length} lines`);
  await context.close();
});

test('exported settings name their build and import again unchanged', async () => {
  const { page, context } = await openPage(browser, `${server.url}?preset=fig8b`);
  const exported = await page.evaluate(() => window.__lab.settings_json());
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const file = path.join(ARTIFACTS, 'settings.json');
  await download.saveAs(file);
  const saved = JSON.parse(readFileSync(file, 'utf8'));
  assert.match(saved.build, /^Power Assist Lab \d+\.\d+\.\d+\+[0-9a-f]{12}/);
  await page.selectOption('#preset', 'fig7a');
  await page.setInputFiles('#import-json', file);
  await page.waitForFunction((s) => window.__lab.settings_json() === s, exported, { timeout: 5_000 });
  assert.equal(await page.textContent('#message'), '');
  assert.match(await page.textContent('#build-label'), /^Power Assist Lab \d+\.\d+\.\d+\+/);
  await context.close();
});

test('invalid input shows a message naming the value and keeps the last good settings', async () => {
  const { page, context } = await openPage(browser, `${server.url}?alpha=abc`);
  assert.match(await page.textContent('#message'), /alpha must be a number in \[0, 1\.2\]/);
  const bad = JSON.parse(await page.evaluate(() => window.__lab.settings_json()));
  bad.beta = 5;
  const file = path.join(ARTIFACTS, 'bad-settings.json');
  writeFileSync(file, JSON.stringify(bad));
  await page.setInputFiles('#import-json', file);
  await page.waitForFunction(() => /beta must be/.test(document.getElementById('message').textContent));
  assert.notEqual(await page.inputValue('#beta'), '5');
  await shot(page, '06-invalid-input');
  await context.close();
});

test('every control is reachable by keyboard', async () => {
  const { page, context } = await openPage(browser, server.url);
  await page.click('summary:has-text("Sensors")'); // open "Sensors and identification"
  await page.selectOption('#law', 'gain-voltage'); // G is enabled, α-δ disabled
  const seen = new Set();
  await page.focus('body');
  for (let i = 0; i < 140; i += 1) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName));
  }
  for (const id of ['scene', 'preset', 'law', 'gain', 'aux-weight', 'play', 'pause', 'step', 'reset', 'speed', 'keys-help',
    'export-csv', 'export-json', 'import-json', 'ideal-sensors', 'cutoff-hz']) {
    assert.ok(seen.has(id), `#${id} reachable by Tab`);
  }
  // Under eq. (16) the terms are reachable, and G (idle there) is not.
  await page.selectOption('#law', 'variable');
  seen.clear();
  await page.focus('body');
  for (let i = 0; i < 140; i += 1) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName));
  }
  for (const id of ['alpha', 'beta', 'gamma', 'delta', 'alpha-on']) assert.ok(seen.has(id), `#${id} reachable by Tab`);
  await context.close();
});

// At 1280x720, the projector size issue 12's frame goal names (mean 3 ms, p95 8 ms).
test('performance: frame work, wasm speed and transfer size (reported, not asserted as timings)', async () => {
  const { page, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.selectOption('#preset', 'fig9c');
  // The frames of the run, not of the start: the first ones measure each new label once.
  await page.waitForTimeout(500);
  await page.evaluate(() => { const p = window.__perf; p.frames = 0; p.workMs = 0; p.maxMs = 0; p.samples.length = 0; });
  await page.waitForTimeout(3000);
  const perf = await page.evaluate(() => {
    const p = window.__perf;
    const sorted = [...p.samples].sort((a, b) => a - b);
    // Best of three 10 s runs of the Fig. 7(d) loop, as criterion's native figure is a best estimate.
    let wasmMs = Infinity;
    for (let i = 0; i < 3; i += 1) {
      const t0 = performance.now();
      window.__lab.constructor.benchmark(10);
      wasmMs = Math.min(wasmMs, performance.now() - t0);
    }
    return { frames: p.frames, meanMs: p.workMs / p.frames, p95Ms: sorted[Math.floor(0.95 * sorted.length)], wasmSimSecondsPerWallSecond: 10 / (wasmMs / 1000) };
  });
  const sizes = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => ({ name: r.name, bytes: r.encodedBodySize })));
  writeFileSync(path.join(ARTIFACTS, 'perf.json'), JSON.stringify({ ...perf, resources: sizes }, null, 2));
  assert.ok(perf.frames > 10);
  await context.close();
});

// The defect: plotters measured every title, tick label and legend entry of every chart by
// adding a <span> to the page and reading its offsetHeight, which makes the browser lay the
// whole page out again; four charts did that about sixty times a draw (6.1 ms of a frame's
// 6.1 ms work at 1280x720, 3.0 ms with each text measured once and remembered).
test('the running plots measure their labels once, without a page layout each frame', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.selectOption('#preset', 'fig9c');
  await page.waitForTimeout(1000); // the preset's first labels are measured
  const r = await page.evaluate(async () => {
    let reads = 0;
    const d = Object.getOwnPropertyDescriptor(HTMLElement.prototype, 'offsetHeight');
    Object.defineProperty(HTMLElement.prototype, 'offsetHeight', { configurable: true, get() { reads += 1; return d.get.call(this); } });
    const f0 = window.__perf.frames;
    const t0 = window.__lab.time_s();
    await new Promise((res) => setTimeout(res, 2000));
    Object.defineProperty(HTMLElement.prototype, 'offsetHeight', d);
    return { reads, frames: window.__perf.frames - f0, simulated: window.__lab.time_s() - t0 };
  });
  assert.ok(r.frames > 20 && r.simulated > 1, `the preset ran with its plots: ${JSON.stringify(r)}`);
  // A new axis range may bring a new label; one read in ten frames is far below one a label.
  assert.ok(r.reads <= r.frames / 10, `${r.reads} layout reads in ${r.frames} frames`);
  assert.deepEqual(errors, []);
  await context.close();
});

// One draw of the four plots (the page paused), recording the canvas calls the charts make:
// each font set, the count of stroke style sets, texts and strokes.
const drawPlotsRecorded = (page) => page.evaluate(() => {
  const seen = { fonts: [], strokeStyle: 0, fillText: 0, stroke: 0 };
  const proto = CanvasRenderingContext2D.prototype;
  const setters = { font: (v) => seen.fonts.push(v), strokeStyle: () => { seen.strokeStyle += 1; } };
  const kept = {};
  for (const [name, note] of Object.entries(setters)) {
    kept[name] = Object.getOwnPropertyDescriptor(proto, name);
    Object.defineProperty(proto, name, { configurable: true, get() { return kept[name].get.call(this); }, set(v) { note(v); kept[name].set.call(this, v); } });
  }
  for (const name of ['fillText', 'stroke']) {
    kept[name] = proto[name];
    proto[name] = function counted(...args) { seen[name] += 1; return kept[name].apply(this, args); };
  }
  try {
    const ids = ['velocity-plot', 'accel-plot', 'torque-plot', 'motor-plot'].map((i) => document.getElementById(i));
    window.__lab.draw_plots(...ids, 1);
  } finally {
    for (const name of Object.keys(setters)) Object.defineProperty(proto, name, kept[name]);
    for (const name of ['fillText', 'stroke']) proto[name] = kept[name];
  }
  return seen;
});

// The cost: plotters' canvas backend set the font, the fill colour, the alignment and the
// baseline before every text, and the stroke colour and width before every grid line, each a
// string built in Rust and parsed by the browser as CSS; the grid and its labels were two
// thirds of a draw of the four plots. The charts now set what changes only (measured.rs), so
// the page can draw every plot every frame; the pixels are the same (checked by comparing the
// four plots' PNGs of a paused Fig. 7(a) before and after, at device pixel ratios 1 and 2).
test('the plots set the canvas font and stroke style only where they change', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.selectOption('#preset', 'fig9c');
  await page.waitForTimeout(1000);
  await page.click('#pause');
  const r = await drawPlotsRecorded(page);
  // Four charts with a title, tick labels, axis labels and legends: dozens of texts and of
  // strokes; one font a chart (two where a legend's differs), a handful of stroke styles.
  assert.ok(r.fillText >= 40 && r.stroke >= 80, JSON.stringify(r));
  assert.ok(r.fonts.length <= 8, `${r.fonts.length} font sets for ${r.fillText} texts`);
  assert.ok(r.strokeStyle <= r.stroke / 4, `${r.strokeStyle} stroke styles for ${r.stroke} strokes`);
  assert.deepEqual(errors, []);
  await context.close();
});

// The defect: present mode (large type, for a projector) enlarged the page's text but not the
// charts', which their canvases draw themselves at 14 px: a class at the back read the ticks
// of the live plots at three quarters of the size of everything else.
test('present mode enlarges the charts\' text with the page\'s, and back', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.selectOption('#preset', 'fig7a');
  await page.click('#pause');
  const fonts = async () => Math.max(...(await drawPlotsRecorded(page)).fonts.map((f) => Number(/(\d+(?:\.\d+)?)px/.exec(f)[1])));
  const normal = await fonts();
  await page.check('#present-mode');
  const large = await fonts();
  const rootGrowth = await page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize)) / 17;
  await page.uncheck('#present-mode');
  const back = await fonts();
  assert.equal(normal, 14);
  // Rounded to whole pixels: 14 x 22/17 = 18.1.
  assert.ok(Math.abs(large - 14 * rootGrowth) <= 0.5 && large > normal, `${normal} px, then ${large} px in present mode`);
  assert.equal(back, normal);
  assert.deepEqual(errors, []);
  await context.close();
});

// The defect: a local `const scene` shadowed the tab's name, so on the arm tab Step advanced the
// hidden winch and Reset wiped the student's winch record.
test('Step and Reset act on the tab that is shown, and leave the other alone', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await runFor(page, 0.5);
  await page.click('#pause');
  const winchT = await page.evaluate(() => window.__lab.time_s());
  const winchRows = await page.evaluate(() => window.__lab.recorded_samples());
  await page.click('#tab-arm');
  await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
  const armT0 = await page.evaluate(() => window.__armLab.time_s());
  await page.click('#step');
  const armT1 = await page.evaluate(() => window.__armLab.time_s());
  assert.ok(armT1 > armT0, `Step on the arm tab advances the arm: ${armT0} → ${armT1}`);
  assert.equal(await page.evaluate(() => window.__lab.time_s()), winchT, 'the winch did not move');
  await page.click('#reset');
  assert.equal(await page.evaluate(() => window.__armLab.time_s()), 0, 'Reset on the arm tab resets the arm');
  assert.equal(await page.evaluate(() => window.__lab.recorded_samples()), winchRows, 'the winch record is kept');
  await page.click('#tab-winch');
  await page.click('#step');
  assert.ok(await page.evaluate(() => window.__lab.time_s()) > winchT, 'Step on the winch tab advances the winch');
  const armT2 = await page.evaluate(() => window.__armLab.time_s());
  await page.click('#reset');
  assert.equal(await page.evaluate(() => window.__lab.time_s()), 0, 'Reset on the winch tab resets the winch');
  assert.equal(await page.evaluate(() => window.__armLab.time_s()), armT2, 'the arm did not move');
  assert.deepEqual(errors, []);
  await context.close();
});

test('drawing on a zero-height canvas or on something that is not a canvas is refused by name', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await page.click('#tab-arm'); // the arm's model loads with its screen
  await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
  await page.click('#tab-winch');
  const msgs = await page.evaluate(() => {
    const tryIt = (f) => { try { f(); return 'no error'; } catch (e) { return e.message; } };
    const flat = document.createElement('canvas');
    flat.width = 300; flat.height = 0;
    return [
      tryIt(() => window.__lab.draw_scene(flat, 1)),
      tryIt(() => window.__lab.draw_scene({}, 1)),
      tryIt(() => window.__armLab.draw_scene(flat, 1)),
      tryIt(() => window.__lab.draw_plots(flat, flat, flat, flat, 1)),
    ];
  });
  assert.match(msgs[0], /canvas must be at least 1 × 1 CSS px, got 300 × 0/);
  assert.match(msgs[1], /canvas must be a <canvas> element/);
  assert.match(msgs[2], /canvas must be at least 1 × 1 CSS px/);
  assert.match(msgs[3], /plot canvas must be at least 1 × 1 CSS px/);
  await runFor(page, 0.2); // the page goes on
  assert.deepEqual(errors, []);
  await context.close();
});

test('a preset link with a changed setting runs as custom, without the paper table', async () => {
  const { page, context } = await openPage(browser, `${server.url}?preset=fig7a&alpha=1.1`);
  const s = JSON.parse(await page.evaluate(() => window.__lab.settings_json()));
  assert.equal(s.preset, 'custom');
  assert.equal(s.alpha, 1.1);
  assert.equal(await page.inputValue('#preset'), 'custom');
  // Free play shows the student's own effort, never the paper's numbers.
  const rows = await page.evaluate(() => JSON.parse(window.__lab.preset_report()).rows);
  assert.ok(rows.every((r) => r.paper === null), JSON.stringify(rows));
  await context.close();
});

// The paper's table on the page is the CLI's: every preset runs its protocol to the end, the
// table freezes, and each number equals `power-assist reproduce --json` (the same crate in
// wasm: equal to the printed 6 decimals).
test('every preset runs its protocol to the end and freezes the table reproduce prints', async () => {
  // `cargo xtask test` names the CLI its native tests just built (a `cargo run` of the CLI
  // alone resolves other features than the workspace's tests, and on a clean clone rebuilt
  // half the model: 28 s).
  const cli = process.env.POWER_ASSIST_CLI;
  const args = ['reproduce', '--json'];
  const native = JSON.parse(cli
    ? execFileSync(cli, args, { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 24 })
    : execFileSync('cargo', ['run', '--release', '-q', '-p', 'power-assist-cli', '--', ...args], { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 24 })).rows;
  const { page, errors, context } = await openPage(browser, server.url);
  const presets = await page.evaluate(() => JSON.parse(window.__lab.constructor.presets_json()));
  let checked = 0;
  for (const p of presets.filter((x) => x.id !== 'free-handling')) {
    await page.selectOption('#preset', p.id);
    await page.click('#pause');
    const report = await page.evaluate(() => {
      for (let i = 0; i < 20 && JSON.parse(window.__lab.preset_report()).state === 'running'; i += 1) window.__lab.advance(1);
      return JSON.parse(window.__lab.preset_report());
    });
    assert.equal(report.state, 'done', p.id);
    for (const r of report.rows) {
      const n = native.find((x) => x.id === r.id);
      assert.ok(n, `${p.id}: ${r.quantity} is in reproduce`);
      assert.ok(r.live !== null && Number.isFinite(r.live), `${p.id}: ${r.quantity} has a value`);
      const close = (a, b) => Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(b));
      assert.ok(close(r.live, n.model), `${p.id} ${r.quantity}: page ${r.live} vs reproduce ${n.model}`);
      if (n.model_min !== null && n.model_max > n.model_min) {
        assert.ok(close(r.band[0], n.model_min) && close(r.band[1], n.model_max), `${p.id} band`);
      }
      assert.equal(r.role, n.role, `${p.id} ${r.quantity} role`);
      checked += 1;
    }
    // The table on the page shows no dash for a completed preset, and its rows carry the ids.
    await page.waitForFunction(() => !/running/.test(document.getElementById('report-caption').textContent));
    const ids = await page.$$eval('#preset-report tbody tr', (trs) => trs.map((t) => t.dataset.id));
    assert.deepEqual(ids, report.rows.map((r) => r.id), p.id);
    await page.evaluate(() => window.__lab.advance(0)); // no-op; the page's table refresh follows
  }
  assert.ok(checked >= 13, `${checked} numbers compared`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a preset pauses at the end of its protocol and shows the whole record on a fixed axis', async () => {
  const { page, context } = await openPage(browser, server.url);
  await page.selectOption('#preset', 'fig7d'); // a 2 s protocol
  await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 20_000 });
  const t1 = await page.evaluate(() => window.__lab.time_s());
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.__lab.time_s()), t1, 'paused at the end');
  assert.ok(Math.abs(t1 - 2.0) < 0.001, `ran the whole 2 s protocol: ${t1}`);
  await page.waitForTimeout(600);
  const cells = await page.locator('#preset-report tbody td').allTextContents();
  assert.ok(cells.every((c) => c !== '—' && c !== 'NaN'), JSON.stringify(cells));
  assert.match(await page.textContent('#report-caption'), /complete, the table is frozen/);
  await shot(page, '07-fig7d-frozen');
  // Touching a control makes it custom and keeps the last completed table.
  await page.fill('#beta', '0.5');
  await page.dispatchEvent('#beta', 'input');
  const r = await page.evaluate(() => JSON.parse(window.__lab.preset_report()));
  assert.equal(r.state, 'last');
  assert.equal(r.preset, 'fig7d');
  await context.close();
});

// axe-core (the npm package, injected into the page) on each screen at the projector's and a
// phone's size: zero violations.
for (const [name, viewport, touch] of [['1280x720', { width: 1280, height: 720 }, false], ['390x844', { width: 390, height: 844 }, true]]) {
  test(`axe-core finds no violation on either screen at ${name}`, async () => {
    const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch });
    const page = await context.newPage();
    await page.goto(server.url);
    await page.waitForSelector('body[data-ready=true]');
    await injectAxe(page);
    for (const tab of ['intro', 'winch', 'arm']) {
      await page.click(`#tab-${tab}`);
      if (tab === 'winch') {
        await page.selectOption('#preset', 'fig7a');
        await page.waitForTimeout(800);
      }
      const violations = await page.evaluate(async () => (await window.axe.run(document)).violations
        .map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`));
      assert.deepEqual(violations, [], `${tab} at ${name}`);
      // No sideways scrolling: the page is as wide as the screen.
      const width = await page.evaluate(() => Math.max(document.documentElement.scrollWidth, window.innerWidth));
      assert.equal(width, viewport.width, `${tab} at ${name} scrolls sideways`);
    }
    await context.close();
  });
}

// The Intro is a first visit's start-up screen: one idea at a time, a cue that invites a drag,
// the hand force in newtons as the main readout, and four switches in plain words.
test('a first visit opens on the Intro, which invites a drag and answers it in newtons', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 }, screen: 'intro' });
  assert.equal(await page.getAttribute('#tab-intro', 'aria-pressed'), 'true');
  assert.ok(await page.isVisible('#intro-switches'));
  assert.ok(!(await page.isVisible('#preset')), 'the Lab\'s preset menu is not on the Intro');
  await page.waitForFunction(() => /drag the weight/.test(document.getElementById('cue').textContent));
  await shot(page, '08-intro-start');
  // Drag: the big readout shows the hand's force in N, and the cue goes.
  const { x, y } = await grabWeight(page);
  let force = 0;
  for (let i = 1; i <= 40; i += 1) {
    await page.mouse.move(x, y + 3 * i);
    await page.waitForTimeout(20);
    force = Math.max(force, Number(await page.textContent('#hand-force')));
  }
  await shot(page, '09-intro-drag');
  await page.mouse.up();
  assert.ok(force > 0.1, `the readout shows the pull in N: peak ${force}`);
  assert.ok(!/drag the weight/.test(await page.textContent('#cue')));
  // Switching gravity compensation off lets the weight fall to the floor, and the cue says so.
  await page.uncheck('[data-intro=delta]');
  await page.waitForFunction(() => /on the floor/.test(document.getElementById('cue').textContent), null, { timeout: 20_000 });
  const s = JSON.parse(await page.evaluate(() => window.__lab.settings_json()));
  assert.equal(s.delta_on, false);
  // A returning visit opens on the Lab.
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.getAttribute('#tab-winch', 'aria-pressed'), 'true');
  assert.deepEqual(errors, []);
  await context.close();
});

// Every lesson walked as a student would: predict, start, do the task with the pointer or the
// keys (or watch the experiment), then see the observation measured from the run.
// The defects: Reset after a preset's end left the page paused at t = 0 with the table on
// "running", though the caption says "Reset runs it again"; Play and Pause never showed which
// held; a lesson started on the Intro changed the law but left the Intro's switches as they
// were (γ off in the Lab, its switch still ticked).
test('Reset runs an ended preset again, Play and Pause show which holds, the Intro follows a lesson', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.selectOption('#preset', 'fig7a');
  await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 30_000 });
  await page.waitForTimeout(100);
  assert.equal(await page.getAttribute('#pause', 'aria-pressed'), 'true', 'the end paused the page');
  assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'false');
  await page.click('#reset');
  await page.waitForTimeout(600);
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.preset_report()).state), 'running');
  assert.ok(await page.evaluate(() => window.__lab.time_s()) > 0.2, 'the protocol runs again');
  assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'true');
  // On the Intro: the γ switch on, then a lesson whose task switches γ off.
  await page.click('#tab-intro');
  await page.check('[data-intro="gamma"]');
  const lessons = await page.evaluate(() => JSON.parse(window.__lab.constructor.lessons_json()));
  const off = lessons.find((l) => /Coulomb compensation is off/.test(l.task));
  assert.ok(off, 'the lesson that switches γ off');
  if (await page.isVisible('#all-lessons')) await page.click('#all-lessons');
  await page.click(`#lessons li[data-lesson="${off.id}"] button`);
  await page.check('#lesson-panel input[name=prediction][value="1"]');
  await page.click('#lesson-start');
  const s = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  for (const k of ['alpha', 'beta', 'gamma', 'delta']) {
    const shown = await page.isChecked(`[data-intro="${k}"]`);
    assert.equal(shown, s.law === 'variable' && s[`${k}_on`] && s[k] > 0, `${off.id}: the ${k} switch`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('controls that do nothing are disabled with the reason; keys, help and text alternatives', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await page.selectOption('#law', 'gain-current');
  assert.ok(await page.isDisabled('#alpha'), 'α does nothing under a constant gain');
  assert.ok(!(await page.isDisabled('#gain')));
  assert.match(await page.textContent('#law-note'), /α, β, γ, δ do nothing/);
  await page.selectOption('#law', 'variable');
  assert.ok(await page.isDisabled('#gain'));
  assert.ok(!(await page.isDisabled('#alpha')));
  // The help dialog lists the shortcuts; Space pauses.
  await page.focus('body');
  await page.keyboard.press('?');
  assert.ok(await page.isVisible('#keys-dialog'));
  assert.match(await page.textContent('#keys-dialog'), /play or pause/);
  await page.keyboard.press('Escape');
  await page.keyboard.press(' ');
  const t0 = await page.evaluate(() => window.__lab.time_s());
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => window.__lab.time_s()), t0, 'Space paused the run');
  await page.keyboard.press(' ');
  await runFor(page, 0.6);
  // Each plot's text alternative says what it shows now.
  assert.match(await page.getAttribute('#velocity-plot', 'aria-label'), /rad\/s now/);
  assert.match(await page.getAttribute('#torque-plot', 'aria-label'), /true .* N, detected .* N now/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('prefers-reduced-motion: nothing runs until the student presses Play', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, reducedMotion: 'reduce' });
  const page = await context.newPage();
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready=true]');
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.__lab.time_s()), 0);
  await page.click('#play');
  await page.waitForFunction(() => window.__lab.time_s() > 0.2);
  await context.close();
});

// A panic in the model is shown on the page with its message: the panic hook hands it to
// the page's powerAssistPanic, since Rust writes to no element but its canvases (issue 22).
test('a panic in the model is shown on the page with its message', async () => {
  const { page, context } = await openPage(browser, server.url);
  assert.equal(await page.isVisible('#panic'), false);
  const thrown = await page.evaluate(() => { try { window.__lab.constructor.panic_for_test(); return ''; } catch (e) { return String(e); } });
  assert.notEqual(thrown, '', 'the panic reaches JavaScript as an exception');
  assert.equal(await page.isVisible('#panic'), true);
  assert.match(await page.textContent('#panic'), /internal error \(a bug\): [^]*a panic the end-to-end test asked for/);
  await context.close();
});

// Real phones and projector laptops have a device pixel ratio of 2 or 3: the Intro (which hides
// three plots) must run there too. (It stopped on "plot canvas must be at least 1 × 1 CSS px".)
// A browser zoomed to 500 % on a dense screen reports more than the model's 16 (17 stopped the
// simulator until a reload), and a plot squeezed to a third of a pixel made a canvas of half a
// CSS pixel, which stopped it too.
for (const dpr of [2, 3, 17]) {
  test(`the Intro runs at a device pixel ratio of ${dpr}, and the Lab with a plot squeezed to nothing`, async () => {
    const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: dpr, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(server.url);
    await page.waitForSelector('body[data-ready=true]');
    await page.waitForFunction(() => window.__lab.time_s() > 0.3, null, { timeout: 10_000 });
    assert.equal(await page.isVisible('#panic'), false, await page.textContent('#panic'));
    await page.click('#tab-winch');
    await page.evaluate(() => { document.getElementById('velocity-plot').style.cssText = 'width: 0.3px; height: 0.3px'; });
    const t = await page.evaluate(() => window.__lab.time_s());
    await page.waitForFunction((t0) => window.__lab.time_s() > t0 + 0.2, t, { timeout: 10_000 });
    assert.equal(await page.isVisible('#panic'), false, await page.textContent('#panic'));
    await page.click('#tab-intro');
    await page.waitForTimeout(300);
    assert.equal(await page.isVisible('#panic'), false, await page.textContent('#panic'));
    assert.deepEqual(errors, []);
    await context.close();
  });
}

// Stored state is read through validating readers (issue 28): a corrupted lesson record once
// stopped the page from starting ('null'), lost every completion ('[]') or made "Start the
// task" throw (5, "x"); a saved setting the model refuses dropped the whole saved record.
// The defect: with the browser's storage for the page full (another app on the same host can
// fill it), a prediction, a started lesson and a finished one were dropped without a word.
// Now what the browser would not keep stays for the visit, and the page says so once.
test('a full storage loses nothing unseen: the page says what it could not keep, and keeps it for the visit', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await page.evaluate(() => {
    let size = 1 << 22;
    const s = 'x'.repeat(size);
    for (let n = 0; size > 16; n += 1) {
      try { localStorage.setItem(`another-app.${n}`, s.slice(0, size)); } catch (_) { size >>= 1; }
    }
  });
  await page.evaluate(() => { document.getElementById('lessons-box').open = true; });
  await page.click('#lessons li[data-lesson="feel-the-hand"] button');
  await page.click('#lesson-panel input[name=prediction][value="0"]');
  await page.click('#lesson-start');
  assert.match(await page.textContent('#storage-note'), /^This browser would not keep (the open lesson and )?your lesson progress on this device \(its storage for this page is full or turned off\): kept until the page closes\./);
  assert.equal(await page.evaluate(() => localStorage.getItem('power-assist-lab.lessons')), null, 'the storage is full');
  // The visit goes on with it: back to the list and into the lesson again, the prediction is there.
  await page.click('#all-lessons');
  await page.click('#lessons li[data-lesson="feel-the-hand"] button');
  assert.equal(await page.isChecked('#lesson-panel input[name=prediction][value="0"]'), true);
  const note = await page.textContent('#storage-note');
  assert.ok(note.includes('your lesson progress') && note.match(/This browser would not keep/g).length === 1, `said once: ${note}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a corrupted lesson record or a stale saved setting never stops the page or loses the rest', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  const lessons = await page.evaluate(() => JSON.parse(window.__lab.constructor.lessons_json()));
  const first = lessons[0].id;
  for (const record of ['null', '[]', '5', '"x"', 'not json', `{"${first}": {"done": "yes"}, "no-such-lesson": {}}`]) {
    await page.evaluate((r) => localStorage.setItem('power-assist-lab.lessons', r), record);
    await page.reload();
    await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
    assert.equal(await page.locator('#lessons li[data-lesson]').count(), lessons.length, record);
    assert.match(await page.textContent('#message'), /could not be used and was left out: .*lesson/, record);
    // Starting a lesson saves its prediction in a record of lessons.
    // (A reload opens the lesson that was open again: back to the list first.)
    if (await page.isVisible('#all-lessons')) await page.click('#all-lessons');
    if (!(await page.isVisible(`#lessons li[data-lesson="${first}"] button`))) await page.click('#lessons-box > summary');
    await page.click(`#lessons li[data-lesson="${first}"] button`);
    await page.check('#lesson-panel input[name=prediction][value="1"]');
    await page.click('#lesson-start');
    const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('power-assist-lab.lessons')));
    assert.ok(saved && !Array.isArray(saved) && typeof saved[first].prediction === 'string', `${record}: ${JSON.stringify(saved)}`);
  }
  // A started lesson with no prediction on record (or one that is not a choice) opens at its
  // prediction, not at its task ("You predicted: undefined" once).
  for (const prediction of [undefined, 'not a choice']) {
    await page.evaluate((p) => {
      localStorage.setItem('power-assist-lab.lessons', JSON.stringify(p === undefined ? {} : { inertia: { prediction: p } }));
      localStorage.setItem('power-assist-lab.lesson-open', JSON.stringify({ id: 'inertia', started: true, screen: 'winch' }));
    }, prediction);
    await page.reload();
    await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
    assert.equal(await page.locator('#lesson-panel input[name=prediction]').count() > 0, true, `${prediction}: the prediction first`);
    assert.equal(await page.locator('.lesson-dock').count(), 0, `${prediction}: no task under way`);
    assert.ok(!/undefined/.test(await page.textContent('#lessons-box')), prediction);
  }
  // A saved setting the model refuses is dropped by name; the other saved settings are kept.
  const good = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  await page.evaluate((s) => localStorage.setItem('power-assist-lab.settings', JSON.stringify(s)),
    { ...good, beta: 0.3, alpha: 5, no_such_key: 1 });
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  const now = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  assert.equal(now.beta, 0.3, 'the good saved setting is kept');
  assert.equal(now.alpha, good.alpha, 'the refused one is the default again');
  const msg = await page.textContent('#message');
  assert.match(msg, /saved setting alpha/);
  assert.match(msg, /saved setting no_such_key/);
  assert.deepEqual(errors, []);
  await context.close();
});

// A valid link sets the lab up but offers the student's saved settings back; a refused import
// clears the file input, so that the mended file chosen again is read (issue 28).
test('a link offers the saved settings back, and a refused import can be chosen again', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  const mine = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  await page.evaluate((s) => localStorage.setItem('power-assist-lab.settings', JSON.stringify(s)), { ...mine, beta: 0.3 });
  await page.goto(`${server.url}?beta=0.7`);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.settings_json()).beta), 0.7);
  assert.match(await page.textContent('#message'), /settings you had saved are kept aside/);
  // Offered again after a reload, until the student chooses.
  await page.reload();
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.settings_json()).beta), 0.7);
  // A second link before the student answered keeps offering the student's own (it once set
  // the first link's settings aside in their place).
  await page.goto(`${server.url}?gamma=0.5`);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.settings_json()).gamma), 0.5);
  assert.match(await page.textContent('#message'), /settings you had saved are kept aside/);
  await page.click('#restore-saved');
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.settings_json()).beta), 0.3);
  const notJson = { name: 'settings.json', mimeType: 'application/json', buffer: Buffer.from('{ not json') };
  await page.setInputFiles('#import-json', notJson);
  await page.waitForFunction(() => /not JSON/.test(document.getElementById('message').textContent));
  assert.equal(await page.inputValue('#import-json'), '');
  await page.evaluate(() => { document.getElementById('message').textContent = ''; });
  await page.setInputFiles('#import-json', notJson);
  await page.waitForFunction(() => /not JSON/.test(document.getElementById('message').textContent));
  // A file that names some settings, with the byte-order mark Windows Notepad writes, is laid
  // over the settings in force (it was refused whole, and the mark as "not JSON").
  const was = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  await page.setInputFiles('#import-json', { name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from('\uFEFF{"beta": 0.6}') });
  await page.waitForFunction(() => JSON.parse(window.__lab.settings_json()).beta === 0.6);
  const now = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  assert.deepEqual({ ...now, beta: was.beta }, was, 'only beta changed');
  assert.deepEqual(errors, []);
  await context.close();
});

// A reload of the page's own address (its settings in the link, the same as the saved ones)
// offers nothing back: only a link that changes the saved settings does.
test('a reload with the page\'s own address makes no offer', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await page.fill('#beta', '0.5');
  await page.dispatchEvent('#beta', 'input');
  await page.reload();
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  assert.equal(await page.locator('#restore-saved').count(), 0, await page.textContent('#message'));
  assert.deepEqual(errors, []);
  await context.close();
});

// The defect: a reload mid-lesson lost the lesson and the prediction, and reopened the Lab
// with the lessons folded. Now the open lesson opens again, and a started task is taken up
// with the settings as the student left them (not set up afresh).
test('a reload mid-lesson resumes it with its prediction, on its screen', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  if (!(await page.isVisible('[data-lesson="root-locus"] button'))) await page.click('#lessons-box > summary');
  assert.match(await page.textContent('#lesson-progress'), /Start here/);
  await page.click('[data-lesson="root-locus"] button');
  await page.check('#lesson-panel input[name=prediction][value="2"]');
  await page.click('#lesson-start');
  assert.ok(await page.isVisible('#stability-panel'), 'the stability lab, where the task is done');
  await page.focus('#stab-alpha');
  for (let i = 0; i < 5; i += 1) await page.keyboard.press('ArrowRight');
  const alpha = await page.evaluate(() => JSON.parse(window.__lab.settings_json()).alpha);
  assert.ok(alpha > 0.5, `α raised to ${alpha}`);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.ok(await page.isVisible('#lesson-check'), 'the task is open again');
  assert.match(await page.textContent('#lesson-panel'), /You predicted: /);
  const lessons = await page.evaluate(() => JSON.parse(window.__lab.constructor.lessons_json()));
  const l = lessons.find((q) => q.id === 'root-locus');
  assert.ok((await page.textContent('#lesson-panel .note')).includes(l.choices[2]), 'the prediction kept');
  assert.equal(JSON.parse(await page.evaluate(() => window.__lab.lesson_progress())).id, 'root-locus');
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.settings_json()).alpha), alpha, 'the student\'s α kept');
  // A lesson started on the Intro comes back on the Intro (it came back on the Lab).
  await page.click('#all-lessons');
  await page.click('#tab-intro');
  await page.click('[data-lesson="feel-the-hand"] button');
  await page.check('#lesson-panel input[name=prediction][value="0"]');
  await page.click('#lesson-start');
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.getAttribute('#tab-intro', 'aria-pressed'), 'true', 'back on the Intro');
  assert.ok(await page.isVisible('#lesson-check'));
  // Closing it forgets it: the next reload opens no lesson.
  await page.click('#all-lessons');
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.locator('#lesson-check').count(), 0);
  assert.deepEqual(errors, []);
  await context.close();
});

// The defects: a push during a preset's protocol made it custom in the model, but the menu, the
// address and the saved copy kept the preset (the page showed the settings only after its own
// changes); a preset's lesson started on the Intro stayed on the Intro, which hides the plots
// its task is read from (the Intro runs the winch too, and "the winch" was taken for the Lab).
test('a push during a preset shows it custom everywhere; a preset lesson from the Intro opens the Lab', async () => {
  const { page, errors, context } = await openPage(browser, server.url);
  await page.selectOption('#preset', 'fig7a');
  await runFor(page, 0.2);
  await page.focus('#scene');
  await page.keyboard.down('ArrowDown');
  await runFor(page, 0.2);
  await page.keyboard.up('ArrowDown');
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.settings_json()).preset), 'custom');
  await page.waitForFunction(() => document.getElementById('preset').value === 'custom', null, { timeout: 5_000 });
  assert.match(await page.evaluate(() => location.search), /preset=custom/);
  assert.equal(await page.evaluate(() => JSON.parse(localStorage.getItem('power-assist-lab.settings')).preset), 'custom');

  await page.click('#tab-intro');
  await page.click('[data-lesson="gravity-coulomb"] button');
  await page.check('input[name=prediction] >> nth=0');
  await page.click('#lesson-start');
  assert.equal(await page.getAttribute('#tab-winch', 'aria-pressed'), 'true');
  assert.ok(await page.isVisible('#velocity-plot'), 'the task\'s plot is on screen');
  assert.deepEqual(errors, []);
  await context.close();
});

// The defect: "focus the scene and hold ↓" needed a keyboard; on a phone the blind-spot lesson
// could not be done. The push buttons push while a finger holds them.
test('on a touch phone the push button does the blind-spot lesson, and the Intro names the α in force', async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready=true]', { timeout: 20_000 });
  // The Intro's inertia switch names the α it sets, or the one in force.
  assert.equal(await page.textContent('[data-intro-value="alpha"]'), '0.7');
  await page.evaluate(() => {
    const s = JSON.parse(window.__lab.settings_json());
    window.__lab.apply_settings(JSON.stringify({ ...s, law: 'variable', alpha: 0.5, alpha_on: true }));
  });
  await page.tap('#tab-winch');
  await page.tap('#tab-intro');
  assert.equal(await page.textContent('[data-intro-value="alpha"]'), '0.5');
  await page.tap('[data-lesson="blind-spot"] button');
  await page.tap('#lesson-panel input[name=prediction][value="1"]');
  await page.tap('#lesson-start');
  const hold = (type) => page.dispatchEvent('#push-down', type, { pointerId: 7, pointerType: 'touch', isPrimary: true, bubbles: true });
  await page.locator('#push-down').scrollIntoViewIfNeeded();
  await hold('pointerdown');
  await page.waitForTimeout(2600);
  const pushing = await page.evaluate(() => JSON.parse(window.__lab.readouts()).manual_torque_nm);
  await hold('pointerup');
  assert.ok(pushing > 0.009, `the button pushed ${pushing} N·m (1 N at the cord)`);
  await page.tap('#lesson-check');
  await page.waitForSelector('#lessons li[data-lesson="blind-spot"][data-done="true"]', { state: 'attached', timeout: 5_000 });
  assert.match(await page.textContent('#lesson-panel .observation'), /detector read 0\.00 N/);
  assert.equal(await page.evaluate(() => JSON.parse(window.__lab.readouts()).holding), false, 'released');
  assert.deepEqual(errors, []);
  await context.close();
});
