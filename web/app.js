// Power Assist Lab page: HTML owns the controls, the Rust crate (web/pkg) owns the model and
// the drawing. This module only wires events, the animation clock, the URL and files.
import init, { Lab } from './pkg/power_assist_web.js';

const $ = (id) => document.getElementById(id);
const STORE = 'power-assist-lab.settings';
const MAX_FRAME_S = 0.05;      // a slow or throttled frame only slows the clock
const controls = [...document.querySelectorAll('[data-key]')];

let lab;
let armLab = null; // the Arm screen's model, from the extra module once the screen opens
let activeScene = 'winch';
let armDragging = false;
const armKeys = new Set();
// prefers-reduced-motion: nothing moves until the student presses Play (or drags).
const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)').matches;
let playing = !reducedMotion;
let speed = 1;
let last = null;
let dragging = false;
let keyDir = 0;
let frame = 0;
const perf = { frames: 0, workMs: 0, maxMs: 0, samples: [] };
window.__perf = perf;

// A slider's value in three significant digits without trailing zeros after the point
// (300 stays 300, 0.50 reads 0.5; a regex that also ate the zeros of 300 read it as 3).
function sliderText(value) {
  const t = Number(value).toPrecision(3);
  const plain = t.includes('e') ? String(Number(t)) : t;
  return plain.includes('.') ? plain.replace(/0+$/, '').replace(/\.$/, '') : plain;
}

function showMessage(text) { $('message').textContent = text; }

// What the validating readers dropped from this browser's stored state, said once at the start.
const storageDropped = new Set();
function noteStorage(what) { storageDropped.add(what); }
function reportStorage() {
  if (storageDropped.size === 0) return;
  // Before any other message (a link's offer of the saved settings), not over it; at most five
  // named (a record of junk once made a message of megabytes).
  const all = [...storageDropped].map((w) => (w.length > 120 ? `${w.slice(0, 120)}…` : w));
  const named = all.length > 5 ? [...all.slice(0, 5), `and ${all.length - 5} more`] : all;
  $('message').prepend(`Some of what this browser saved could not be used and was left out: ${named.join('; ')}. Everything else is kept. `);
}

// A slider snaps to its step, but a setting may be finer (the identified hats are a fraction
// of a percent): a slider the student has not moved off its setting keeps the setting's value.
function readControls() {
  const s = {};
  const now = lab ? JSON.parse(lab.settings_json()) : {};
  for (const c of controls) {
    const k = c.dataset.key;
    if (c.type === 'checkbox') s[k] = c.checked;
    else if (c.type === 'range') {
      const v = Number(c.value);
      const step = Number(c.step) || 0;
      s[k] = typeof now[k] === 'number' && Math.abs(v - now[k]) <= step / 2 ? now[k] : v;
    }
    else s[k] = c.value;
  }
  return s;
}

function writeControls(s) {
  for (const c of controls) {
    const v = s[c.dataset.key];
    if (v === undefined) continue;
    if (c.type === 'checkbox') c.checked = Boolean(v);
    else c.value = String(v);
  }
  // The stability lab's α and β sliders mirror the assist law's, and the Intro's switches show
  // the same law (a lesson started on the Intro changes it there).
  for (const m of document.querySelectorAll('[data-mirror]')) {
    const v = s[m.dataset.mirror];
    if (v !== undefined) m.value = String(v);
  }
  if (s.law !== undefined) writeIntro(s);
  // The 0.1 kg auxiliary weight pulls on the cord as a hand would (Sec. 4.2's step tests):
  // the force card counts it, and says so.
  if (s.aux_weight !== undefined) $('hand-who').textContent = s.aux_weight ? 'you + 0.1 kg' : 'your force';
  for (const o of document.querySelectorAll('output')) {
    const input = $(o.htmlFor.value);
    if (input) o.textContent = sliderText(input.value);
  }
  disableIdleControls(s.law);
}

// Controls that do nothing under the present law are disabled, and the reason is shown.
function disableIdleControls(law) {
  const terms = ['alpha', 'beta', 'gamma', 'delta', 'alpha-on', 'beta-on', 'gamma-on', 'delta-on', 'home-stiffness'];
  const idleTerms = law !== 'variable';
  const idleGain = law === 'variable' || law === 'off';
  for (const id of terms) $(id).disabled = idleTerms;
  for (const id of ['stab-alpha', 'stab-beta']) $(id).disabled = idleTerms; // the mirrors follow
  $('gain').disabled = idleGain;
  $('law-note').textContent = law === 'off' ? 'The motor is unpowered: α, β, γ, δ and G do nothing (the weight falls).'
    : idleTerms ? 'A constant gain G scales every term at once: α, β, γ, δ do nothing under this law.'
      : 'Each term is set on its own: G belongs to the constant-gain laws.';
}

function persist() {
  const json = lab.settings_json();
  const s = JSON.parse(json);
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(s)) q.set(k, String(v));
  history.replaceState(null, '', `${location.pathname}?${q}`);
  $('share-url').value = location.href;
  try { localStorage.setItem(STORE, json); } catch (_) { /* private mode: the URL still holds them */ }
  scheduleStability();
}

// Applies a settings object; on refusal shows the message and keeps the last good settings.
function apply(s, source) {
  try {
    lab.apply_settings(JSON.stringify(s));
    showMessage('');
  } catch (e) {
    showMessage(`${source} refused: ${e.message}. The last good settings are kept.`);
  }
  writeControls(JSON.parse(lab.settings_json()));
  persist();
}

// The link's values laid over `base` (a link may name only the settings it changes); every
// value is then validated by the model, so a bad or unknown one is refused by name.
function settingsFromUrl(base) {
  const q = new URLSearchParams(location.search);
  if ([...q.keys()].length === 0) return null;
  const s = { ...base };
  for (const [k, v] of q) s[k] = v;
  return s;
}

// The preset menu is the model's registry (the CLI's report reads the same table).
function fillPresetMenu() {
  const menu = $('preset');
  for (const p of JSON.parse(Lab.presets_json())) {
    const o = document.createElement('option');
    o.value = p.id;
    o.textContent = p.menu;
    o.title = p.title;
    menu.append(o);
  }
}

// The saved settings laid over the defaults one field at a time: each field the model takes is
// kept, each it refuses (a value out of range, a preset id or key a newer build removed) is
// dropped and named, instead of the whole record being replaced by the defaults unseen.
function storedSettings(defaults) {
  let raw = null;
  try { raw = localStorage.getItem(STORE); } catch (_) { return null; }
  if (raw === null) return null;
  try { return JSON.parse(new Lab(raw).settings_json()); } catch (_) { /* field by field below */ }
  let saved;
  try { saved = JSON.parse(raw); } catch (_) { saved = undefined; }
  // The settings are a few dozen fields; a record of thousands is junk, not worth a model
  // built for each of its fields (100,000 fields once took 5 s at the start).
  if (!saved || typeof saved !== 'object' || Array.isArray(saved) || Object.keys(saved).length > 4 * Object.keys(defaults).length) {
    noteStorage('your saved settings, which could not be read (every setting starts from its default)');
    return null;
  }
  let good = { ...defaults };
  for (const [k, v] of Object.entries(saved)) {
    const next = { ...good, [k]: v };
    try { good = JSON.parse(new Lab(JSON.stringify(next)).settings_json()); } catch (e) { noteStorage(`the saved setting ${k} (${e.message})`); }
  }
  return good;
}

