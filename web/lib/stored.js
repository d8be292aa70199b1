// @ts-check
// The validating readers of what a browser stored or a link carries. Pure: the model's
// validation comes in as a function, so that node's tests (and fast-check) can drive them.
// None of them throws on any input: a corrupted record once stopped the page from starting.
import { isLanguage, LANGUAGES } from './languages.js';
import { errorText, t } from './messages.js';

/**
 * @typedef {{ done?: boolean, prediction?: string | null, observation?: string, started_at?: number,
 *   task_s?: number, value?: number | null, baseline?: number | null, unit?: string | null }} LessonRecord
 * @typedef {Record<string, LessonRecord>} Progress
 * @typedef {Record<string, unknown>} SettingsObject
 */

/** @param {unknown} v @returns {v is Record<string, unknown>} */
export const isRecord = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/**
 * The lesson record as stored: an object of lesson id to { done, prediction, observation }.
 * Anything else (a record that is not an object, an entry for no lesson, a field of the wrong
 * type) is dropped and named in `dropped`.
 * @param {string | null} raw the stored text, or null when nothing is stored
 * @param {Set<string>} ids the lessons this build has
 * @returns {{ progress: Progress, dropped: string[] }}
 */
export function readProgress(raw, ids) {
  /** @type {string[]} */
  const dropped = [];
  /** @type {Progress} */
  const progress = {};
  if (raw === null) return { progress, dropped };
  let stored;
  try { stored = JSON.parse(raw); } catch (_) { stored = undefined; }
  if (!isRecord(stored)) {
    dropped.push(t('stored.progress-unreadable'));
    return { progress, dropped };
  }
  for (const [id, v] of Object.entries(stored)) {
    if (!ids.has(id) || !isRecord(v)) {
      dropped.push(t('stored.lesson-progress', { id }));
      continue;
    }
    /** @type {LessonRecord} */
    const e = {};
    if (typeof v.done === 'boolean') e.done = v.done;
    else if (v.done !== undefined) dropped.push(t('stored.lesson-done', { id }));
    if (typeof v.prediction === 'string' || v.prediction === null) e.prediction = v.prediction;
    else if (v.prediction !== undefined) dropped.push(t('stored.lesson-prediction', { id }));
    if (typeof v.observation === 'string') e.observation = v.observation;
    else if (v.observation !== undefined) dropped.push(t('stored.lesson-result', { id }));
    // The task's timing and the result's numbers (for the progress file), each kept only
    // when it is what it should be; a record saved before they existed has none.
    for (const k of /** @type {const} */ (['started_at', 'task_s'])) {
      const x = v[k];
      if (typeof x === 'number' && Number.isFinite(x) && x >= 0) e[k] = x;
      else if (x !== undefined) dropped.push(t('stored.lesson-time', { id }));
    }
    for (const k of /** @type {const} */ (['value', 'baseline'])) {
      const x = v[k];
      if (x === null || (typeof x === 'number' && Number.isFinite(x))) e[k] = x;
      else if (x !== undefined) dropped.push(t('stored.lesson-numbers', { id }));
    }
    if (typeof v.unit === 'string' || v.unit === null) e.unit = v.unit;
    else if (v.unit !== undefined) dropped.push(t('stored.lesson-unit', { id }));
    progress[id] = e;
  }
  return { progress, dropped };
}

/**
 * The lesson that was open when the page was left: its id and whether its task had started;
 * null when none was, or when what is stored is not a lesson of this build.
 * @param {string | null} raw
 * @param {Set<string>} ids
 * @returns {{ id: string, started: boolean, screen: 'intro' | 'winch' | 'arm' | null } | null}
 */
export function readOpenLesson(raw, ids) {
  if (raw === null) return null;
  let v;
  try { v = JSON.parse(raw); } catch (_) { return null; }
  if (!isRecord(v) || typeof v.id !== 'string' || !ids.has(v.id) || typeof v.started !== 'boolean') return null;
  const screen = v.screen === 'intro' || v.screen === 'winch' || v.screen === 'arm' ? v.screen : null;
  return { id: v.id, started: v.started, screen };
}

/**
 * The saved settings laid over the defaults one field at a time: each field `validate` takes
 * is kept, each it refuses (a value out of range, a preset id or key a newer build removed) is
 * dropped and named, instead of the whole record being replaced by the defaults unseen.
 * `validate` returns the settings as the model holds them, or throws its refusal.
 * @param {string | null} raw
 * @param {SettingsObject} defaults
 * @param {(s: string) => SettingsObject} validate
 * @returns {{ settings: SettingsObject | null, dropped: string[] }}
 */
