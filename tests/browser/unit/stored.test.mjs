// Unit and property tests of the page's validating readers (web/lib/stored.js), in node: what
// a browser stored or a link carries, however broken, never throws and never yields a field
// of the wrong type.
import assert from 'node:assert/strict';
import './english.mjs'; // the page's English messages, as the page sets them
import test from 'node:test';
import fc from 'fast-check';
import { SEED } from './seed.mjs';
import { classLink, importedSettings, linkSettings, mergeSaved, readOpenLesson, readProgress, settingsQuery, splitLink } from '../../../web/lib/stored.js';

const IDS = new Set(['fig7a', 'root-locus', 'which-detector']);

/** Any JSON-ish text: valid JSON of any shape, or junk. */
const storedText = fc.oneof(
  fc.json(),
  fc.string(),
  fc.dictionary(fc.constantFrom(...IDS, 'gone', '__proto__'), fc.anything()).map((o) => JSON.stringify(o)),
  fc.dictionary(fc.constantFrom(...IDS), fc.record({ done: fc.anything(), prediction: fc.anything(), observation: fc.anything() }, { requiredKeys: [] }))
    .map((o) => JSON.stringify(o)),
);

test('the lesson record, whatever was stored, keeps only typed entries of known lessons', () => {
  fc.assert(fc.property(storedText, (raw) => {
    const { progress, dropped } = readProgress(raw, IDS);
    for (const [id, e] of Object.entries(progress)) {
      if (!IDS.has(id)) return false;
      if (e.done !== undefined && typeof e.done !== 'boolean') return false;
      if (e.prediction !== undefined && e.prediction !== null && typeof e.prediction !== 'string') return false;
      if (e.observation !== undefined && typeof e.observation !== 'string') return false;
    }
    return dropped.every((d) => typeof d === 'string' && d.length > 0);
  }), { seed: SEED, numRuns: 3000 });
});

test('a record that is not an object is named once and starts afresh', () => {
  for (const raw of ['null', '[]', '5', '"x"', '{', 'junk']) {
    const r = readProgress(raw, IDS);
    assert.deepEqual(r.progress, {}, raw);
    assert.equal(r.dropped.length, 1, raw);
  }
  assert.deepEqual(readProgress(null, IDS), { progress: {}, dropped: [] });
  const mixed = readProgress(JSON.stringify({ fig7a: { done: 'yes', prediction: 'A' }, gone: {} }), IDS);
  assert.deepEqual(mixed.progress, { fig7a: { prediction: 'A' } });
  assert.equal(mixed.dropped.length, 2);
});

// A model of the model's validation: known keys with a number in [0, 2], else refused by name.
const DEFAULTS = { alpha: 0.5, beta: 0, gain: 1 };
function validate(text) {
  const s = JSON.parse(text);
  for (const [k, v] of Object.entries(s)) {
    if (!(k in DEFAULTS)) throw new Error(`unknown setting '${k}'`);
    if (typeof v !== 'number' || !(v >= 0 && v <= 2)) throw new Error(`${k} must be a number in [0, 2]`);
  }
  return { ...DEFAULTS, ...s };
}

test('saved settings keep every field the model takes and name every one it refuses', () => {
  const settings = fc.dictionary(fc.constantFrom('alpha', 'beta', 'gain', 'gone'), fc.oneof(fc.double(), fc.string(), fc.constant(null)));
  fc.assert(fc.property(fc.oneof(settings.map((o) => JSON.stringify(o)), fc.string()), (raw) => {
    const { settings: s, dropped } = mergeSaved(raw, DEFAULTS, validate);
    if (s === null) return dropped.length === 1;
    if (Object.keys(s).some((k) => !(k in DEFAULTS))) return false;
    // Every valid saved field is kept as it was saved.
    let saved = {};
    try { saved = JSON.parse(raw); } catch (_) { return false; }
    for (const [k, v] of Object.entries(saved)) {
      const ok = k in DEFAULTS && typeof v === 'number' && v >= 0 && v <= 2;
      if (ok && s[k] !== v) return false;
      if (!ok && !dropped.some((d) => d.includes(k))) return false;
    }
    return true;
  }), { seed: SEED, numRuns: 3000 });
  assert.deepEqual(mergeSaved(null, DEFAULTS, validate), { settings: null, dropped: [] });
});

