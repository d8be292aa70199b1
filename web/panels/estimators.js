// @ts-check
// The estimator arena: four estimates of the hand's force beside the true one, the standard
// inputs' table and identification (the winch), and the momentum observer on the arm's joint
// plots. All from the on-demand module, loaded when the panel first comes on screen; while loaded,
// the page's loop hands it every control period's signals.
import { decode, settingsOf } from '../boundary.js';
import { $, button, canvas, cell, input, pixelRatio, select, sizeCanvas, typeset } from '../lib/dom.js';
import { cellNumber, fmt, milli } from '../lib/format.js';
import { loadExtra } from '../loader.js';
import { errorText, t } from '../lib/messages.js';
import { showSettings } from '../settings.js';
import { app, showMessage, wake } from '../state.js';

/** @type {import('../boundary.js').Arena | null} */
let arena = null;
let visible = false;
let followed = -1;           // the settings revision the arena last followed
/** @type {Record<string, number> | null} */
let identified = null;       // the last identification's hat errors

/** @returns {[string, string, (x: number | null) => string, string | null][]} */
const arenaColumns = () => [
  ['rms_error_nm', t('arena.col-rms'), milli, null],
  ['lag_63_s', t('arena.col-lag'), milli, 'lag'],
  ['noise_rms_nm', t('arena.col-noise'), milli, 'noise'],
  ['bias_nm', t('arena.col-bias'), milli, 'bias'],
  ['detection_delay_s', t('arena.col-detected'), milli, 'detection'],
  ['peak_before_contact_nm', t('arena.col-peak'), (x) => (x === null ? '—' : fmt(x, 3)), 'detection'],
];

function loadArena() {
  loadExtra('arena-status', { loading: t('loader.loading-estimators'), failed: (reason) => t('loader.failed-estimators', { reason }) }).then((extra) => {
    if (!arena) {
      followed = app.lab.settings_revision();
      arena = new extra.Arena(app.lab.settings_json());
      for (const box of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('[data-estimator]'))) arena.set_shown(box.dataset.estimator ?? '', box.checked);
      for (const b of ['arena-run', 'ident-run', 'ident-drag']) button(b).disabled = false;
      $('estimators-panel').dataset.loaded = 'true';
    }
    app.lab.set_estimator_feed(true);
    wake(); // the run so far is handed over: draw it, even on a paused page
  }).catch(() => { /* the status says why */ });
}

/**
 * Once loaded, the estimators follow the run even off screen (a drag made above the panel is
 * there when the student scrolls down); only the drawing waits for the panel to show.
 * @param {boolean} draw
 */
export function renderEstimators(draw) {
  if (!arena) return;
  const lab = app.lab;
  const revision = lab.settings_revision();
  if (revision !== followed) {
    try { arena.follow(lab.settings_json()); followed = revision; } catch (e) { showMessage(t('arena.follow-refused', { reason: errorText(e) })); }
  }
  const [from, to] = lab.plot_window();
  arena.feed(lab.take_signals(), from);
  if (!visible) return;
  if (draw) {
    const c = canvas('estimators-plot');
    sizeCanvas(c);
    arena.draw(c, pixelRatio(), from, to);
  }
  if (app.frame % 15 !== 0) return;
  /** @type {import('../boundary.js').ArenaLive} */
  const live = decode(arena.live_json());
  for (const r of live.rows) {
    const cells = document.querySelectorAll(`[data-estimator-row="${r.id}"] td`);
    [r.now_n, r.rms_error_n, r.mean_error_n].forEach((v, i) => { cells[i].textContent = cellNumber(v); });
  }
  $('estimators-true').textContent = cellNumber(live.true_now_n);
}

/** @param {import('../boundary.js').ArenaTable} tab */
function showArenaTable(tab) {
  const cols = arenaColumns().filter((c) => c[3] === null || tab.applies[c[3]]);
  const head = document.createElement('tr');
  head.append(...[t('arena.col-estimator'), ...cols.map((c) => c[1])].map((h) => cell('th', h, 'col')));
  const table = /** @type {HTMLTableElement} */ ($('arena-table'));
  table.tHead?.replaceChildren(head);
  table.tBodies[0].replaceChildren(...tab.rows.map((r) => {
    const tr = document.createElement('tr');
    tr.dataset.id = r.id;
    tr.append(cell('th', r.name, 'row'), ...cols.map(([key, , show]) => cell('td', show(r[key]))));
    return tr;
  }));
  $('arena-caption').textContent = tab.applies.detection
    ? t('arena.caption-detection', { title: tab.title, threshold: tab.threshold_nm })
    : t('arena.caption', { title: tab.title });
  if (tab.observation) app.lab.note_detectors(tab.observation);
}

/**
 * @param {import('../boundary.js').Identification} r
 * @param {boolean} fromDrag the student's own run, where the assist law's share is the prediction to compare
 */