// A link sets the lab up and is saved over what this browser had: the student's own settings
// are kept aside and offered back until the next link (a valid link used to replace them with
// no way back).
const BEFORE_LINK = 'power-assist-lab.settings-before-link';
function offerSavedBack(saved) {
  try { localStorage.setItem(BEFORE_LINK, saved); } catch (_) { /* private mode: offered for this visit only */ }
  const forget = () => { try { localStorage.removeItem(BEFORE_LINK); } catch (_) { /* private mode */ } };
  const mine = document.createElement('button');
  mine.type = 'button';
  mine.id = 'restore-saved';
  mine.textContent = 'Use my saved settings instead';
  mine.addEventListener('click', () => { forget(); apply(JSON.parse(saved), 'Your saved settings'); });
  const keep = document.createElement('button');
  keep.type = 'button';
  keep.id = 'keep-link';
  keep.textContent = "Keep the link's";
  keep.addEventListener('click', () => { forget(); showMessage(''); });
  $('message').replaceChildren('This link changed the settings it names; the settings you had saved are kept aside. ', mine, ' ', keep);
}

// The settings kept aside by a link, offered again after a reload until the student chooses.
function savedBeforeLink() {
  try { return localStorage.getItem(BEFORE_LINK); } catch (_) { return null; }
}

function boot() {
  fillPresetMenu();
  const defaults = JSON.parse(new Lab('').settings_json());
  const saved = storedSettings(defaults);
  const stored = saved ? JSON.stringify(saved) : null;
  const base = saved ?? defaults;
  const fromUrl = settingsFromUrl(base);
  if (fromUrl) {
    try {
      lab = new Lab(JSON.stringify(fromUrl));
      // Compared as JavaScript writes them (the model writes 5.0 where JSON.stringify writes 5).
      const now = JSON.stringify(JSON.parse(lab.settings_json()));
      const aside = savedBeforeLink();
      if (stored && now !== stored) offerSavedBack(stored);
      else if (aside && now !== aside) offerSavedBack(aside);
    } catch (e) {
      showMessage(`Link settings refused: ${e.message}. Your last good settings are used instead.`);
    }
  }
  if (!lab && stored) {
    try { lab = new Lab(stored); } catch (_) { lab = null; }
  }
  if (!lab) lab = new Lab('');
  writeControls(JSON.parse(lab.settings_json()));
  persist();
}

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function sizeCanvas(c) {
  const dpr = window.devicePixelRatio || 1;
  const r = c.getBoundingClientRect();
  const w = Math.max(1, Math.round(r.width * dpr));
  const h = Math.max(1, Math.round(r.height * dpr));
  if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
  return dpr;
}

// A force at the hand for the big readouts: two decimals below 10 N, one above, so that the
// text keeps its width.
function newtons(f) {
  if (!Number.isFinite(f)) return '—';
  const a = Math.abs(f);
  return a < 0.005 ? '0.00' : f.toFixed(a < 10 ? 2 : 1);
}

function fmt(x, digits = 3) {
  if (!Number.isFinite(x)) return '—';
  if (Math.abs(x) < 5e-4) return '0';
  const t = x.toPrecision(digits);
  return t.includes('e') ? String(Number(t)) : t;
}

const REPORT_CAPTION = {
  running: (t) => `${t}: running the paper's protocol…`,
  done: (t) => `${t}: complete, the table is frozen. Reset runs it again; any control makes it custom.`,
  last: (t) => `Last completed run: ${t}. The settings are now custom.`,
  free: () => 'Your own run: the hand force you used.',
};

function updateReport() {
  const report = JSON.parse(lab.preset_report());
  $('report-caption').textContent = REPORT_CAPTION[report.state](report.title);
  const body = $('preset-report').tBodies[0];
  body.replaceChildren(...report.rows.map((r) => {
    const tr = document.createElement('tr');
    if (r.id) tr.dataset.id = r.id; // the row's id in `power-assist reproduce --json`
    const unit = r.unit === '1' ? '' : ` ${r.unit.replace('^2', '²')}`;
    const band = r.band && r.band[1] > r.band[0] ? `${fmt(r.band[0], 3)} to ${fmt(r.band[1], 3)}` : '—';
    const paper = r.paper === null ? '—' : `${fmt(r.paper, 3)}${unit}${r.role === 'input' ? ' (calibration)' : ''}`;
    const live = r.live === null && report.state === 'running' ? 'running…' : r.live;
    for (const v of [r.quantity, paper, live, band, r.theory]) {
      const td = document.createElement('td');
      td.textContent = typeof v === 'string' ? v : v === null ? '—' : `${fmt(v, 3)}${unit}`;
      tr.append(td);
    }
    return tr;
  }));
  // What each number is and why the model and the paper differ, as the report says it.
  $('report-notes').replaceChildren(...report.rows.filter((r) => r.note).map((r) => {
    const li = document.createElement('li');
    li.textContent = `${r.quantity}: ${r.note.replaceAll('_hat', '̂').replaceAll('+-', '±')}`;
    return li;
  }));
}

function renderArm(draw) {
  if (!armLab) return;
  renderArmEstimators();
  if (draw) {
    const dpr = sizeCanvas($('arm-scene'));
    armLab.draw_scene($('arm-scene'), dpr);
    const plots = ['joint1-plot', 'joint2-plot'].map($);
    plots.forEach(sizeCanvas);
    armLab.draw_plots(...plots, window.devicePixelRatio || 1);
  }
  if (frame % 6 === 0 || !playing) {
    const r = JSON.parse(armLab.readouts());
    $('joint1-true').textContent = fmt(r.external[0]);
    $('joint1-detected').textContent = fmt(r.detected[0]);
    $('joint2-true').textContent = fmt(r.external[1]);
    $('joint2-detected').textContent = fmt(r.detected[1]);
    $('apparent-mass').textContent = r.apparent_mass;
  }
}

// Each plot's text alternative, kept current: the latest value and what it is doing.
let lastDescribed = null;
function describePlots() {
  const r = JSON.parse(lab.readouts());
  const trend = lastDescribed === null ? 'starting'
    : Math.abs(r.velocity_rad_s - lastDescribed) < 0.3 ? 'steady'
      : r.velocity_rad_s > lastDescribed ? 'rising' : 'falling';
  lastDescribed = r.velocity_rad_s;
  const n = (x) => fmt(x, 3);
  $('velocity-plot').setAttribute('aria-label', `Angular velocity plot: ${n(r.velocity_rad_s)} rad/s now, ${trend}.`);
  $('accel-plot').setAttribute('aria-label', 'Angular acceleration plot, filtered, as the controller uses it.');
  $('torque-plot').setAttribute('aria-label', `Force at the hand plot: true ${n(r.manual_torque_nm / r.drum_radius_m)} N, detected ${n(r.detected_torque_nm / r.drum_radius_m)} N now.`);
  $('motor-plot').setAttribute('aria-label', `Motor torque plot: ${n(1e3 * r.motor_torque_nm)} mN·m now.`);
}

// The big force readouts are averaged over about 0.2 s, as a hand feels a force: the spring of
// a pointer steps with every mouse event, and a number that flickers cannot be read.
const shown = { hand: 0, detected: 0, t: null };
function smoothReadouts() {
  const r = JSON.parse(lab.readouts());
  const dt = shown.t === null ? 1 : Math.max(0, r.time_s - shown.t);
  const k = 1 - Math.exp(-dt / 0.2);
  shown.hand += (r.manual_torque_nm / r.drum_radius_m - shown.hand) * k;
  shown.detected += (r.detected_torque_nm / r.drum_radius_m - shown.detected) * k;
  shown.t = r.time_s;
}

