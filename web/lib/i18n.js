// @ts-check
// The page's languages. Every text the student reads comes from one catalog per language,
// web/i18n/<lang>.json, a flat object of key → message. The page fetches the catalog of the
// language it shows, and only that one (the single file reads it from its inline block), and
// fills index.html's marked elements from it (they are empty in the page as served, so that a
// page in Japanese does not carry the English too). docs/translating.md says how to add a
// language.
import { KEYS, store, stored } from '../state.js';
import { isLanguage, LANGUAGES } from './languages.js';
import { errorText, setCatalog, t } from './messages.js';

export { t };

/** @typedef {import('./messages.js').Catalog} Catalog */
/** The language shown. */
export let language = 'en';

/** What a marked attribute fills: `data-i18n-aria-label` fills `aria-label`. */
const ATTRIBUTES = ['title', 'aria-label', 'placeholder', 'alt', 'data-match'];

/**
 * Fills the marked elements under `root` from the catalog in force (index.html's marks:
 * `data-i18n` the text, `data-i18n-html` inline markup, `data-i18n-<attribute>`).
 * @param {ParentNode} root
 */
export function translatePage(root) {
  for (const e of root.querySelectorAll('[data-i18n]')) e.textContent = t(/** @type {string} */ (e.getAttribute('data-i18n')));
  for (const e of root.querySelectorAll('[data-i18n-html]')) e.innerHTML = t(/** @type {string} */ (e.getAttribute('data-i18n-html')));
  for (const a of ATTRIBUTES) {
    for (const e of root.querySelectorAll(`[data-i18n-${a}]`)) e.setAttribute(a, t(/** @type {string} */ (e.getAttribute(`data-i18n-${a}`))));
  }
}

/**
 * A language's catalog: the single file's inline block, or the file the build named in the
 * page's meta (`data-catalogs="ja=catalog-ja.<hash>.json …"`).
 * @param {string} lang
 * @returns {Promise<Catalog>}
 */
async function fetchCatalog(lang) {
  const inline = document.getElementById(`catalog-${lang}-inline`);
  if (inline) return JSON.parse(inline.textContent ?? '{}');
  const meta = document.querySelector('meta[name="power-assist-build"]');
  const files = Object.fromEntries((meta?.getAttribute('data-catalogs') ?? '').split(' ').filter(Boolean).map((p) => p.split('=')));
  const file = files[lang] ?? `i18n/${lang}.json`;
  const r = await fetch(file);
  if (!r.ok) throw new Error(`${file}: ${r.status}`);
  return r.json();
}

/**
 * The language a link asks for (`?lang=ja`), else the one chosen before, else English.
 * @returns {string}
 */
function askedLanguage() {
  const fromLink = new URLSearchParams(location.search).get('lang');
  if (fromLink !== null && isLanguage(fromLink)) return fromLink;
  const chosen = stored(KEYS.language);
  return chosen !== null && isLanguage(chosen) ? chosen : 'en';
}

/** Shows the page in `lang`: its catalog loaded, the page's texts filled, `<html lang>` set. @param {string} lang */
export async function useLanguage(lang) {
  setCatalog(await fetchCatalog(lang));
  language = lang;
  document.documentElement.lang = lang;
  translatePage(document);
}

/** Why the asked language is not shown, or ''. */
export let languageProblem = '';

// Before any other module of the page runs: they read elements the catalog fills.
const asked = askedLanguage();
try {
  await useLanguage(asked);
} catch (e) {
  // The page falls back to English and says why once it is up (main.js shows
  // `languageProblem`).
  const reason = errorText(e);
  if (asked !== 'en') await useLanguage('en').catch(() => {});
  languageProblem = t('language.failed', { language: isLanguage(asked) ? LANGUAGES[asked] : asked, reason });
}

/**
 * The picker: `#language`, one option per language, the choice remembered and in the
 * address. A change reloads the page in the new language (every text, the model's too, is
 * drawn afresh); the settings are in the address and the progress in storage, so nothing the
 * student did is lost, but a run recorded since the last reset is, so the page asks first.
 * @param {HTMLSelectElement} select
 * @param {() => boolean} hasRecording
 */
export function wireLanguagePicker(select, hasRecording) {
  select.replaceChildren(...Object.entries(LANGUAGES).map(([code, name]) => {
    const o = document.createElement('option');
    o.value = code;
    o.lang = code;
    o.textContent = name;
    return o;
  }));
  select.value = language;
  select.addEventListener('change', () => {
    const lang = select.value;
    if (!isLanguage(lang) || lang === language) return;
    if (hasRecording() && !window.confirm(t('language.confirm-reload'))) { select.value = language; return; }
    store(KEYS.language, lang);
    const q = new URLSearchParams(location.search);
    if (lang === 'en') q.delete('lang'); else q.set('lang', lang);
    location.search = q.toString();
  });
}
