// A teacher can adopt the page (issue 24): links that set a class up, a link made from what the
// page shows, and the record a student hands in (downloaded, opened by the teacher, printed on
// one page).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer, launch, injectAxe } from './harness.mjs';
import { labelFaults, labelsNow, recordLabels } from './labels.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
let server;
let browser;
before(async () => { server = await startServer(); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

/** The page at `query`, ready, at a projector's size. */
async function open(query, viewport = { width: 1280, height: 720 }) {
  const context = await browser.newContext({ viewport, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${server.url}${query}`);
  await page.waitForSelector('body[data-ready=true]');
  return { context, page, errors };
}

/**
 * Runs the preset's protocol to its end through the model's handle (the page's own frames would
 * take its seconds in real time), paused, then lets the page show the frozen table.
 */
async function finishPreset(page) {
  // Paused first: the page's clock pauses itself when a protocol ends, and here the handle's
  // answer that it ended goes to the test, so a playing page would play on past it.
  await page.click('#pause');
  await page.evaluate(() => { const lab = window.__lab; for (let i = 0; i < 400 && !lab.advance(0.25); i += 1); });
  await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 30_000 });
  await page.waitForFunction(() => document.querySelectorAll('#preset-report tbody tr').length > 0 && /complete/.test(document.getElementById('report-caption').textContent));
}

const settings = (page) => page.evaluate(() => JSON.parse(window.__lab.settings_json()));
const shownScreen = (page) => page.evaluate(() => ['intro', 'winch', 'arm'].find((s) => document.getElementById(`tab-${s}`).getAttribute('aria-pressed') === 'true'));

// The defect: `?preset=fig9c` was laid over this browser's saved settings, so it opened as
// custom settings (α = 0) without a word. The short form now runs the paper's experiment.
test('a link naming a preset alone runs that experiment, with its table', async () => {
  const { context, page, errors } = await open('?preset=fig9c');
  const s = await settings(page);
  assert.equal(s.preset, 'fig9c');
  assert.equal(s.alpha, 0.92);
  assert.equal(await page.inputValue('#preset'), 'fig9c');
  await finishPreset(page);
  assert.equal(await page.textContent('#message'), '');
  // A preset with a changed setting runs as custom, and now says so.
  const changed = await open('?preset=fig7a&alpha=1.1');
  assert.equal((await settings(changed.page)).preset, 'custom');
  assert.match(await changed.page.textContent('#message'), /changes settings of the preset "fig7a", so it runs as custom settings/);
  await changed.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test('a link sets the screen, opens a lesson and present mode, and present mode stays after a reload', async () => {
  const { context, page, errors } = await open('?screen=lab&lesson=hunting&present=1');
  assert.equal(await shownScreen(page), 'winch');
  assert.match(await page.textContent('#lesson-panel h2'), /Why α near 1 hunts/);
  assert.ok(await page.isVisible('#lesson-start'), 'the lesson opens at its question');
  assert.equal(await page.evaluate(() => document.documentElement.classList.contains('present')), true);
  assert.equal(await page.isChecked('#present-mode'), true);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.evaluate(() => document.documentElement.classList.contains('present')), true, 'present mode is remembered');
  await page.uncheck('#present-mode');
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.isChecked('#present-mode'), false);
  for (const [query, screen] of [['?screen=arm', 'arm'], ['?screen=intro', 'intro']]) {
    const o = await open(query);
    assert.equal(await shownScreen(o.page), screen, query);
    await o.context.close();
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a link\'s bad page key and unknown lesson are refused by name, and the rest of it applies', async () => {
  const { context, page } = await open('?screen=lab2&present=yes&alpha=0.3&lesson=nope');
  const message = await page.textContent('#message');
  assert.match(message, /screen must be one of intro, lab, arm, got "lab2"/);
  assert.match(message, /lesson must be one of feel-the-hand, .*got "nope"/);
  assert.equal((await settings(page)).alpha, 0.3);
  const unknown = await open('?colour=red');
  assert.match(await unknown.page.textContent('#message'), /unknown setting 'colour'/);
  await unknown.context.close();
  await context.close();
});

test('"Share with your class" makes the link of what the page shows, and it opens the same', async () => {
  const { context, page } = await open('?preset=fig7d&lesson=inertia&screen=lab');
  await page.click('#share-class');
  const url = await page.inputValue('#class-url');
  const q = new URL(url).searchParams;
  assert.deepEqual([q.get('screen'), q.get('lesson'), q.get('preset'), q.get('present')], ['lab', 'inertia', 'fig7d', null]);
  assert.equal([...q.keys()].length, 3, `the short form: ${url}`);
  const again = await open(new URL(url).search);
  assert.equal((await settings(again.page)).preset, 'fig7d');
  assert.match(await again.page.textContent('#lesson-panel h2'), /Inertia/);
  await again.context.close();
  await context.close();
});

// Found by a lecturer's fresh try: from the single file the class link pointed at the
// teacher's own disk and the page still said "Copied: paste it where your class will find it".
test('"Share with your class" from the single file says the link works only on this computer', async () => {
  const file = new URL(`file://${path.resolve(ROOT, 'dist/power-assist-lab.html')}`).href;
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(`${file}?screen=lab`);
  await page.waitForSelector('body[data-ready=true]');
  await page.click('#share-class');
  const note = await page.textContent('#class-url-note');
  assert.match(note, /opens only here, not on a student's device/);
  assert.doesNotMatch(note, /Copied/);
  await context.close();
});

// Found by a lecturer's fresh try: a started Arm lesson, stored, resumed when the Arm's module
// arrived, after a link's own lesson had opened, and took its place (the link's lesson never
// showed; the Arm's task strip stayed, on the Lab).
test('a link\'s lesson opens even when an Arm lesson was left started', async () => {
  const { context, page, errors } = await open('?lesson=arm-collision');
  await page.check('#lesson-panel input[name=prediction][value="0"]');
  await page.click('#lesson-start');
  await page.waitForSelector('.lesson-dock .task');
  await page.goto(`${server.url}?lesson=hunting`);
  await page.waitForSelector('body[data-ready=true]');
  // The Arm's module loads on its own time: wait until it has (and its resume has run), then look.
  await page.waitForSelector('#arm-panel[data-loaded=true]', { state: 'attached', timeout: 30_000 });
  await page.waitForTimeout(300);
  assert.equal(await page.getAttribute('#tab-winch', 'aria-pressed'), 'true');
  assert.match(await page.textContent('#lesson-panel h2'), /hunts/);
  assert.equal(await page.$('.lesson-dock'), null, 'no task strip: the hunting lesson is at its prediction');
  assert.deepEqual(errors, []);
  await context.close();
});

// Found by a lecturer's fresh try: in present mode at 1280×720 the blind spot's progress line
// (five lines) ran under the task strip's bottom edge.
test('in present mode at 1280×720 the task strip holds its whole progress line', async () => {
  const { context, page, errors } = await open('?lesson=blind-spot&present=1');
  await page.check('#lesson-panel input[name=prediction][value="0"]');
  await page.click('#lesson-start');
  await page.evaluate(() => { window.__lab.push_key(1); for (let i = 0; i < 6; i += 1) window.__lab.advance(0.25); });
  await page.waitForFunction(() => /So far/.test(document.querySelector('.lesson-dock .lesson-status')?.textContent ?? ''));
  const fit = await page.evaluate(() => { const d = document.querySelector('.lesson-dock'); return { scroll: d.scrollHeight, client: d.clientHeight }; });
  assert.ok(fit.scroll <= fit.client, `the strip's content is ${fit.scroll} px in ${fit.client} px`);
  assert.deepEqual(errors, []);
  await context.close();
});

/** Every lesson of the build, done, with an observation as long as a real one. */
const doneEverything = (page) => page.evaluate(() => {
  const lessons = JSON.parse(window.__lab.constructor.lessons_json());
  const p = {};
  for (const l of lessons) {
    p[l.id] = { done: true, prediction: l.choices[0], started_at: 1, task_s: 75, value: 1.234, baseline: 2.345, unit: 'N',
      observation: 'Your run: a steady pull of 0.52 N read 0.51 N on the detector; the same hand without the term took 1.04 N. '.repeat(2) };
  }
  localStorage.setItem('power-assist-lab.lessons', JSON.stringify(p));
  localStorage.setItem('power-assist-lab.name', 'Aiko Tanaka');
  return lessons.length;
});

test('a student\'s progress downloads with its numbers and time on task, and a teacher opens it', async () => {
  const { context, page, errors } = await open('?lesson=inertia&screen=lab');
  // One lesson done for real: its numbers and time come from the run.
  await page.check('#lesson-panel input[name=prediction][value="0"]');
  await page.click('#lesson-start');
  await page.evaluate(() => { for (let i = 0; i < 12; i += 1) window.__lab.advance(0.25); });
  await page.click('#lesson-check');
  await page.waitForSelector('#lessons li[data-lesson="inertia"][data-done="true"]', { state: 'attached', timeout: 10_000 });
  await page.click('#all-lessons'); // back to the list, where the results are
  await page.click('#lesson-summary > summary');
  await page.fill('#summary-name', 'Aiko Tanaka');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download-progress')]);
  assert.equal(download.suggestedFilename(), 'power-assist-progress-Aiko-Tanaka.json');
  const file = JSON.parse(readFileSync(await download.path(), 'utf8'));
  assert.equal(file.kind, 'power-assist-lab progress');
  assert.equal(file.name, 'Aiko Tanaka');
  assert.match(file.build, /Power Assist Lab/);
  assert.ok(!Number.isNaN(Date.parse(file.saved)));
  const inertia = file.lessons.find((l) => l.id === 'inertia');
  assert.equal(inertia.done, true);
  assert.equal(inertia.prediction, 'Twice as fast');
  assert.equal(inertia.unit, 'rad/s^2');
  // Fig. 7(d)'s initial rate against Fig. 7(a)'s, the lesson's baseline (about 110 and 61).
  assert.ok(inertia.value > 100 && inertia.value < 120, `${inertia.value}`);
  assert.ok(inertia.baseline > 55 && inertia.baseline < 65, `${inertia.baseline}`);
  assert.ok(inertia.task_s > 0 && inertia.task_s < 120, `${inertia.task_s}`);
  assert.equal(file.done, 1);
  // The teacher's page opens the student's file, read-only, beside nothing of the teacher's.
  const teacher = await open('?screen=lab');
  // The teacher's own results are on the device too (the class's run on the projector).
  await doneEverything(teacher.page);
  await teacher.page.reload();
  await teacher.page.waitForSelector('body[data-ready=true]');
  await teacher.page.evaluate(() => { document.getElementById('lessons-box').open = true; document.getElementById('lesson-summary').open = true; });
  await teacher.page.setInputFiles('#open-progress', await download.path());
  await teacher.page.waitForSelector('#progress-view:not([hidden])');
  const view = await teacher.page.textContent('#progress-view');
  assert.match(view, /Aiko Tanaka: 1 of \d+ lessons done/);
  // Its heading is on screen (a lecturer's try found it under the fold, below their own results).
  const top = await teacher.page.evaluate(() => document.querySelector('#progress-view h2').getBoundingClientRect().top);
  assert.ok(top >= -1 && top < 720, `the file's heading at ${top} px`);
  assert.match(view, /Inertia α[^]*Predicted: Twice as fast[^]*time on the task: \d+ s/);
  await teacher.page.setInputFiles('#open-progress', { name: 'x.json', mimeType: 'application/json', buffer: Buffer.from('{"kind":"other"}') });
  await teacher.page.waitForFunction(() => document.getElementById('progress-view').textContent.includes('cannot be shown'));
  assert.match(await teacher.page.textContent('#progress-view'), /cannot be shown: not a Power Assist Lab progress file/);
  await teacher.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test('"Print my summary" prints every lesson of a full record on one page', async () => {
  const { context, page } = await open('?screen=lab');
  const n = await doneEverything(page);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  await page.evaluate(() => { window.print = () => {}; document.getElementById('lessons-box').open = true; document.getElementById('lesson-summary').open = true; });
  await page.click('#print-summary');
  assert.equal(await page.locator('#print-sheet h3').count(), n);
  await page.emulateMedia({ media: 'print' });
  const pdf = (await page.pdf({ preferCSSPageSize: true })).toString('latin1');
  const pages = (pdf.match(/\/Type\s*\/Page[^s]/g) ?? []).length;
  assert.equal(pages, 1, `the summary of ${n} lessons printed on ${pages} pages`);
  await context.close();
});

/** axe-core's violations on the page as it is now. */
const axeViolations = async (page) => {
  await injectAxe(page);
  return page.evaluate(async () => (await window.axe.run(document)).violations.map((x) => `${x.id}: ${x.help}`));
};

test('the About dialog cites the paper and points to the teacher\'s guide, and the new controls are axe-clean', async () => {
  for (const viewport of [{ width: 1280, height: 720 }, { width: 390, height: 844 }]) {
    const { context, page } = await open('?screen=lab', viewport);
    await page.click('#share-class');
    await page.evaluate(() => { document.getElementById('lessons-box').open = true; document.getElementById('lesson-summary').open = true; });
    assert.deepEqual(await axeViolations(page), [], `the Lab at ${viewport.width} px`);
    await page.click('#about-open');
    const about = await page.textContent('#about-dialog');
    assert.match(about, /Force detection and active power\s+assistance of a direct-drive manipulator/);
    assert.match(about, /Journal of the Robotics Society of Japan,\s+vol\. 4, no\. 3, p\. 209, 1986/);
    assert.match(about, /docs\/teaching\//);
    assert.deepEqual(await axeViolations(page), [], `the About dialog at ${viewport.width} px`);
    await page.keyboard.press('Escape');
    assert.equal(await page.isVisible('#about-dialog'), false, 'Escape closes it');
    await context.close();
  }
});

// The defect: with the JIT off, as hardened school policies set it, the page said only "The
// page cannot run: WebAssembly is not defined." while every control still looked live.
test('without WebAssembly the page says what to do, in plain words, and its controls are off', async () => {
  const jitless = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--js-flags=--jitless'],
  });
  try {
    const page = await jitless.newPage();
    await page.goto(server.url);
    await page.waitForSelector('#panic:not([hidden])');
    assert.equal(await page.evaluate(() => typeof WebAssembly), 'undefined', 'the JIT-less browser has no WebAssembly');
    const text = await page.textContent('#panic');
    assert.match(text, /This browser runs no WebAssembly, which the lab needs/);
    assert.match(text, /Ask your school to allow WebAssembly for this page, or open it in another browser/);
    assert.doesNotMatch(text, /is not defined/);
    assert.equal(await page.isDisabled('#play'), true);
    assert.equal(await page.isDisabled('#preset'), true);
    assert.equal(await page.isEnabled('#reset-all'), true, 'the way out stays');
  } finally {
    await jitless.close();
  }
});

// Storage blocked (a sandboxed frame, a school policy): the page warns at once that progress is
// not saved and offers the download of it.
test('with storage blocked the page warns that progress is not saved and offers its download', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, acceptDownloads: true });
  await context.addInitScript(() => {
    const refuse = () => { throw new DOMException('The operation is insecure.', 'SecurityError'); };
    Storage.prototype.setItem = refuse;
    Storage.prototype.getItem = refuse;
    Storage.prototype.removeItem = refuse;
  });
  const page = await context.newPage();
  await page.goto(`${server.url}?screen=lab`);
  await page.waitForSelector('body[data-ready=true]');
  assert.match(await page.textContent('#storage-note'), /would not keep .*Your progress is not saved: download it before you close the page/);
  assert.ok(await page.isVisible('#storage-download'));
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#storage-download')]);
  assert.equal(JSON.parse(readFileSync(await download.path(), 'utf8')).kind, 'power-assist-lab progress');
  await context.close();
});

// The defect: in a sandboxed frame the CSV download needs `allow-downloads`, and without it the
// file was dropped without a word. Everything else works there; a download says what the host
// must allow.
test('in a sandboxed frame the page runs, and a download says what the host must allow', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  // The host page is of the lab's own origin (the server allows framing by 'self' only, as a
  // course platform on the same host would frame it): a plain document of that origin.
  await page.goto(`${server.url}sw.js`);
  await page.evaluate((src) => {
    const f = document.createElement('iframe');
    f.id = 'lab';
    f.setAttribute('sandbox', 'allow-scripts allow-same-origin');
    f.src = src;
    f.style.cssText = 'width:1200px;height:850px';
    document.body.replaceChildren(f);
  }, `${server.url}?screen=lab`);
  const frame = await (await page.waitForSelector('#lab')).contentFrame();
  await frame.waitForSelector('body[data-ready=true]');
  await frame.waitForFunction(() => window.__lab.time_s() > 0.2);
  await frame.click('#export-csv');
  assert.match(await frame.textContent('#message'), /power-assist-run\.csv did not arrive: the lab is inside another page, which must allow downloads .*allow-downloads/);
  await context.close();
});

// The defect: on a phone after Fig. 7(b) the force card's label read "you + 0.1 kg (+ dow".
for (const [size, viewport, touch, present] of [['a phone', { width: 390, height: 844 }, true, ''], ['a projector in present mode', { width: 1280, height: 720 }, false, '&present=1']]) test(`on ${size} the force cards' labels are whole, the auxiliary weight's too`, async () => {
  const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch });
  const page = await context.newPage();
  await page.goto(`${server.url}?screen=lab&preset=fig7b${present}`);
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.textContent('#hand-who'), 'you + 0.1 kg');
  const cut = await page.evaluate(() => [...document.querySelectorAll('.forces div')]
    .filter((d) => d.scrollWidth > d.clientWidth).map((d) => `${d.textContent.trim()}: ${d.scrollWidth} > ${d.clientWidth}`));
  assert.deepEqual(cut, []);
  await context.close();
});

