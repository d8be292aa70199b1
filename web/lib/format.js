// @ts-check
// Numbers and messages as the page writes them. Pure: no DOM, no model (unit-tested from node).
import { t } from './messages.js';

/**
 * A slider's value in three significant digits without trailing zeros after the point
 * (300 stays 300, 0.50 reads 0.5; a regex that also ate the zeros of 300 read it as 3).
 * @param {string | number} value
 */
export function sliderText(value) {
  const p = Number(value).toPrecision(3);
  const plain = p.includes('e') ? String(Number(p)) : p;
  return plain.includes('.') ? plain.replace(/0+$/, '').replace(/\.$/, '') : plain;
}

/**
 * A force at the hand for the big readouts: two decimals below 10 N, one above, so that the
 * text keeps its width.
 * @param {number} f
 */
export function newtons(f) {
  if (!Number.isFinite(f)) return '—';
  const a = Math.abs(f);
  return a < 0.005 ? '0.00' : f.toFixed(a < 10 ? 2 : 1);
}

/**
 * `decimals` decimals, never a negative zero (a velocity of −0.04 rad/s read "-0.0").
 * @param {number} x
 * @param {number} decimals
 */
export function fixed(x, decimals) {
  if (!Number.isFinite(x)) return '—';
  const p = x.toFixed(decimals);
  return /^-[0.]+$/.test(p) ? p.slice(1) : p;
}

/**
 * `digits` significant digits, plain notation; 0 below 5e-4, a dash for what is not a number.
 * @param {number} x
 * @param {number} [digits]
 */
export function fmt(x, digits = 3) {
  if (!Number.isFinite(x)) return '—';
  if (Math.abs(x) < 5e-4) return '0';
  const p = x.toPrecision(digits);
  return p.includes('e') ? String(Number(p)) : p;
}

/** An α the loop reaches, or that it stays stable up to 2. @param {number | null | undefined} v */
export const fmt3 = (v) => (v === null || v === undefined ? t('format.stable-to-2') : Number(v).toPrecision(3));

/** Seconds or N·m shown in thousandths, or "never". @param {number | null} x */
export const milli = (x) => (x === null ? t('format.never') : fmt(1e3 * x, 3));

/** A value of a table cell, or a dash. @param {number | null} v */
export const cellNumber = (v) => (v === null ? '–' : fmt(v, 3));

/**
 * What the validating readers dropped from this browser's stored state, in one sentence: at
 * most five named, each cut at 120 characters (a record of junk once made a message of
 * megabytes); empty when nothing was dropped.
 * @param {Iterable<string>} dropped
 */
export function storageMessage(dropped) {
  const all = [...dropped].map((w) => (w.length > 120 ? `${w.slice(0, 120)}…` : w));
  if (all.length === 0) return '';
  const named = all.length > 5 ? [...all.slice(0, 5), t('format.and-more', { n: all.length - 5 })] : all;
  return `${t('format.storage-dropped', { list: named.join(t('format.semicolon')) })} `;
}

/** The report's caption for each state of the preset's run. */
export const REPORT_CAPTION = {
  /** @param {string} title */
  running: (title) => t('report.running', { title }),
  /** @param {string} title */
  done: (title) => t('report.done', { title }),
  /** @param {string} title */
  last: (title) => t('report.last', { title }),
  /** @param {string} title */
  free: (title) => (title ? t('report.free-titled', { title }) : t('report.free')),
};

/**
 * One row of the report's table as its five cells' text: quantity, paper, live, band, theory.
 * @param {import('../boundary.js').ReportRow} r
 * @param {import('../boundary.js').Report['state']} state
 * @returns {string[]}
 */
export function reportCells(r, state) {
  const unit = r.unit === '1' ? '' : ` ${r.unit.replace('^2', '²')}`;
  const band = r.band && r.band[1] > r.band[0] ? t('report.band', { lo: fmt(r.band[0], 3), hi: fmt(r.band[1], 3) }) : '—';
  const paper = r.paper === null ? '—' : `${fmt(r.paper, 3)}${unit}${r.role === 'input' ? t('report.calibration') : ''}`;
  const live = r.live === null && state === 'running' ? t('report.running-cell') : r.live;
  return [r.quantity, paper, live, band, r.theory]
    .map((v) => (typeof v === 'string' ? v : v === null ? '—' : `${fmt(v, 3)}${unit}`));
}

