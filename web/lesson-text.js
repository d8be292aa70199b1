// @ts-check
// The texts a lesson shows beside its task: the glossary's words its text uses, and the
// summary of the student's predictions and results under the list.
import { $, el } from './lib/dom.js';
import { runText, summaryEntries } from './lib/format.js';

/**
 * The student's predictions and results so far, under the list; open once every lesson is done.
 * @param {import('./boundary.js').Lesson[]} lessonList
 * @param {import('./lib/stored.js').Progress} p
 * @param {number} done
 */
export function renderSummary(lessonList, p, done) {
  const entries = summaryEntries(lessonList, p);
  $('summary-count').textContent = entries.length === 0 ? 'none yet' : `${done} of ${lessonList.length} done`;
  $('summary-list').replaceChildren(...entries.flatMap((e) => [
    el('h3', e.title),
    el('p', `You predicted: ${e.prediction ?? '(nothing)'}`),
    ...(e.observation === null ? [el('p', 'Not done yet.')] : [el('p', runText(e.observation, 'Your run')), el('p', `The answer: ${e.answer}`)]),
  ]));
  /** @type {HTMLButtonElement} */ ($('summary-save')).disabled = entries.length === 0;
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
    if (!tokens.some((t) => text.includes(t))) continue;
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
  if (words.childElementCount > 0) words.prepend(el('span', 'Words (tap one):', 'note'));
  return words;
}
