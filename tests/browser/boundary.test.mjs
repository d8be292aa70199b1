// The seam between the page and its wasm modules: every JSON shape web/boundary.js declares
// (its @typedef blocks) checked against what the Rust writes, from node. A field the Rust
// renames, adds or drops fails here, not on a student's screen. Settings are declared as the
// fields the page reads by name (a subset); every other shape is declared whole.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { loadWasm, ROOT } from './harness.mjs';

/** The @typedef blocks of boundary.js: name -> { property: type text }. */
function declaredShapes() {
  const text = readFileSync(path.join(ROOT, 'web/boundary.js'), 'utf8');
  const shapes = {};
  for (const block of text.split('/**').slice(1)) {
    const body = block.split('*/')[0];
    const name = body.match(/@typedef \{object\} (\w+)/)?.[1];
    if (!name) continue;
    shapes[name] = {};
    for (const m of body.matchAll(/@property \{(.+?)\} (\w+)/g)) shapes[name][m[2]] = m[1];
  }
  return shapes;
}

const SHAPES = declaredShapes();
const PARTIAL = new Set(['Settings']);

/** Whether `v` has the declared type `t` (the subset of JSDoc types boundary.js uses). */
function hasType(v, t, where) {
  const alternatives = t.split('|').map((s) => s.trim());
  return alternatives.some((a) => {
    if (a === 'null') return v === null;
    if (a === 'number' || a === 'string' || a === 'boolean') return typeof v === a;
    if (a === 'true' || a === 'false') return v === (a === 'true');
    if (/^'.*'$/.test(a)) return v === a.slice(1, -1);
    if (a === '[number, number]') return Array.isArray(v) && v.length === 2 && v.every((x) => typeof x === 'number');
    if (a.endsWith('[]')) return Array.isArray(v) && v.every((x) => hasType(x, a.slice(0, -2).replace(/^\((.*)\)$/, '$1'), where));
    if (a.startsWith('Record<string, ')) return v !== null && typeof v === 'object' && !Array.isArray(v);
    if (a.startsWith('(Record<string')) return v !== null && typeof v === 'object';
    if (SHAPES[a]) { check(v, a, where); return true; }
    throw new Error(`${where}: boundary.test.mjs cannot read the type ${a}`);
  });
}

/** Fails unless `v` is the declared shape `name`: every declared field of its type, none more. */
function check(v, name, where = name) {
  const shape = SHAPES[name];
  assert.ok(shape, `boundary.js declares no ${name}`);
  assert.ok(v && typeof v === 'object', `${where}: not an object`);
  for (const [k, t] of Object.entries(shape)) {
    assert.ok(k in v, `${where}: the Rust writes no "${k}" (boundary.js declares it ${t})`);
    assert.ok(hasType(v[k], t, `${where}.${k}`), `${where}.${k} = ${JSON.stringify(v[k])} is not ${t}`);
  }
  if (!PARTIAL.has(name)) {
    const extra = Object.keys(v).filter((k) => !(k in shape));
    assert.deepEqual(extra, [], `${where}: the Rust writes fields boundary.js does not declare`);
  }
}

test('every JSON shape the page reads is declared once, as the Rust writes it', async () => {
  const m = await loadWasm('pkg');
  const x = await loadWasm('pkg-on-demand');
  const lab = new m.Lab('');
  check(JSON.parse(lab.settings_json()), 'Settings');
  for (const p of JSON.parse(m.Lab.presets_json())) check(p, 'Preset');
  for (const l of JSON.parse(m.Lab.lessons_json())) check(l, 'Lesson', `lesson ${l.id}`);
  lab.start_lesson('which-detector');
  check(JSON.parse(lab.lesson_progress()), 'LessonProgress');
  check(JSON.parse(lab.lesson_result()), 'LessonProgress');
  lab.load_preset('fig7a');
  for (let k = 0; k < 60; k += 1) lab.advance(1 / 60);
  check(JSON.parse(lab.readouts()), 'Readouts');
  lab.set_probes('hand detected');
  check(JSON.parse(lab.diagram_json()), 'Diagram');
  assert.equal(lab.probe_values().length, JSON.parse(lab.diagram_json()).probes.length, 'a value for every probe');
  for (const law of ['gain-current', 'gain-voltage']) {
    lab.apply_settings(JSON.stringify({ ...JSON.parse(lab.settings_json()), preset: 'custom', law }));
    check(JSON.parse(lab.diagram_json()), 'Diagram', `diagram under ${law}`);
  }
  lab.load_preset('fig7a');
  for (let k = 0; k < 60; k += 1) lab.advance(1 / 60);
  check(JSON.parse(lab.preset_report()), 'Report');
  const settings = lab.settings_json();
  for (const alpha of [0, 0.95, 1.2]) {
    lab.apply_settings(JSON.stringify({ ...JSON.parse(settings), preset: 'custom', law: 'variable', alpha }));
    const st = JSON.parse(lab.stability_json());
    check(st, st.ok ? 'StabilityNumbers' : 'StabilityRefused', `stability at alpha ${alpha}`);
  }
  // Settings the linear picture does not take give the refusal's shape: ideal sensors have no
  // filter to lose its damping.
  lab.apply_settings(JSON.stringify({ ...JSON.parse(settings), preset: 'custom', law: 'variable', ideal_sensors: true }));
  const refused = JSON.parse(lab.stability_json());
  assert.equal(refused.ok, false, 'ideal sensors have no linear picture');
  check(refused, 'StabilityRefused');
  lab.apply_settings(settings);
  const map = new x.StabilityDrawing();
  map.map_start(settings, 3, 2, true);
  check(JSON.parse(map.map_work(5, () => performance.now())), 'MapProgress');

  const arm = new x.ArmLab();
  arm.advance(0.1);
  check(JSON.parse(arm.readouts()), 'ArmReadouts');
  const arena = new x.Arena(settings);
  lab.set_estimator_feed(true);
  lab.advance(0.2);
  arena.feed(lab.take_signals(), lab.plot_window()[0]);
  check(JSON.parse(arena.live_json()), 'ArenaLive');
  arm.set_observer(true);
  arm.advance(0.2);
  check(JSON.parse(arm.observer_live_json()), 'ArmObserverLive');
  for (const scenario of ['fig7a', 'arm-collision']) check(JSON.parse(x.arena_table_json(scenario, settings)), 'ArenaTable', scenario);
  check(JSON.parse(x.identify_json('multisine', settings)), 'Identification');
  const lessons = JSON.parse(m.Lab.lessons_json());
  // A lesson's standard input is one of the Estimators panel's (the page selects it).
  for (const l of lessons.filter((q) => q.standard_input)) {
    assert.doesNotThrow(() => x.arena_table_json(l.standard_input, settings), `lesson ${l.id}'s standard input`);
  }
});
