// @ts-check
// The winch's settings: the HTML controls (data-key) and the Intro's switches both ways, the
// link and localStorage, import and export. The model validates every value (Lab refuses a bad
// one by name); this module never keeps a setting the model has not taken.
import { Lab } from './pkg/power_assist_web_main.js';
import { decode, settingsOf } from './boundary.js';
import { $, download, input, plainButton, select, showOutputs } from './lib/dom.js';
import { sliderText } from './lib/format.js';
import { language } from './lib/i18n.js';
import { errorText, t } from './lib/messages.js';
import { importedSettings, linkSettings, mergeSaved, settingsQuery, splitLink } from './lib/stored.js';
import { app, forget, KEYS, noteStorage, settingsChanged, showMessage, store, stored } from './state.js';
import { buildLine } from './loader.js';

/** @typedef {import('./boundary.js').Settings} Settings */

const controls = /** @type {HTMLInputElement[]} */ ([...document.querySelectorAll('[data-key]')]);

/**
 * The controls' values. A slider snaps to its step, but a setting may be finer (the identified
 * hats are a fraction of a percent): a slider the student has not moved off its setting keeps
 * the setting's value.
 * @returns {Record<string, unknown>}
 */
export function readControls() {
  /** @type {Record<string, unknown>} */
  const s = {};
  /** @type {Record<string, unknown>} */
  const now = app.lab ? settingsOf(app.lab) : {};
  for (const c of controls) {
    const k = /** @type {string} */ (c.dataset.key);
    const held = now[k];
    if (c.type === 'checkbox') s[k] = c.checked;
    else if (c.type === 'range') {
      const v = Number(c.value);
      const step = Number(c.step) || 0;
      s[k] = typeof held === 'number' && Math.abs(v - held) <= step / 2 ? held : v;
    } else s[k] = c.value;
  }
  return s;
}

/** The settings into every control that shows them. @param {Partial<Settings> & Record<string, unknown>} s */
export function writeControls(s) {
  for (const c of controls) {
    const v = s[/** @type {string} */ (c.dataset.key)];
    if (v === undefined) continue;
    if (c.type === 'checkbox') c.checked = Boolean(v);
    else c.value = String(v);
  }
  // The stability lab's α and β sliders mirror the assist law's, and the Intro's switches show
  // the same law (a lesson started on the Intro changes it there).
  for (const m of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('[data-mirror]'))) {
    const v = s[/** @type {string} */ (m.dataset.mirror)];
    if (v !== undefined) m.value = String(v);
  }
  if (s.law !== undefined) writeIntro(/** @type {Settings} */ (s));
  // The 0.1 kg auxiliary weight pulls on the cord as a hand would (Sec. 4.2's step tests):
  // the force card counts it, and says so.
  if (s.aux_weight !== undefined) $('hand-who').textContent = s.aux_weight ? t('settings.hand-you-weight') : t('settings.hand-you');
  showOutputs(document, sliderText);
  if (typeof s.law === 'string') disableIdleControls(s.law);
}

/** Controls that do nothing under the present law are disabled, and the reason is shown. @param {string} law */
function disableIdleControls(law) {
  const terms = ['alpha', 'beta', 'gamma', 'delta', 'alpha-on', 'beta-on', 'gamma-on', 'delta-on', 'home-stiffness'];
  const idleTerms = law !== 'variable';
  const idleGain = law === 'variable' || law === 'off';
  for (const id of terms) input(id).disabled = idleTerms;
  for (const id of ['stab-alpha', 'stab-beta']) input(id).disabled = idleTerms; // the mirrors follow
  input('gain').disabled = idleGain;
  $('law-note').textContent = law === 'off' ? t('settings.law-off')
    : idleTerms ? t('settings.law-gain') : t('settings.law-variable');
}

/** The settings in force into the address, the share box and localStorage; then the listeners. */
export function persist() {
  const json = app.lab.settings_json();
  // Present mode rides in the address too, so that a reload keeps it where storage is blocked.
  const present = document.documentElement.classList.contains('present') ? '&present=1' : '';
  // So does a language other than English (a link in Japanese stays in Japanese).
  const lang = language === 'en' ? '' : `&lang=${language}`;
  history.replaceState(null, '', `${location.pathname}?${settingsQuery(settingsOf(app.lab))}${present}${lang}`);
  input('share-url').value = location.href;
  store(KEYS.settings, json);
  app.shownRevision = app.lab.settings_revision();
  settingsChanged();
}

