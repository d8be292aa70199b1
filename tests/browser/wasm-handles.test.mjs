// The page's two wasm modules as shipped (web/pkg, web/pkg-on-demand), driven from node as the
// page drives them: bad input is refused with a message and leaves the run as it was; a preset
// gives the paper's Fig. 7(a) rates; a pull is detected and exported; the settings' revision
// follows every change; the estimators and identification run. (These were wasm-bindgen tests
// compiled for wasm32 a second time, in another profile than the page's; here they run on the
// very files the page loads.)
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { loadWasm, ROOT } from './harness.mjs';

let winch;
let extra;
before(async () => {
  winch = await loadWasm('pkg');
  extra = await loadWasm('pkg-on-demand');
});

/** The message of what `f` throws (it must throw an Error with one). */
function refusal(f) {
  try {
    f();
  } catch (e) {
    assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
    return e.message;
  }
  return assert.fail('not refused');
}

const reportValue = (lab, quantity) => JSON.parse(lab.preset_report()).rows.find((r) => r.quantity === quantity)?.live ?? Number.NaN;

// Fig. 7(a), paper: initial rate 61 rad/s², final velocity 28 rad/s; the native tests' 5 %
// reading tolerance (docs/reproduction.md).
const FIG7A_RATE_RAD_S2 = 61;
const FIG7A_VELOCITY_RAD_S = 28;

test('the Fig. 7(a) preset gives the paper\'s rates in wasm', () => {
  const lab = new winch.Lab('');
  lab.load_preset('fig7a');
  for (let k = 0; k < 250; k += 1) lab.advance(1 / 60);
  const rate = reportValue(lab, 'initial rate');
  assert.ok(Math.abs(rate - FIG7A_RATE_RAD_S2) < 0.05 * FIG7A_RATE_RAD_S2, `initial rate ${rate}`);
  const w = reportValue(lab, 'final velocity');
  assert.ok(Math.abs(w - FIG7A_VELOCITY_RAD_S) < 0.05 * FIG7A_VELOCITY_RAD_S, `final velocity ${w}`);
});

test('bad settings and bad calls are refused and change nothing', () => {
  const lab = new winch.Lab('');
  const before0 = lab.settings_json();
  const v = JSON.parse(before0);
  for (const alpha of [7, 'NaN', undefined]) {
    const s = { ...v, alpha };
    if (alpha === undefined) delete s.alpha;
    assert.match(refusal(() => lab.apply_settings(JSON.stringify(s))), /alpha/);
  }
  refusal(() => lab.apply_settings('not json'));
  assert.equal(lab.settings_json(), before0);
  refusal(() => new winch.Lab('{"alpha": 1}'));
  lab.advance(0.5);
  const t = lab.time_s();
  for (const dt of [Number.NaN, Infinity, -1]) assert.match(refusal(() => lab.advance(dt)), /^dt_s must be/);
  refusal(() => lab.grab_at(Number.NaN, 0));
  refusal(() => lab.push_key(0.5));
  refusal(() => lab.load_preset('fig99'));
  assert.equal(lab.time_s(), t);
  lab.advance(0.1);
  assert.ok(Number.isFinite(JSON.parse(lab.readouts()).velocity_rad_s));
});

// A number where the API takes text is refused by name. Found by the node fuzz of the API
// (wasm-api.test.mjs): the glue, given 0 for a text, read outside the module's memory and trapped.
test('a number, null or a flag for a text argument is refused by name', () => {
  assert.equal(refusal(() => new winch.Lab(0)), 'settings_json must be a string');
  const lab = new winch.Lab('');
  refusal(() => lab.load_preset(null));
  refusal(() => lab.apply_settings(true));
});