export function mergeSaved(raw, defaults, validate) {
  /** @type {string[]} */
  const dropped = [];
  if (raw === null) return { settings: null, dropped };
  try { return { settings: validate(raw), dropped }; } catch (_) { /* field by field below */ }
  let saved;
  try { saved = JSON.parse(raw); } catch (_) { saved = undefined; }
  // The settings are a few dozen fields; a record of thousands is junk, not worth a model
  // built for each of its fields (100,000 fields once took 5 s at the start).
  if (!isRecord(saved) || Object.keys(saved).length > 4 * Object.keys(defaults).length) {
    dropped.push(t('stored.settings-unreadable'));
    return { settings: null, dropped };
  }
  let good = { ...defaults };
  for (const [k, v] of Object.entries(saved)) {
    try { good = validate(JSON.stringify({ ...good, [k]: v })); } catch (e) {
      dropped.push(t('stored.setting', { key: k, reason: errorText(e) }));
    }
  }
  return { settings: good, dropped };
}

/**
 * A link's values laid over `base` (a link may name only the settings it changes); null for a
 * link with none. The values stay text: the model validates each and refuses a bad one by name.
 * @param {string} search `location.search`
 * @param {SettingsObject} base
 * @returns {SettingsObject | null}
 */
export function linkSettings(search, base) {
  const q = new URLSearchParams(search);
  if ([...q.keys()].length === 0) return null;
  /** @type {SettingsObject} */
  const s = { ...base };
  // defineProperty: a key such as __proto__ is a setting's name like any other, which the
  // model then refuses by name (plain assignment would change the object's prototype instead).
  for (const [k, v] of q) Object.defineProperty(s, k, { value: v, enumerable: true, writable: true, configurable: true });
  return s;
}

/** What a link's `screen` may be, and the page's name of each screen. */
const LINK_SCREENS = /** @type {const} */ ({ intro: 'intro', lab: 'winch', arm: 'arm' });

/**
 * @typedef {{ screen?: 'intro' | 'winch' | 'arm', lesson?: string, present?: boolean, lang?: string }} LinkPage
 */

/**
 * A link's query split into what sets the page up (`screen`, `lesson`, `present`: a teacher's
 * link) and the settings, everything else, which the model validates (an unknown key is still
 * refused there, by name). A page key with a value it cannot take is named in `errors` and left
 * out; the rest of the link still applies.
 * @param {string} search
 * @returns {{ page: LinkPage, settings: string, errors: string[] }}
 */
export function splitLink(search) {
  const q = new URLSearchParams(search);
  const rest = new URLSearchParams();
  /** @type {LinkPage} */
  const page = {};
  /** @type {string[]} */
  const errors = [];
  const shown = (/** @type {string} */ v) => JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v);
  for (const [k, v] of q) {
    if (k === 'screen') {
      if (Object.hasOwn(LINK_SCREENS, v)) page.screen = LINK_SCREENS[/** @type {keyof typeof LINK_SCREENS} */ (v)];
      else errors.push(t('stored.bad-screen', { got: shown(v) }));
    } else if (k === 'present') {
      if (v === '1' || v === 'true') page.present = true;
      else if (v === '0' || v === 'false') page.present = false;
      else errors.push(t('stored.bad-present', { got: shown(v) }));
    } else if (k === 'lesson') {
      page.lesson = v;
    } else if (k === 'lang') {
      if (isLanguage(v)) page.lang = v;
      else errors.push(t('stored.bad-lang', { langs: Object.keys(LANGUAGES).join(', '), got: shown(v) }));
    } else rest.append(k, v);
  }
  const settings = rest.toString();
  return { page, settings: settings ? `?${settings}` : '', errors };
}

/**
 * The link for a class: the screen, the open lesson, present mode and the settings; a preset
 * the settings have not left is named alone (`preset=fig7d`), the short form a teacher can
 * read.
 * @param {{ base: string, screen: string, lesson: string | null, present: boolean, lang?: string, settings: SettingsObject }} at
 */
export function classLink({ base, screen, lesson, present, lang, settings }) {
  const q = new URLSearchParams();
  q.set('screen', screen === 'winch' ? 'lab' : screen);
  if (lesson) q.set('lesson', lesson);
  if (present) q.set('present', '1');
  if (lang && lang !== 'en') q.set('lang', lang);
  if (typeof settings.preset === 'string' && settings.preset !== 'custom') q.set('preset', settings.preset);
  else for (const [k, v] of Object.entries(settings)) q.set(k, String(v));
  return `${base}?${q}`;
}

/**
 * An imported settings file: its settings (the "build" line an export writes is dropped), or
 * why it is refused.
 * @param {string} text
 * @returns {{ settings: unknown } | { error: string }}
 */
export function importedSettings(text) {
  let s;
  // A byte-order mark (Windows Notepad writes one) is not part of the JSON.
  try { s = JSON.parse(text.replace(/^\uFEFF/, '')); } catch (e) {
    return { error: t('stored.not-json', { reason: errorText(e) }) };
  }
  if (isRecord(s)) delete s.build;
  return { settings: s };
}

/**
 * The settings as a link's query, in the order the model writes them.
 * @param {SettingsObject} s
 */
export function settingsQuery(s) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(s)) q.set(k, String(v));
  return q.toString();
}
