// @ts-check
// The Arm screen: the two-link arm of Sec. 2.3 and 3.3, from the on-demand module once the screen
// first opens. Its controls go through ArmLab.apply_settings, which refuses bad values by name.
import { decode } from '../boundary.js';
import { wireHand } from '../drag.js';
import { $, canvas, input, markPoints, pixelRatio, select, setCue, showOutputs, sizeCanvas } from '../lib/dom.js';
import { fmt, sliderText } from '../lib/format.js';
import { errorText, t } from '../lib/messages.js';
import { loadExtra } from '../loader.js';
import { app, showMessage, wake } from '../state.js';

const armControls = /** @type {HTMLInputElement[]} */ ([...document.querySelectorAll('[data-arm]')]);

/** @type {Record<string, () => string>} */
const LAW_NOTE = {
  off: () => t('arm.law-off'),
  gravity: () => t('arm.law-gravity'),
  gain: () => t('arm.law-gain'),
  virtual: () => t('arm.law-virtual'),
};

/** The arm's settings into its controls. */
export function writeArmControls() {
  if (!app.armLab) return;
  /** @type {import('../boundary.js').ArmSettings} */
  const s = decode(app.armLab.settings_json());
  for (const c of armControls) {
    const v = s[/** @type {string} */ (c.dataset.arm)];
    if (c.type === 'checkbox') c.checked = Boolean(v); else c.value = String(v);
  }
  showOutputs($('arm-panel'), sliderText);
  // As on the winch: what does nothing under the arm's law is disabled, with the reason.
  const virtual = s.law === 'virtual';
  for (const id of ['arm-alpha1', 'arm-alpha2', 'arm-delta1', 'arm-delta2', 'arm-beta', 'arm-gamma', 'arm-coupling']) input(id).disabled = !virtual;
  input('arm-gain').disabled = s.law !== 'gain';
  $('arm-law-note').textContent = LAW_NOTE[s.law]?.() ?? '';
}

/** The arm's controls into its model; a refusal keeps the last good settings. */
function applyArm() {
  if (!app.armLab) return;
  /** @type {Record<string, unknown>} */
  const s = {};
  for (const c of armControls) {
    s[/** @type {string} */ (c.dataset.arm)] = c.type === 'checkbox' ? c.checked : c.type === 'range' ? Number(c.value) : c.value;
  }
  try {
    app.armLab.apply_settings(JSON.stringify(s));
    showMessage('');
  } catch (e) {
    showMessage(t('arm.setting-refused', { reason: errorText(e) }));
  }
  writeArmControls();
}

/** Every cue the arm can show (its room is kept from the start). @type {string[]} */
let armCues = [];

/** The Arm screen's model, created when the screen first opens. */
export function ensureArm() {
  return loadExtra('arm-status', { loading: t('loader.loading-arm'), failed: (reason) => t('loader.failed-arm', { reason }) }).then((extra) => {
    if (app.armLab) return;
    app.armLab = new extra.ArmLab();
    armCues = extra.ArmLab.cue_texts();
    Object.assign(window, { __armLab: app.armLab }); // for the end-to-end tests' measurements
    writeArmControls();
    $('arm-panel').dataset.loaded = 'true';
    wake();
  });
}

/** The arm's frame: the canvases when `draw`, the readouts every few frames. @param {boolean} draw */
export function renderArm(draw) {
  const arm = app.armLab;
  if (!arm) return;
  if (draw) {
    const scene = canvas('arm-scene');
    markPoints(scene, ['base', 'link1', 'tip'], arm.draw_scene(scene, sizeCanvas(scene)));
    const [j1, j2] = ['joint1-plot', 'joint2-plot'].map(canvas);
    sizeCanvas(j1);
    sizeCanvas(j2);
    arm.draw_plots(j1, j2, pixelRatio());
  }
  if (app.frame % 6 === 0 || !app.playing) {
    /** @type {import('../boundary.js').ArmReadouts} */
    const r = decode(arm.readouts());
    $('joint1-true').textContent = fmt(r.external[0]);
    $('joint1-detected').textContent = fmt(r.detected[0]);
    $('joint2-true').textContent = fmt(r.external[1]);
    $('joint2-detected').textContent = fmt(r.detected[1]);
    $('apparent-mass').textContent = r.apparent_mass;
    setCue($('arm-cue'), r.cue, armCues);
  }
}

/**
 * The Arm screen's controls (which do nothing until its model has loaded, a moment after the
 * screen first opens) and the hand on the arm: the pointer, or the four arrows.
 * @returns {() => boolean} whether the hand is on the arm
 */
export function wireArm() {
  /** @param {(arm: import('../boundary.js').ArmLab) => void} f */
  const withArm = (f) => () => { if (app.armLab) f(app.armLab); };
  for (const c of armControls) c.addEventListener('input', applyArm);
  input('arm-key-force').addEventListener('input', withArm(writeArmControls));
  const preset = select('arm-preset');
  preset.addEventListener('change', withArm((arm) => {
    try { arm.load_preset(preset.value); showMessage(''); app.playing = true; } catch (e) {
      showMessage(t('arm.preset-refused', { reason: errorText(e) }));
    }
    writeArmControls();
  }));
  $('arm-reset').addEventListener('click', withArm((arm) => { arm.reset(); renderArm(false); }));
  $('arm-place-post').addEventListener('click', withArm((arm) => arm.place_post()));
  $('arm-remove-post').addEventListener('click', withArm((arm) => arm.remove_post()));
  return wireHand(canvas('arm-scene'), () => {
    const arm = app.armLab;
    return arm && {
      grab: (x, y) => arm.grab_at(x, y),
      release: () => arm.release(),
      push: (dx, dy) => arm.push_key(dx, dy, Number(input('arm-key-force').value)),
      arrows: ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'],
    };
  });
}
