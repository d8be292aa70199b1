// The two-link arm scene (issue: multi-link manipulator), in real headless Chromium: a drag on
// link 1 is detected at joint 1 and not at joint 2; a drag at the tip at both; the keyboard
// pushes the tip; presets load; screenshots in artifacts/browser/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launch, openPage, shot } from './harness.mjs';

let server;
let browser;
before(async () => { server = await startServer(); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

async function armPage() {
  const o = await openPage(browser, server.url);
  await o.page.click('#tab-arm');
  await o.page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
  await o.page.selectOption('#arm-preset', 'guiding');
  await o.page.waitForTimeout(300);
  return o;
}

// Drags from the canvas point named by data-<name>-x/y along (dx, dy) px per step.
async function drag(page, name, dx, dy, steps) {
  const c = page.locator('#arm-scene');
  const box = await c.boundingBox();
  const x = Number(await c.getAttribute(`data-${name}-x`));
  const y = Number(await c.getAttribute(`data-${name}-y`));
  await page.mouse.move(box.x + x, box.y + y);
  await page.mouse.down();
  const t0 = await page.evaluate(() => window.__armLab.time_s());
  for (let i = 1; i <= steps; i += 1) {
    await page.mouse.move(box.x + x + dx * i, box.y + y + dy * i);
    await page.waitForTimeout(20);
  }
  // Measured while the hand still moves: once it stops, the arm catches up and the force
  // falls to the friction level.
  // Means over the whole drag, from its first 0.1 s on (the grab itself).
  const m = JSON.parse(await page.evaluate((t) => window.__armLab.recent_means(window.__armLab.time_s() - t - 0.1), t0));
  return m;
}

test('a drag on link 1 is detected at joint 1 and not at joint 2', async () => {
  const { page, errors, context } = await armPage();
  // Link 1 hangs down-right: pull its middle sideways to the right.
  const m = await drag(page, 'link1', 2, 0, 50);
  await shot(page, '10-arm-drag-link1');
  await page.mouse.up();
  assert.ok(Math.abs(m.external[1]) < 1e-9, `a force on link 1 has no joint-2 torque: ${m.external[1]}`);
  assert.ok(Math.abs(m.detected[0]) > 0.02, `joint 1 detects the pull: ${m.detected[0]}`);
  // "Beyond noise": joint 2's detection stays under a quarter of joint 1's (the filtered
  // accelerations of the coupled links lag, which the detector's inertia terms see).
  assert.ok(Math.abs(m.detected[1]) < 0.25 * Math.abs(m.detected[0]), `joint 2 ${m.detected[1]} vs joint 1 ${m.detected[0]}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a drag at the tip is detected at both joints', async () => {
  const { page, context } = await armPage();
  // Perpendicular to the line from the base to the tip, whichever way the arm hangs now, so
  // that joint 1 always feels the pull's full lever arm (a fixed screen direction was flaky:
  // nearly radial for some poses).
  const c = page.locator('#arm-scene');
  const at = async (n) => Number(await c.getAttribute(`data-${n}`));
  const [bx, by, tx, ty] = [await at('base-x'), await at('base-y'), await at('tip-x'), await at('tip-y')];
  const len = Math.hypot(tx - bx, ty - by);
  const m = await drag(page, 'tip', (2 * (ty - by)) / len, (-2 * (tx - bx)) / len, 50);
  await shot(page, '11-arm-drag-tip');
  await page.mouse.up();
  for (const i of [0, 1]) {
    assert.ok(Math.abs(m.detected[i]) > 0.02, `joint ${i + 1} detects the tip pull: ${m.detected[i]}`);
    // Same sign as the true torque.
    assert.ok(Math.sign(m.detected[i]) === Math.sign(m.external[i]), `joint ${i + 1}: ${m.detected[i]} vs ${m.external[i]}`);
  }
  await context.close();
});

test('the keyboard pushes the tip and every arm preset runs, with the ellipse text', async () => {
  const { page, errors, context } = await armPage();
  await page.focus('#arm-scene');
  await page.keyboard.down('ArrowLeft');
  await page.waitForTimeout(600);
  const ext = await page.evaluate(() => [...JSON.parse(window.__armLab.readouts()).external]);
  await page.keyboard.up('ArrowLeft');
  assert.ok(Math.abs(ext[0]) > 0.1, `the key force loads joint 1: ${ext}`);
  for (const id of ['guiding-virtual', 'collision', 'apparent-mass']) {
    await page.selectOption('#arm-preset', id);
    // Link 1 falling onto the post: the detector overshoots at the bump, and the cue says why.
    if (id === 'collision') await page.waitForFunction(() => /^a bump/.test(document.getElementById('arm-cue').textContent), null, { timeout: 5_000 });
    await page.waitForTimeout(id === 'collision' ? 2500 : 500);
    await shot(page, `12-arm-${id}`);
    if (id === 'collision') {
      // Link 1 rests on the post: joint 1 carries the post's torque (about 0.4 N m), joint 2 none.
      const post = await page.evaluate(() => [...JSON.parse(window.__armLab.readouts()).external]);
      assert.ok(Math.abs(post[0]) > 0.3 && post[1] === 0, `post torques: ${post}`);
    }
  }
  assert.match(await page.textContent('#apparent-mass'), /hardest to easiest direction\): real .* kg to .* kg; assisted .* kg/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('arm controls refuse nothing valid and are reachable by keyboard', async () => {
  const { page, context } = await armPage();
  await page.selectOption('#arm-preset', 'guiding-virtual'); // the law whose sliders act
  const seen = new Set();
  await page.focus('body');
  for (let i = 0; i < 60; i += 1) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => document.activeElement?.id));
  }
  for (const id of ['tab-winch', 'tab-arm', 'arm-scene', 'arm-preset', 'arm-law', 'arm-alpha1', 'arm-alpha2', 'arm-delta1', 'arm-delta2', 'arm-place-post']) {
    assert.ok(seen.has(id), `#${id} reachable by Tab`);
  }
  await page.fill('#arm-alpha1', '0.5');
  await page.dispatchEvent('#arm-alpha1', 'input');
  assert.equal(await page.textContent('#message'), '');
  await context.close();
});

test('performance of the arm scene (reported, not asserted as timings)', async () => {
  const { page, context } = await armPage();
  await page.selectOption('#arm-preset', 'guiding-virtual');
  await page.evaluate(() => { Object.assign(window.__perf, { frames: 0, workMs: 0, maxMs: 0, samples: [] }); });
  await page.waitForTimeout(3000);
  const perf = await page.evaluate(() => {
    const p = window.__perf;
    const sorted = [...p.samples].sort((a, b) => a - b);
    return { frames: p.frames, fps: p.frames / 3, meanMs: p.workMs / p.frames, p95Ms: sorted[Math.floor(0.95 * sorted.length)] };
  });
  const { writeFileSync } = await import('node:fs');
  const { ARTIFACTS } = await import('./harness.mjs');
  writeFileSync(`${ARTIFACTS}/perf-arm.json`, JSON.stringify(perf, null, 2));
  assert.ok(perf.frames > 10);
  await context.close();
});

test('arm controls that do nothing under the present law are disabled, with the reason', async () => {
  const { page, context } = await armPage(); // the guiding preset: gravity compensation only
  assert.ok(await page.isDisabled('#arm-alpha1'));
  assert.ok(await page.isDisabled('#arm-gain'));
  assert.match(await page.textContent('#arm-law-note'), /sliders below do nothing/);
  await page.selectOption('#arm-law', 'virtual');
  assert.ok(!(await page.isDisabled('#arm-alpha1')));
  assert.ok(await page.isDisabled('#arm-gain'));
  await page.selectOption('#arm-law', 'gain');
  assert.ok(!(await page.isDisabled('#arm-gain')));
  assert.ok(await page.isDisabled('#arm-beta'));
  await context.close();
});

// The defect: a cue was on screen only while its cause lasted, and its two or three lines came
// and went, pushing what is below it up and down (on a phone, a lesson's result 42 px out of
// view). The bump's cue now stays to be read (3 s of the model's time), and the room of the
// arm's longest cue is kept from the start: nothing under it moves when a cue comes or goes.
test('the bump\'s cue stays to be read, and nothing under it moves when it comes or goes', async () => {
  const { page, errors, context } = await openPage(browser, server.url, { viewport: { width: 390, height: 844 }, touch: true, screen: 'arm' });
  // What is under the cue (the hint shares its room and is read there while no cue shows).
  const hintTop = () => page.evaluate(() => Math.round(document.querySelector('#arm-panel .readouts').getBoundingClientRect().top + window.scrollY));
  const hintShown = () => page.evaluate(() => getComputedStyle(document.querySelector('#arm-panel .hint')).visibility === 'visible');
  assert.equal(await hintShown(), true, 'the hint is read while no cue shows');
  await page.waitForTimeout(300);
  const first = await hintTop();
  await page.selectOption('#arm-preset', 'collision');
  await page.waitForFunction(() => document.getElementById('arm-cue').textContent.startsWith('a bump'), null, { timeout: 10_000 });
  const shownAt = await page.evaluate(() => window.__armLab.time_s());
  assert.equal(await hintTop(), first, 'the cue came without moving what is under it');
  assert.equal(await hintShown(), false, 'the cue in the hint\'s place');
  await page.waitForFunction(() => document.getElementById('arm-cue').textContent === '', null, { timeout: 10_000 });
  const goneAt = await page.evaluate(() => window.__armLab.time_s());
  assert.ok(goneAt - shownAt > 2.5, `shown ${goneAt - shownAt} s of the model's time`);
  assert.equal(await hintTop(), first, 'the cue went without moving what is under it');
  // The readouts keep their height whatever their values: a value column sized by its content
  // narrowed the names' column for "−0.000788", two names wrapped, and a phone's lesson result
  // moved 42 px out of view. (Paused, and written and measured within one task: no frame
  // writes the model's values in between.)
  await page.tap('#pause');
  const heights = await page.evaluate(() => {
    const dl = document.querySelector('#arm-panel .readouts');
    return ['0', '2.44', '\u22120.000788', '\u22120.0000123', '\u2212123'].map((v) => {
      for (const id of ['joint1-true', 'joint1-detected', 'joint2-true', 'joint2-detected']) document.getElementById(id).textContent = v;
      return Math.round(dl.getBoundingClientRect().height);
    });
  });
  assert.equal(new Set(heights).size, 1, `the readouts' height changed with their values: ${heights}`);
  assert.deepEqual(errors, []);
  await context.close();
});

