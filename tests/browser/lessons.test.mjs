// Every lesson walked as a student would, at a projector's size with the mouse and the keys
// and on a touch phone with a finger: predict, start, do the task, Check, see the observation
// beside its baseline. Three walks at each size start each lesson from each of the three
// screens, and each start checks that its task's screen and panel are open and in view.
// The defects these hold: lessons that completed untouched ("what a wrong F̂_c does" in 2 s,
// the wrong term drove the weight down), "match the paper's hunting frequency" recording the
// first in-range value the slider crossed, dead ends from the Intro (a task in a panel it does
// not show), and on a phone the task, Check and the force 1-3 screens away from the weight.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startServer, launch, openPage, shot, grabWeight, injectAxe, ROOT } from './harness.mjs';

let server;
let browser;
before(async () => { server = await startServer(); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

const SCREENS = ['intro', 'winch', 'arm'];
const PROJECTOR = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };

/** A language's catalog: the page's messages the walker reads back. */
const catalog = (lang) => JSON.parse(readFileSync(path.join(ROOT, `web/i18n/${lang}.json`), 'utf8'));

/** A phone: touch, a small screen, no mouse or keyboard used. */
const openPhone = (query = '') => openPage(browser, `${server.url}${query}`, { viewport: PHONE, touch: true, screen: 'intro' });

/** A finger's drag from (x, y) by (dx, dy) viewport px in `steps` moves of 25 ms (touch events). */
async function touchDrag(page, x, y, dx, dy, steps = 60) {
  const cdp = await page.context().newCDPSession(page);
  const at = (i) => [{ x: x + (dx * i) / steps, y: y + (dy * i) / steps }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let i = 1; i <= steps; i += 1) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(i) });
    await page.waitForTimeout(25);
  }
  await page.waitForTimeout(400);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