// `draw`: the canvases too; the text (readouts, the table, the equations) always follows.
function render(draw) {
  if (activeScene === 'arm') { renderArm(draw); return; }
  smoothReadouts();
  if (draw) {
    const dpr = sizeCanvas($('scene'));
    lab.draw_scene($('scene'), dpr);
    // Only the plots on screen are sized and drawn (a hidden one has no size to draw at).
    const plots = ['velocity-plot', 'accel-plot', 'torque-plot', 'motor-plot'].map($)
      .map((c) => (c.offsetParent === null ? null : c));
    plots.forEach((c) => c && sizeCanvas(c));
    // Every frame: the charts set the canvas state only where it changes (measured.rs).
    lab.draw_plots(...plots, window.devicePixelRatio || 1);
  }
  if (frame % 30 === 0) describePlots();
  if (frame % 6 === 0) {
    const r = JSON.parse(lab.readouts());
    $('time').textContent = r.time_s.toFixed(2);
    $('velocity').textContent = r.velocity_rad_s.toFixed(1);
    // Human units: N at the hand (T_o / r), mN·m at the drum, 3 significant digits.
    $('hand-force').textContent = newtons(shown.hand);
    $('detected-force').textContent = newtons(shown.detected);
    $('true-manual-torque').textContent = fmt(1e3 * r.manual_torque_nm, 3);
    $('detected-manual-torque').textContent = fmt(1e3 * r.detected_torque_nm, 3);
    $('motor-torque').textContent = fmt(1e3 * r.motor_torque_nm, 3);
    $('status').textContent = r.status;
    if ($('cue').textContent !== r.cue) $('cue').textContent = r.cue;
  }
  if (frame % 15 === 0) $('equations').innerHTML = lab.equations_mathml();
  renderEstimators(draw);
  if (frame % 30 === 0) updateReport();
}

// A paused page with nothing new to show does not redraw its canvases, so that it costs
// little CPU on a school laptop; its text still follows the model. (Measured on Debian's
// headless Chromium 156: a page that redraws its canvases every frame starves the service
// worker's update check, which then never settles.) Any input, a resize or a scroll draws
// the next few frames.
let redraw = 2;
const wake = () => { redraw = 2; };
for (const type of ['input', 'change', 'click', 'pointerdown', 'pointermove', 'pointerup', 'keydown', 'keyup', 'wheel', 'focusin']) {
  document.addEventListener(type, wake, { capture: true, passive: true });
}
window.addEventListener('resize', wake);
window.addEventListener('scroll', wake, { passive: true });
document.fonts?.addEventListener?.('loadingdone', wake);

// Play and Pause show which one holds (a preset's end pauses the page by itself).
let shownPlaying = null;
function showPlaying() {
  if (playing === shownPlaying) return;
  shownPlaying = playing;
  $('play').setAttribute('aria-pressed', String(playing));
  $('pause').setAttribute('aria-pressed', String(!playing));
}

function tick(now) {
  try {
    const t0 = performance.now();
    if (last !== null && playing) {
      const dt = Math.min((now - last) / 1000, MAX_FRAME_S) * speed;
      if (activeScene === 'arm') armLab?.advance(dt);
      else if (lab.advance(dt)) { playing = false; updateReport(); } // the protocol ended
    }
    last = now;
    const busy = playing || dragging || keyDir !== 0 || armDragging || armKeys.size > 0;
    render(busy || redraw > 0);
    showPlaying();
    if (!busy && redraw > 0) redraw -= 1;
    if (frame % 30 === 0) updateLesson();
    frame += 1;
    const ms = performance.now() - t0;
    perf.frames += 1; perf.workMs += ms; perf.maxMs = Math.max(perf.maxMs, ms);
    if (perf.samples.length < 600) perf.samples.push(ms);
    requestAnimationFrame(tick);
  } catch (e) {
    $('panic').hidden = false;
    if (!$('panic').textContent) $('panic').textContent = `The simulator stopped: ${e.message || e}. Reload the page; your settings are kept in the address.`;
  }
}

// The stability lab: the poles and the map follow the settings, a little after the last
// change (a slider drag moves them several times a second), and only once on screen.
let stabilityTimer = null;
let stabilityVisible = false;
const mapJob = { running: false, started: 0 };

function scheduleStability() {
  if (!stabilityVisible || stabilityTimer !== null) return;
  stabilityTimer = setTimeout(() => { stabilityTimer = null; updateStability(); }, 80);
}

const fmt3 = (v) => (v === null || v === undefined ? 'no (up to 2)' : Number(v).toPrecision(3));

function updateStability() {
  const panel = $('stability-panel');
  const st = JSON.parse(lab.stability_json());
  panel.dataset.ok = String(st.ok);
  if (!st.ok) {
    $('stability-note').textContent = st.note;
    for (const id of ['stab-frequency', 'stab-damping', 'stab-rings', 'stab-ringing', 'stab-limit']) $(id).textContent = '–';
  } else {
    const d = st.dominant;
    $('stab-frequency').textContent = d ? d.frequency_hz.toFixed(2) : '–';
    $('stab-damping').textContent = d ? d.damping_ratio.toFixed(3) : '–';
    panel.dataset.damping = d ? String(d.damping_ratio) : '';
    panel.dataset.frequency = d ? String(d.frequency_hz) : '';
    const does = { settles: 'settles', rings: 'rings, then settles', hunts: 'hunts: the swing grows', 'runs away': 'runs away' };
    $('stab-rings').textContent = does[st.state];
    panel.dataset.state = st.state;
    $('stab-ringing').textContent = fmt3(st.ringing_alpha);
    $('stab-limit').textContent = st.alpha_limit === null ? 'no (up to 2)'
      : st.alpha_limit === 0 ? 'any α (β above 1: the motor cancels more drag than there is)'
        : `${fmt3(st.alpha_limit)} at ${st.limit_frequency_hz.toFixed(2)} Hz`;
    const a = st.alpha.toFixed(2);
    $('stability-note').textContent = {
      rings: `At α = ${a} the loop rings: a pull or a stop makes it swing at ${d.frequency_hz.toFixed(2)} Hz a few times before it settles.`,
      hunts: `At α = ${a} the loop hunts: its swing at ${d.frequency_hz.toFixed(2)} Hz grows until something limits it.`,
      'runs away': `At α = ${a}, β = ${st.beta.toFixed(2)} the loop runs away: the weight speeds off without swinging.`,
      settles: '',
    }[st.state];
    const poles = $('poles-plot');
    lab.draw_poles(poles, sizeCanvas(poles));
  }
  if (!mapJob.running && lab.map_stale() && st.ok) {
    const simulated = JSON.parse(lab.map_work(0, () => performance.now())).done > 0;
    if (simulated) {
      // A simulated map is kept until the student simulates again: it is never thrown away.
      $('map-progress').textContent = 'The map was simulated for earlier settings: simulate again to see these.';
    } else {
      // A first look, or other hardware: the linear lines for these settings (no simulation).
      lab.map_start(23, 13, false);
      $('map-progress').textContent = 'The lines are the linear model for these settings; simulate to colour the cells.';
    }
  }
  drawMap();
}

function drawMap() {
  const map = $('map-plot');
  lab.draw_map(map, sizeCanvas(map));
}

function mapWork() {
  if (!mapJob.running) return;
  // A few milliseconds at a time between frames: the page keeps its 60 frames a second.
  const p = JSON.parse(lab.map_work(6, () => performance.now()));
  $('map-progress').textContent = `Simulated ${p.done} of ${p.total} runs…`;
  if (p.done % 8 === 0 || !p.running) drawMap();
  if (p.running) { setTimeout(mapWork, 0); return; }
  mapJob.running = false;
  $('map-run').disabled = false;
  $('map-stop').disabled = true;
  const s = ((performance.now() - mapJob.started) / 1000).toFixed(1);
  $('map-progress').textContent = `Simulated all ${p.total} runs in ${s} s. Cells: the full simulation; lines: the linear model.`;
  $('stability-panel').dataset.mapDone = 'true';
}