test('a record of thousands of fields is junk, refused whole without validating each', () => {
  let calls = 0;
  const counted = (t) => { calls += 1; return validate(t); };
  const junk = JSON.stringify(Object.fromEntries(Array.from({ length: 5000 }, (_, i) => [`k${i}`, i])));
  const r = mergeSaved(junk, DEFAULTS, counted);
  assert.equal(r.settings, null);
  assert.equal(calls, 1); // the whole record once, then no field by field
});

test("a link's __proto__ is a setting's name like any other (refused by the model by name)", () => {
  // Plain assignment changed the object's prototype instead, and the value went unseen.
  const s = linkSettings('?__proto__=1&alpha=0.7', { alpha: 0.5 });
  assert.ok(Object.hasOwn(s, '__proto__'));
  assert.match(JSON.stringify(s), /"__proto__":"1"/);
  assert.equal(s.alpha, '0.7');
  assert.equal(linkSettings('', { alpha: 0.5 }), null);
});

test('a link holds every setting and reads back to the same text values', () => {
  fc.assert(fc.property(fc.dictionary(fc.string({ minLength: 1 }), fc.oneof(fc.string(), fc.double(), fc.boolean())), (s) => {
    const back = linkSettings(`?${settingsQuery(s)}`, {});
    if (Object.keys(s).length === 0) return back === null;
    return Object.entries(s).every(([k, v]) => back[k] === String(v));
  }), { seed: SEED, numRuns: 1000 });
});

test('an imported file: JSON or a refusal that says why, never a throw; its build line dropped', () => {
  fc.assert(fc.property(fc.oneof(fc.json(), fc.string()), (text) => {
    const r = importedSettings(text);
    return 'settings' in r || (typeof r.error === 'string' && r.error.startsWith('not JSON'));
  }), { seed: SEED, numRuns: 2000 });
  assert.deepEqual(importedSettings('{"build":"x","alpha":1}'), { settings: { alpha: 1 } });
  assert.deepEqual(importedSettings('\uFEFF{"alpha":1}'), { settings: { alpha: 1 } }, 'a byte-order mark is not JSON');
});

test('the open lesson comes back on its screen, or not at all when what is stored is junk', () => {
  assert.deepEqual(readOpenLesson('{"id":"fig7a","started":true,"screen":"intro"}', IDS), { id: 'fig7a', started: true, screen: 'intro' });
  assert.deepEqual(readOpenLesson('{"id":"fig7a","started":false}', IDS), { id: 'fig7a', started: false, screen: null });
  assert.equal(readOpenLesson('{"id":"fig7a","started":true,"screen":"moon"}', IDS).screen, null);
  for (const raw of [null, 'junk', '[]', '{"id":"gone","started":true}', '{"id":"fig7a"}']) assert.equal(readOpenLesson(raw, IDS), null, raw);
  fc.assert(fc.property(storedText, (raw) => {
    const r = readOpenLesson(raw, IDS);
    return r === null || (IDS.has(r.id) && typeof r.started === 'boolean');
  }), { seed: SEED, numRuns: 2000 });
});

// A teacher's link (issue 24): the page's keys are split off, the settings left to the model.
test('a teacher\'s link sets the screen, the lesson and present mode, and leaves the settings to the model', () => {
  const r = splitLink('?screen=lab&lesson=hunting&present=1&alpha=0.5&preset=fig7d');
  assert.deepEqual(r.page, { screen: 'winch', lesson: 'hunting', present: true });
  assert.deepEqual(Object.fromEntries(new URLSearchParams(r.settings)), { alpha: '0.5', preset: 'fig7d' });
  assert.deepEqual(r.errors, []);
  assert.deepEqual(splitLink('?screen=arm&present=0').page, { screen: 'arm', present: false });
  assert.deepEqual(splitLink('').page, {});
  assert.equal(splitLink('?screen=intro').settings, '', 'no settings: the saved ones stay');
  // A value the page cannot take is named, left out, and the rest of the link still applies.
  const bad = splitLink('?screen=lab2&present=yes&beta=1');
  assert.deepEqual(bad.page, {});
  assert.deepEqual(bad.errors, ['screen must be one of intro, lab, arm, got "lab2"', 'present must be 1 or 0, got "yes"']);
  assert.equal(bad.settings, '?beta=1');
  // An unknown key is a setting's name for the model to refuse by name, not dropped here.
  assert.equal(splitLink('?colour=red').settings, '?colour=red');
});

