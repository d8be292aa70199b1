// @ts-check
// The stability lab: the poles and the map follow the settings, a little after the last
// change (a slider drag moves them several times a second), and only once on screen. Its
// numbers are the main module's; its drawings (the s-plane and the map) the on-demand
// module's, loaded when the panel first comes on screen.
import { Lab } from '../pkg/power_assist_web_main.js';
import { decode } from '../boundary.js';
import { $, button, canvas, input, markPoints, sizeCanvas } from '../lib/dom.js';
import { fixed, fmt3 } from '../lib/format.js';
import { loadExtra } from '../loader.js';
import { errorText, t } from '../lib/messages.js';
import { apply, readControls } from '../settings.js';
import { app, onSettings, showMessage } from '../state.js';
import { mapOnWorkers, warmMapWorkers } from './map-workers.js';

/** @typedef {import('../boundary.js').Stability} Stability */

/** @type {ReturnType<typeof setTimeout> | null} */
let timer = null;
let visible = false;
/** The map in progress: on workers (`stop` ends them), or in slices between frames. */
const mapJob = { running: false, started: 0, stop: () => {}, drawPending: false };
/** @type {import('../boundary.js').StabilityDrawing | null} */
let drawing = null;

function loadDrawing() {
  loadExtra('stability-status', { loading: t('loader.loading-stability'), failed: (reason) => t('loader.failed-stability', { reason }) }).then((extra) => {
    if (drawing) return;
    drawing = new extra.StabilityDrawing();
    // The map's workers load the module now, not when the student asks for the map.
    warmMapWorkers();
    button('map-run').disabled = false;
    $('stability-panel').dataset.loaded = 'true';
    update();
  }).catch(() => { /* the status says why */ });
}

function schedule() {
  if (!visible || timer !== null) return;
  timer = setTimeout(() => { timer = null; update(); }, 80);
}

/** @returns {Stability} */
const stability = () => decode(app.lab.stability_json());

/** @returns {Record<import('../boundary.js').StabilityNumbers['state'], string>} */
const does = () => ({ settles: t('stability.settles'), rings: t('stability.rings'), hunts: t('stability.hunts'), 'runs away': t('stability.runs-away') });

/** The dominant mode's numbers and what the loop does. @param {import('../boundary.js').StabilityNumbers} st */
function showAnalysis(st) {
  const panel = $('stability-panel');
  const d = st.dominant;
  $('stab-frequency').textContent = d ? fixed(d.frequency_hz, 2) : '–';
  $('stab-damping').textContent = d ? fixed(d.damping_ratio, 3) : '–';
  panel.dataset.damping = d ? String(d.damping_ratio) : '';
  panel.dataset.frequency = d ? String(d.frequency_hz) : '';
  // "Settles" by the ringing criterion, but a swing past the final speed is told (Fig. 9(c)'s
  // α = 0.92 overshoots by 45 % beside it; the word alone contradicted the run).
  const swing = st.overshoot >= 0.05 ? t('stability.settles-after-swing', { percent: Math.round(100 * st.overshoot) }) : null;
  $('stab-rings').textContent = st.state === 'settles' && swing ? swing : does()[st.state];
  panel.dataset.state = st.state;
  $('stab-ringing').textContent = fmt3(st.ringing_alpha);
  $('stab-limit').textContent = st.alpha_limit === null ? t('format.stable-to-2')
    : st.alpha_limit === 0 ? t('stability.any-alpha')
      : t('stability.limit-at', { alpha: fmt3(st.alpha_limit), hz: fixed(st.limit_frequency_hz ?? 0, 2) });
  const a = fixed(st.alpha, 2);
  const hz = d ? fixed(d.frequency_hz, 2) : '–';
  $('stability-note').textContent = {
    rings: t('stability.note-rings', { a, hz }),
    hunts: t('stability.note-hunts', { a, hz }),
    'runs away': t('stability.note-runs-away', { a, b: fixed(st.beta, 2) }),
    settles: '',
  }[st.state];
  const poles = canvas('poles-plot');
  drawing?.draw_poles(app.lab.settings_json(), poles, sizeCanvas(poles));
  drawBode();
}

/** A margin's value and where it is read, or its "none". @param {number | null} value @param {number | null} hz @param {string} unit @param {string} none */
const margin = (value, hz, unit, none) => (value === null ? none
  : t('stability.bode-margin', { value: fixed(value, unit === '' ? 3 : 2), unit, hz: fixed(hz ?? 0, 2) }).replace(/\s+/g, ' ').trim());

