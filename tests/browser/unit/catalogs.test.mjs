// The message catalogs (web/i18n/<lang>.json, issue 25): every catalog has every key English
// has and no other, each message keeps its placeholders and its markup in every language, every
// key the page's code names is in the catalogs and no catalog carries one the code does not
// use. In node, no browser.
import assert from 'node:assert/strict';
import test from 'node:test';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { LANGUAGES } from '../../../web/lib/languages.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
const I18N = path.join(ROOT, 'web/i18n');

/** Every file under `dir` whose name ends with `ext`, leaving out the folders in `skip`. */
function files(dir, ext, skip = []) {
  return readdirSync(dir).flatMap((name) => {
    const p = path.join(dir, name);
    if (statSync(p).isDirectory()) return skip.includes(name) ? [] : files(p, ext, skip);
    return name.endsWith(ext) ? [p] : [];
  });
}

const catalogs = Object.fromEntries(readdirSync(I18N).filter((n) => n.endsWith('.json'))
  .map((n) => [n.replace(/\.json$/, ''), JSON.parse(readFileSync(path.join(I18N, n), 'utf8'))]));
const english = catalogs.en;

/** The keys the page's code names: index.html's marks, `t('…')` in its scripts, `tr("…")`, `trf!("…"` and `text_key("…")` in the Rust of its modules. */
function usedKeys() {
  const used = new Set();
  const html = readFileSync(path.join(ROOT, 'web/index.html'), 'utf8');
  for (const m of html.matchAll(/\sdata-i18n(?:-[a-z-]+)?="([^"]+)"/g)) used.add(m[1]);
  for (const p of files(path.join(ROOT, 'web'), '.js', ['pkg', 'pkg-on-demand', 'i18n'])) {
    for (const m of readFileSync(p, 'utf8').matchAll(/\bt\(\s*'([^']+)'/g)) used.add(m[1]);
  }
  for (const krate of ['power-assist-web-common', 'power-assist-web-main', 'power-assist-web-on-demand', 'power-assist-plot']) {
    for (const p of files(path.join(ROOT, 'crates', krate, 'src'), '.rs')) {
      for (const m of readFileSync(p, 'utf8').matchAll(/\b(?:trf?!?|text_key)\(\s*"([^"]+)"/g)) used.add(m[1]);
    }
  }
  return used;
}

/** A message's placeholders, sorted. @param {string} m */
const placeholders = (m) => [...m.matchAll(/\{(\w+)\}/g)].map((x) => x[1]).sort();
/** A message's markup: its tags with their ids and data attributes, sorted. @param {string} m */
const markup = (m) => [...m.matchAll(/<(\/?[a-z0-9]+)((?:\s+(?:id|data-[a-z-]+)="[^"]*")*)[^>]*>/g)]
  .map((x) => `${x[1]}${x[2]}`).sort();

test('every language the picker offers has its catalog, and every catalog is offered', () => {
  assert.deepEqual(Object.keys(catalogs).sort(), Object.keys(LANGUAGES).sort());
});

test('every catalog is one flat object of non-empty strings', () => {
  for (const [lang, c] of Object.entries(catalogs)) {
    for (const [k, v] of Object.entries(c)) {
      assert.equal(typeof v, 'string', `${lang}: ${k}`);
      assert.ok(v.trim().length > 0, `${lang}: ${k} is empty`);
    }
  }
});

test('every catalog has exactly the keys English has', () => {
  for (const [lang, c] of Object.entries(catalogs)) {
    const missing = Object.keys(english).filter((k) => !Object.hasOwn(c, k));
    const extra = Object.keys(c).filter((k) => !Object.hasOwn(english, k));
    assert.deepEqual({ missing, extra }, { missing: [], extra: [] }, lang);
  }
});

test('every message keeps its placeholders and its markup in every language', () => {
  for (const [lang, c] of Object.entries(catalogs)) {
    for (const [k, en] of Object.entries(english)) {
      assert.deepEqual(placeholders(c[k]), placeholders(en), `${lang}: ${k}'s placeholders`);
      assert.deepEqual(markup(c[k]), markup(en), `${lang}: ${k}'s markup`);
    }
  }
});

test('every key the code names is in the catalogs, and the catalogs hold no key the code does not use', () => {
  const used = usedKeys();
  assert.ok(used.size >= 300, `${used.size} keys found in the code`);
  const unknown = [...used].filter((k) => !Object.hasOwn(english, k));
  // Two families are named from ids, not in the code, and each has its exact Rust test: the
  // lessons' texts, `lesson.<id>.<text>` (lessons.rs), and the model's registries' texts,
  // `model.…` (model_text.rs, which also checks that their English is the model's own).
  const unused = Object.keys(english).filter((k) => !used.has(k) && !k.startsWith('lesson.') && !k.startsWith('model.'));
  assert.deepEqual({ unknown, unused }, { unknown: [], unused: [] });
});

test('the checks above fail on a catalog that lost a key or a placeholder, or markup', () => {
  // The same comparisons on a broken copy: they are not vacuous.
  const broken = { ...english };
  const [first] = Object.keys(broken);
  delete broken[first];
  assert.ok(Object.keys(english).some((k) => !Object.hasOwn(broken, k)));
  assert.notDeepEqual(placeholders('{language} ({reason})'), placeholders('{language}'));
  assert.notDeepEqual(markup('T<sub>o</sub>'), markup('To'));
  assert.notDeepEqual(markup('<span id="a">x</span>'), markup('<span id="b">x</span>'));
});
