// @ts-check
// What the page's modules share: the model handles, the clock's state, the storage keys, the
// message line, and a change event for the settings (modules listen instead of polling).
import { $ } from './lib/dom.js';
import { storageMessage } from './lib/format.js';
import { listText, t } from './lib/messages.js';

/** The keys of this page in localStorage (Reset all forgets every one). */
export const KEYS = {
  settings: 'power-assist-lab.settings',
  beforeLink: 'power-assist-lab.settings-before-link',
  lessons: 'power-assist-lab.lessons',
  openLesson: 'power-assist-lab.lesson-open',
  visited: 'power-assist-lab.visited',
  name: 'power-assist-lab.name',
  present: 'power-assist-lab.present',
  language: 'power-assist-lab.language',
  probes: 'power-assist-lab.probes',
};

// prefers-reduced-motion: nothing moves until the student presses Play (or drags).
export const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)').matches;

/**
 * The page's shared state. `lab` is set by `settings.bootSettings` once the model has loaded,
 * before any other module reads it; the Arm's handle and the on-demand module arrive when first
 * needed. `screen` is the screen shown; `scene` the model it runs (the Intro and the Lab
 * share the winch's).
 */
export const app = {
  lab: /** @type {import('./boundary.js').Lab} */ (/** @type {unknown} */ (null)),
  /** @type {import('./boundary.js').ArmLab | null} */
  armLab: null,
  /** @type {import('./boundary.js').Extra | null} */
  extra: null,
  /** The on-demand module compiled, and its glue: what the map's workers load. */
  /** @type {WebAssembly.Module | null} */
  extraModule: null,
  /** @type {{ glue: string } | { glueText: string }} */
  extraGlue: { glue: '' },
  /** @type {'intro' | 'winch' | 'arm'} */
  screen: 'winch',
  /** @type {'winch' | 'arm'} */
  scene: 'winch',
  /** The winch's settings revision the page last showed and saved (see `settings.persist`). */
  shownRevision: -1,
  playing: !reducedMotion,
  speed: 1,
  /** Frames drawn so far: the text follows every few. */
  frame: 0,
  /** Frames still to draw on a paused page (any input draws the next few). */
  redraw: 2,
  /** What the page's link asked for besides settings (a teacher's link: screen, lesson, present). @type {import('./lib/stored.js').LinkPage} */
  link: {},
};

/** Draw the next few frames, even on a paused page. */
export function wake() { app.redraw = 2; }

/** @param {string} text */
export function showMessage(text) { $('message').textContent = text; }

/** What the validating readers dropped from this browser's stored state, said once at the start. */
const storageDropped = new Set();
/** @param {Iterable<string>} what */
export function noteStorage(what) { for (const w of what) storageDropped.add(w); }
export function reportStorage() {
  // Before any other message (a link's offer of the saved settings), not over it.
  const text = storageMessage(storageDropped);
  if (text) $('message').prepend(text);
}

/** @type {Set<() => void>} */
const settingsListeners = new Set();
/** Calls `f` after every change of the winch's settings. @param {() => void} f */
export function onSettings(f) { settingsListeners.add(f); }
export function settingsChanged() { for (const f of settingsListeners) f(); }

// What the browser would not store (its storage for the page full, as another app on the same
// host can make it, or turned off): kept here for the rest of the visit, and said once for
// each thing. It was dropped without a word, and a finished lesson was lost on the spot.
/** @type {Map<string, string>} */
const unstored = new Map();
/** What each key holds, in the student's words (null: nothing worth a message). */
const HOLDS = () => ({
  [KEYS.settings]: t('state.holds-settings'), [KEYS.beforeLink]: t('state.holds-kept-aside'), [KEYS.lessons]: t('state.holds-lessons'),
  [KEYS.openLesson]: t('state.holds-open-lesson'), [KEYS.visited]: null, [KEYS.name]: t('state.holds-name'), [KEYS.probes]: t('state.holds-probes'),
});
/** @type {Set<string>} */
const told = new Set();

/** localStorage (or what it would not take, this visit), or nothing. @param {string} key */
export function stored(key) {
  if (unstored.has(key)) return unstored.get(key) ?? null;
  try { return localStorage.getItem(key); } catch (_) { return null; }
}
/** @param {string} key @param {string} value */
export function store(key, value) {
  try {
    localStorage.setItem(key, value);
    unstored.delete(key);
  } catch (_) {
    unstored.set(key, value);
    const what = /** @type {Record<string, string | null>} */ (HOLDS())[key];
    if (what && !told.has(what)) {
      told.add(what);
      const all = [...told];
      // A line of its own: the message line is cleared by the next action (a lesson's start).
      const note = $('storage-note');
      note.textContent = `${t('state.not-kept', { list: listText(all) })} `;
      const b = document.createElement('button');
      b.type = 'button';
      b.id = 'storage-download';
      b.textContent = t('state.download');
      b.addEventListener('click', () => $('download-progress').click());
      note.append(b);
    }
  }
}
/** @param {string} key */
export function forget(key) {
  unstored.delete(key);
  try { localStorage.removeItem(key); } catch (_) { /* storage turned off */ }
}