/** The frequency response beside the poles: what the hand feels, and the loop gain's margins. */
function drawBode() {
  if (!drawing) return;
  const [a, g] = [canvas('bode-admittance-plot'), canvas('bode-loop-plot')];
  const dpr = sizeCanvas(a);
  sizeCanvas(g);
  /** @type {import('../boundary.js').BodeMargins | null} */
  let m = null;
  let why = '';
  const settings = app.lab.settings_json();
  try { m = decode(drawing.draw_bode(settings, a, g, dpr)); } catch (e) { why = errorText(e); }
  // The loop-gain lesson's observation is read here, with the plots it is about: the
  // frequency response is this module's, not the first load's.
  try { app.lab.note_margins(app.lab.settings_revision(), drawing.margin_observation(settings)); } catch (e) { why ||= errorText(e); }
  const panel = $('stability-panel');
  if (!m) {
    // Where the linear picture does not apply (or the loop is singular), no chart is left
    // from the settings before: the readouts say '–' and the note why.
    for (const c of [a, g]) c.getContext('2d')?.clearRect(0, 0, c.width, c.height);
    for (const id of ['bode-gm', 'bode-pm', 'bode-mm']) $(id).textContent = '–';
    $('bode-summary').textContent = why;
    for (const k of ['gainMargin', 'phaseMargin', 'modulusMargin']) delete panel.dataset[k];
    return;
  }
  const off = m.modulus_margin === null;
  const gm = margin(m.gain_margin_db, m.gain_margin_hz, 'dB', off ? t('stability.bode-no-loop') : t('stability.bode-no-gm'));
  // At β = 1 the margin at 0 Hz is 0 dB whatever α is (the weight coasts): the margin to
  // hunting, above 0 Hz, is told beside it.
  const hunting = m.hunting_margin_db !== null && m.hunting_margin_db !== m.gain_margin_db;
  $('bode-gm').textContent = hunting ? t('stability.bode-hunting', { gm, hunt: `${fixed(m.hunting_margin_db ?? 0, 2)} dB` }) : gm;
  $('bode-pm').textContent = margin(m.phase_margin_deg, m.phase_margin_hz, '°', off ? t('stability.bode-no-loop') : t('stability.bode-no-pm'));
  $('bode-mm').textContent = margin(m.modulus_margin, m.modulus_margin_hz, '', t('stability.bode-no-loop'));
  $('bode-summary').textContent = m.summary;
  panel.dataset.gainMargin = m.gain_margin_db === null ? '' : String(m.gain_margin_db);
  panel.dataset.phaseMargin = m.phase_margin_deg === null ? '' : String(m.phase_margin_deg);
  panel.dataset.modulusMargin = m.modulus_margin === null ? '' : String(m.modulus_margin);
}

function update() {
  const st = stability();
  $('stability-panel').dataset.ok = String(st.ok);
  if (!st.ok) {
    $('stability-note').textContent = st.note;
    for (const id of ['stab-frequency', 'stab-damping', 'stab-rings', 'stab-ringing', 'stab-limit']) $(id).textContent = '–';
    drawBode();
  } else showAnalysis(st);
  if (!drawing) return;
  const settings = app.lab.settings_json();
  if (!mapJob.running && drawing.map_stale(settings) && st.ok) {
    /** @type {import('../boundary.js').MapProgress} */
    const p = decode(drawing.map_work(0, () => performance.now()));
    if (p.done > 0) {
      // A simulated map is kept until the student simulates again: it is never thrown away.
      $('map-progress').textContent = t('stability.map-stale');
    } else {
      // A first look, or other hardware: the linear lines for these settings (no simulation).
      drawing.map_start(settings, 23, 13, false);
      $('map-progress').textContent = t('stability.map-lines');
    }
  }
  drawMap();
}

function drawMap() {
  if (!drawing) return;
  const map = canvas('map-plot');
  markPoints(map, ['present'], drawing.draw_map(app.lab.settings_json(), map, sizeCanvas(map)));
}

/** @param {boolean} running */
function mapButtons(running) {
  mapJob.running = running;
  button('map-run').disabled = running;
  button('map-stop').disabled = !running;
}

/** The map, done: how long it took, and the marker a test waits for. */
function mapFinished() {
  mapButtons(false);
  const ms = performance.now() - mapJob.started;
  $('map-progress').textContent = t('stability.map-done', { total: drawing?.map_cell_count() ?? 0, s: (ms / 1000).toFixed(1) });
  drawMap();
  const panel = $('stability-panel');
  // The time to the millisecond, for the browser test's report (docs/performance.md).
  panel.dataset.mapMs = ms.toFixed(0);
  panel.dataset.mapDone = 'true';
}

