// Unit and property tests of the record a student hands in (web/lib/progress.js), in node.
import assert from 'node:assert/strict';
import './english.mjs'; // the page's English messages, as the page sets them
import test from 'node:test';
import fc from 'fast-check';
import { SEED } from './seed.mjs';
import { PROGRESS_KIND, progressFile, readProgressFile, taskTime } from '../../../web/lib/progress.js';

const LESSONS = [
  { id: 'inertia', title: 'Inertia α', choices: ['Twice as fast', 'The same', 'Half as fast'], answer: 0 },
  { id: 'hunting', title: 'Why α near 1 hunts', choices: ['Settles', 'Rings', 'Stops'], answer: 1 },
];

test('the progress file carries the name, build, date, and per lesson the prediction, the numbers and the time on task', () => {
  const progress = {
    inertia: { done: true, prediction: 'The same', observation: 'initial rate 110 rad/s²', value: 109.7, baseline: 61.0, unit: 'rad/s²', started_at: 1, task_s: 42.4 },
    hunting: { prediction: 'Rings', started_at: 5 },
  };
  const f = progressFile(LESSONS, progress, { name: 'Aiko', build: '0.1.0+abc', saved: new Date('2026-12-21T10:00:00Z') });
  assert.equal(f.kind, PROGRESS_KIND);
  assert.deepEqual([f.name, f.build, f.saved, f.done, f.total], ['Aiko', '0.1.0+abc', '2026-12-21T10:00:00.000Z', 1, 2]);
  assert.deepEqual(f.lessons[0], { id: 'inertia', title: 'Inertia α', done: true, prediction: 'The same', answer: 'Twice as fast',
    observation: 'initial rate 110 rad/s²', value: 109.7, baseline: 61.0, unit: 'rad/s²', task_s: 42.4 });
  // A task not done has no result and no time, whatever was started.
  // A lesson not done keeps its answer out of the file (it would be the answer key).
  assert.deepEqual(f.lessons[1], { id: 'hunting', title: 'Why α near 1 hunts', done: false, prediction: 'Rings', answer: '',
    observation: null, value: null, baseline: null, unit: null, task_s: null });
  // What the page writes, a teacher's page reads back unchanged.
  assert.deepEqual(readProgressFile(JSON.stringify(f, null, 1)), { file: f });
});

test('a file that is not a progress file is refused with a reason, never thrown', () => {
  assert.match(readProgressFile('{').error, /not JSON/);
  assert.match(readProgressFile('{"kind":"x"}').error, /not a Power Assist Lab progress file/);
  assert.match(readProgressFile(JSON.stringify({ kind: PROGRESS_KIND, version: 2 })).error, /version 2/);
  const f = progressFile(LESSONS, {}, { name: '', build: 'b', saved: new Date(0) });
  f.lessons[1].value = 'lots';
  assert.match(readProgressFile(JSON.stringify(f)).error, /lesson 2 of the file/);
  fc.assert(fc.property(fc.oneof(fc.json(), fc.string()), (text) => {
    const r = readProgressFile(text);
    return ('error' in r && typeof r.error === 'string') || ('file' in r && Array.isArray(r.file.lessons));
  }), { seed: SEED, numRuns: 2000 });
});

test('a time on task reads in seconds, then minutes', () => {
  assert.equal(taskTime(42.4), '42 s');
  assert.equal(taskTime(185), '3 min 5 s');
  assert.equal(taskTime(-3), '0 s');
});