// The estimator arena: four estimates of the hand's force beside the true one. Its own wasm
// module (web/pkg-extra) is loaded only when the panel first comes on screen, so the page's
// first load does not carry it; while the panel is on screen the page's loop hands it every
// control period's signals, and the curves are drawn.
let arena = null;            // the module's Arena, once loaded
let extraModule = null;      // the module's exports
let arenaLoading = null;     // the promise of the load, once started
let estimatorsVisible = false;
let arenaSettings = '';      // the settings the arena last followed
let identified = null;       // the last identification's hat errors
const mN = (x) => (x === null ? 'never' : fmt(1e3 * x, 3));
const ARENA_COLUMNS = [
  ['rms_error_nm', 'RMS error (mN·m)', mN, null],
  ['lag_63_s', 'lag to 63 % (ms)', mN, 'lag'],
  ['noise_rms_nm', 'noise at rest (mN·m)', mN, 'noise'],
  ['bias_nm', 'bias (mN·m)', mN, 'bias'],
  ['detection_delay_s', 'detected after (ms)', mN, 'detection'],
  ['peak_before_contact_nm', 'largest before contact (N·m)', (x) => fmt(x, 3), 'detection'],
];

function inlineBytes(id) {
  const holder = $(id); // the single-file page carries its wasm as base64
  if (!holder) return null;
  const bin = atob(holder.textContent.trim());
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

// A wasm module of this build, compiled: from the single file's base64, else fetched. A module
// of another build is refused.
async function compileWasm(inlineId, path) {
  const bytes = inlineBytes(inlineId);
  let module;
  if (bytes) module = await WebAssembly.compile(bytes);
  else {
    const url = new URL(path, document.baseURI);
    try { module = await WebAssembly.compileStreaming(fetch(url)); } catch (_) {
      // A host that serves .wasm without application/wasm: compile from the bytes instead.
      const r = await fetch(url);
      if (!r.ok) throw new Error(`the model ${url.pathname} could not be loaded (${r.status})`);
      module = await WebAssembly.compile(await r.arrayBuffer());
    }
  }
  const section = WebAssembly.Module.customSections(module, 'power-assist-build')[0];
  const built = section ? new TextDecoder().decode(section) : 'dev';
  if (built !== BUILD.label) {
    throw new Error(`this page (build ${BUILD.label}) and its model (build ${built}) come from different builds. Reload the page; if this stays, clear the site's data`);
  }
  return module;
}

// Loads the extra module (the Arm screen and the estimators) once; a failed load is tried
// again next time. `status` names the element that shows the progress.
function loadExtra(status, what) {
  $(status).textContent = `Loading ${what}…`;
  arenaLoading ??= (async () => {
    const glue = $('extra-glue-inline');
    const url = glue ? URL.createObjectURL(new Blob([glue.textContent], { type: 'text/javascript' }))
      : new URL(buildMeta.dataset.extraGlue, document.baseURI).href;
    const [m, module] = await Promise.all([import(url), compileWasm('extra-wasm-inline', buildMeta.dataset.extraWasm)]);
    await m.default({ module_or_path: module });
    m.set_chart_text_scale(chartTextScale());
    extraModule = m;
  })().catch((e) => { arenaLoading = null; throw e; });
  return arenaLoading.then(() => { $(status).textContent = ''; }, (e) => {
    $(status).textContent = `${what[0].toUpperCase()}${what.slice(1)} could not be loaded: ${e.message}.`;
    throw e;
  });
}

// The Arm screen's model, created when the screen first opens.
function ensureArm() {
  return loadExtra('arm-status', 'the arm').then(() => {
    if (armLab) return;
    armLab = new extraModule.ArmLab();
    window.__armLab = armLab; // for the end-to-end tests' measurements
    writeArmControls();
    $('arm-panel').dataset.loaded = 'true';
    redraw = 2;
  });
}

function loadArena() {
  loadExtra('arena-status', 'the estimators').then(() => {
    if (!arena) {
      arenaSettings = lab.settings_json();
      arena = new extraModule.Arena(arenaSettings);
      for (const box of document.querySelectorAll('[data-estimator]')) arena.set_shown(box.dataset.estimator, box.checked);
      for (const b of ['arena-run', 'ident-run', 'ident-drag']) $(b).disabled = false;
      $('estimators-panel').dataset.loaded = 'true';
    }
    lab.set_estimator_feed(true);
    wake(); // the run so far is handed over: draw it, even on a paused page
  }).catch(() => { /* the status says why */ });
}

// The arm's momentum observer, drawn on the joint plots while its switch is on.
let armArena = null;
let armDesign = '';
function setArmObserver(on) {
  if (!on) {
    armLab.set_estimator_feed(false);
    armArena = null;
    $('arm-estimators').dataset.loaded = 'false';
    for (const td of document.querySelectorAll('#arm-estimators-live td')) td.textContent = '–';
    redraw = 2;
    return;
  }
  loadExtra('arm-arena-status', 'the estimators').then(() => {
    if (!$('arm-observer').checked) return;
    armDesign = armLab.observer_design_json();
    armArena = new extraModule.ArmArena(armDesign);
    armLab.set_estimator_feed(true);
    $('arm-estimators').dataset.loaded = 'true';
  }).catch(() => { $('arm-observer').checked = false; });
}

function renderArmEstimators() {
  if (!armArena) return;
  const d = armLab.observer_design_json();
  if (d !== armDesign) {
    try { armArena.follow(d); armDesign = d; } catch (e) { showMessage(`Estimators: ${e.message}`); }
  }
  armArena.feed(armLab.take_signals(), armLab.plot_window()[0]);
  armLab.set_observer_curve(armArena.curve());
  if (frame % 15 !== 0) return;
  for (const j of JSON.parse(armArena.live_json()).joints) {
    const cells = document.querySelector(`[data-arm-joint="${j.joint}"]`).querySelectorAll('td');
    [j.true_now, j.eq6_now, j.momentum_now, j.eq6_rms_error, j.momentum_rms_error]
      .forEach((v, i) => { cells[i].textContent = v === null ? '–' : fmt(v, 3); });
  }
}

// Once loaded, the estimators follow the run even off screen (a drag made above the panel is
// there when the student scrolls down); only the drawing waits for the panel to show.
function renderEstimators(draw) {
  if (!arena || activeScene !== 'winch') return;
  const s = lab.settings_json();
  if (s !== arenaSettings) {
    try { arena.follow(s); arenaSettings = s; } catch (e) { showMessage(`Estimators: ${e.message}`); }
  }
  const [from, to] = lab.plot_window();
  arena.feed(lab.take_signals(), from);
  if (!estimatorsVisible) return;
  if (draw) {
    const c = $('estimators-plot');
    sizeCanvas(c);
    arena.draw(c, window.devicePixelRatio || 1, from, to);
  }
  if (frame % 15 !== 0) return;
  const live = JSON.parse(arena.live_json());
  for (const r of live.rows) {
    const cells = document.querySelector(`[data-estimator-row="${r.id}"]`).querySelectorAll('td');
    [r.now_n, r.rms_error_n, r.mean_error_n].forEach((v, i) => { cells[i].textContent = v === null ? '–' : fmt(v, 3); });
  }
  $('estimators-true').textContent = live.true_now_n === null ? '–' : fmt(live.true_now_n, 3);
}

function cell(tag, text, scope) {
  const c = document.createElement(tag);
  if (scope) c.scope = scope;
  c.textContent = text;
  return c;
}

function showArenaTable(t) {
  const cols = ARENA_COLUMNS.filter((c) => c[3] === null || t.applies[c[3]]);
  const head = document.createElement('tr');
  head.append(...['estimator', ...cols.map((c) => c[1])].map((h) => cell('th', h, 'col')));
  $('arena-table').tHead.replaceChildren(head);
  $('arena-table').tBodies[0].replaceChildren(...t.rows.map((r) => {
    const tr = document.createElement('tr');
    tr.dataset.id = r.id;
    tr.append(cell('th', r.name, 'row'), ...cols.map(([key, , show]) => cell('td', show(r[key]))));
    return tr;
  }));
  $('arena-caption').textContent = t.applies.detection
    ? `${t.title}: detection at ${t.threshold_nm} N·m (a crossing before contact would be a false alarm).`
    : `${t.title}, with your estimator settings and sensors.`;
  if (t.observation) lab.note_detectors(t.observation);
}

// `fromDrag`: the student's own run, where the assist law's share is the prediction to compare.
function showIdentification(r, fromDrag) {
  $('ident-table').tBodies[0].replaceChildren(...r.rows.map((row) => {
    const tr = document.createElement('tr');
    // Identified values are small (Ĵ is about 2e-4 kg·m²): significant digits, never rounded to 0.
    const share = row.share === null ? '–' : row.share.toPrecision(3);
    tr.append(cell('th', row.name, 'row'), ...[`${row.value.toPrecision(4)} ${row.unit}`, row.std.toPrecision(2), `${(100 * row.error).toFixed(2)} %`, share].map((v) => cell('td', v)));
    return tr;
  }));
  identified = r.hat_errors;
  // The detector takes hats within ±50 % of the rig (the Sensors sliders' range).
  const usable = Object.values(identified).every((e) => Math.abs(e) <= 0.5);
  $('ident-use').disabled = !usable;
  $('ident-table').classList.toggle('from-drag', fromDrag); // the law's share: a drag's column only
  $('ident-caption').textContent = fromDrag ? 'Identified from your run, against the rig as it is'
    : 'Identified against true (the rig without the extra weight)';
  const used = `${r.samples} samples of the record used${r.notes.length ? `; ${r.notes.join('; ')}` : ''}.`;
  $('ident-note').textContent = fromDrag
    ? `${used} While the assist law runs, the motor's current is the law's own output, αĴθ̈ + βF̂_bθ̇ + γF̂_c + δĝ: your hand supplied the rest. So a drag finds the law's share (last column), not the rig, and the standard error, which assumes the model fits, does not cover your hand. To identify the rig, the motor must drive the weight itself: use the excitation above.${usable ? '' : ' These values are too far from the rig for the detector (it takes hats within ±50 %), so "Use these hats" is off.'}`
    : `${used} Static friction cannot be identified this way: it acts only when the weight stands still.`;
}

function useIdentifiedHats() {
  const s = { ...JSON.parse(lab.settings_json()), ...identified, preset: 'custom' };
  try { lab.apply_settings(JSON.stringify(s)); } catch (e) { $('ident-note').textContent = `Refused: ${e.message}. These values are too far from the rig for the detector: identify the rig with the excitation above.`; return; }
  writeControls(s);
  persist();
  const pc = (x) => `${(100 * x).toFixed(2)} %`;
  $('ident-note').textContent = `The detector now uses the identified hats: Ĵ ${pc(s.hat_j)}, F̂_b ${pc(s.hat_fb)}, F̂_c ${pc(s.hat_fc)}, ĝ ${pc(s.hat_g)} off the truth (see Sensors). Drag the weight: the detected force and the feel follow them.`;
}

// The standard inputs and identification take a second or two: the button says so first.
function whileRunning(button, work) {
  button.disabled = true;
  const label = button.textContent;
  button.textContent = 'Running…';
  setTimeout(() => {
    try { work(); } finally { button.disabled = false; button.textContent = label; }
  }, 30);
}

function wireEstimators() {
  new IntersectionObserver((entries) => {
    estimatorsVisible = entries.some((e) => e.isIntersecting);
    // A paused page draws only when woken: the panel coming on screen is such a moment.
    if (estimatorsVisible) { loadArena(); wake(); }
  }).observe($('estimators-panel'));
  for (const box of document.querySelectorAll('[data-estimator]')) {
    box.addEventListener('change', () => arena?.set_shown(box.dataset.estimator, box.checked));
  }
  $('arena-run').addEventListener('click', () => whileRunning($('arena-run'), () => {
    try {
      showArenaTable(JSON.parse(extraModule.arena_table_json($('arena-scenario').value, lab.settings_json())));
      showMessage('');
    } catch (e) { showMessage(`Standard input refused: ${e.message}`); }
  }));
  $('ident-run').addEventListener('click', () => whileRunning($('ident-run'), () => {
    try { showIdentification(JSON.parse(extraModule.identify_json($('ident-waveform').value, lab.settings_json())), false); } catch (e) {
      $('ident-note').textContent = `Identification refused: ${e.message}`;
    }
  }));
  $('ident-drag').addEventListener('click', () => whileRunning($('ident-drag'), () => {
    try { showIdentification(JSON.parse(extraModule.identify_drag_json(lab.drag_record(), lab.settings_json())), true); } catch (e) {
      $('ident-note').textContent = `Identification from your run refused: ${e.message}. Drag the weight up and down for a few seconds first.`;
    }
  }));
  $('ident-use').addEventListener('click', useIdentifiedHats);
}

function wireStability() {
  const panel = $('stability-panel');
  new IntersectionObserver((entries) => {
    stabilityVisible = entries.some((e) => e.isIntersecting);
    if (stabilityVisible) scheduleStability();
  }).observe(panel);
  for (const m of document.querySelectorAll('[data-mirror]')) {
    m.addEventListener('input', () => {
      const main = $(m.dataset.mirror);
      main.value = m.value;
      main.dispatchEvent(new Event('input'));
    });
  }
  // A toggle: the Ĵ measured with the weight hung, used without it, and back to the exact one.
  $('jhat-with-weight').addEventListener('click', () => {
    const s = readControls();
    const before = JSON.parse(lab.stability_json()).alpha_limit;
    const on = $('jhat-with-weight').getAttribute('aria-pressed') !== 'true';
    s.preset = 'custom';
    s.hat_j = on ? Math.round(Lab.jhat_error_with_aux_weight() * 100) / 100 : 0; // the slider's 0.01 steps
    if (on) s.aux_weight = false;
    apply(s, 'Setting');
    $('jhat-with-weight').setAttribute('aria-pressed', String(on));
    const after = JSON.parse(lab.stability_json()).alpha_limit;
    const lim = (v) => (v === null || v === undefined ? 'never' : `from α = ${Number(v).toFixed(3)}`);
    $('jhat-note').textContent = on
      ? `The detector now takes the drum for ${Math.round(100 * s.hat_j)} % heavier than it is: unstable ${lim(after)} instead of ${lim(before)}. Press again for the exact Ĵ.`
      : `Back to the exact Ĵ: unstable ${lim(after)}.`;
  });
  $('map-run').addEventListener('click', () => {
    try { lab.map_start(23, 13, true); } catch (e) { showMessage(`Map refused: ${e.message}`); return; }
    delete panel.dataset.mapDone;
    mapJob.running = true;
    mapJob.started = performance.now();
    $('map-run').disabled = true;
    $('map-stop').disabled = false;
    mapWork();
  });
  $('map-stop').addEventListener('click', () => {
    mapJob.running = false;
    $('map-run').disabled = false;
    $('map-stop').disabled = true;
    $('map-progress').textContent = 'Stopped: the coloured cells are the runs done so far.';
  });
}

// Present mode's larger type reaches the charts too, whose canvases draw their own text: the
// root font's growth (22 px over 17 px) is the charts' text scale, in both modules.
const baseFontPx = parseFloat(getComputedStyle(document.documentElement).fontSize);
function chartTextScale() {
  const px = parseFloat(getComputedStyle(document.documentElement).fontSize);
  return Math.min(2, Math.max(1, px / baseFontPx || 1));
}
function applyTextScale() {
  const scale = chartTextScale();
  Lab.set_chart_text_scale(scale);
  extraModule?.set_chart_text_scale(scale);
  redraw = 2;
}

function wire() {
  const present = $('present-mode');
  present.addEventListener('change', () => {
    document.documentElement.classList.toggle('present', present.checked);
    applyTextScale();
  });
  for (const c of controls) {
    if (c.id === 'preset') continue;
    c.addEventListener('input', () => {
      const s = readControls();
      s.preset = 'custom';
      apply(s, 'Setting');
    });
  }
  $('preset').addEventListener('change', () => {
    const id = $('preset').value;
    if (id === 'custom') { apply(readControls(), 'Setting'); return; }
    try { lab.load_preset(id); showMessage(''); playing = true; } catch (e) { showMessage(`Preset refused: ${e.message}`); }
    writeControls(JSON.parse(lab.settings_json()));
    persist();
    updateReport();
  });
  $('play').addEventListener('click', () => { playing = true; });
  $('keys-help').addEventListener('click', () => $('keys-dialog').showModal());
  document.addEventListener('keydown', (ev) => {
    if (ev.target.closest('input, select, textarea, canvas') || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const act = {
      ' ': () => { playing = !playing; },
      s: () => $('step').click(),
      r: () => $('reset').click(),
      1: () => showScene('intro'),
      2: () => showScene('winch'),
      3: () => showScene('arm'),
      '?': () => $('keys-dialog').showModal(),
    }[ev.key.toLowerCase()];
    if (act) { ev.preventDefault(); act(); }
  });
  $('pause').addEventListener('click', () => { playing = false; });
  $('step').addEventListener('click', () => {
    playing = false;
    if (activeScene === 'arm') armLab?.advance(1 / 60); else lab.advance(1 / 60);
    render(true);
    updateReport();
  });
  $('reset').addEventListener('click', () => {
    if (activeScene === 'arm') { armLab?.reset(); } else {
      lab.reset();
      // A preset's protocol starts again from t = 0 and runs, as choosing the preset does
      // (the caption promises it); with reduced motion it waits for Play.
      if (JSON.parse(lab.preset_report()).state === 'running' && !reducedMotion) playing = true;
      updateReport();
    }
    render(true);
  });
  $('speed').addEventListener('change', () => { speed = Number($('speed').value); });
  $('export-csv').addEventListener('click', () => download('power-assist-run.csv', 'text/csv', `# ${buildLine()}\n${lab.csv()}`));
  $('export-json').addEventListener('click', () => {
    const s = { build: buildLine(), ...JSON.parse(lab.settings_json()) };
    download('power-assist-settings.json', 'application/json', JSON.stringify(s, null, 1));
  });
  $('import-json').addEventListener('change', async (ev) => {
    const f = ev.target.files[0];
    if (!f) return;
    const text = await f.text();
    // Cleared at once, whatever the file holds: the same file chosen again (mended) is a
    // change again.
    ev.target.value = '';
    let s;
    try { s = JSON.parse(text); } catch (e) { showMessage(`Imported file refused: not JSON (${e.message}). The last good settings are kept.`); return; }
    // An exported file names the build that wrote it; the settings are the rest.
    if (s && typeof s === 'object' && !Array.isArray(s)) delete s.build;
    apply(s, 'Imported file');
  });

  const winchCanvas = $('scene');
  winchCanvas.addEventListener('pointerdown', (ev) => {
    const r = winchCanvas.getBoundingClientRect();
    const x = ev.clientX - r.left, y = ev.clientY - r.top;
    if (!lab.grab_at(x, y)) return; // the model hit-tests, as it does for the arm
    dragging = true;
    winchCanvas.setPointerCapture(ev.pointerId);
    ev.preventDefault();
  });
  winchCanvas.addEventListener('pointermove', (ev) => {
    if (!dragging) return;
    const r = winchCanvas.getBoundingClientRect();
    lab.grab_at(ev.clientX - r.left, ev.clientY - r.top);
  });
  const letGo = () => { if (dragging) { dragging = false; lab.release(); } };
  winchCanvas.addEventListener('pointerup', letGo);
  winchCanvas.addEventListener('pointercancel', letGo);
  winchCanvas.addEventListener('keydown', (ev) => {
    const dir = ev.key === 'ArrowDown' ? 1 : ev.key === 'ArrowUp' ? -1 : 0;
    if (!dir) return;
    ev.preventDefault();
    if (dir !== keyDir) { keyDir = dir; lab.push_key(dir); }
  });
  winchCanvas.addEventListener('keyup', (ev) => {
    if (ev.key === 'ArrowDown' || ev.key === 'ArrowUp') { keyDir = 0; lab.release(); }
  });
  winchCanvas.addEventListener('blur', () => { if (keyDir) { keyDir = 0; lab.release(); } });
}

// The arm scene: its controls go through ArmLab.set_law, which refuses bad values by name.
const armControls = [...document.querySelectorAll('[data-arm]')];

function writeArmControls() {
  const s = JSON.parse(armLab.settings_json());
  for (const c of armControls) {
    const v = s[c.dataset.arm];
    if (c.type === 'checkbox') c.checked = Boolean(v); else c.value = String(v);
  }
  for (const o of document.querySelectorAll('#arm-panel output')) {
    const input = $(o.htmlFor.value);
    if (input) o.textContent = sliderText(input.value);
  }
  // As on the winch: what does nothing under the arm's law is disabled, with the reason.
  const virtual = s.law === 'virtual';
  for (const id of ['arm-alpha1', 'arm-alpha2', 'arm-delta1', 'arm-delta2', 'arm-beta', 'arm-gamma', 'arm-coupling']) $(id).disabled = !virtual;
  $('arm-gain').disabled = s.law !== 'gain';
  $('arm-law-note').textContent = {
    off: 'The motors are unpowered: no setting below acts (the arm falls).',
    gravity: 'The motors hold the real arm\'s weight only: the sliders below do nothing.',
    gain: 'Each joint multiplies its detected torque by G (eq. 14): the virtual arm\'s sliders do nothing.',
    virtual: 'The motors make the arm feel like the virtual one set below (eq. 18): G does nothing.',
  }[s.law];
}

function applyArm() {
  const s = {};
  for (const c of armControls) {
    const k = c.dataset.arm;
    s[k] = c.type === 'checkbox' ? c.checked : c.type === 'range' ? Number(c.value) : c.value;
  }
  try {
    armLab.apply_settings(JSON.stringify(s));
    showMessage('');
  } catch (e) {
    showMessage(`Arm setting refused: ${e.message}. The last good settings are kept.`);
  }
  writeArmControls();
}

// Guided lessons (the table is the web crate's): predict, do the task, see the observation from
// your own run, then the explanation. Progress and predictions stay in localStorage.
const PROGRESS = 'power-assist-lab.lessons';
let lessonList = [];
let currentLesson = null;

// The lesson record as stored, read through one validating reader: an object of lesson id to
// { done, prediction, observation }. Anything else (a record that is not an object, an entry
// for no lesson, a field of the wrong type) is dropped, named once in the page's message, and
// never thrown: a corrupted record once stopped the page from starting at all.
function progress() {
  let raw = null;
  try { raw = localStorage.getItem(PROGRESS); } catch (_) { return {}; }
  if (raw === null) return {};
  let stored;
  try { stored = JSON.parse(raw); } catch (_) { stored = undefined; }
  if (!stored || typeof stored !== 'object' || Array.isArray(stored)) {
    noteStorage('your lesson progress, which could not be read and starts afresh');
    return {};
  }
  const ids = new Set(lessonList.map((l) => l.id));
  const out = {};
  for (const [id, v] of Object.entries(stored)) {
    if (!ids.has(id) || !v || typeof v !== 'object' || Array.isArray(v)) {
      noteStorage(`the progress of lesson "${id}"`);
      continue;
    }
    const e = {};
    if (typeof v.done === 'boolean') e.done = v.done;
    else if (v.done !== undefined) noteStorage(`whether lesson "${id}" is done`);
    if (typeof v.prediction === 'string' || v.prediction === null) e.prediction = v.prediction;
    else if (v.prediction !== undefined) noteStorage(`your prediction for lesson "${id}"`);
    if (typeof v.observation === 'string') e.observation = v.observation;
    else if (v.observation !== undefined) noteStorage(`your result for lesson "${id}"`);
    out[id] = e;
  }
  return out;
}

function saveProgress(p) {
  try { localStorage.setItem(PROGRESS, JSON.stringify(p)); } catch (_) { /* private mode */ }
}

function renderLessonList() {
  const p = progress();
  $('lessons').replaceChildren(...lessonList.map((l) => {
    const li = document.createElement('li');
    li.dataset.lesson = l.id;
    li.dataset.done = String(Boolean(p[l.id]?.done));
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = `${p[l.id]?.done ? '✓ ' : ''}${l.title}`;
    b.addEventListener('click', () => openLesson(l));
    li.append(b);
    return li;
  }));
}

function el(tag, text, cls) {
  const e = document.createElement(tag);
  if (text) e.textContent = text;
  if (cls) e.className = cls;
  return e;
}

// The handle a lesson runs on, and its screen.
const lessonHandle = (l) => (l.screen === 'arm' ? armLab : lab);  // armLab null until the Arm loads

function openLesson(l) {
  currentLesson = { lesson: l, started: false };
  $('lessons-box').classList.add('in-lesson'); // one lesson at a time: the list folds away
  $('lessons-box').open = true;
  if (l.screen === 'arm' && activeScene !== 'arm') showScene('arm');
  if (l.screen !== 'arm' && activeScene === 'arm') showScene('winch');
  const panel = $('lesson-panel');
  const form = el('fieldset');
  form.append(el('legend', 'Your prediction'));
  l.choices.forEach((c, i) => {
    const label = el('label', '', 'switch');
    const r = document.createElement('input');
    r.type = 'radio';
    r.name = 'prediction';
    r.value = String(i);
    label.append(r, ` ${c}`);
    form.append(label);
  });
  const start = el('button', 'Start the task');
  start.type = 'button';
  start.id = 'lesson-start';
  start.disabled = true;
  form.addEventListener('change', () => { start.disabled = false; });
  start.addEventListener('click', () => startLesson(l));
  panel.replaceChildren(el('h2', l.title), el('p', l.question, 'question'), form, start);
  panel.scrollIntoView({ block: 'nearest' });
}

function startLesson(l) {
  if (l.screen === 'arm' && !armLab) { ensureArm().then(() => startLesson(l), () => { /* the status says why */ }); return; }
  const choice = document.querySelector('input[name=prediction]:checked');
  const p = progress();
  p[l.id] = { ...p[l.id], prediction: choice ? l.choices[Number(choice.value)] : null };
  saveProgress(p);
  try { lessonHandle(l).start_lesson(l.id); showMessage(''); } catch (e) { showMessage(`Lesson refused: ${e.message}`); return; }
  if (l.screen === 'arm') writeArmControls(); else { writeControls(JSON.parse(lab.settings_json())); persist(); }
  // An experiment's lesson is watched on the Lab, where its speed plot is.
  if (l.preset && activeScene !== 'winch') showScene('winch');
  $('lesson-task').textContent = l.screen === 'arm' ? '' : l.task;
  if (l.id === 'which-detector') $('arena-scenario').value = 'arm-collision'; // the input its task names
  playing = true;
  currentLesson = { lesson: l, started: true };
  $('lesson-panel').replaceChildren(el('h2', l.title), el('p', `You predicted: ${p[l.id].prediction}`, 'note'),
    el('p', l.task, 'task'), el('p', 'Not done yet.', 'lesson-status'));
  (l.screen === 'arm' ? $('arm-scene') : $('scene')).scrollIntoView({ block: 'nearest' });
}

function updateLesson() {
  if (!currentLesson?.started || !lessonHandle(currentLesson.lesson)) return;
  const r = JSON.parse(lessonHandle(currentLesson.lesson).lesson_progress());
  if (r.id !== currentLesson.lesson.id) return;
  const status = document.querySelector('#lesson-panel .lesson-status');
  if (!r.done) { if (status) status.textContent = 'Not done yet.'; return; }
  const l = currentLesson.lesson;
  const p = progress();
  p[l.id] = { ...p[l.id], done: true, observation: r.observation };
  saveProgress(p);
  currentLesson = null;
  const answer = l.choices[l.answer];
  const verdict = p[l.id].prediction === answer ? `You predicted it: ${answer}.` : `The answer: ${answer} (you predicted: ${p[l.id].prediction}).`;
  $('lesson-task').textContent = '';
  $('lesson-panel').replaceChildren(el('h2', `✓ ${l.title}`), el('p', r.observation, 'observation'),
    el('p', verdict, 'verdict'), el('p', l.explain), el('p', `${l.equation} · ${l.figure}`, 'note'),
    el('p', `Now try: ${l.now_try}`, 'note'));
  renderLessonList();
}

function wireLessons() {
  renderLessonList();
  $('all-lessons').addEventListener('click', () => {
    $('lessons-box').classList.remove('in-lesson');
    currentLesson = null;
    $('lesson-panel').replaceChildren();
    $('lesson-task').textContent = '';
  });
}

// Forgets what this browser saved and starts again with every default. Wired before anything
// that can fail, so that it is the way out of any start-up failure.
function resetAll() {
  try { for (const k of [STORE, PROGRESS, VISITED, BEFORE_LINK]) localStorage.removeItem(k); } catch (_) { /* private mode */ }
  location.href = location.pathname; // every default, no settings in the address
}
$('reset-all').addEventListener('click', () => {
  if (window.confirm('Reset every setting and forget which lessons are done?')) resetAll();
});

// A start that fails says so once, with the way out, instead of leaving live-looking controls.
function bootFailed(e) {
  const p = $('panic');
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = 'Reset all and start again';
  b.addEventListener('click', resetAll);
  // The model's own refusal (a wrong build, no WebAssembly) has already said why.
  if (p.hidden) p.replaceChildren(`The lab could not start: ${e.message}. `, b);
  else p.append(' ', b);
  p.hidden = false;
}

// Three screens in the PhET pattern: Intro (the winch with one idea at a time), Lab (the winch
// with everything) and Arm. Intro and Lab share the winch's model.
function showScene(name) {
  activeScene = name === 'arm' ? 'arm' : 'winch';
  document.body.dataset.screen = name;
  $('winch-panel').hidden = name === 'arm';
  $('arm-panel').hidden = name !== 'arm';
  if (name === 'arm') ensureArm().catch(() => { /* the status says why */ });
  for (const t of ['intro', 'winch', 'arm']) $(`tab-${t}`).setAttribute('aria-pressed', String(name === t));
  // The lessons go with the student: at the top of the shown screen's controls (after the
  // Intro's switches).
  // Open on the Intro or during a lesson; folded on the Lab and Arm, whose controls come first.
  $('lessons-box').open = name === 'intro' || $('lessons-box').classList.contains('in-lesson');
  if (name === 'intro') $('intro-switches').after($('lessons-box'));
  else $(name === 'arm' ? 'arm-controls' : 'controls').prepend($('lessons-box'));
  if (name === 'intro') writeIntro();
  last = null;
}

// The Intro's switches in plain words, each one term of eq. (16) at a value that feels right.
const INTRO_VALUES = { alpha: 0.7, beta: 0.8, gamma: 1, delta: 1 };
const introSwitches = [...document.querySelectorAll('[data-intro]')];

function writeIntro(s = JSON.parse(lab.settings_json())) {
  for (const c of document.querySelectorAll('[data-intro]')) {
    const k = c.dataset.intro;
    c.checked = s.law === 'variable' && s[`${k}_on`] && s[k] > 0;
  }
}

function wireIntro() {
  for (const c of introSwitches) {
    c.addEventListener('change', () => {
      const s = JSON.parse(lab.settings_json());
      const k = c.dataset.intro;
      s.law = 'variable';
      s.preset = 'custom';
      s[`${k}_on`] = c.checked;
      if (c.checked) s[k] = INTRO_VALUES[k];
      apply(s, 'Intro switch');
      writeIntro();
    });
  }
  $('tab-intro').addEventListener('click', () => showScene('intro'));
}

// The Arm screen's controls do nothing until its model has loaded (a moment after the screen
// first opens).
const withArm = (f) => (...args) => { if (armLab) f(...args); };

function wireArm() {
  for (const c of armControls) c.addEventListener('input', withArm(applyArm));
  $('arm-key-force').addEventListener('input', withArm(() => writeArmControls()));
  $('arm-preset').addEventListener('change', () => {
    if (!armLab) return;
    try { armLab.load_preset($('arm-preset').value); showMessage(''); playing = true; } catch (e) { showMessage(`Arm preset refused: ${e.message}`); }
    writeArmControls();
  });
  $('arm-reset').addEventListener('click', withArm(() => { armLab.reset(); renderArm(); }));
  $('arm-place-post').addEventListener('click', withArm(() => armLab.place_post()));
  $('arm-remove-post').addEventListener('click', withArm(() => armLab.remove_post()));
  $('arm-observer').addEventListener('change', withArm(() => setArmObserver($('arm-observer').checked)));
  $('tab-winch').addEventListener('click', () => showScene('winch'));
  wireIntro();
  $('tab-arm').addEventListener('click', () => showScene('arm'));
  const armCanvas = $('arm-scene');
  armCanvas.addEventListener('pointerdown', (ev) => {
    if (!armLab) return;
    const r = armCanvas.getBoundingClientRect();
    if (!armLab.grab_at(ev.clientX - r.left, ev.clientY - r.top)) return;
    armDragging = true;
    armCanvas.setPointerCapture(ev.pointerId);
    ev.preventDefault();
  });
  armCanvas.addEventListener('pointermove', (ev) => {
    if (!armDragging) return;
    const r = armCanvas.getBoundingClientRect();
    armLab.grab_at(ev.clientX - r.left, ev.clientY - r.top);
  });
  const letGo = () => { if (armDragging) { armDragging = false; armLab.release(); } };
  armCanvas.addEventListener('pointerup', letGo);
  armCanvas.addEventListener('pointercancel', letGo);
  const keyPush = () => {
    const dx = (armKeys.has('ArrowRight') ? 1 : 0) - (armKeys.has('ArrowLeft') ? 1 : 0);
    const dy = (armKeys.has('ArrowUp') ? 1 : 0) - (armKeys.has('ArrowDown') ? 1 : 0);
    if (dx === 0 && dy === 0) armLab.release(); else armLab.push_key(dx, dy, Number($('arm-key-force').value));
  };
  armCanvas.addEventListener('keydown', (ev) => {
    if (!ev.key.startsWith('Arrow') || !armLab) return;
    ev.preventDefault();
    if (!armKeys.has(ev.key)) { armKeys.add(ev.key); keyPush(); }
  });
  armCanvas.addEventListener('keyup', (ev) => { if (armKeys.delete(ev.key)) keyPush(); });
  armCanvas.addEventListener('blur', () => { if (armKeys.size) { armKeys.clear(); armLab.release(); } });
}

// Which build this page is: `cargo xtask dist` writes the label (version from Cargo.toml and the
// git commit) into the page and into a custom section of the wasm; a mismatch is refused.
const buildMeta = document.querySelector('meta[name="power-assist-build"]');
const BUILD = { label: buildMeta.content, date: buildMeta.dataset.date };

async function loadModel() {
  let module;
  try { module = await compileWasm('wasm-inline', buildMeta.dataset.wasm); } catch (e) {
    const text = `The page cannot run: ${e.message}.`;
    $('panic').textContent = text;
    $('panic').hidden = false;
    throw e;
  }
  await init({ module_or_path: module });
  $('build-label').textContent = BUILD.label === 'dev' ? 'Power Assist Lab, unbuilt sources'
    : `Power Assist Lab ${BUILD.label}${BUILD.date ? `, ${BUILD.date}` : ''}`;
}

// Offline after the first visit (served pages only: a file:// page is already on the disk).
function wireOffline() {
  const net = $('net-state');
  const showNet = () => { net.textContent = navigator.onLine ? '' : 'Offline: running from the copy saved on this device.'; };
  window.addEventListener('online', showNet);
  window.addEventListener('offline', showNet);
  showNet();
  if (!('serviceWorker' in navigator) || !location.protocol.startsWith('http') || BUILD.label === 'dev') return;
  // Reload only for the update the student asked for (a first visit's worker also takes
  // control, and that must not reload the page under the student's hand).
  let asked = false;
  const offerUpdate = (worker) => {
    const b = $('update-ready');
    b.hidden = false;
    b.onclick = () => { asked = true; worker.postMessage('take-over'); };
  };
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (asked) { asked = false; persist(); location.reload(); }
  });
  // A worker that has installed while another controls the page is a new build.
  const watch = (w) => {
    if (!w) return;
    const check = () => { if (w.state === 'installed' && navigator.serviceWorker.controller) offerUpdate(w); };
    check();
    w.addEventListener('statechange', check);
  };
  navigator.serviceWorker.register('sw.js').then((reg) => {
    watch(reg.waiting);
    watch(reg.installing);
    reg.addEventListener('updatefound', () => watch(reg.installing));
    // Ask the host for a newer build soon after the start (Chromium skips an update asked for
    // while the page is still loading), then every ten minutes while the page is open.
    const check = () => { if (navigator.onLine && navigator.serviceWorker.controller) reg.update().catch(() => { /* offline */ }); };
    setTimeout(check, 2000);
    setInterval(check, 600_000);
  }).catch((e) => { if (navigator.onLine) showMessage(`Offline use is not available here: ${e.message}`); });
}

// The build that produced an exported file, in its first line (CSV) or a "build" field (JSON).
const buildLine = () => `Power Assist Lab ${BUILD.label}`;

// A first visit starts on the Intro; a returning student or a shared link, on the Lab (read
// before boot() writes the settings into the address).
const VISITED = 'power-assist-lab.visited';
let firstVisit = !location.search;
try { firstVisit = firstVisit && !localStorage.getItem(VISITED); localStorage.setItem(VISITED, '1'); } catch (_) { /* private mode */ }
try {
  await loadModel();
  lessonList = JSON.parse(Lab.lessons_json()); // before boot: the readers check lesson ids
  boot();
  wire();
  wireStability();
  wireEstimators();
  wireArm();
  wireLessons();
  updateReport();
  showScene(firstVisit ? 'intro' : 'winch');
  reportStorage();
  requestAnimationFrame(tick);
  wireOffline();
  window.__lab = lab; // for the end-to-end tests' measurements
  document.body.dataset.ready = 'true';
} catch (e) {
  bootFailed(e);
}
