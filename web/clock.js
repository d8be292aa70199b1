// @ts-check
// The animation clock: one requestAnimationFrame loop that advances the shown screen's model
// by the frame's time (times the speed), draws, and measures its own cost (window.__perf).
import { $, select } from './lib/dom.js';
import { errorText, t } from './lib/messages.js';
import { app, wake } from './state.js';

const MAX_FRAME_S = 0.05; // a slow or throttled frame only slows the clock

/** The frame's cost, read by the end-to-end tests and the performance record. */
const perf = { frames: 0, workMs: 0, maxMs: 0, samples: /** @type {number[]} */ ([]) };
Object.assign(window, { __perf: perf });

/**
 * What the clock drives.
 * @typedef {object} Frame
 * @property {(dt: number) => boolean} advance the shown model by `dt` s: true when a preset's
 *   protocol ended (the page pauses)
 * @property {(draw: boolean) => void} render the text always, the canvases when `draw`
 * @property {() => boolean} busy a hand on a scene: keep drawing even when paused
 * @property {() => void} every30 every 30th frame (the lesson's progress)
 */

// A paused page with nothing new to show does not redraw its canvases, so that it costs
// little CPU on a school laptop; its text still follows the model. (Measured on Debian's
// headless Chromium 156: a page that redraws its canvases every frame starves the service
// worker's update check, which then never settles.) Any input, a resize or a scroll draws
// the next few frames.
for (const type of ['input', 'change', 'click', 'pointerdown', 'pointermove', 'pointerup', 'keydown', 'keyup', 'wheel', 'focusin']) {
  document.addEventListener(type, wake, { capture: true, passive: true });
}
window.addEventListener('resize', wake);
window.addEventListener('scroll', wake, { passive: true });
document.fonts?.addEventListener?.('loadingdone', wake);

/** @type {boolean | null} */
let shownPlaying = null;
/** Play and Pause show which one holds (a preset's end pauses the page by itself). */
function showPlaying() {
  if (app.playing === shownPlaying) return;
  shownPlaying = app.playing;
  $('play').setAttribute('aria-pressed', String(app.playing));
  $('pause').setAttribute('aria-pressed', String(!app.playing));
}

/** @type {number | null} */
let last = null;
/** The next frame starts the clock afresh (a screen change: no jump over the time away). */
export function restartClock() { last = null; }

/** Starts the loop. @param {Frame} f */
export function startClock(f) {
  $('play').addEventListener('click', () => { app.playing = true; });
  $('pause').addEventListener('click', () => { app.playing = false; });
  const speed = select('speed');
  speed.addEventListener('change', () => { app.speed = Number(speed.value); });
  /** @param {number} now */
  const tick = (now) => {
    try {
      const t0 = performance.now();
      if (last !== null && app.playing) {
        if (f.advance(Math.min((now - last) / 1000, MAX_FRAME_S) * app.speed)) app.playing = false;
      }
      last = now;
      const busy = app.playing || f.busy();
      f.render(busy || app.redraw > 0);
      showPlaying();
      if (!busy && app.redraw > 0) app.redraw -= 1;
      if (app.frame % 30 === 0) f.every30();
      app.frame += 1;
      const ms = performance.now() - t0;
      perf.frames += 1; perf.workMs += ms; perf.maxMs = Math.max(perf.maxMs, ms);
      if (perf.samples.length < 600) perf.samples.push(ms);
      requestAnimationFrame(tick);
    } catch (e) {
      const panic = $('panic');
      panic.hidden = false;
      if (!panic.textContent) panic.textContent = t('clock.stopped', { reason: errorText(e) });
    }
  };
  requestAnimationFrame(tick);
}