/** A finger held on an element for `ms`. */
async function touchHold(page, selector, ms) {
  const box = await page.locator(selector).boundingBox();
  const cdp = await page.context().newCDPSession(page);
  const point = [{ x: box.x + box.width / 2, y: box.y + box.height / 2 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: point });
  await page.waitForTimeout(ms);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

/** A tap on a slider where `value` sits on its track. */
async function tapSlider(page, selector, value) {
  const s = page.locator(selector);
  await s.scrollIntoViewIfNeeded();
  const box = await s.boundingBox();
  const [min, max] = [Number(await s.getAttribute('min')), Number(await s.getAttribute('max'))];
  await page.touchscreen.tap(box.x + (box.width * (value - min)) / (max - min), box.y + box.height / 2);
}

/** Whether an element is on screen, wholly: in the viewport and, unless it is in the task's strip, above it. */
const inView = (page, selector) => page.evaluate((sel) => {
  const e = document.querySelector(sel);
  const r = e?.getBoundingClientRect();
  const dock = document.querySelector('.lesson-dock');
  const bottom = dock && !dock.contains(e) ? dock.getBoundingClientRect().top : window.innerHeight;
  return Boolean(r) && r.height > 0 && r.top >= -1 && r.bottom <= bottom + 1;
}, selector);

/** Asserts `selector` is in view, and if it is not, says where it and the page are. */
async function assertInView(page, selector, message) {
  if (await inView(page, selector)) return;
  const where = await page.evaluate((sel) => {
    const r = document.querySelector(sel)?.getBoundingClientRect();
    const dock = document.querySelector('.lesson-dock')?.getBoundingClientRect();
    return { top: r?.top, bottom: r?.bottom, dockTop: dock?.top ?? null, scrollY: window.scrollY, innerHeight: window.innerHeight };
  }, selector);
  assert.fail(`${message}: ${JSON.stringify(where)}`);
}

/** Opens the lesson from `screen`'s list, as a student finds it there. */
async function openFrom(page, screen, id, touch) {
  const press = (sel) => (touch ? page.tap(sel) : page.click(sel));
  await press(`#tab-${screen}`);
  if (await page.isVisible('#all-lessons')) await press('#all-lessons');
  const item = `#lessons li[data-lesson="${id}"] button`;
  if (!(await page.isVisible(item))) await press('#lessons-box > summary'); // folded on the Lab and Arm
  await press(item);
}

/**
 * Presses Check until the lesson is done (an experiment runs to its end first, and a watch
 * waits out its seconds). `fast`: the model is advanced half a second between presses through
 * the page's handle (a walk after the first at each size: the same run, sooner), else the
 * walker waits half a second, as a student does.
 */
async function checkUntilDone(page, id, touch, fast) {
  for (let k = 0; k < 60; k += 1) {
    await (touch ? page.tap('#lesson-check') : page.click('#lesson-check'));
    if (await page.locator(`#lessons li[data-lesson="${id}"][data-done="true"]`).count()) return;
    if (fast) {
      await page.evaluate(() => window.__shown().advance(0.5));
      await page.waitForTimeout(100);
    } else await page.waitForTimeout(500);
  }
  assert.fail(`${id}: not done after its task: ${await page.textContent('#lesson-panel')} ${await page.textContent('.lesson-dock')}`);
}

/** The lesson's task, done as its text says (by its goal, in any language), with the mouse and keys or with a finger. */
async function doTask(page, l, touch) {
  if (l.goal === 'pull-down') {
    if (touch) {
      const scene = page.locator('#scene');
      const box = await scene.boundingBox();
      const x = box.x + Number(await scene.getAttribute('data-weight-x'));
      const y = box.y + Number(await scene.getAttribute('data-weight-y'));
      const pxPerM = await page.evaluate(() => JSON.parse(window.__lab.readouts()).px_per_m);
      await touchDrag(page, x, y, 0, 0.3 * pxPerM);
    } else {
      const { x, y, pxPerM } = await grabWeight(page);
      for (let i = 1; i <= 60; i += 1) { await page.mouse.move(x, y + 0.005 * pxPerM * i); await page.waitForTimeout(25); }
      await page.waitForTimeout(400);
      await page.mouse.up();
    }
  } else if (l.goal === 'let-go') {
    // Caught and held a second, then let go (Check, pressed until done, waits out the 3 s).
    if (touch) await touchHold(page, '#push-up', 1000);
    else {
      await grabWeight(page);
      await page.waitForTimeout(1000);
      await page.mouse.up();
    }
  } else if (l.goal === 'arm-tip-moved') {
    const c = page.locator('#arm-scene');
    await c.scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    const box = await c.boundingBox();
    const at = async (n) => Number(await c.getAttribute(`data-${n}`));
    const [tx, ty] = [await at('tip-x'), await at('tip-y')];
    // 15 cm to the right, as the task says, within the arm's reach (the scene shows 1.7 m
    // across its width), in 1.5 s, and held 0.4 s.
    const dx = (0.155 * box.width) / 1.7;
    if (touch) await touchDrag(page, box.x + tx, box.y + ty, dx, 0);
    else {
      await page.mouse.move(box.x + tx, box.y + ty);
      await page.mouse.down();
      for (let i = 1; i <= 60; i += 1) { await page.mouse.move(box.x + tx + (dx * i) / 60, box.y + ty); await page.waitForTimeout(25); }
      await page.waitForTimeout(400);
      await page.mouse.up();
    }
  } else if (l.goal === 'alpha-reached' || l.goal === 'margin-read') {
    if (touch) await tapSlider(page, '#stab-alpha', 0.97);
    else {
      // The keyboard on the stability lab's α slider, 0.01 a press.
      await page.focus('#stab-alpha');
      for (let i = 0; i < 45; i += 1) await page.keyboard.press('ArrowRight');
    }
  } else if (l.goal === 'probes-followed') {
    // The hand's wire and the three at the detector's Σ: a finger's tap on each, or Enter on
    // each focused.
    for (const name of ['hand', 'measured-torque', 'model', 'detected']) {
      const wire = page.locator(`#block-diagram [data-probe="${name}"] .wire-label`);
      await wire.scrollIntoViewIfNeeded();
      if (touch) await wire.tap();
      else {
        await page.focus(`#block-diagram [data-probe="${name}"]`);
        await page.keyboard.press('Enter');
      }
    }
    assert.equal(await page.getAttribute('#probe-plot', 'data-probes'), 'hand measured-torque model detected', `${l.id}: the scope shows the four`);
    // Then the weight dragged down and up, about 1.5 s each way.
    await page.locator('#scene').scrollIntoViewIfNeeded();
    const scene = page.locator('#scene');
    const box = await scene.boundingBox();
    const x = box.x + Number(await scene.getAttribute('data-weight-x'));
    const y = box.y + Number(await scene.getAttribute('data-weight-y'));
    const pxPerM = await page.evaluate(() => JSON.parse(window.__lab.readouts()).px_per_m);
    if (touch) await touchDrag(page, x, y, 0, 0.25 * pxPerM);
    else {
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let i = 1; i <= 60; i += 1) { await page.mouse.move(x, y + 0.004 * pxPerM * i); await page.waitForTimeout(25); }
      for (let i = 1; i <= 60; i += 1) { await page.mouse.move(x, y + 0.004 * pxPerM * (60 - i)); await page.waitForTimeout(25); }
      await page.waitForTimeout(300);
      await page.mouse.up();
    }
  } else if (l.goal === 'hunts-in-band') {
    if (touch) await tapSlider(page, '#rolloff', 15);
    else {
      await page.focus('#rolloff');
      for (let i = 0; i < 15; i += 1) await page.keyboard.press('ArrowRight');
    }
  } else if (l.goal === 'detectors-compared') {
    // The Estimators panel loads its module when it comes on screen; the lesson chose the input.
    await page.waitForSelector('#estimators-panel[data-loaded=true]', { timeout: 20_000 });
    assert.equal(await page.inputValue('#arena-scenario'), 'arm-collision', 'the lesson chose the input its task names');
    await (touch ? page.tap('#arena-run') : page.click('#arena-run'));
  } else if (l.goal === 'push-at-rest') {
    if (touch) await touchHold(page, '#push-down', 3000);
    else {
      await page.focus('#scene');
      await page.keyboard.down('ArrowDown');
      await page.waitForTimeout(3000);
      await page.keyboard.up('ArrowDown');
    }
  }
}

