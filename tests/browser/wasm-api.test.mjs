// The page's wasm API fuzzed from node (issue 28): every exported method, called with wrong
// types, NaN, infinities and extremes. Each call returns or throws an Error with a message;
// none traps (a Rust panic is a WebAssembly.RuntimeError), and afterwards the handle still
// answers with finite numbers. Node has no canvas: there the drawing methods are fuzzed with
// everything that is not one (a plain object shaped like a canvas among them), and each must
// refuse it by name; the browser tests draw on real canvases, zero-sized ones and with ranges
// that overflow. The figures go to the test's output.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadWasm } from './harness.mjs';

const NUMBERS = [0, 0.5, 1, -1, 1.2, 60, 1e308, -1e308, Number.NaN, Infinity, -Infinity, Number.MIN_VALUE];
const STRINGS = ['', 'x', '{}', '[]', 'null', '{"alpha": 1e308}', 'fig7a', 'inertia', 'two-link', 'a'.repeat(10_000)];
const OTHERS = [undefined, null, true, {}, [], () => 1];
const ARGS = [...NUMBERS, ...STRINGS, ...OTHERS];

// Every number in a JSON text is finite (JSON has no NaN: a NaN would not parse at all).
function finiteJson(text) {
  const walk = (v) => (typeof v === 'number' ? Number.isFinite(v)
    : v && typeof v === 'object' ? Object.values(v).every(walk) : true);
  return walk(JSON.parse(text));
}

// Calls `fn` with each argument list; counts the calls, their refusals, and fails on a trap.
function fuzz(name, fn, argLists, counts) {
  for (const args of argLists) {
    counts.calls += 1;
    try {
      fn(...args);
    } catch (e) {
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `${name}(${args.map(String).join(', ')}) trapped: ${e}`);
      assert.ok(String(e?.message ?? e).length > 0, `${name}: an error without a message`);
      counts.refused += 1;
    }
  }
}

const one = ARGS.map((a) => [a]);
const two = ARGS.flatMap((a) => [[a, 0.5], [0.5, a]]);
const three = ARGS.flatMap((a) => [[a, 0, 1], [0, a, 1], [0, 1, a]]);

// Something shaped like a canvas that is not one, and argument lists for a drawing method of
// `canvases` canvas arguments then `numbers` numbers (a device pixel ratio, a time axis).
const FAKE_CANVAS = { width: 300, height: 150, getContext: () => null, getBoundingClientRect: () => ({ width: 300, height: 150 }) };
const drawing = (canvases, numbers) => [...ARGS, FAKE_CANVAS].flatMap((a) => [
  [...Array(canvases).fill(a), ...Array(numbers).fill(1)],
  [...Array(canvases).fill(FAKE_CANVAS), ...Array(numbers).fill(a)],
]);

// Fuzzes drawing methods, each of which must refuse every call (node has no canvas) and say
// what was wrong with its canvas or number; but for `skips`, the calls that draw nothing
// (the live plots take null for a plot the page does not show).
function fuzzDrawing(name, fn, argLists, counts, skips = () => false) {
  const before = counts.refused;
  fuzz(name, fn, argLists, counts);
  const expected = argLists.filter((a) => !skips(a)).length;
  assert.equal(counts.refused - before, expected, `${name} drew on something that is not a canvas`);
}

const nullish = (v) => v === null || v === undefined;