// Each module's texts come from the catalog the page hands it, which must be one.
test('a module takes its texts from the catalog it is given, and refuses what is not one', () => {
  const title = () => JSON.parse(winch.Lab.lessons_json())[0].title;
  assert.equal(title(), 'How can the motor feel your hand?', 'English, as the harness set it');
  assert.equal(refusal(() => winch.set_catalog(0)), 'catalog must be a string');
  assert.match(refusal(() => winch.set_catalog('["not", "a catalog"]')), /^catalog: line 1: expected '\{'/);
  assert.equal(title(), 'How can the motor feel your hand?', 'a refused catalog keeps the one in use');
  const english = JSON.parse(readFileSync(path.join(ROOT, 'web/i18n/en.json'), 'utf8'));
  const japanese = readFileSync(path.join(ROOT, 'web/i18n/ja.json'), 'utf8');
  winch.set_catalog(japanese);
  assert.equal(title(), JSON.parse(japanese)['lesson.feel-the-hand.title']);
  winch.set_catalog(JSON.stringify(english));
  assert.equal(title(), english['lesson.feel-the-hand.title']);
});

// The map's grid is refused as the number it was: taken as a u32, NaN arrived as 0 and the
// message said "got 0".
test('the map\'s grid is refused as given', () => {
  const settings = new winch.Lab('').settings_json();
  const map = new extra.StabilityDrawing();
  assert.match(refusal(() => map.map_start(settings, Number.NaN, 13, false)), /^alpha_steps must be a whole number in \[.*got NaN$/);
  assert.match(refusal(() => map.map_start(settings, 23, 2.5, false)), /got 2\.5$/);
  assert.equal(map.map_stale(settings), true, 'no map yet');
  map.map_start(settings, 23, 13, false);
  assert.equal(map.map_stale(settings), false);
  assert.equal(map.map_stale(JSON.stringify({ ...JSON.parse(settings), preset: 'custom', alpha: 0.9 })), false, 'α only moves the point');
  assert.equal(map.map_stale(JSON.stringify({ ...JSON.parse(settings), preset: 'custom', rolloff_hz: 15 })), true, 'other hardware: stale');
});

// The page's Web Workers run the map's cells with `map_cell_behaviour` and hand them to the
// drawing with `map_put`: the same map as the slices between frames, cell for cell.
test("cells a worker runs make the map the page's slices make", () => {
  const settings = new winch.Lab('').settings_json();
  const small = new extra.StabilityDrawing();
  small.map_start(settings, 3, 2, true);
  for (let i = 0; i < 10_000 && JSON.parse(small.map_work(1000, () => performance.now())).running; i += 1);
  const byWorker = new extra.StabilityDrawing();
  byWorker.map_start(settings, 3, 2, true);
  assert.equal(byWorker.map_cell_count(), 6);
  assert.equal(byWorker.map_done(), 0);
  const names = [];
  for (let k = 0; k < byWorker.map_cell_count(); k += 1) {
    const [a, b] = byWorker.map_point(k);
    const name = extra.map_cell_behaviour(settings, a, b);
    byWorker.map_put(k, name);
    names.push(name);
  }
  assert.equal(byWorker.map_done(), 6);
  assert.deepEqual(Array.from(byWorker.map_point(6)), [], 'past the last cell: none');
  assert.ok(names.every((n) => ['stable', 'rings', 'hunts', 'runs away'].includes(n)), names.join());
  const cells = (d) => Array.from({ length: 6 }, (_, k) => d.map_cell_name(k));
  assert.deepEqual(cells(byWorker), cells(small), 'the same map, cell for cell');
  assert.match(refusal(() => byWorker.map_put(6, 'stable')), /^cell must be below 6, got 6$/);
  assert.match(refusal(() => byWorker.map_put(0, 'wobbles')), /^behaviour must be one of/);
  assert.match(refusal(() => extra.map_cell_behaviour(settings, 9, 0)), /^alpha must be in/);
});

test('a pull on the weight is detected, and the CSV holds the run', () => {
  const lab = new winch.Lab('');
  // Grab the weight at its centre, then keep the pointer 1 cm below it (300 N/m: about 3 N,
  // 0.03 N m) for 1.5 s, through the page's own hit test and drag.
  const at = () => { const r = JSON.parse(lab.readouts()); return [r.weight_x, r.weight_y, r.px_per_m]; };
  const [x, y] = at();
  assert.equal(lab.grab_at(x, y), true, 'the pointer lands on the weight');
  assert.equal(new winch.Lab('').grab_at(x + 200, y), false, 'beside it, nothing');
  for (let k = 0; k < 90; k += 1) {
    const [wx, wy, pxPerM] = at();
    lab.grab_at(wx, wy + 0.01 * pxPerM);
    lab.advance(1 / 60);
  }
  const csv = lab.csv();
  const lines = csv.trimEnd().split('\n');
  assert.equal(lines[0], 't_s,theta_rad,omega_rad_s,omega_meas_rad_s,accel_meas_rad_s2,motor_torque_nm,manual_torque_nm,detected_manual_torque_nm');
  assert.equal(lines.length - 1, lab.recorded_samples());
  // Mean true and detected torque after the first second: the pointer's force is a sawtooth at
  // the 60 Hz frame rate, which the 10 Hz filter averages.
  const rows = lines.slice(1).map((l) => l.split(',').map(Number)).filter((r) => r[0] > 1);
  const mean = (i) => rows.reduce((a, r) => a + r[i], 0) / rows.length;
  const [tr, det] = [mean(6), mean(7)];
  assert.ok(tr > 2e-3, `the pull keeps the weight moving: true ${tr}`);
  // Once the filter has settled the detector follows within 10 % on average.
  assert.ok(Math.abs(det - tr) < 0.1 * tr, `detected ${det} vs true ${tr}`);
});

// The page reads the settings only when their revision changes: every way they change (applied,
// a preset, a lesson, a push that makes a preset custom) must change it, and a refused setting
// or a plain step must not.
test('every change of the settings changes their revision, and nothing else does', () => {
  const lab = new winch.Lab('');
  let seen = lab.settings_revision();
  const changed = (what, expected) => {
    const now = lab.settings_revision();
    assert.equal(now !== seen, expected, `${what}: revision ${seen} -> ${now}`);
    seen = now;
  };
  lab.advance(0.1);
  changed('a step', false);
  lab.apply_settings(JSON.stringify({ ...JSON.parse(lab.settings_json()), alpha: 0.3 }));
  changed('applied settings', true);
  refusal(() => lab.apply_settings('{"alpha": 9}'));
  changed('refused settings', false);
  lab.load_preset('fig7a');
  changed('a preset', true);
  lab.advance(0.1);
  lab.push_key(1);
  lab.advance(0.1);
  changed('a push during the preset\'s protocol', true);
  lab.start_lesson('which-detector');
  changed('a lesson', true);
});

test('the estimators refuse bad input by name and change nothing', () => {
  refusal(() => new extra.Arena('{}'));
  const lab = new winch.Lab('');
  const s = lab.settings_json();
  lab.set_estimator_feed(true);
  lab.advance(0.3);
  const rows = lab.take_signals();
  assert.ok(rows.length >= 10 * 100, `${rows.length} numbers fed`);
  const a = new extra.Arena(s);
  a.feed(rows, 0);
  const live = a.live_json();
  refusal(() => a.feed(new Float64Array(3).fill(1), 0));
  refusal(() => a.feed(new Float64Array(10).fill(Number.NaN), 0));
  refusal(() => a.set_shown('sensor', true));
  refusal(() => a.follow(JSON.stringify({ ...JSON.parse(s), dob_bandwidth_rad_s: 1e6 })));
  assert.equal(a.live_json(), live);
  refusal(() => extra.arena_table_json('nothing', s));
  refusal(() => extra.identify_json('square', s));
});

test('the standard input and identification run in wasm', () => {
  const s = new winch.Lab('').settings_json();
  const t = JSON.parse(extra.arena_table_json('fig7a', s));
  assert.equal(t.rows.length, 4);
  // docs/estimators.md: 5-17 ms for the four on Fig. 7(a)'s step.
  for (const r of t.rows) assert.ok(r.lag_63_s > 0.002 && r.lag_63_s < 0.03, JSON.stringify(r));
  const id = JSON.parse(extra.identify_json('chirp', s));
  for (const k of ['hat_j', 'hat_fb', 'hat_fc', 'hat_g']) assert.ok(Math.abs(id.hat_errors[k]) < 0.02, JSON.stringify(id));
});