// The defect: in present mode at 1280×720 the frozen table began at y = 813, below the fold and
// never on screen with its plot, and its theory column was cut (431 px of table in a 397 px
// box). Now it sits under the caption, whole, in the first screen beside the velocity plot.
test('in present mode at 1280x720 each preset\'s frozen table is whole and on one screen with its plot', async () => {
  for (const preset of ['fig7b', 'fig7d', 'fig9c']) {
    const { context, page } = await open(`?screen=lab&preset=${preset}&present=1`);
    await finishPreset(page);
    await page.waitForTimeout(300);
    const at = await page.evaluate(() => {
      window.scrollTo(0, 0);
      const t = document.getElementById('preset-report');
      const rows = t.querySelectorAll('tbody tr').length;
      const tb = t.getBoundingClientRect();
      const pb = document.getElementById('velocity-plot').getBoundingClientRect();
      return { rows, clipped: t.scrollWidth - t.clientWidth, tableTop: tb.top, tableBottom: tb.bottom, plotTop: pb.top, plotBottom: pb.bottom };
    });
    assert.ok(at.rows >= 1, `${preset}: ${JSON.stringify(at)}`);
    assert.ok(at.clipped <= 0, `${preset}: the table is cut by ${at.clipped} px`);
    assert.ok(at.tableTop >= 0 && at.tableBottom <= 720 && at.plotTop >= 0 && at.plotBottom <= 720, `${preset}: ${JSON.stringify(at)}`);
    await context.close();
  }
});

