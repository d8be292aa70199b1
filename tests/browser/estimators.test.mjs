// The Estimators panel as a student uses it, in real headless Chromium: its module loads only
// when the panel comes on screen, each estimator's curve is drawn over the true force, the
// standard inputs' table fills, and "use these hats" changes the detector without losing the
// identified values to the sliders. Screenshots: artifacts/browser/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startServer, launch, openPage, shot, grabWeight, ARTIFACTS } from './harness.mjs';

let server;
let browser;
before(async () => { server = await startServer({ slot: 3 }); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

// Each estimator's colour (power-assist-plot's PALETTE at the slot the module gives it).
const COLOURS = {
  eq5: [0, 122, 90], dob: [213, 94, 0], momentum: [86, 180, 233], kalman: [204, 121, 167],
};

// Pixels of the estimators' plot within 30 of `rgb` in every channel.
const pixelsOf = (page, rgb) => page.evaluate(([r, g, b]) => {
  const c = document.getElementById('estimators-plot');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - r) < 30 && Math.abs(d[i + 1] - g) < 30 && Math.abs(d[i + 2] - b) < 30) n += 1;
  }
  return n;
}, rgb);

async function openPanel(page) {
  await page.locator('#estimators-panel').scrollIntoViewIfNeeded();
  await page.waitForSelector('#estimators-panel[data-loaded=true]', { timeout: 20_000 });
}