test('the winch module\'s API refuses what it cannot take and never traps', async () => {
  const m = await loadWasm('pkg');
  const counts = { calls: 0, refused: 0 };
  fuzz('new Lab', (s) => new m.Lab(s), one, counts);
  const lab = new m.Lab('');
  const calls = {
    apply_settings: one, load_preset: one, start_lesson: one, resume_lesson: one, advance: one, push_key: one,
    grab_at: two, set_estimator_feed: one, note_detectors: one,
  };
  for (const [name, lists] of Object.entries(calls)) {
    fuzz(`Lab.${name}`, (...a) => lab[name](...a), lists, counts);
    assert.ok(finiteJson(lab.readouts()), `after ${name}: ${lab.readouts()}`);
    assert.ok(finiteJson(lab.settings_json()), `after ${name}`);
  }
  fuzz('Lab.set_chart_text_scale', (s) => m.Lab.set_chart_text_scale(s), one, counts);
  fuzzDrawing('Lab.draw_scene', (...a) => lab.draw_scene(...a), drawing(1, 1), counts);
  fuzzDrawing('Lab.draw_plots', (...a) => lab.draw_plots(...a), drawing(4, 1), counts, (a) => a.slice(0, 4).every(nullish) && a[4] === 1);
  assert.ok(finiteJson(lab.readouts()), 'after drawing');
  // The handle still runs: a preset from the start, to its end.
  lab.apply_settings(new m.Lab('').settings_json());
  lab.load_preset('fig7a');
  for (let k = 0; k < 250; k += 1) lab.advance(1 / 60);
  assert.ok(finiteJson(lab.preset_report()));
  console.log(`wasm API (winch module): ${counts.calls} calls with wrong types and extremes, ${counts.refused} refused with a message, 0 traps`);
});

test('the on-demand module\'s API refuses what it cannot take and never traps', async () => {
  const m = await loadWasm('pkg-on-demand');
  const counts = { calls: 0, refused: 0 };
  const arm = new m.ArmLab();
  const calls = {
    apply_settings: one, load_preset: one, start_lesson: one, resume_lesson: one, advance: one, grab_at: two,
    push_key: three, recent_means: one, set_observer: one,
  };
  for (const [name, lists] of Object.entries(calls)) {
    fuzz(`ArmLab.${name}`, (...a) => arm[name](...a), lists, counts);
    assert.ok(finiteJson(arm.readouts()), `after ${name}: ${arm.readouts()}`);
    assert.ok(finiteJson(arm.observer_live_json()), `after ${name}: ${arm.observer_live_json()}`);
  }
  fuzzDrawing('ArmLab.draw_scene', (...a) => arm.draw_scene(...a), drawing(1, 1), counts);
  fuzzDrawing('ArmLab.draw_plots', (...a) => arm.draw_plots(...a), drawing(2, 1), counts);
  assert.ok(finiteJson(arm.readouts()), 'after drawing');
  fuzz('new Arena', (s) => new m.Arena(s), one, counts);
  const winch = await loadWasm('pkg');
  const arena = new m.Arena(new winch.Lab('').settings_json());
  fuzzDrawing('Arena.draw', (...a) => arena.draw(...a), [...drawing(1, 3), [FAKE_CANVAS, 1, -1e308, 1e308]], counts);
  fuzz('arena_table_json', (a, b) => m.arena_table_json(a, b), two, counts);
  fuzz('identify_json', (a, b) => m.identify_json(a, b), two, counts);
  // The stability lab's drawings take the page's settings first.
  const settings = new winch.Lab('').settings_json();
  const lab = new m.StabilityDrawing();
  fuzz('StabilityDrawing.map_start', (...a) => lab.map_start(settings, ...a), three, counts);
  for (const name of ['map_start', 'map_stale', 'draw_poles', 'draw_map']) {
    fuzz(`StabilityDrawing.${name}'s settings`, (a) => lab[name](a, 3, 2, false), one, counts);
  }
  fuzz('StabilityDrawing.map_work', (a) => lab.map_work(a, () => performance.now()), one, counts);
  fuzzDrawing('StabilityDrawing.draw_poles', (...a) => lab.draw_poles(settings, ...a), drawing(1, 1), counts);
  fuzzDrawing('StabilityDrawing.draw_map', (...a) => lab.draw_map(settings, ...a), drawing(1, 1), counts);
  lab.map_start(settings, 3, 2, true);
  assert.equal(lab.map_stale(settings), false, 'the handle still works after the fuzz');
  console.log(`wasm API (on-demand module): ${counts.calls} calls with wrong types and extremes, ${counts.refused} refused with a message, 0 traps`);
});