// The defect: the winch scene's labels stayed at 16 and 14 px in present mode while every other
// text grew. The fonts the scene's canvas is given, read as it draws.
test('the winch scene\'s labels grow with present mode, and shrink back', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript(() => {
    const d = Object.getOwnPropertyDescriptor(CanvasRenderingContext2D.prototype, 'font');
    window.__sceneFonts = new Set();
    Object.defineProperty(CanvasRenderingContext2D.prototype, 'font', {
      set(v) { if (this.canvas.id === 'scene') window.__sceneFonts.add(v); d.set.call(this, v); },
      get() { return d.get.call(this); },
      configurable: true,
    });
  });
  const page = await context.newPage();
  await page.goto(`${server.url}?screen=lab`);
  await page.waitForSelector('body[data-ready=true]');
  const fonts = async () => {
    await page.evaluate(() => window.__sceneFonts.clear());
    await page.mouse.move(5, 5);
    await page.waitForTimeout(400);
    return page.evaluate(() => [...window.__sceneFonts].map((f) => Number(/(\d+)px/.exec(f)[1])).sort((a, b) => a - b));
  };
  const small = await fonts();
  assert.ok(small.length > 0 && small.every((px) => px <= 16), `usual: ${small}`);
  await page.check('#present-mode');
  const big = await fonts();
  assert.ok(big.length > 0 && big.every((px) => px >= 20), `present mode: ${big}`);
  await page.uncheck('#present-mode');
  assert.ok((await fonts()).every((px) => px <= 16));
  await context.close();
});

