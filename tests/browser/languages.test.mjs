// The page in Japanese as well as English (issue 25): `?lang=ja` fills every text of the page
// from the Japanese catalog, `<html lang>` follows, the picker switches and remembers, and the
// page stays axe-clean and without sideways scroll at a projector's and a phone's size.
// (What is still English in the page's scripts and the model's texts is the next part.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { startServer, launch, injectAxe } from './harness.mjs';
import { labelsNow, recordLabels } from './labels.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const catalog = (lang) => JSON.parse(readFileSync(path.join(ROOT, `web/i18n/${lang}.json`), 'utf8'));
const PROJECTOR = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };

let server;
let browser;
before(async () => { server = await startServer(); browser = await launch(); });
after(async () => { await browser?.close(); server?.stop(); });

/** The page at `url`, ready. */
async function open(url, viewport = PROJECTOR, touch = false) {
  const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]');
  return { context, page, errors };
}

/** Each marked element's text (or markup, or attribute) against the catalog's message: the keys whose differ. */
function unlike(page, messages) {
  return page.evaluate((m) => {
    const norm = (s) => s.replace(/\s+/g, ' ').trim();
    const scratch = document.createElement('div');
    const asHtml = (s) => { scratch.innerHTML = s; return norm(scratch.innerHTML); };
    const bad = [];
    for (const e of document.querySelectorAll('[data-i18n]')) {
      const k = e.getAttribute('data-i18n');
      // A few marked texts are the page's first words, which its scripts then replace with live ones.
      if (!e.closest('[aria-live], #build-label, #summary-count, #hand-who') && norm(e.textContent) !== norm(m[k])) bad.push(k);
    }
    for (const e of document.querySelectorAll('[data-i18n-html]')) {
      const k = e.getAttribute('data-i18n-html');
      if (!e.matches('[aria-live]') && !e.querySelector('#summary-count, [data-intro-value], [data-swing], #estimators-true') && norm(e.innerHTML) !== asHtml(m[k])) bad.push(k);
    }
    for (const a of ['title', 'aria-label', 'placeholder', 'alt', 'data-match']) {
      for (const e of document.querySelectorAll(`[data-i18n-${a}]`)) {
        const k = e.getAttribute(`data-i18n-${a}`);
        // The live plots' labels are rewritten each frame with what they show.
        if (!(a === 'aria-label' && e.matches('canvas[id$="-plot"]')) && e.getAttribute(a) !== m[k]) bad.push(`${k} (${a})`);
      }
    }
    return bad;
  }, messages);
}