/** The observation's numbers against the lesson's own check (its words, in English). */
async function checkObservation(page, l, lang) {
  const obs = await page.textContent('#lesson-panel .observation');
  assert.match(obs, /\d/, `${l.id}: the observation has the student's numbers: ${obs}`);
  assert.ok(!/NaN|undefined|-0\.0+\b/.test(obs), `${l.id}: ${obs}`);
  const english = lang === 'en';
  if (l.id === 'arm-collision') assert.match(obs, english ? /tip would read 0\.00 N/ : / 0\.00 N /);
  if (l.id === 'blind-spot') assert.match(obs, english ? /detector read 0\.00 N/ : / 0\.00 N /);
  // The third choice has its numbers too: the Kalman filter's quick step and its scatter.
  if (l.id === 'which-detector' && english) assert.match(obs, /the Kalman filter met 63 % of the paper's step after [\d.]+ ms .* scattered by [\d.]+ N/);
  // A claim is shown against its baseline: the same set-up without the lesson's term, with
  // the student's own hand replayed or the same protocol.
  if (l.baseline) {
    // (The page typesets F̂_c as F̂ with a subscript c: its text has no underscore.)
    const what = l.baseline.replaceAll('_', '');
    assert.ok(obs.includes(english ? `The same with ${what}` : what), `${l.id}: ${obs}`);
    const data = await page.evaluate(() => ({ ...document.querySelector('#lesson-panel .observation').dataset }));
    assert.ok(Number.isFinite(Number(data.value)) && data.unit, `${l.id}: ${JSON.stringify(data)}`);
    // The lessons' own checks: the gain halves the student's force; α speeds the start.
    if (l.id === 'constant-gain') assert.ok(Number(data.baseline) > 1.4 * Number(data.value), `${l.id}: ${JSON.stringify(data)}`);
    if (l.id === 'inertia') assert.ok(Number(data.value) > 1.5 * Number(data.baseline), `${l.id}: ${JSON.stringify(data)}`);
    if (l.id === 'gravity-coulomb') assert.equal(data.baseline, undefined, 'without γ the weight does not move');
    // The wrong F̂_c reads as a hand of (F̂_c − F_c) / r = 0.49 N with nobody touching; the
    // true one reads nothing.
    if (l.id === 'wrong-hats') assert.ok(Math.abs(Number(data.value)) > 0.3 && Math.abs(Number(data.baseline)) < 0.05, `${l.id}: ${JSON.stringify(data)}`);
    // The walker's drag is the task's, 15 cm sideways within the reach: the lighter virtual
    // arm loads joint 1 less than plain guiding (the lesson's answer says so).
    if (l.id === 'virtual-manipulator') assert.ok(Number(data.value) < Number(data.baseline), `${l.id}: ${JSON.stringify(data)}`);
  }
  // The verdict names the answer the run bears out, in the page's language.
  assert.ok((await page.textContent('#lesson-panel .verdict')).includes(l.choices[l.answer].replaceAll('_', '')), `${l.id}: the verdict names the answer`);
}

/**
 * A started lesson is where its task is done, from whichever screen it was started, with the
 * task, Check and what the task needs in view (a winch lesson: the force cards, the weight and
 * the push buttons; on a phone also the small force plot).
 */
async function inViewAfterStart(page, l, screen, size, touch) {
  const target = { stability: '#stability-panel h2', bode: '#bode-loop-plot', diagram: '#block-diagram', estimators: '#arena-run', plots: '#velocity-plot' };
  await page.waitForTimeout(150);
  const shown = await page.evaluate(() => document.body.dataset.screen);
  const where = `${l.id} from ${screen} at ${size}`;
  if (l.screen === 'arm') assert.equal(shown, 'arm', where);
  else if (l.panel) assert.equal(shown, 'winch', `${where}: its panel is on the Lab`);
  else assert.notEqual(shown, 'arm', where);
  assert.ok(await inView(page, '#lesson-check'), `${where}: Check in view`);
  // A stability task moves a slider while watching the poles: on a phone too, both in view.
  if (l.panel === 'stability') {
    const slider = l.goal === 'hunts-in-band' ? '#rolloff' : '#stab-alpha';
    assert.ok(await inView(page, '#poles-plot') && await inView(page, slider), `${where}: the poles and ${slider} in view`);
  }
  // A loop-gain task moves α while reading the loop gain's chart: both in view.
  if (l.panel === 'bode') assert.ok(await inView(page, '#bode-loop-plot') && await inView(page, '#stab-alpha'), `${where}: the loop gain and α in view`);
  if (l.panel) assert.ok(await inView(page, target[l.panel]), `${where}: ${l.panel} in view`);
  else if (l.screen === 'arm') assert.ok(await inView(page, '#arm-scene'), `${where}: the arm in view`);
  else {
    assert.ok(await inView(page, '#scene-panel .forces') && await inView(page, '#scene'), `${where}: the weight and the force cards in view`);
    assert.ok(await inView(page, '#push-down'), `${where}: the push buttons in view (a task asks to hold one)`);
    if (touch && !(await inView(page, '#torque-plot'))) {
      const info = JSON.stringify(await page.evaluate(() => ({ y: window.scrollY, h: innerHeight, ...Object.fromEntries(['torque-plot', 'scene-panel', 'scene', 'controls', 'plots'].map((id) => [id, Math.round(document.getElementById(id).getBoundingClientRect().top)])), dock: document.querySelector('.lesson-dock').getBoundingClientRect().top })));
      assert.fail(`${where}: the force plot in view: ${info}`);
    }
  }
  if (touch && screen === 'intro' && l.id === 'feel-the-hand') await shot(page, '11-phone-lesson-started');
}

/**
 * Walks every lesson, lesson i started from screen `SCREENS[(i + shift) % 3]`.
 * @param {import('playwright-core').Page} page
 * @param {boolean} touch
 * @param {number} shift
 * @param {string} size for the screenshots' names
 */
async function walkEveryLesson(page, touch, shift, size, lang = 'en') {
  const messages = catalog(lang);
  const notYet = messages['lessons.not-yet'].split('{text}')[0];
  const lessons = await page.evaluate(() => JSON.parse(window.__lab.constructor.lessons_json()));
  assert.ok(lessons.length >= 13);
  await injectAxe(page);
  const press = (sel) => (touch ? page.tap(sel) : page.click(sel));
  const axe = async (state) => {
    const v = await page.evaluate(async () => (await window.axe.run(document)).violations.map((x) => `${x.id}: ${x.help}`));
    assert.deepEqual(v, [], `axe on ${state} at ${size}`);
  };
  for (const [i, l] of lessons.entries()) {
    const screen = SCREENS[(i + shift) % 3];
    await openFrom(page, screen, l.id, touch);
    assert.ok(await page.isDisabled('#lesson-start'), 'a prediction comes first');
    await press('#lesson-panel input[name=prediction][value="1"]');
    // axe on every lesson opened, started and finished, in the first walk at each size.
    if (shift === 0) await axe(`the opened lesson ${l.id}`);
    await press('#lesson-start');
    const task = await page.textContent('.lesson-dock .task');
    assert.equal(task.trim().length > 0, true, `${l.id}: a task`);
    // An experiment to watch is paused at once, so that its untouched Check below comes
    // before its end however slow the machine is (CI once took 3 s of wall time from here to
    // Check, and the arm's collision had ended). Pause is the page's own control; Play
    // resumes it before the task.
    const watch = l.preset !== null || l.goal === 'arm-runs';
    if (watch) await page.evaluate(() => document.getElementById('pause')?.click());
    if (shift === 0) await axe(`the started lesson ${l.id}`);
    // The task and Check are on screen (on a phone: the strip at the bottom), and so is
    // what the task is done on.
    assert.ok(await inView(page, '#lesson-check'), `${l.id} at ${size}: Check in view`);
    const dockHeight = () => page.evaluate(() => document.querySelector('.lesson-dock').getBoundingClientRect().height);
    const startHeight = await dockHeight();
    await inViewAfterStart(page, l, screen, size, touch);
    // Untouched, no lesson is done: 10 s of the model's time with no hand, then Check (an
    // experiment to watch, at once: it is not over yet). The model is advanced through the
    // page's handle, as fast as it runs: the frames that run meanwhile carry no hand either.
    if (!watch) {
      await page.evaluate(() => { const h = window.__shown(); for (let k = 0; k < 10; k += 1) h.advance(1); });
      await page.waitForTimeout(100);
    }
    // The strip keeps its height as its progress line changes: one that grew covered what
    // the lesson had brought into view.
    assert.equal(await dockHeight(), startHeight, `${l.id} at ${size}: the strip's height`);
    // A tap's click may reach the page after the tap returns (CI once read the status before
    // it): the answer to Check is waited for, a done lesson or a "Not yet". CI once saw no
    // answer in 5 s to a tap on the arm's Check (four walks under load since answered every
    // time): a student whose press did nothing presses again, and so does the walker, once;
    // a second press unanswered fails with what the page showed.
    const answered = () => page.waitForFunction(([id, prefix]) => document.querySelector(`#lessons li[data-lesson="${id}"]`)?.dataset.done === 'true'
      || (document.querySelector('.lesson-dock .lesson-status')?.textContent ?? '').startsWith(prefix), [l.id, notYet], { timeout: 5000 }).then(() => true, () => false);
    await press('#lesson-check');
    if (!(await answered())) {
      const why = await page.evaluate(() => ({ status: document.querySelector('.lesson-dock .lesson-status')?.textContent, progress: window.__shown()?.lesson_progress() }));
      console.log(`# ${l.id} at ${size}: Check unanswered in 5 s, pressed again: ${JSON.stringify(why)}`);
      await press('#lesson-check');
      await answered();
    }
    assert.equal(await page.getAttribute(`#lessons li[data-lesson="${l.id}"]`, 'data-done'), 'false', `${l.id} was done untouched`);
    const status = await page.textContent('.lesson-dock .lesson-status');
    if (!status.startsWith(notYet)) {
      const why = await page.evaluate(() => ({ shown: document.body.dataset.screen, progress: window.__shown()?.lesson_progress(),
        check: document.getElementById('lesson-check')?.getBoundingClientRect().toJSON() }));
      assert.fail(`${l.id} at ${size}: Check answered ${JSON.stringify(status)}: ${JSON.stringify(why)}`);
    }
    if (watch) await page.evaluate(() => document.getElementById('play')?.click());
    await doTask(page, l, touch);
    // Folding the Lessons box keeps the task's strip (it lived inside the box and went with
    // it), and the result opens the box again.
    await press('#lessons-box > summary');
    assert.ok(await inView(page, '#lesson-check'), `${l.id} at ${size}: Check in view with the Lessons box folded`);
    await checkUntilDone(page, l.id, touch, shift > 0);
    await checkObservation(page, l, lang);
    await assertInView(page, '#lesson-panel .observation', `${l.id} at ${size}: the result in view`);
    if (l.id === 'feel-the-hand' || l.id === 'virtual-manipulator') await shot(page, `10-lesson-done-${l.id}-${size}`);
    if (shift === 0) await axe(`the finished lesson ${l.id}`);
  }
  const n = String(lessons.length);
  assert.equal(await page.textContent('#lesson-progress'), messages['lessons.done-of'].replace('{done}', n).replace('{n}', n));
  // The summary at the end, under the list: every prediction and result, open once all are done.
  await press('#all-lessons');
  assert.ok(await page.isVisible('#summary-list'), 'the summary is open');
  assert.equal(await page.locator('#summary-list h3').count(), lessons.length);
  if (lang === 'en') assert.match(await page.textContent('#summary-count'), new RegExp(`${lessons.length} of ${lessons.length} done`));
  return lessons;
}

// Three walks at each size, lesson i started from screen (i + shift) mod 3: every lesson's
// whole task from every screen, at both sizes. The two sizes' walks of a shift run side by
// side, in two browser contexts: a walk waits on its page far more than it computes (two side
// by side took 167 s for the six walks against 358 s one at a time, each walk as long as
// alone; three at once took 220 s, each walk twice as long). The lessons' results replay the
// student's own hand, so a slower frame changes no claim.
describe('every lesson, walked at both sizes side by side', { concurrency: 2 }, () => {
for (const shift of [0, 1, 2]) {
  const from = SCREENS.map((_, i) => SCREENS[(i + shift) % 3]).join(', ');
  test(`every lesson at 1280×720 with the mouse and keys, started from ${from}, …`, async () => {
    const { page, errors, context } = await openPage(browser, server.url, { viewport: PROJECTOR });
    const lessons = await walkEveryLesson(page, false, shift, '1280x720');
    if (shift === 1) {
      // The results as a file to hand in, with the student's name and the build.
      await page.fill('#summary-name', 'A. Student');
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('#summary-save')]);
      const text = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
      assert.match(text, new RegExp(`${lessons.length} of ${lessons.length} lessons done\\)\\nName: A\\. Student\\nSaved: .+\\nBuild: Power Assist Lab`));
      // Progress survives a reload; Reset all clears it and every setting.
      await page.reload();
      await page.waitForSelector('body[data-ready=true]');
      assert.equal(await page.locator('#lessons li[data-done="true"]').count(), lessons.length);
      page.once('dialog', (d) => d.accept());
      if (!(await page.isVisible('#reset-all'))) await page.click('#lessons-box > summary');
      await page.click('#reset-all');
      await page.waitForSelector('body[data-ready=true]');
      assert.equal(await page.locator('#lessons li[data-done="true"]').count(), 0);
      assert.equal(await page.getAttribute('#tab-intro', 'aria-pressed'), 'true', 'a fresh start opens on the Intro');
    }
    assert.deepEqual(errors, []);
    await context.close();
  });

  test(`every lesson on a 390×844 touch phone with a finger, started from ${from}, …`, async () => {
    const { page, errors, context } = await openPhone();
    await walkEveryLesson(page, true, shift, '390x844');
    assert.deepEqual(errors, []);
    await context.close();
  });
}
});

// The same walk in Japanese (issue 25), once at each size: the tasks are done by their goals,
// and the page's answers are read back from the Japanese catalog.
describe('every lesson in Japanese, walked at both sizes side by side', { concurrency: 2 }, () => {
  test('every lesson in Japanese at 1280×720 with the mouse and keys, started from intro, winch, arm', async () => {
    const { page, errors, context } = await openPage(browser, `${server.url}?lang=ja`, { viewport: PROJECTOR });
    await walkEveryLesson(page, false, 0, '1280x720-ja', 'ja');
    assert.deepEqual(errors, []);
    await context.close();
  });
  test('every lesson in Japanese on a 390×844 touch phone with a finger, started from winch, arm, intro', async () => {
    const { page, errors, context } = await openPhone('?lang=ja');
    await walkEveryLesson(page, true, 1, '390x844-ja', 'ja');
    assert.deepEqual(errors, []);
    await context.close();
  });
});