// No chart label over another, none off its canvas (the labels' boxes, read as the page draws
// them). The defects this holds: the root locus's "hunts, the swing grows: …" ran off the
// plane's right edge past α = 1, "unstable →" ran off a phone's, and the Arm's plot titles
// were cut at both ends in present mode.
for (const [size, viewport, touch, present] of [['1280x720 in present mode', { width: 1280, height: 720 }, false, '&present=1'], ['390x844', { width: 390, height: 844 }, true, '']]) {
  test(`at ${size} no chart label overlaps another or leaves its canvas`, async () => {
    const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch });
    await recordLabels(context);
    const page = await context.newPage();
    await page.goto(`${server.url}?screen=lab&preset=fig9c${present}`);
    await page.waitForSelector('body[data-ready=true]');
    await finishPreset(page);
    const faults = labelFaults(await labelsNow(page));
    await page.locator('#stability-panel').scrollIntoViewIfNeeded();
    for (const alpha of ['0.5', '0.9', '0.96', '1.05']) {
      const labels = await labelsNow(page, async () => { await page.fill('#stab-alpha', alpha); await page.dispatchEvent('#stab-alpha', 'input'); });
      assert.ok(labels['poles-plot']?.boxes.length > 0, `the root locus drew its labels at α = ${alpha}`);
      faults.push(...labelFaults(labels).map((f) => `α = ${alpha}: ${f}`));
    }
    await page.click('#tab-arm');
    await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
    await page.click('#play');
    const arm = await labelsNow(page);
    assert.ok(arm['joint1-plot']?.boxes.some((b) => /Joint 1/.test(b.text)), 'the arm\'s plot has its title');
    faults.push(...labelFaults(arm));
    assert.deepEqual(faults, []);
    await context.close();
  });
}

