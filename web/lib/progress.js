// @ts-check
// The record a student hands in: the lessons' progress as one JSON file (name, build, date,
// and per lesson the prediction, what the run measured beside its baseline, and the time on
// the task), and the reader a teacher's page opens such a file with. Pure: no DOM, no storage.
import { errorText, t } from './messages.js';
import { isRecord } from './stored.js';

/** What a progress file says it is (its `kind`), and the version of its shape. */
export const PROGRESS_KIND = 'power-assist-lab progress';
export const PROGRESS_VERSION = 1;

/**
 * @typedef {object} ProgressEntry
 * @property {string} id
 * @property {string} title
 * @property {boolean} done
 * @property {string | null} prediction
 * @property {string} answer
 * @property {string | null} observation what the student's run showed, in words
 * @property {number | null} value the run's number
 * @property {number | null} baseline the baseline's number, from the same hand
 * @property {string | null} unit
 * @property {number | null} task_s seconds from starting the task to the Check that passed
 */

/**
 * @typedef {object} ProgressFile
 * @property {string} kind
 * @property {number} version
 * @property {string} name
 * @property {string} build
 * @property {string} saved ISO 8601
 * @property {number} done
 * @property {number} total
 * @property {ProgressEntry[]} lessons
 */

/**
 * The file for the lessons in teaching order, from the stored progress.
 * @param {{ id: string, title: string, choices: string[], answer: number }[]} lessons
 * @param {import('./stored.js').Progress} progress
 * @param {{ name: string, build: string, saved: Date }} about
 * @returns {ProgressFile}
 */
export function progressFile(lessons, progress, about) {
  const entries = lessons.map((l) => {
    const r = progress[l.id] ?? {};
    return {
      id: l.id,
      title: l.title,
      done: r.done === true,
      prediction: r.prediction ?? null,
      // The answer of a lesson not done stays out: the file would be the answer key.
      answer: r.done === true ? l.choices[l.answer] ?? '' : '',
      observation: r.done ? r.observation ?? null : null,
      value: r.done ? r.value ?? null : null,
      baseline: r.done ? r.baseline ?? null : null,
      unit: r.done ? r.unit ?? null : null,
      task_s: r.done ? r.task_s ?? null : null,
    };
  });
  return {
    kind: PROGRESS_KIND,
    version: PROGRESS_VERSION,
    name: about.name,
    build: about.build,
    saved: about.saved.toISOString(),
    done: entries.filter((e) => e.done).length,
    total: lessons.length,
    lessons: entries,
  };
}

/** @param {unknown} v */
const textOrNull = (v) => typeof v === 'string' || v === null;
/** @param {unknown} v */
const numberOrNull = (v) => v === null || (typeof v === 'number' && Number.isFinite(v));

/**
 * A progress file a teacher opens: the file, or why it is refused (never a throw).
 * @param {string} text
 * @returns {{ file: ProgressFile } | { error: string }}
 */
export function readProgressFile(text) {
  let f;
  try { f = JSON.parse(text.replace(/^\uFEFF/, '')); } catch (e) {
    return { error: t('stored.not-json', { reason: errorText(e) }) };
  }
  if (!isRecord(f) || f.kind !== PROGRESS_KIND) return { error: t('progress.not-a-file') };
  if (f.version !== PROGRESS_VERSION) return { error: t('progress.version', { version: JSON.stringify(f.version), reads: PROGRESS_VERSION }) };
  if (typeof f.name !== 'string' || typeof f.build !== 'string' || typeof f.saved !== 'string') return { error: t('progress.no-name-build-date') };
  if (!Array.isArray(f.lessons)) return { error: t('progress.no-lessons') };
  /** @type {ProgressEntry[]} */
  const lessons = [];
  for (const [i, e] of f.lessons.entries()) {
    const ok = isRecord(e) && typeof e.id === 'string' && typeof e.title === 'string' && typeof e.done === 'boolean'
      && textOrNull(e.prediction) && typeof e.answer === 'string' && textOrNull(e.observation)
      && numberOrNull(e.value) && numberOrNull(e.baseline) && textOrNull(e.unit) && numberOrNull(e.task_s);
    if (!ok) return { error: t('progress.bad-lesson', { n: i + 1 }) };
    lessons.push(/** @type {ProgressEntry} */ (/** @type {unknown} */ (e)));
  }
  const done = lessons.filter((e) => e.done).length;
  return { file: { kind: PROGRESS_KIND, version: PROGRESS_VERSION, name: f.name, build: f.build, saved: f.saved, done, total: lessons.length, lessons } };
}

/**
 * A time on task in words: "42 s", "3 min 5 s".
 * @param {number} s
 */
export function taskTime(s) {
  const whole = Math.max(0, Math.round(s));
  return whole < 60 ? t('progress.seconds', { s: whole }) : t('progress.minutes', { min: Math.floor(whole / 60), s: whole % 60 });
}