function showIdentification(r, fromDrag) {
  const table = /** @type {HTMLTableElement} */ ($('ident-table'));
  table.tBodies[0].replaceChildren(...r.rows.map((row) => {
    const tr = document.createElement('tr');
    // Identified values are small (Ĵ is about 2e-4 kg·m²): significant digits, never rounded to 0.
    const share = row.share === null ? '–' : row.share.toPrecision(3);
    tr.append(cell('th', row.name, 'row'), ...[`${row.value.toPrecision(4)} ${row.unit}`, row.std.toPrecision(2), `${(100 * row.error).toFixed(2)} %`, share].map((v) => cell('td', v)));
    return tr;
  }));
  identified = r.hat_errors;
  // The detector takes hats within ±50 % of the rig (the Sensors sliders' range).
  const usable = Object.values(identified).every((e) => Math.abs(e) <= 0.5);
  button('ident-use').disabled = !usable;
  table.classList.toggle('from-drag', fromDrag); // the law's share: a drag's column only
  $('ident-caption').textContent = fromDrag ? t('ident.caption-drag') : t('page.ident-caption');
  const used = r.notes.length ? t('ident.used-notes', { n: r.samples, notes: r.notes.join(t('format.semicolon')) }) : t('ident.used', { n: r.samples });
  $('ident-note').replaceChildren(...typeset(fromDrag
    ? `${used} ${t('ident.drag-note')}${usable ? '' : ` ${t('ident.too-far')}`}`
    : `${used} ${t('page.ident-note')}`));
}

function useIdentifiedHats() {
  const s = { ...settingsOf(app.lab), ...identified, preset: 'custom' };
  try { app.lab.apply_settings(JSON.stringify(s)); } catch (e) {
    $('ident-note').textContent = t('ident.use-refused', { reason: errorText(e) });
    return;
  }
  showSettings();
  const pc = (/** @type {number} */ x) => `${(100 * x).toFixed(2)} %`;
  $('ident-note').replaceChildren(...typeset(t('ident.in-use', { j: pc(s.hat_j), fb: pc(s.hat_fb), fc: pc(s.hat_fc), g: pc(s.hat_g) })));
}

/**
 * The standard inputs and identification take a second or two: the button says so first.
 * @param {string} id
 * @param {(extra: import('../boundary.js').Extra) => void} work
 */
function whileRunning(id, work) {
  const b = button(id);
  b.addEventListener('click', () => {
    const extra = app.extra;
    if (!extra) return;
    b.disabled = true;
    const label = b.textContent;
    b.textContent = t('arena.running');
    setTimeout(() => {
      try { work(extra); } finally { b.disabled = false; b.textContent = label; }
    }, 30);
  });
}

export function wireEstimators() {
  new IntersectionObserver((entries) => {
    visible = entries.some((e) => e.isIntersecting);
    // A paused page draws only when woken: the panel coming on screen is such a moment.
    if (visible) { loadArena(); wake(); }
  }).observe($('estimators-panel'));
  for (const box of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('[data-estimator]'))) {
    box.addEventListener('change', () => arena?.set_shown(box.dataset.estimator ?? '', box.checked));
  }
  whileRunning('arena-run', (extra) => {
    try {
      showArenaTable(decode(extra.arena_table_json(select('arena-scenario').value, app.lab.settings_json())));
      showMessage('');
    } catch (e) { showMessage(t('arena.input-refused', { reason: errorText(e) })); }
  });
  whileRunning('ident-run', (extra) => {
    try { showIdentification(decode(extra.identify_json(select('ident-waveform').value, app.lab.settings_json())), false); } catch (e) {
      $('ident-note').textContent = t('ident.refused', { reason: errorText(e) });
    }
  });
  whileRunning('ident-drag', (extra) => {
    try { showIdentification(decode(extra.identify_drag_json(app.lab.drag_record(), app.lab.settings_json())), true); } catch (e) {
      $('ident-note').textContent = t('ident.drag-refused', { reason: errorText(e) });
    }
  });
  $('ident-use').addEventListener('click', useIdentifiedHats);
}

// The arm's momentum observer, drawn on the joint plots while its switch is on: the ArmLab
// owns and feeds it inside the on-demand module; the page reads only its live values.
/** @param {boolean} on */
function setArmObserver(on) {
  const arm = app.armLab;
  if (!arm) return;
  try { arm.set_observer(on); } catch (e) {
    $('arm-arena-status').textContent = t('arena.observer-refused', { reason: errorText(e) });
    input('arm-observer').checked = false;
    return;
  }
  $('arm-estimators').dataset.loaded = String(on);
  if (!on) for (const td of document.querySelectorAll('#arm-estimators-live td')) td.textContent = '–';
  wake();
}

export function renderArmEstimators() {
  const arm = app.armLab;
  if (!arm || !input('arm-observer').checked || app.frame % 15 !== 0) return;
  /** @type {import('../boundary.js').ArmObserverLive} */
  const live = decode(arm.observer_live_json());
  for (const j of live.joints) {
    const cells = document.querySelectorAll(`[data-arm-joint="${j.joint}"] td`);
    [j.true_now, j.eq6_now, j.momentum_now, j.eq6_rms_error, j.momentum_rms_error]
      .forEach((v, i) => { cells[i].textContent = cellNumber(v); });
  }
}

export function wireArmObserver() {
  const box = input('arm-observer');
  box.addEventListener('change', () => setArmObserver(box.checked));
}