// The defect, on the page: after Fig. 7(d), choosing "free handling (Sec. 4.5)" said "the
// settings are now custom" and kept 7(d)'s table while the menu and the link said free-handling.
test('free handling chosen after a finished experiment reports its own run under its name', async () => {
  const { context, page } = await open('?screen=lab&preset=fig7d');
  await finishPreset(page);
  await page.selectOption('#preset', 'free-handling');
  await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'free');
  const caption = await page.textContent('#report-caption');
  assert.doesNotMatch(caption, /now custom/);
  assert.match(caption, /your own run/);
  assert.equal((await settings(page)).preset, 'free-handling');
  assert.equal(new URL(page.url()).searchParams.get('preset'), 'free-handling');
  await context.close();
});

// The defect, on the page: the arm pulled 400 px past its reach under the virtual manipulator.
// It sways (the paper's law at full stretch, docs/arm.md), and the page now says why.
test('the arm dragged far past its reach says why its elbow sways', async () => {
  const { context, page } = await open('?screen=arm');
  await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
  await page.selectOption('#arm-preset', 'guiding-virtual');
  const scene = page.locator('#arm-scene');
  const box = await scene.boundingBox();
  const x = box.x + Number(await scene.getAttribute('data-tip-x'));
  const y = box.y + Number(await scene.getAttribute('data-tip-y'));
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 30; i += 1) { await page.mouse.move(x + (400 * i) / 30, y); await page.waitForTimeout(16); }
  await page.waitForFunction(() => /pulled out straight, the elbow sways sideways/.test(document.getElementById('arm-cue').textContent), null, { timeout: 10_000 });
  await page.mouse.up();
  await context.close();
});
