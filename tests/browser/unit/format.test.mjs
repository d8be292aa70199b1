// Unit tests of the page's pure formatting module (web/lib/format.js), in node: no browser.
import assert from 'node:assert/strict';
import './english.mjs'; // the page's English messages, as the page sets them
import test from 'node:test';
import fc from 'fast-check';
import { SEED } from './seed.mjs';
import { fixed, fmt, newtons, noteText, reportCells, sliderText, storageMessage, subscriptParts, summaryEntries, summaryText } from '../../../web/lib/format.js';

test('a slider reads in three significant digits, its zeros before the point kept', () => {
  // 300 once read as 3: a regex that ate trailing zeros also ate those of an integer.
  assert.equal(sliderText(300), '300');
  assert.equal(sliderText('0.50'), '0.5');
  assert.equal(sliderText(0.123456), '0.123');
  assert.equal(sliderText(1), '1');
  assert.equal(sliderText(2.5e-7), '2.5e-7');
});

test('the big force readouts keep their width: two decimals below 10 N, one above', () => {
  assert.equal(newtons(0.004), '0.00');
  assert.equal(newtons(-0.004), '0.00');
  assert.equal(newtons(1.234), '1.23');
  assert.equal(newtons(12.34), '12.3');
  assert.equal(newtons(Number.NaN), '—');
});

test('fixed never writes a negative zero', () => {
  // A velocity of −0.04 rad/s read "-0.0" on the Lab's readouts.
  assert.equal(fixed(-0.04, 1), '0.0');
  assert.equal(fixed(-0.004, 2), '0.00');
  assert.equal(fixed(-0.06, 1), '-0.1');
  assert.equal(fixed(2.345, 2), (2.345).toFixed(2));
  assert.equal(fixed(Number.NaN, 2), '—');
  fc.assert(fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.integer({ min: 0, max: 6 }), (x, d) => {
    const t = fixed(x, d);
    return !/^-[0.]+$/.test(t) && Math.abs(Number(t) - x) <= 0.5 * 10 ** -d + 1e-9 * Math.abs(x);
  }), { seed: SEED, numRuns: 2000 });
});

test('fmt gives significant digits in plain notation, a dash for what is not a number', () => {
  assert.equal(fmt(0.0001), '0');
  assert.equal(fmt(123456), '123000'); // three digits, not 1.23e+5
  assert.equal(fmt(0.012345), '0.0123');
  assert.equal(fmt(Number.POSITIVE_INFINITY), '—');
});

test('fmt never throws and never writes NaN for any number', () => {
  fc.assert(fc.property(fc.double(), fc.integer({ min: 1, max: 21 }), (x, d) => {
    const t = fmt(x, d);
    return typeof t === 'string' && !t.includes('NaN');
  }), { seed: SEED, numRuns: 2000 });
});

test('the storage message names at most five losses, each at most 121 characters', () => {
  assert.equal(storageMessage([]), '');
  const many = Array.from({ length: 9 }, (_, i) => `item ${i} ${'x'.repeat(200)}`);
  const m = storageMessage(many);
  assert.match(m, /and 4 more/);
  assert.ok(!m.includes('item 5'));
  assert.ok(m.length < 5 * 125 + 200, `${m.length} characters`);
  fc.assert(fc.property(fc.array(fc.string({ maxLength: 500 }), { maxLength: 50 }), (list) => {
    const text = storageMessage(list);
    return list.length === 0 ? text === '' : text.length <= 5 * 122 + 200;
  }), { seed: SEED });
});

test("a report row's cells: the paper's value with its unit, a calibration input marked", () => {
  const row = { id: 'fig7a.initial_rate', quantity: 'initial rate', unit: 'rad/s^2', paper: 61, live: 60.99, band: [60, 62], theory: null, role: 'input', note: null };
  assert.deepEqual(reportCells(row, 'done'), ['initial rate', '61.0 rad/s² (calibration)', '61.0 rad/s²', '60.0 to 62.0', '—']);
  assert.equal(reportCells({ ...row, live: null }, 'running')[2], 'running…');
  assert.equal(reportCells({ ...row, band: [1, 1] }, 'done')[3], '—');
});

test("a note's ASCII shorthand reads as symbols", () => {
  assert.equal(noteText('F_b_hat +- 2 %'), 'F_b̂ ± 2 %');
});

test('subscripts are typeset, never shown as underscores', () => {
  assert.deepEqual(subscriptParts('T_o/F_b'), [
    { text: 'T', sub: false }, { text: 'o', sub: true }, { text: '/F', sub: false }, { text: 'b', sub: true },
  ]);
  assert.deepEqual(subscriptParts('F̂_bθ̇ and T̂_mi'), [
    { text: 'F̂', sub: false }, { text: 'b', sub: true }, { text: 'θ̇ and T̂', sub: false }, { text: 'mi', sub: true },
  ]);
  assert.deepEqual(subscriptParts('no subscript'), [{ text: 'no subscript', sub: false }]);
  // The text reads the same with the subscripts put back, whatever it holds.
  fc.assert(fc.property(fc.string(), (t) => {
    const back = subscriptParts(t).map((p) => (p.sub ? `_${p.text}` : p.text)).join('');
    return back === t;
  }), { seed: SEED, numRuns: 2000 });
});

test('the summary lists each lesson the student predicted or did, in order, with the answer once done', () => {
  const lessons = [
    { id: 'a', title: 'A', choices: ['x', 'y'], answer: 1 },
    { id: 'b', title: 'B', choices: ['p', 'q'], answer: 0 },
    { id: 'c', title: 'C', choices: ['m', 'n'], answer: 0 },
  ];
  const progress = { c: { prediction: 'n' }, a: { done: true, prediction: 'y', observation: 'You pulled 0.20 m.' } };
  const e = summaryEntries(lessons, progress);
  assert.deepEqual(e.map((x) => x.title), ['A', 'C'], 'B was never opened');
  assert.deepEqual(e[0], { title: 'A', prediction: 'y', answer: 'y', observation: 'You pulled 0.20 m.' });
  assert.equal(e[1].observation, null);
  const t = summaryText(e, 3);
  assert.match(t, /1 of 3 lessons done/);
  assert.match(t, /My run: You pulled 0\.20 m\.\n {2}The answer: y \(as I predicted\)/);
  assert.match(t, /C\n {2}I predicted: n\n {2}not done yet/);
  // A preset's observation begins "Your run:" already: not said twice.
  const preset = summaryText([{ title: 'P', prediction: 'a', answer: 'a', observation: 'Your run: 57.5 rad/s².' }], 1);
  assert.match(preset, /\n {2}Your run: 57\.5/);
  assert.ok(!/My run: Your run/.test(preset), preset);
  // The record handed in says whose it is, when it was saved and which build made it.
  const signed = summaryText(e, 3, { name: 'A. Student', saved: '20 Dec 2026, 22:40', build: 'Power Assist Lab 0.1.0+abc' });
  assert.match(signed, /^Power Assist Lab: my results \(1 of 3 lessons done\)\nName: A\. Student\nSaved: 20 Dec 2026, 22:40\nBuild: Power Assist Lab 0\.1\.0\+abc\n\n/);
  assert.ok(!/Name:/.test(t), 'no name line without a name');
  // A record named like an Object property is not a lesson's.
  assert.deepEqual(summaryEntries([{ id: 'toString', title: 'T', choices: ['a'], answer: 0 }], {}), []);
});