test('the module loads when the panel comes on screen, and each estimator is drawn over the true force', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  const requested = [];
  page.on('request', (r) => requested.push(r.url()));
  await page.waitForTimeout(500);
  // Not part of the first load: nothing of the estimator module is fetched until the panel shows.
  assert.ok(!requested.some((u) => u.includes('power_assist_web_on_demand')), requested.join('\n'));
  // Fig. 7(a): the weight is hung at t = 0, a step of the true force to follow.
  await page.selectOption('#preset', 'fig7a');
  await openPanel(page);
  assert.ok(requested.some((u) => /power_assist_web_on_demand_bg\.[0-9a-f]{16}\.wasm$/.test(u)), requested.join('\n'));
  await page.waitForTimeout(1500);
  for (const id of Object.keys(COLOURS)) {
    for (const other of Object.keys(COLOURS)) {
      const box = page.locator(`[data-estimator="${other}"]`);
      if ((await box.isChecked()) !== (other === id)) await box.click();
    }
    await page.waitForTimeout(400);
    const n = await pixelsOf(page, COLOURS[id]);
    assert.ok(n > 200, `${id}: ${n} pixels of its colour with only it shown`);
    const now = await page.locator(`[data-estimator-row="${id}"] td`).first().textContent();
    assert.ok(Number.isFinite(Number(now)), `${id}: live value '${now}'`);
  }
  // Hidden, a curve is gone from the plot.
  await page.locator('[data-estimator="kalman"]').click();
  await page.waitForTimeout(400);
  assert.ok((await pixelsOf(page, COLOURS.kalman)) < 20);
  for (const id of ['eq5', 'dob', 'momentum', 'kalman']) await page.locator(`[data-estimator="${id}"]`).check();
  await page.waitForTimeout(400);
  await page.locator('#estimators-panel').screenshot({ path: path.join(ARTIFACTS, 'estimators-1280.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

// The defect: opened after a preset had ended (the page paused), the panel's plot stayed empty,
// since the feed started with nothing and a paused page draws only when woken; opened earlier
// and scrolled back to, it showed the run before the preset until the next input.
test('the panel opened after a preset has ended shows that run at once', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await page.selectOption('#preset', 'fig7a');
  await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 30_000 });
  await openPanel(page);
  await page.waitForTimeout(800);
  // The true force's step to the 0.98 N of the 0.1 kg weight, and eq. (5) following it.
  assert.ok((await pixelsOf(page, COLOURS.eq5)) > 200, 'eq. (5) is drawn');
  const rows = await page.$$eval('[data-estimator-row="eq5"] td', (tds) => tds.map((t) => t.textContent));
  assert.ok(Math.abs(Number(rows[0]) - 0.98) < 0.1, `eq. (5) now: ${rows.join(' ')}`);
  // Away and back while paused: the plot is the same run, drawn again.
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForTimeout(300);
  await page.locator('#estimators-panel').scrollIntoViewIfNeeded();
  await page.waitForTimeout(800);
  assert.ok((await pixelsOf(page, COLOURS.eq5)) > 200, 'still drawn');
  await page.locator('#estimators-panel').screenshot({ path: path.join(ARTIFACTS, 'estimators-after-preset.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the standard inputs fill the table, and the arm table answers the lesson', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await openPanel(page);
  await page.selectOption('#arena-scenario', 'fig7a');
  await page.click('#arena-run');
  await page.waitForFunction(() => document.querySelectorAll('#arena-table tbody tr').length === 4, null, { timeout: 30_000 });
  const lags = await page.locator('#arena-table tbody tr').evaluateAll((rows) => rows.map((r) => r.querySelectorAll('td')[1].textContent));
  // The lag to 63 % in ms: every one a number (docs/estimators.md gives 5-17 ms).
  for (const l of lags) assert.ok(Number(l) > 1 && Number(l) < 50, lags.join(', '));
  await page.selectOption('#arena-scenario', 'arm-collision');
  await page.click('#arena-run');
  await page.waitForFunction(() => document.querySelector('#arena-table tbody tr[data-id="momentum-joint1"]'), null, { timeout: 30_000 });
  const observed = await page.evaluate(() => {
    window.__lab.start_lesson('which-detector');
    return JSON.parse(window.__lab.lesson_progress());
  });
  assert.equal(observed.done, true, JSON.stringify(observed));
  assert.match(observed.observation, /the time to cross 0\.5 N·m at joint 1 was [\d.]+ ms for eq\. \(6\) and [\d.]+ ms for the momentum observer/);
  await shot(page, 'estimators-table');
  assert.deepEqual(errors, []);
  await context.close();
});

test('"use these hats" feeds the identified values to the detector, and a slider does not round them away', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 390, height: 844 } });
  await openPanel(page);
  const detectorBefore = await page.evaluate(() => window.__lab.equations_mathml());
  await page.click('#ident-run');
  await page.waitForFunction(() => document.querySelectorAll('#ident-table tbody tr').length === 4, null, { timeout: 30_000 });
  assert.equal(await page.isEnabled('#ident-use'), true);
  await page.click('#ident-use');
  const s = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  for (const k of ['hat_j', 'hat_fb', 'hat_fc', 'hat_g']) {
    // Identification is a fraction of a percent off the truth: not zero, well inside ±2 %.
    assert.ok(s[k] !== 0 && Math.abs(s[k]) < 0.02, `${k} = ${s[k]}`);
  }
  await page.waitForTimeout(300);
  assert.notEqual(await page.evaluate(() => window.__lab.equations_mathml()), detectorBefore);
  assert.match(await page.textContent('#ident-note'), /now uses the identified hats/);
  // Another control changed: the hats stay the identified values, not the sliders' 0.01 steps.
  await page.evaluate(() => { document.getElementById('ideal-sensors').closest('details').open = true; });
  await page.locator('#ideal-sensors').click();
  const later = await page.evaluate(() => JSON.parse(window.__lab.settings_json()));
  for (const k of ['hat_j', 'hat_fb', 'hat_fc', 'hat_g']) assert.equal(later[k], s[k], k);
  assert.equal(later.ideal_sensors, !s.ideal_sensors);
  await page.locator('#estimators-panel').screenshot({ path: path.join(ARTIFACTS, 'estimators-390.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('identification from the student\'s own drag finds the assist law\'s share, and says so', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 } });
  await openPanel(page);
  // The default law is eq. (16) with α = 0, β = 0, γ = δ = 1: a drag down and up by the mouse.
  const { x, y, pxPerM } = await grabWeight(page);
  for (let i = 1; i <= 40; i += 1) { await page.mouse.move(x, y + pxPerM * 0.15 * Math.sin((Math.PI * i) / 20)); await page.waitForTimeout(50); }
  for (let i = 1; i <= 40; i += 1) { await page.mouse.move(x, y + pxPerM * 0.15 * Math.sin((Math.PI * i) / 20)); await page.waitForTimeout(50); }
  await page.mouse.up();
  await page.click('#ident-drag');
  await page.waitForFunction(() => document.getElementById('ident-caption').textContent.includes('your run'), null, { timeout: 30_000 });
  const rows = await page.locator('#ident-table tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent)));
  assert.equal(rows.length, 4);
  // Ĵ: the law's share is α J = 0; what the drag finds is near 0, not near the rig's J
  // (its error is near −100 %), because the hand, not the motor, supplied the inertia.
  const [value, , error, share] = rows[0];
  assert.equal(Number(share), 0);
  assert.ok(Number(error.replace(' %', '')) < -50, `Ĵ ${value}, error ${error}`);
  assert.match(await page.textContent('#ident-note'), /the law's share/);
  // Such hats are outside the detector's ±50 %: "use these hats" is off, and the note says why.
  assert.equal(await page.isDisabled('#ident-use'), true);
  assert.match(await page.textContent('#ident-note'), /too far from the rig for the detector/);
  await page.locator('#estimators-panel').screenshot({ path: path.join(ARTIFACTS, 'estimators-drag.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('on the arm the momentum observer is drawn on the joint plots and sees the post at joint 1 only', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 1280, height: 720 }, screen: 'arm' });
  const sky = [213, 94, 0]; // the observer's colour (PALETTE slot 1, vermillion)
  const skyPixels = (id) => page.evaluate(([cid, [r, g, b]]) => {
    const c = document.getElementById(cid);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - r) < 30 && Math.abs(d[i + 1] - g) < 30 && Math.abs(d[i + 2] - b) < 30) n += 1;
    return n;
  }, [id, sky]);
  await page.locator('#arm-observer').scrollIntoViewIfNeeded();
  await page.locator('#arm-observer').check();
  await page.waitForSelector('#arm-estimators[data-loaded=true]', { timeout: 20_000 });
  await page.selectOption('#arm-preset', 'collision');
  await page.waitForFunction(() => window.__armLab.time_s() > 3, null, { timeout: 30_000 });
  await page.waitForTimeout(500);
  const row = async (j) => (await page.locator(`[data-arm-joint="${j}"] td`).allTextContents()).map(Number);
  // Columns: true now, eq. (6) now, observer now, the two RMS errors. A single "now" flickers:
  // one step of a tacho's A/D (0.032 rad/s) moves the observer's momentum by M₁₁ times it, and
  // its output by K M₁₁ × 0.032 ≈ 0.7 N·m for a moment. So the median of 11 readings over 2 s.
  const median = (xs) => [...xs].sort((p, q) => p - q)[Math.floor(xs.length / 2)];
  const reads = [];
  for (let i = 0; i < 11; i += 1) { reads.push([await row(1), await row(2)]); await page.waitForTimeout(200); }
  const [j1, j2] = [0, 1].map((j) => [0, 1, 2, 3, 4].map((c) => median(reads.map((r) => r[j][c]))));
  // Link 1 rests on the post. At rest an estimate is the smallest torque consistent with static
  // friction (joint 1's is 1.2 × 0.05 = 0.06 N·m, arms/two-link.json), so joint 1's observer
  // reads the true torque less 0.06 N·m (within 0.03 N·m); joint 2's, where the post puts no
  // torque, reads 0 within the same 0.03 N·m.
  assert.ok(j1[0] > 0.3 && Math.abs(j1[2] - (j1[0] - 0.06)) < 0.03, j1.join(', '));
  assert.ok(Math.abs(j2[0]) < 1e-9 && Math.abs(j2[2]) < 0.03, j2.join(', '));
  for (const v of [...j1, ...j2]) assert.ok(Number.isFinite(v), `${j1} / ${j2}`);
  await page.locator('#arm-plots').scrollIntoViewIfNeeded();
  await page.waitForTimeout(300);
  assert.ok((await skyPixels('joint1-plot')) > 200);
  // Off: the curve leaves the plots.
  await page.locator('#arm-observer').uncheck();
  await page.waitForTimeout(400);
  assert.ok((await skyPixels('joint1-plot')) < 20);
  await page.locator('#arm-observer').check();
  await page.waitForTimeout(1500);
  await shot(page, 'estimators-arm');
  assert.deepEqual(errors, []);
  await context.close();
});
