// @ts-check
// The texts a lesson shows beside its task: the glossary's words its text uses, the summary of
// the student's predictions and results under the list, and the record a student hands in
// (download it, print it; a teacher opens a student's file here).
import { $, download, el, input, plainButton } from './lib/dom.js';
import { t } from './lib/messages.js';
import { fmt, runText, summaryEntries } from './lib/format.js';
import { progressFile, readProgressFile, taskTime } from './lib/progress.js';

/**
 * The student's predictions and results so far, under the list; open once every lesson is done.
 * @param {import('./boundary.js').Lesson[]} lessonList
 * @param {import('./lib/stored.js').Progress} p
 * @param {number} done
 */
export function renderSummary(lessonList, p, done) {
  const entries = summaryEntries(lessonList, p);
  $('summary-count').textContent = entries.length === 0 ? t('summary.none-yet') : t('summary.count', { done, n: lessonList.length });
  $('summary-list').replaceChildren(...entries.flatMap((e) => [
    el('h3', e.title),
    el('p', t('lessons.you-predicted', { prediction: e.prediction ?? t('summary.nothing') })),
    ...(e.observation === null ? [el('p', t('summary.not-done-yet'))] : [el('p', runText(e.observation, t('format.your-run'))), el('p', t('summary.answer', { answer: e.answer }))]),
  ]));
  /** @type {HTMLButtonElement} */ ($('summary-save')).disabled = entries.length === 0;
  /** @type {HTMLButtonElement} */ ($('print-summary')).disabled = entries.length === 0;
  if (done === lessonList.length && lessonList.length > 0) /** @type {HTMLDetailsElement} */ ($('lesson-summary')).open = true;
}

/**
 * The glossary's words that a lesson's text uses, each a definition to tap open (or hover:
 * its title): the glossary's own entry, so that each word is defined once.
 * @param {string} text the lesson's question, choices and task
 */
export function wordsOf(text) {
  const words = el('div', '', 'lesson-words');
  for (const dt of document.querySelectorAll('#glossary dt[data-match]')) {
    const tokens = /** @type {HTMLElement} */ (dt).dataset.match?.split(',') ?? [];
    if (!tokens.some((token) => text.includes(token))) continue;
    const dd = dt.nextElementSibling;
    const d = el('details');
    const s = el('summary');
    s.append(...[...dt.childNodes].map((n) => n.cloneNode(true)));
    s.title = dd?.textContent ?? '';
    const p = el('p');
    p.append(...[...(dd?.childNodes ?? [])].map((n) => n.cloneNode(true)));
    d.append(s, p);
    words.append(d);
  }
  if (words.childElementCount > 0) words.prepend(el('span', t('lessons.words'), 'note'));
  return words;
}

/**
 * One lesson of a progress file, as the teacher's view and the printed sheet show it.
 * @param {import('./lib/progress.js').ProgressEntry} e
 */
function entryLines(e) {
  const lines = [el('h3', `${e.done ? '✓ ' : ''}${e.title}`), el('p', t('progress.predicted', { prediction: e.prediction ?? t('summary.nothing') }))];
  if (!e.done) return [...lines, el('p', t('summary.not-done-yet'))];
  const unit = (e.unit ?? '').replace('^2', '²');
  const numbers = e.value !== null && e.unit !== null
    ? (e.baseline !== null ? t('progress.numbers-against', { value: fmt(e.value), baseline: fmt(e.baseline), unit }) : t('progress.numbers', { value: fmt(e.value), unit })) : '';
  return [...lines, el('p', `${runText(e.observation ?? '', t('progress.the-run'))}${numbers}`),
    el('p', `${t('summary.answer', { answer: e.answer })}${e.prediction === e.answer ? t('progress.as-predicted') : ''}${e.task_s !== null ? t('progress.time-on-task', { time: taskTime(e.task_s) }) : ''}`)];
}

/**
 * A progress file's heading and lessons.
 * @param {import('./lib/progress.js').ProgressFile} f
 */
function fileView(f) {
  const saved = new Date(f.saved);
  const when = Number.isNaN(saved.getTime()) ? f.saved : saved.toLocaleString(undefined, { dateStyle: 'medium', timeStyle: 'short' });
  return [el('h2', t('progress.heading', { name: f.name || t('progress.no-name'), done: f.done, total: f.total })), el('p', t('progress.saved', { when, build: f.build }), 'note'),
    ...f.lessons.flatMap(entryLines)];
}

/**
 * The record a student hands in, its print, and a teacher's view of a student's file.
 * @param {() => import('./boundary.js').Lesson[]} lessons
 * @param {() => import('./lib/stored.js').Progress} progress
 */
export function wireProgress(lessons, progress) {
  const now = () => progressFile(lessons(), progress(), {
    name: input('summary-name').value.trim(),
    build: $('build-label').textContent ?? '',
    saved: new Date(),
  });
  $('download-progress').addEventListener('click', () => {
    const f = now();
    // Without a name, the time it was saved (sixty files named "my" would overwrite each other).
    const who = f.name.replace(/[^\p{L}\p{N}]+/gu, '-').replace(/^-|-$/g, '') || `unnamed-${f.saved.slice(0, 16).replace(/[:T]/g, '-')}`;
    download(`power-assist-progress-${who}.json`, 'application/json', JSON.stringify(f, null, 1));
  });
  $('print-summary').addEventListener('click', () => {
    $('print-sheet').replaceChildren(el('p', t('progress.print-heading'), 'note'), ...fileView(now()));
    document.documentElement.classList.add('print-summary');
    window.addEventListener('afterprint', () => document.documentElement.classList.remove('print-summary'), { once: true });
    window.print();
  });
  const file = input('open-progress');
  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    if (!f) return;
    const read = readProgressFile(await f.text());
    file.value = '';
    const view = $('progress-view');
    const close = plainButton(t('progress.close'), 'close-progress');
    close.addEventListener('click', () => { view.hidden = true; view.replaceChildren(); });
    view.replaceChildren(...('error' in read ? [el('p', t('progress.cannot-show', { reason: read.error }))] : [...fileView(read.file), close]));
    view.hidden = false;
    // Below the teacher's own results: its heading brought into view (it opened under the fold).
    view.firstElementChild?.scrollIntoView({ block: 'start' });
  });
}
