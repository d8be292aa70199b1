// @ts-check
// Guided lessons (the table is the Rust's, lessons.rs): predict, do the task, see the
// observation from your own run, then the explanation. Progress and predictions stay in
// localStorage, read through one validating reader.
import { Lab } from './pkg/power_assist_web.js';
import { decode } from './boundary.js';
import { $, el, select } from './lib/dom.js';
import { readProgress } from './lib/stored.js';
import { showScene } from './scenes.js';
import { ensureArm, writeArmControls } from './screens/arm.js';
import { showSettings } from './settings.js';
import { app, KEYS, noteStorage, showMessage, store, stored } from './state.js';

/** @typedef {import('./boundary.js').Lesson} Lesson */

/** @type {Lesson[]} */
let lessonList = [];
/** @type {{ lesson: Lesson, started: boolean } | null} */
let current = null;

/** The lessons of this build, read once at the start (before the stored progress, whose ids they check). */
export function loadLessons() {
  lessonList = decode(Lab.lessons_json());
  noteStorage(readProgress(stored(KEYS.lessons), new Set(lessonList.map((l) => l.id))).dropped);
}

/** The stored progress, what is valid of it. */
const progress = () => readProgress(stored(KEYS.lessons), new Set(lessonList.map((l) => l.id))).progress;

/** @param {import('./lib/stored.js').Progress} p */
const saveProgress = (p) => store(KEYS.lessons, JSON.stringify(p));

function renderLessonList() {
  const p = progress();
  $('lessons').replaceChildren(...lessonList.map((l) => {
    const li = el('li');
    li.dataset.lesson = l.id;
    li.dataset.done = String(Boolean(p[l.id]?.done));
    const b = el('button', `${p[l.id]?.done ? '✓ ' : ''}${l.title}`);
    b.type = 'button';
    b.addEventListener('click', () => openLesson(l));
    li.append(b);
    return li;
  }));
}

/** The handle a lesson runs on (the arm's is null until the Arm loads). @param {Lesson} l */
const handle = (l) => (l.screen === 'arm' ? app.armLab : app.lab);

/** @param {Lesson} l */
function openLesson(l) {
  current = { lesson: l, started: false };
  const box = /** @type {HTMLDetailsElement} */ ($('lessons-box'));
  box.classList.add('in-lesson'); // one lesson at a time: the list folds away
  box.open = true;
  if (l.screen === 'arm' && app.scene !== 'arm') showScene('arm');
  if (l.screen !== 'arm' && app.scene === 'arm') showScene('winch');
  const form = el('fieldset');
  form.append(el('legend', 'Your prediction'));
  l.choices.forEach((c, i) => {
    const label = el('label', '', 'switch');
    const r = el('input');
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
  const panel = $('lesson-panel');
  panel.replaceChildren(el('h2', l.title), el('p', l.question, 'question'), form, start);
  panel.scrollIntoView({ block: 'nearest' });
}

/** @param {Lesson} l */
function startLesson(l) {
  if (l.screen === 'arm' && !app.armLab) { ensureArm().then(() => startLesson(l), () => { /* the status says why */ }); return; }
  const choice = /** @type {HTMLInputElement | null} */ (document.querySelector('input[name=prediction]:checked'));
  const p = progress();
  const prediction = choice ? l.choices[Number(choice.value)] : null;
  p[l.id] = { ...p[l.id], prediction };
  saveProgress(p);
  try { handle(l)?.start_lesson(l.id); showMessage(''); } catch (e) {
    showMessage(`Lesson refused: ${e instanceof Error ? e.message : e}`);
    return;
  }
  if (l.screen === 'arm') writeArmControls(); else showSettings();
  // An experiment's lesson is watched on the Lab, where its speed plot is.
  // (The Intro runs the winch too, but hides the plots: a preset's lesson leaves it.)
  if (l.preset && app.screen !== 'winch') showScene('winch');
  $('lesson-task').textContent = l.screen === 'arm' ? '' : l.task;
  if (l.standard_input) select('arena-scenario').value = l.standard_input; // the input its task names
  app.playing = true;
  current = { lesson: l, started: true };
  $('lesson-panel').replaceChildren(el('h2', l.title), el('p', `You predicted: ${prediction}`, 'note'),
    el('p', l.task, 'task'), el('p', 'Not done yet.', 'lesson-status'));
  $(l.screen === 'arm' ? 'arm-scene' : 'scene').scrollIntoView({ block: 'nearest' });
}

/** The lesson under way, from its model's observation of the student's run (every 30 frames). */
export function updateLesson() {
  const l = current?.started ? current.lesson : null;
  const h = l && handle(l);
  if (!l || !h) return;
  /** @type {import('./boundary.js').LessonProgress} */
  const r = decode(h.lesson_progress());
  if (r.id !== l.id) return;
  const status = document.querySelector('#lesson-panel .lesson-status');
  if (!r.done) { if (status) status.textContent = 'Not done yet.'; return; }
  const p = progress();
  p[l.id] = { ...p[l.id], done: true, observation: r.observation };
  saveProgress(p);
  current = null;
  const answer = l.choices[l.answer];
  const predicted = p[l.id].prediction;
  const verdict = predicted === answer ? `You predicted it: ${answer}.` : `The answer: ${answer} (you predicted: ${predicted}).`;
  $('lesson-task').textContent = '';
  $('lesson-panel').replaceChildren(el('h2', `✓ ${l.title}`), el('p', r.observation, 'observation'),
    el('p', verdict, 'verdict'), el('p', l.explain), el('p', `${l.equation} · ${l.figure}`, 'note'),
    el('p', `Now try: ${l.now_try}`, 'note'));
  renderLessonList();
}

/** Whether a lesson is open: its box stays open on every screen. */
export const inLesson = () => $('lessons-box').classList.contains('in-lesson');

export function wireLessons() {
  renderLessonList();
  $('all-lessons').addEventListener('click', () => {
    $('lessons-box').classList.remove('in-lesson');
    current = null;
    $('lesson-panel').replaceChildren();
    $('lesson-task').textContent = '';
  });
}