/**
 * A text with the model's ASCII subscripts (T_o, F̂_b, ω_c) as parts to typeset: plain text,
 * and the subscripts (one to three letters or digits after an underscore) marked `sub`.
 * @param {string} text
 * @returns {{ text: string, sub: boolean }[]}
 */
export function subscriptParts(text) {
  /** @type {{ text: string, sub: boolean }[]} */
  const parts = [];
  let at = 0;
  for (const m of text.matchAll(/_([A-Za-z0-9]{1,3})/g)) {
    const i = m.index ?? 0;
    if (i === 0) continue; // a subscript belongs to a symbol before it
    if (i > at) parts.push({ text: text.slice(at, i), sub: false });
    parts.push({ text: m[1], sub: true });
    at = i + m[0].length;
  }
  if (at < text.length) parts.push({ text: text.slice(at), sub: false });
  return parts;
}

/**
 * A report note as a reader sees it: the CLI's ASCII shorthand (F_b_hat, +-) as the symbols.
 * @param {string} note
 */
export const noteText = (note) => note.replaceAll('_hat', '̂').replaceAll('+-', '±');

/**
 * @typedef {object} SummaryEntry
 * @property {string} title
 * @property {string | null} prediction what the student predicted, or null
 * @property {string} answer
 * @property {string | null} observation the student's own result, or null before Check
 */

/**
 * The student's results, lesson by lesson in the lessons' order: each lesson with a
 * prediction or a result (a lesson never opened is left out).
 * @param {{ title: string, choices: string[], answer: number, id: string }[]} lessons
 * @param {Record<string, { done?: boolean, prediction?: string | null, observation?: string }>} progress
 * @returns {SummaryEntry[]}
 */
export function summaryEntries(lessons, progress) {
  return lessons.flatMap((l) => {
    const p = Object.hasOwn(progress, l.id) ? progress[l.id] : undefined;
    if (!p || (!p.done && !p.prediction)) return [];
    return [{
      title: l.title,
      prediction: p.prediction ?? null,
      answer: l.choices[l.answer] ?? '',
      observation: p.done && p.observation ? p.observation : null,
    }];
  });
}

/**
 * A result under a heading, without saying it twice (an observation of a preset already
 * begins "Your run:", which read "Your run: Your run:").
 * @param {string} observation
 * @param {string} heading
 */
export function runText(observation, heading) {
  // (The model's observations are still English in every language: their heading too.)
  const headed = observation.startsWith(t('format.your-run')) || /^Your run\b/.test(observation);
  return headed ? observation : t('format.headed', { heading, text: observation });
}

/**
 * The results as plain text, to save or hand in.
 * @param {SummaryEntry[]} entries
 * @param {number} total how many lessons there are
 * @param {{ name?: string, saved?: string, build?: string }} [about] the student's name, when it
 *   was saved and the page's build, each written when given
 */
export function summaryText(entries, total, about = {}) {
  const done = entries.filter((e) => e.observation !== null).length;
  const lines = [t('summary.heading', { done, total })];
  // Who, when and which build: a record handed in says whose it is and what produced it.
  if (about.name) lines.push(t('summary.name', { name: about.name }));
  if (about.saved) lines.push(t('summary.saved', { saved: about.saved }));
  if (about.build) lines.push(t('summary.build', { build: about.build }));
  lines.push('');
  for (const e of entries) {
    lines.push(e.title, `  ${t('summary.predicted', { prediction: e.prediction ?? t('summary.nothing') })}`);
    if (e.observation === null) lines.push(`  ${t('summary.not-done')}`);
    else lines.push(`  ${runText(e.observation, t('summary.my-run'))}`, `  ${t('summary.answer', { answer: e.answer })}${e.prediction === e.answer ? t('summary.as-predicted') : ''}`);
    lines.push('');
  }
  return lines.join('\n');
}
