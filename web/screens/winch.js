// @ts-check
// The winch (the Intro and Lab screens): its scene and plots drawn by the model, the readouts,
// the plots' text alternatives, the preset's report and the equations.
import { decode } from '../boundary.js';
import { wireHand } from '../drag.js';
import { $, canvas, markPoints, pixelRatio, setCue, sizeCanvas, typeset } from '../lib/dom.js';
import { fixed, fmt, newtons, noteText, REPORT_CAPTION, reportCells } from '../lib/format.js';
import { t } from '../lib/messages.js';
import { app } from '../state.js';

/** @typedef {import('../boundary.js').Readouts} Readouts */

/** The preset's report: its caption, its table and the notes under it. */
export function updateReport() {
  /** @type {import('../boundary.js').Report} */
  const report = decode(app.lab.preset_report());
  $('report-caption').textContent = REPORT_CAPTION[report.state](report.title);
  const table = /** @type {HTMLTableElement} */ ($('preset-report'));
  table.tBodies[0].replaceChildren(...report.rows.map((r) => {
    const tr = document.createElement('tr');
    if (r.id) tr.dataset.id = r.id; // the row's id in `power-assist reproduce --json`
    for (const text of reportCells(r, report.state)) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    return tr;
  }));
  // What each number is and why the model and the paper differ, as the report says it.
  $('report-notes').replaceChildren(...report.rows.filter((r) => r.note).map((r) => {
    const li = document.createElement('li');
    li.append(...typeset(t('format.headed', { heading: r.quantity, text: noteText(r.note ?? '') })));
    return li;
  }));
}

/** @type {number | null} */
let lastDescribed = null;
/** Each plot's text alternative, kept current: the latest value and what it is doing. @param {Readouts} r */
function describePlots(r) {
  const trend = lastDescribed === null ? t('winch.trend-starting')
    : Math.abs(r.velocity_rad_s - lastDescribed) < 0.3 ? t('winch.trend-steady')
      : r.velocity_rad_s > lastDescribed ? t('winch.trend-rising') : t('winch.trend-falling');
  lastDescribed = r.velocity_rad_s;
  const n = (/** @type {number} */ x) => fmt(x, 3);
  $('velocity-plot').setAttribute('aria-label', t('winch.velocity-label', { v: n(r.velocity_rad_s), trend }));
  $('accel-plot').setAttribute('aria-label', t('winch.accel-label'));
  $('torque-plot').setAttribute('aria-label', t('winch.torque-label', { truth: n(r.manual_torque_nm / r.drum_radius_m), detected: n(r.detected_torque_nm / r.drum_radius_m) }));
  $('motor-plot').setAttribute('aria-label', t('winch.motor-label', { torque: n(1e3 * r.motor_torque_nm) }));
}

// The big force readouts are averaged over about 0.2 s, as a hand feels a force: the spring of
// a pointer steps with every mouse event, and a number that flickers cannot be read.
const shown = { hand: 0, detected: 0, t: /** @type {number | null} */ (null) };
/** @param {Readouts} r */
function smoothReadouts(r) {
  const dt = shown.t === null ? 1 : Math.max(0, r.time_s - shown.t);
  const k = 1 - Math.exp(-dt / 0.2);
  shown.hand += (r.manual_torque_nm / r.drum_radius_m - shown.hand) * k;
  shown.detected += (r.detected_torque_nm / r.drum_radius_m - shown.detected) * k;
  shown.t = r.time_s;
}

/** @param {Readouts} r */
function showReadouts(r) {
  $('time').textContent = fixed(r.time_s, 2);
  $('velocity').textContent = fixed(r.velocity_rad_s, 1);
  // Human units: N at the hand (T_o / r), mN·m at the drum, 3 significant digits.
  $('hand-force').textContent = newtons(shown.hand);
  $('detected-force').textContent = newtons(shown.detected);
  $('true-manual-torque').textContent = fmt(1e3 * r.manual_torque_nm, 3);
  $('detected-manual-torque').textContent = fmt(1e3 * r.detected_torque_nm, 3);
  $('motor-torque').textContent = fmt(1e3 * r.motor_torque_nm, 3);
  $('status').textContent = r.status;
  setCue($('cue'), r.cue);
}

const plotIds = ['velocity-plot', 'accel-plot', 'torque-plot', 'motor-plot'];

/** The winch's frame: one readouts decode; the canvases when `draw`. @param {boolean} draw */
export function renderWinch(draw) {
  const lab = app.lab;
  /** @type {Readouts} */
  const r = decode(lab.readouts());
  smoothReadouts(r);
  if (draw) {
    const scene = canvas('scene');
    markPoints(scene, ['weight'], lab.draw_scene(scene, sizeCanvas(scene)));
    // Only the plots on screen are sized and drawn (a hidden one has no size to draw at).
    const [v, a, tq, m] = plotIds.map(canvas).map((c) => (c.offsetParent === null ? undefined : c));
    for (const c of [v, a, tq, m]) if (c) sizeCanvas(c);
    // Every frame: the charts set the canvas state only where it changes (measured.rs).
    lab.draw_plots(v, a, tq, m, pixelRatio());
  }
  if (app.frame % 30 === 0) describePlots(r);
  if (app.frame % 6 === 0) showReadouts(r);
  if (app.frame % 15 === 0) $('equations').innerHTML = lab.equations_mathml();
  if (app.frame % 30 === 0) updateReport();
}

/**
 * A button that pushes while it is held (a finger, the mouse, or Space/Enter on it): the
 * arrow keys' push for a phone.
 * @param {string} id
 * @param {number} direction 1 down, −1 up
 * @param {{ held: boolean }} state
 */
function pushButton(id, direction, state) {
  const b = $(id);
  const push = () => { if (!state.held) { state.held = true; app.lab.push_key(direction); } };
  const stop = () => { if (state.held) { state.held = false; app.lab.release(); } };
  b.addEventListener('pointerdown', (ev) => {
    try { b.setPointerCapture(ev.pointerId); } catch (_) { /* a pointer the page cannot capture: the release still stops it */ }
    ev.preventDefault();
    push();
  });
  for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) b.addEventListener(type, stop);
  b.addEventListener('keydown', (ev) => { if ((ev.key === ' ' || ev.key === 'Enter') && !ev.repeat) { ev.preventDefault(); push(); } });
  b.addEventListener('keyup', (ev) => { if (ev.key === ' ' || ev.key === 'Enter') stop(); });
  b.addEventListener('blur', stop);
  b.addEventListener('contextmenu', (ev) => ev.preventDefault()); // a long press is a push
}

/**
 * The hand on the winch's weight: the pointer, Up and Down on the focused scene, or the two
 * push buttons.
 * @returns {() => boolean} whether the hand is on it
 */
export function wireWinch() {
  const held = { held: false };
  pushButton('push-down', 1, held);
  pushButton('push-up', -1, held);
  const onScene = wireHand(canvas('scene'), () => ({
    grab: (x, y) => app.lab.grab_at(x, y),
    release: () => app.lab.release(),
    push: (_dx, dy) => { if (dy === 0) app.lab.release(); else app.lab.push_key(-dy); },
    arrows: ['ArrowUp', 'ArrowDown'],
  }));
  return () => held.held || onScene();
}