/** Cells came back from the workers: the count now, the map a few times a second (a draw of
 * the whole map is several milliseconds of the main thread's frame). */
function workersProgress(/** @type {number} */ done, /** @type {number} */ total) {
  $('map-progress').textContent = t('stability.map-running', { done, total });
  if (mapJob.drawPending) return;
  mapJob.drawPending = true;
  setTimeout(() => requestAnimationFrame(() => { mapJob.drawPending = false; if (mapJob.running) drawMap(); }), MAP_REDRAW_MS);
}

/** How often the map is redrawn while its cells arrive. */
const MAP_REDRAW_MS = 250;

/** Every cell on workers; where they cannot run (no Worker, a failed start), between frames. */
function runMap() {
  if (!drawing) return;
  const job = typeof Worker === 'undefined' ? null : mapOnWorkers(drawing, app.lab.settings_json(), workersProgress);
  if (!job) { mapWork(); return; }
  const panel = $('stability-panel');
  panel.dataset.mapWorkers = 'running';
  mapJob.stop = job.stop;
  job.finished.then((complete) => {
    panel.dataset.mapWorkers = complete ? 'done' : 'stopped';
    if (complete) mapFinished();
  }, () => {
    // The cells the workers sent are kept; the rest run between frames.
    panel.dataset.mapWorkers = 'failed';
    mapJob.stop = () => {};
    if (mapJob.running) mapWork();
  });
}

function mapWork() {
  if (!mapJob.running || !drawing) return;
  // A few milliseconds at a time between frames: the page keeps its 60 frames a second.
  /** @type {import('../boundary.js').MapProgress} */
  const p = decode(drawing.map_work(6, () => performance.now()));
  $('map-progress').textContent = t('stability.map-running', { done: p.done, total: p.total });
  if (p.done % 8 === 0 || !p.running) drawMap();
  if (p.running) { setTimeout(mapWork, 0); return; }
  mapFinished();
}

/** The α where the loop turns unstable, null when never (or no linear picture). */
const alphaLimit = () => { const st = stability(); return st.ok ? st.alpha_limit : null; };

/** @param {number | null | undefined} v */
const limitText = (v) => (v === null || v === undefined ? t('format.never') : t('stability.from-alpha', { alpha: Number(v).toFixed(3) }));

/** A toggle: the Ĵ measured with the weight hung, used without it, and back to the exact one. */
function toggleJhatWithWeight() {
  const toggle = $('jhat-with-weight');
  const s = readControls();
  const before = alphaLimit();
  const on = toggle.getAttribute('aria-pressed') !== 'true';
  s.preset = 'custom';
  const hatJ = on ? Math.round(Lab.jhat_error_with_aux_weight() * 100) / 100 : 0; // the slider's 0.01 steps
  s.hat_j = hatJ;
  if (on) s.aux_weight = false;
  apply(s, t('settings.source-setting'));
  toggle.setAttribute('aria-pressed', String(on));
  const after = alphaLimit();
  $('jhat-note').textContent = on
    ? t('stability.jhat-on', { percent: Math.round(100 * hatJ), after: limitText(after), before: limitText(before) })
    : t('stability.jhat-off', { after: limitText(after) });
}

export function wireStability() {
  const panel = $('stability-panel');
  new IntersectionObserver((entries) => {
    visible = entries.some((e) => e.isIntersecting);
    if (visible) { loadDrawing(); schedule(); }
  }).observe(panel);
  onSettings(schedule);
  for (const m of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('[data-mirror]'))) {
    m.addEventListener('input', () => {
      const main = input(/** @type {string} */ (m.dataset.mirror));
      main.value = m.value;
      main.dispatchEvent(new Event('input'));
    });
  }
  $('jhat-with-weight').addEventListener('click', toggleJhatWithWeight);
  $('map-run').addEventListener('click', () => {
    if (!drawing) return;
    try { drawing.map_start(app.lab.settings_json(), 23, 13, true); } catch (e) { showMessage(t('stability.map-refused', { reason: errorText(e) })); return; }
    delete panel.dataset.mapDone;
    mapJob.started = performance.now();
    mapButtons(true);
    runMap();
  });
  $('map-stop').addEventListener('click', () => {
    mapJob.stop();
    mapJob.stop = () => {};
    mapButtons(false);
    $('map-progress').textContent = t('stability.map-stopped');
  });
}
