// The block diagram (issue 27) as a student uses it, in real headless Chromium at both judged
// sizes: a wire probed by the mouse or a finger and by the keyboard, the probes' values the
// model's recorded ones, the scope's limit said, a block's settings edited in place, the
// diagram drawn for the law in force, the probes kept over a reload, and axe-core clean.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launch, openPage, shot, injectAxe, JUDGED_SIZES } from './harness.mjs';

let server;
let browser;
before(async () => { server = await startServer({ slot: 4 }); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

const probes = (page) => page.getAttribute('#probe-plot', 'data-probes');

for (const [size, viewport, touch] of JUDGED_SIZES) {
  test(`the block diagram's probes at ${size}${touch ? ' by touch' : ' by mouse and keys'}`, async () => {
    const { page, errors } = await openPage(browser, server.url, { viewport, touch });
    await page.locator('#block-diagram').scrollIntoViewIfNeeded();
    const wire = (name) => page.locator(`#block-diagram [data-probe="${name}"] .wire-label`);
    const press = async (name) => {
      await wire(name).scrollIntoViewIfNeeded();
      await (touch ? wire(name).tap() : wire(name).click());
    };
    // One wire by the pointer, one by the keyboard (on a phone, by a finger too).
    await press('hand');
    if (touch) await press('detected');
    else {
      await page.focus('#block-diagram [data-probe="detected"]');
      await page.keyboard.press('Enter');
    }
    assert.equal(await probes(page), 'hand detected');
    assert.equal(await page.getAttribute('[data-probe="hand"]', 'aria-pressed'), 'true');
    assert.equal(await page.getAttribute('[data-probe="model"]', 'aria-pressed'), 'false');

    // The probes' values are the model's recorded sample's: the same numbers the readouts
    // give, read in one turn of the page (one sample), torques in mN·m.
    const { names, values, r } = await page.evaluate(() => ({
      names: JSON.parse(window.__lab.diagram_json()).probes.map((p) => p.name),
      values: Array.from(window.__lab.probe_values()),
      r: JSON.parse(window.__lab.readouts()),
    }));
    const v = (n) => values[names.indexOf(n)];
    assert.equal(v('hand'), 1e3 * r.manual_torque_nm);
    assert.equal(v('detected'), 1e3 * r.detected_torque_nm);
    assert.equal(v('motor'), 1e3 * r.motor_torque_nm);
    assert.equal(v('velocity'), r.true_velocity_rad_s);
    assert.equal(v('tacho'), r.velocity_rad_s);

    // Four at most: the fifth is refused in words, and the scope keeps its four.
    await press('velocity');
    await press('current');
    assert.equal(await probes(page), 'hand detected velocity current');
    await press('model');
    assert.equal(await probes(page), 'hand detected velocity current');
    assert.match(await page.textContent('#probe-status'), /at most 4 probes/);
    // A probed wire pressed again comes off.
    await press('velocity');
    assert.equal(await probes(page), 'hand detected current');

    // A block's settings in place: the law's α through its editor moves the Lab's own α.
    const law = page.locator('[data-edit="law"] .block-name');
    await law.scrollIntoViewIfNeeded();
    await (touch ? law.tap() : law.click());
    assert.ok(await page.isVisible('#block-editor'), 'the editor opens on the block');
    await page.fill('#block-edit-alpha', '0.3');
    await page.waitForFunction(() => JSON.parse(window.__lab.settings_json()).alpha === 0.3);
    assert.equal(await page.inputValue('#alpha'), '0.3', "the Lab's own control follows");
    await shot(page, `diagram-editor-${size}`);
    await page.keyboard.press('Escape');
    assert.ok(!(await page.isVisible('#block-editor')), 'Escape closes the editor');
    assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('data-edit')), 'law', 'and gives the focus back to the block');

    await injectAxe(page);
    const violations = await page.evaluate(async () => (await window.axe.run(document)).violations.map((x) => `${x.id}: ${x.help}`));
    assert.deepEqual(violations, [], `axe at ${size}`);

    // Drawn for the law in force: eq. (16)'s terms only under eq. (16).
    assert.equal(await page.getAttribute('[data-probe="inertia-term"]', 'display'), 'inline');
    await page.selectOption('#law', 'gain-current');
    await page.waitForFunction(() => document.querySelector('[data-probe="inertia-term"]').getAttribute('display') === 'none');
    assert.match(await page.textContent('[data-param="law"]'), /^\(7\) G = /);
    await shot(page, `diagram-${size}`);

    // The probes are kept over a reload.
    await page.reload();
    await page.waitForSelector('body[data-ready=true]');
    assert.equal(await probes(page), 'hand detected current');
    assert.deepEqual(errors, []);
  });
}

// The defect: after an early Check, the strip's "Not yet" froze with its reason, and a student
// who then put the probes on still read "put these on the scope first".
test("after an early Check, the lesson's not-yet follows the run", async () => {
  const { page, errors } = await openPage(browser, `${server.url}?lesson=follow-the-detector`, { viewport: { width: 1280, height: 720 } });
  await page.check('input[name=prediction] >> nth=0');
  await page.click('#lesson-start');
  const status = () => page.textContent('.lesson-dock .lesson-status');
  const notYet = /^Not yet/;
  await page.click('#lesson-check');
  await page.waitForFunction(() => /^Not yet/.test(document.querySelector('.lesson-dock .lesson-status')?.textContent ?? ''));
  assert.match(await status(), /Put these on the scope first/);
  for (const name of ['hand', 'measured-torque', 'model', 'detected']) {
    await page.focus(`#block-diagram [data-probe="${name}"]`);
    await page.keyboard.press('Enter');
  }
  await page.waitForFunction(() => !/Put these on the scope first/.test(document.querySelector('.lesson-dock .lesson-status')?.textContent ?? ''), null, { timeout: 5000 });
  const now = await status();
  assert.match(now, notYet, 'the answer to Check stays');
  assert.match(now, /drag the weight down and up/, 'and says what is left to do');
  assert.deepEqual(errors, []);
});