/**
 * Applies a settings object; on refusal shows the message and keeps the last good settings.
 * @param {unknown} s
 * @param {string} source who asked, for the message
 */
export function apply(s, source) {
  try {
    app.lab.apply_settings(JSON.stringify(s));
    showMessage('');
  } catch (e) {
    showMessage(t('settings.refused', { source, reason: errorText(e) }));
  }
  writeControls(settingsOf(app.lab));
  persist();
}

/** Shows the settings in force everywhere and saves them (after the model changed them). */
export function showSettings() {
  writeControls(settingsOf(app.lab));
  persist();
}

/** The preset menu is the model's registry (the CLI's report reads the same table). */
function fillPresetMenu() {
  const menu = $('preset');
  for (const p of /** @type {import('./boundary.js').Preset[]} */ (decode(Lab.presets_json()))) {
    const o = document.createElement('option');
    o.value = p.id;
    o.textContent = p.menu;
    o.title = p.title;
    menu.append(o);
  }
}

/**
 * A link sets the lab up and is saved over what this browser had: the student's own settings
 * are kept aside and offered back until they choose (a valid link used to replace them with
 * no way back).
 * @param {string} saved
 * @param {string[]} [notes] what else the link's message must say
 */
function offerSavedBack(saved, notes = []) {
  store(KEYS.beforeLink, saved);
  const mine = plainButton(t('settings.use-saved'), 'restore-saved');
  mine.addEventListener('click', () => { forget(KEYS.beforeLink); apply(decode(saved), t('settings.source-saved')); });
  const keep = plainButton(t('settings.keep-link'), 'keep-link');
  keep.addEventListener('click', () => { forget(KEYS.beforeLink); showMessage(''); });
  $('message').replaceChildren(...notes.map((n) => `${n} `), `${t('settings.link-changed')} `, mine, ' ', keep);
}

/** The model's validation of a settings text: the settings it holds, or its refusal thrown. @param {string} text */
const validated = (text) => /** @type {Record<string, unknown>} */ (decode(new Lab(text).settings_json()));

/**
 * The settings of a preset a link names (`?preset=fig9c`, the short form), as the base the
 * link's other keys are laid over: the preset's own gains and rig, not this browser's saved
 * settings (over which the preset's id alone ran as custom, without a word). Null when the
 * link names no preset; an unknown one is left to the model, which refuses it by name.
 * @param {string} settings the link's settings query
 * @returns {Record<string, unknown> | null}
 */
function presetBase(settings) {
  const id = new URLSearchParams(settings).get('preset');
  if (!id || id === 'custom') return null;
  const l = new Lab('');
  try {
    l.load_preset(id);
    return /** @type {Record<string, unknown>} */ (decode(l.settings_json()));
  } catch (_) {
    return null;
  } finally {
    l.free();
  }
}

/**
 * Creates the winch's model from the link, else the saved settings, else the defaults; the
 * link's page keys (screen, lesson, present) are left in `app.link` for the boot to act on.
 */
export function bootSettings() {
  fillPresetMenu();
  const defaults = validated('');
  const merged = mergeSaved(stored(KEYS.settings), defaults, validated);
  noteStorage(merged.dropped);
  const saved = merged.settings;
  const savedText = saved ? JSON.stringify(saved) : null;
  const link = splitLink(location.search);
  app.link = link.page;
  const named = new URLSearchParams(link.settings).get('preset');
  const fromUrl = linkSettings(link.settings, presetBase(link.settings) ?? saved ?? defaults);
  /** @type {Lab | null} */
  let lab = null;
  /** @type {string[]} */
  const notes = link.errors.length ? [t('settings.link-part-refused', { errors: link.errors.join(t('format.semicolon')) })] : [];
  if (fromUrl) {
    try {
      lab = new Lab(JSON.stringify(fromUrl));
      // Compared as JavaScript writes them (the model writes 5.0 where JSON.stringify writes 5).
      const now = JSON.stringify(settingsOf(lab));
      if (named && named !== 'custom' && settingsOf(lab).preset === 'custom') {
        notes.push(t('settings.link-custom', { preset: named }));
      }
      // Settings already kept aside are the student's own, from before an earlier link they
      // have not answered: a second link keeps offering those (it once set the first link's
      // aside in their place, and the student's own were gone).
      const aside = stored(KEYS.beforeLink);
      if (aside) {
        if (now !== aside) offerSavedBack(aside, notes);
        else forget(KEYS.beforeLink);
      } else if (savedText && now !== savedText) offerSavedBack(savedText, notes);
      else if (notes.length) showMessage(notes.join(' '));
    } catch (e) {
      showMessage(`${notes.join(' ')} ${t('settings.link-refused', { reason: errorText(e) })}`.trim());
    }
  } else if (notes.length) showMessage(notes.join(' '));
  if (!lab && savedText) {
    try { lab = new Lab(savedText); } catch (_) { lab = null; }
  }
  app.lab = lab ?? new Lab('');
  showSettings();
}