for (const [size, viewport, touch] of [['1280×720', PROJECTOR, false], ['390×844 touch', PHONE, true]]) {
  test(`?lang=ja shows the page's own texts in Japanese at ${size}, axe-clean, no sideways scroll`, async () => {
    const { context, page, errors } = await open(`${server.url}?lang=ja&screen=lab`, viewport, touch);
    assert.equal(await page.getAttribute('html', 'lang'), 'ja');
    assert.equal(await page.inputValue('#language'), 'ja');
    assert.deepEqual(await unlike(page, catalog('ja')), []);
    assert.equal(await page.textContent('#tab-winch'), '実験');
    assert.match(await page.getAttribute('#scene', 'aria-label'), /ウインチ/);
    await injectAxe(page);
    for (const screen of ['intro', 'winch', 'arm']) {
      await page.click(`#tab-${screen}`);
      const v = await page.evaluate(async () => (await window.axe.run(document)).violations.map((x) => `${x.id}: ${x.help}`));
      assert.deepEqual(v, [], `axe on ${screen} in Japanese at ${size}`);
      const wide = await page.evaluate(() => document.scrollingElement.scrollWidth - window.innerWidth);
      assert.ok(wide <= 0, `${screen} in Japanese at ${size} scrolls sideways by ${wide} px`);
    }
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('English is the default: without a link or a choice the page is in English, from the English catalog', async () => {
  const { context, page, errors } = await open(`${server.url}?screen=lab`);
  assert.equal(await page.getAttribute('html', 'lang'), 'en');
  assert.equal(await page.inputValue('#language'), 'en');
  assert.deepEqual(await unlike(page, catalog('en')), []);
  assert.equal(await page.textContent('#tab-winch'), 'Lab');
  assert.doesNotMatch(page.url(), /lang=/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the picker reloads the page in the chosen language, the address and storage remember it, and English comes back', async () => {
  const { context, page, errors } = await open(`${server.url}?screen=lab&alpha=0.4&preset=custom`);
  await Promise.all([page.waitForNavigation(), page.selectOption('#language', 'ja')]);
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.getAttribute('html', 'lang'), 'ja');
  assert.match(page.url(), /lang=ja/);
  assert.equal(JSON.parse(await page.evaluate(() => window.__lab.settings_json())).alpha, 0.4, 'the settings are kept');
  // A later visit without the link's key: the choice is remembered.
  await page.goto(`${server.url}?screen=lab`);
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.getAttribute('html', 'lang'), 'ja');
  await Promise.all([page.waitForNavigation(), page.selectOption('#language', 'en')]);
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.getAttribute('html', 'lang'), 'en');
  assert.doesNotMatch(page.url(), /lang=/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a run with a force on the weight is not lost to a language change without asking', async () => {
  const { context, page, errors } = await open(`${server.url}?screen=lab`);
  await page.click('#pause');
  await page.evaluate(() => { window.__lab.push_key(1); window.__lab.advance(0.5); });
  let asked = '';
  page.once('dialog', (d) => { asked = d.message(); d.dismiss(); });
  await page.selectOption('#language', 'ja');
  await page.waitForTimeout(300);
  assert.match(asked, /Export run \(CSV\)/);
  assert.equal(await page.inputValue('#language'), 'en', 'Cancel keeps the language');
  assert.equal(await page.getAttribute('html', 'lang'), 'en');
  assert.ok(await page.evaluate(() => window.__lab.recorded_force()), 'and the run');
  assert.deepEqual(errors, []);
  await context.close();
});

test('an unknown language in a link is named, and the page stays in English', async () => {
  const { context, page, errors } = await open(`${server.url}?lang=fr&screen=lab`);
  assert.equal(await page.getAttribute('html', 'lang'), 'en');
  assert.match(await page.textContent('#message'), /lang must be one of en, ja, got "fr"/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the single file carries the Japanese catalog inline: ?lang=ja works from file:// with no request', async () => {
  const file = pathToFileURL(path.join(ROOT, 'dist/power-assist-lab.html')).href;
  const { context, page, errors } = await open(`${file}?lang=ja`);
  assert.equal(await page.getAttribute('html', 'lang'), 'ja');
  assert.equal(await page.textContent('#tab-winch'), '実験');
  assert.deepEqual(await unlike(page, catalog('ja')), []);
  assert.deepEqual(errors, []);
  await context.close();
});

// "Adding a language is one catalog file and one line" (docs/translating.md), done here: a
// copy of web/ gets web/i18n/xx.json (English with a mark before every message) and one line
// in lib/languages.js, the build makes a site of it, and the page shows it.
test('a third language is one catalog file and one line: built, offered, shown', async () => {
  const tmp = mkdtempSync(path.join(os.tmpdir(), 'power-assist-xx-'));
  try {
    const web = path.join(tmp, 'web');
    cpSync(path.join(ROOT, 'web'), web, { recursive: true });
    const xx = Object.fromEntries(Object.entries(catalog('en')).map(([k, v]) => [k, `[xx] ${v}`]));
    writeFileSync(path.join(web, 'i18n/xx.json'), JSON.stringify(xx, null, 1));
    const languages = path.join(web, 'lib/languages.js');
    const source = readFileSync(languages, 'utf8');
    assert.match(source, /ja: '日本語',\n/);
    writeFileSync(languages, source.replace("ja: '日本語',\n", "ja: '日本語',\n  xx: 'Test language',\n"));
    const out = path.join(tmp, 'dist');
    const built = spawnSync('cargo', ['xtask', 'dist', '--no-build', '--web', web, '--out', out], { cwd: ROOT, encoding: 'utf8' });
    assert.equal(built.status, 0, built.stderr);
    assert.ok(readdirSync(out).some((f) => /^catalog-xx\.[0-9a-f]{16}\.json$/.test(f)), 'the catalog is a file of the site');
    const site = await startServer({ dir: out, slot: 1 });
    try {
      const { context, page, errors } = await open(`${site.url}?lang=xx&screen=lab`);
      assert.equal(await page.getAttribute('html', 'lang'), 'xx');
      assert.equal(await page.textContent('#tab-winch'), '[xx] Lab');
      assert.deepEqual(await page.$$eval('#language option', (o) => o.map((x) => [x.value, x.textContent])),
        [['en', 'English'], ['ja', '日本語'], ['xx', 'Test language']]);
      assert.deepEqual(await unlike(page, xx), []);
      // The scripts' messages come from it too.
      assert.match(await page.textContent('#lesson-progress'), /^\[xx\] /);
      assert.deepEqual(errors, []);
      await context.close();
    } finally { site.stop(); }
  } finally {
    rmSync(tmp, { recursive: true, force: true }); // the site and its zip
  }
});

// Units, symbols and names a Japanese page keeps in Latin letters: SI units, abbreviations,
// file formats, names (the page's, the tools', and each language's own name in the picker),
// and the values a setting takes. Code (a <code> or <kbd>, a path like calibration::calibrate)
// is not prose and is left out before the words are read.
const KEPT = new Set([
  'rad', 'kg', 'Hz', 'mN', 'mm', 'cm', 'rms', 'RMS', 'PWM', 'CSV', 'JSON', 'SVG', 'PNG', 'MathML', 'WebAssembly',
  'Power', 'Assist', 'Lab', 'GitHub', 'Moodle', 'English', 'dirty', 'dev', 'min', 'max', 'sqrt', 'log', 'true', 'false',
]);

/** The words of three or more Latin letters the page shows that are neither kept nor a symbol. */
async function englishLeft(page, where) {
  await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  const labels = await labelsNow(page);
  const drawn = Object.entries(labels ?? {}).flatMap(([id, c]) => c.boxes.map((b) => [`${id} canvas`, b.text]));
  assert.ok(drawn.length > 10, `${where}: the canvases' texts were read (${drawn.length})`);
  const shown = await page.evaluate(() => {
    let text = document.body.innerText;
    // The build's stamp (its version, commit and date) first: a commit such as eae234ac5beb
    // lost its 2 to a <code>2</code> below and read as the word "eae".
    const stamp = document.getElementById('build-label')?.innerText;
    if (stamp) text = text.replaceAll(stamp, ' ');
    for (const c of document.querySelectorAll('code, kbd, samp')) if (c.innerText) text = text.replaceAll(c.innerText, ' ');
    const out = [['text', text]];
    for (const e of document.querySelectorAll('[aria-label], [title], [placeholder]')) {
      if (e.closest('[hidden]') || getComputedStyle(e).display === 'none') continue;
      for (const a of ['aria-label', 'title', 'placeholder']) if (e.hasAttribute(a)) out.push([`${e.id || e.tagName} ${a}`, e.getAttribute(a)]);
    }
    return out;
  });
  const left = [];
  for (const [from, text] of [...shown, ...drawn]) {
    // A word, not part of a symbol (T_o, F̂_c, θ̇) or of a code (fig7a, eq5, dt_s, a::b).
    for (const m of String(text).replace(/\w+(::\w+)+/g, ' ').matchAll(/(?<![\p{L}\p{M}\d_.-])[A-Za-z]{3,}(?![\p{L}\p{M}\d_(])/gu)) {
      if (!KEPT.has(m[0])) left.push(`${where}, ${from}: ${m[0]}`);
    }
  }
  return [...new Set(left)];
}

test('in Japanese no English is left on any screen: the page, its messages and what its canvases draw', async () => {
  const context = await browser.newContext({ viewport: PROJECTOR });
  await recordLabels(context);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${server.url}?lang=ja&screen=intro`);
  await page.waitForSelector('body[data-ready=true]');
  const left = await englishLeft(page, 'Intro');
  // The Lab, with a preset run to its end (its table), the stability lab and the estimators.
  await page.click('#tab-winch');
  await page.selectOption('#preset', 'fig7a');
  await page.click('#pause');
  await page.evaluate(() => { const lab = window.__lab; for (let i = 0; i < 400 && !lab.advance(0.25); i += 1); });
  await page.waitForFunction(() => document.querySelectorAll('#preset-report tbody tr').length > 0);
  for (const panel of ['#stability-panel', '#estimators-panel']) {
    await page.locator(panel).scrollIntoViewIfNeeded();
    await page.waitForSelector(`${panel}[data-loaded=true]`, { timeout: 20_000 });
  }
  await page.click('#play');
  left.push(...await englishLeft(page, 'Lab'));
  // A lesson open, and the Arm.
  await page.goto(`${server.url}?lang=ja&lesson=wrong-hats`);
  await page.waitForSelector('body[data-ready=true]');
  left.push(...await englishLeft(page, 'a lesson'));
  await page.click('#tab-arm');
  await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
  await page.click('#play');
  left.push(...await englishLeft(page, 'Arm'));
  assert.deepEqual(left, []);
  // Not vacuous: the same reading of the English page finds its words.
  await page.goto(`${server.url}?lang=en`);
  await page.waitForSelector('body[data-ready=true]');
  await page.click('#tab-arm');
  assert.ok((await englishLeft(page, 'Arm in English')).length > 50, 'the check reads English words');
  assert.deepEqual(errors, []);
  await context.close();
});