// The page's language (issue 25) is a page key too: a code the picker offers, or named.
test('a link\'s language is one the page offers, and any other is named and left out', () => {
  assert.deepEqual(splitLink('?lang=ja&screen=lab&alpha=0.5').page, { lang: 'ja', screen: 'winch' });
  assert.equal(splitLink('?lang=ja&alpha=0.5').settings, '?alpha=0.5');
  const bad = splitLink('?lang=fr&beta=1');
  assert.deepEqual(bad.page, {});
  assert.deepEqual(bad.errors, ['lang must be one of en, ja, got "fr"']);
  assert.equal(bad.settings, '?beta=1');
  const base = 'https://example.org/lab/';
  assert.equal(classLink({ base, screen: 'winch', lesson: null, present: false, lang: 'ja', settings: { preset: 'fig7d' } }),
    `${base}?screen=lab&lang=ja&preset=fig7d`);
  assert.equal(classLink({ base, screen: 'winch', lesson: null, present: false, lang: 'en', settings: { preset: 'fig7d' } }),
    `${base}?screen=lab&preset=fig7d`, 'English, the default, is not written');
});

test('any link splits without throwing, and what it keeps for the page is valid', () => {
  fc.assert(fc.property(fc.array(fc.tuple(fc.constantFrom('screen', 'present', 'lesson', 'alpha', 'x'), fc.string()), { maxLength: 6 }), (pairs) => {
    const q = new URLSearchParams(pairs).toString();
    const { page, errors } = splitLink(`?${q}`);
    return (page.screen === undefined || ['intro', 'winch', 'arm'].includes(page.screen))
      && (page.present === undefined || typeof page.present === 'boolean')
      && errors.every((e) => typeof e === 'string' && e.length < 120);
  }), { seed: SEED, numRuns: 2000 });
});

test('the class link names a preset alone, and custom settings in full', () => {
  const base = 'https://example.org/lab/';
  assert.equal(classLink({ base, screen: 'winch', lesson: 'inertia', present: true, settings: { preset: 'fig7d', alpha: 0.5 } }),
    `${base}?screen=lab&lesson=inertia&present=1&preset=fig7d`);
  const custom = classLink({ base, screen: 'intro', lesson: null, present: false, settings: { preset: 'custom', alpha: 0.3, alpha_on: true } });
  assert.equal(custom, `${base}?screen=intro&preset=custom&alpha=0.3&alpha_on=true`);
  // What the page writes, it reads back.
  const back = splitLink(new URL(custom).search);
  assert.deepEqual(back.page, { screen: 'intro' });
  assert.deepEqual(Object.fromEntries(new URLSearchParams(back.settings)), { preset: 'custom', alpha: '0.3', alpha_on: 'true' });
});

test('a lesson record keeps its timing and numbers when they are what they should be, and names what it drops', () => {
  const raw = JSON.stringify({ 'root-locus': { done: true, observation: 'x', started_at: 1000, task_s: 12.5, value: 0.3, baseline: null, unit: 'Hz' },
    fig7a: { started_at: 'noon', task_s: -1, value: 'big', unit: 7 } });
  const { progress, dropped } = readProgress(raw, IDS);
  assert.deepEqual(progress['root-locus'], { done: true, observation: 'x', started_at: 1000, task_s: 12.5, value: 0.3, baseline: null, unit: 'Hz' });
  assert.deepEqual(progress.fig7a, {});
  assert.deepEqual(dropped, ['the time on lesson "fig7a"', 'the time on lesson "fig7a"', 'your result\'s numbers for lesson "fig7a"', 'your result\'s unit for lesson "fig7a"']);
});
