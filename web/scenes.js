// @ts-check
// Three screens in the PhET pattern: Intro (the winch with one idea at a time), Lab (the winch
// with everything) and Arm. Intro and Lab share the winch's model. Also the buttons and keys
// that act on the shown screen: Step, Reset and the keyboard shortcuts.
import { decode } from './boundary.js';
import { restartClock } from './clock.js';
import { $ } from './lib/dom.js';
import { inLesson } from './lessons.js';
import { renderDiagram } from './panels/diagram.js';
import { renderArmEstimators, renderEstimators } from './panels/estimators.js';
import { ensureArm, renderArm } from './screens/arm.js';
import { renderWinch, updateReport } from './screens/winch.js';
import { showSettings, writeIntro } from './settings.js';
import { app, reducedMotion } from './state.js';

/** @typedef {'intro' | 'winch' | 'arm'} Screen */

/** @param {Screen} name */
export function showScene(name) {
  app.screen = name;
  app.scene = name === 'arm' ? 'arm' : 'winch';
  document.body.dataset.screen = name;
  $('winch-panel').hidden = name === 'arm';
  $('arm-panel').hidden = name !== 'arm';
  if (name === 'arm') ensureArm().catch(() => { /* the status says why */ });
  for (const t of ['intro', 'winch', 'arm']) $(`tab-${t}`).setAttribute('aria-pressed', String(name === t));
  // The lessons go with the student: at the top of the shown screen's controls (after the
  // Intro's switches). Open on the Intro or during a lesson; folded on the Lab and Arm, whose
  // controls come first.
  const box = /** @type {HTMLDetailsElement} */ ($('lessons-box'));
  box.open = name === 'intro' || inLesson();
  placeLessons();
  if (name === 'intro') writeIntro();
  restartClock();
}

/**
 * The lessons' box on the shown screen: at the top of its controls, but after the Intro's
 * switches while no lesson is open (the list is long; an open lesson is short and goes first).
 */
export function placeLessons() {
  const box = $('lessons-box');
  if (app.screen === 'intro' && !inLesson()) $('intro-switches').after(box);
  else $(app.screen === 'arm' ? 'arm-controls' : 'controls').prepend(box);
  box.after($('lesson-dock-host')); // the task's strip, outside the box: folding it keeps the strip
}

/** The shown screen's model advanced by `dt` s: true when a preset's protocol ended. @param {number} dt */
export function advanceShown(dt) {
  if (app.scene === 'arm') { app.armLab?.advance(dt); return false; }
  const ended = app.lab.advance(dt);
  if (ended) updateReport();
  return ended;
}

/** The shown screen's frame, its estimators with it. @param {boolean} draw */
export function renderShown(draw) {
  if (app.scene === 'arm') { renderArmEstimators(); renderArm(draw); return; }
  // The model changed its settings itself (a drag turns a running preset custom): shown and
  // saved like any other change (the menu, the address and the saved copy kept the preset).
  if (app.lab.settings_revision() !== app.shownRevision) showSettings();
  renderWinch(draw);
  renderDiagram(draw);
  renderEstimators(draw);
}

/** One frame's step of the shown screen, then drawn. */
function step() {
  app.playing = false;
  advanceShown(1 / 60);
  renderShown(true);
  updateReport();
}

function reset() {
  if (app.scene === 'arm') app.armLab?.reset(); else {
    app.lab.reset();
    // A preset's protocol starts again from t = 0 and runs, as choosing the preset does
    // (the caption promises it); with reduced motion it waits for Play.
    /** @type {import('./boundary.js').Report} */
    const report = decode(app.lab.preset_report());
    if (report.state === 'running' && !reducedMotion) app.playing = true;
    updateReport();
  }
  renderShown(true);
}

export function wireScenes() {
  for (const t of /** @type {Screen[]} */ (['intro', 'winch', 'arm'])) $(`tab-${t}`).addEventListener('click', () => showScene(t));
  $('step').addEventListener('click', step);
  $('reset').addEventListener('click', reset);
  const keys = /** @type {HTMLDialogElement} */ ($('keys-dialog'));
  $('keys-help').addEventListener('click', () => keys.showModal());
  const about = /** @type {HTMLDialogElement} */ ($('about-dialog'));
  $('about-open').addEventListener('click', () => about.showModal());
  /** @type {Record<string, () => void>} */
  const act = {
    ' ': () => { app.playing = !app.playing; },
    s: step,
    r: reset,
    1: () => showScene('intro'),
    2: () => showScene('winch'),
    3: () => showScene('arm'),
    '?': () => keys.showModal(),
  };
  document.addEventListener('keydown', (ev) => {
    const target = /** @type {Element} */ (ev.target);
    if (target.closest?.('input, select, textarea, canvas') || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const f = act[ev.key.toLowerCase()];
    if (f) { ev.preventDefault(); f(); }
  });
}