// The Intro's switches in plain words, each one term of eq. (16) at a value that feels right.
/** @type {Record<string, number>} */
const INTRO_VALUES = { alpha: 0.7, beta: 0.8, gamma: 1, delta: 1 };
const introSwitches = /** @type {HTMLInputElement[]} */ ([...document.querySelectorAll('[data-intro]')]);

/** The Intro's switches from the settings. @param {Settings} [s] */
export function writeIntro(s = settingsOf(app.lab)) {
  /** @type {Record<string, unknown>} */
  const all = s;
  for (const c of introSwitches) {
    const k = /** @type {string} */ (c.dataset.intro);
    c.checked = s.law === 'variable' && Boolean(all[`${k}_on`]) && Number(all[k]) > 0;
    // The value its label names: the one in force while it is on, else the one it will set
    // (the label said α = 0.7 while the Lab had set 0.5).
    const shown = document.querySelector(`[data-intro-value="${k}"]`);
    if (shown) shown.textContent = sliderText(c.checked ? Number(all[k]) : INTRO_VALUES[k]);
  }
}

/** Every control of the winch's settings, the preset menu, the Intro's switches and the files. */
export function wireSettings() {
  for (const c of controls) {
    if (c.id === 'preset') continue;
    c.addEventListener('input', () => apply({ ...readControls(), preset: 'custom' }, t('settings.source-setting')));
  }
  for (const c of introSwitches) {
    c.addEventListener('change', () => {
      /** @type {Record<string, unknown>} */
      const s = settingsOf(app.lab);
      const k = /** @type {string} */ (c.dataset.intro);
      s.law = 'variable';
      s.preset = 'custom';
      s[`${k}_on`] = c.checked;
      if (c.checked) s[k] = INTRO_VALUES[k];
      apply(s, t('settings.source-intro'));
      writeIntro();
    });
  }
  // The run's settings ride along as a comment line, so that a CSV handed in says what made it.
  $('export-csv').addEventListener('click', () => download('power-assist-run.csv', 'text/csv',
    `# ${buildLine()}\n# settings: ${app.lab.settings_json()}\n${app.lab.csv()}`));
  $('export-json').addEventListener('click', () => {
    const s = { build: buildLine(), ...settingsOf(app.lab) };
    download('power-assist-settings.json', 'application/json', JSON.stringify(s, null, 1));
  });
  const file = input('import-json');
  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    if (!f) return;
    const text = await f.text();
    // Cleared at once, whatever the file holds: the same file chosen again (mended) is a
    // change again.
    file.value = '';
    const read = importedSettings(text);
    if ('error' in read) { showMessage(t('settings.import-refused', { reason: read.error })); return; }
    // A file may name only some settings, as a link may: laid over the settings in force.
    const over = read.settings !== null && typeof read.settings === 'object' && !Array.isArray(read.settings)
      ? { ...settingsOf(app.lab), ...read.settings } : read.settings;
    apply(over, t('settings.source-import'));
  });
}

/**
 * The preset menu: a preset loads its protocol and runs it; `custom` keeps the controls.
 * @param {() => void} loaded after a preset loaded (the report follows)
 */
export function wirePresetMenu(loaded) {
  const menu = select('preset');
  menu.addEventListener('change', () => {
    const id = menu.value;
    if (id === 'custom') { apply(readControls(), t('settings.source-setting')); return; }
    try { app.lab.load_preset(id); showMessage(''); app.playing = true; } catch (e) {
      showMessage(t('settings.preset-refused', { reason: errorText(e) }));
    }
    showSettings();
    loaded();
  });
}
