// @ts-check
// Guided lessons (the table is the Rust's, lessons.rs): predict, do the task, check, see the
// observation from your own run, then the explanation. A lesson ends when the student presses
// Check and its goal holds (never by itself, so that a task nobody did is not done); it opens
// the screen and panel its task needs; the open lesson and the progress stay in localStorage.
import { Lab } from './pkg/power_assist_web_main.js';
import { decode } from './boundary.js';
import { $, download, el, plainButton, reveal, select, typeset } from './lib/dom.js';
import { errorText, t } from './lib/messages.js';
import { summaryEntries, summaryText } from './lib/format.js';
import { renderSummary, wireProgress, wordsOf } from './lesson-text.js';
import { readOpenLesson, readProgress } from './lib/stored.js';
import { placeLessons, showScene } from './scenes.js';
import { ensureArm, writeArmControls } from './screens/arm.js';
import { showSettings } from './settings.js';
import { app, forget, KEYS, noteStorage, showMessage, store, stored } from './state.js';

/** @typedef {import('./boundary.js').Lesson} Lesson */

/** @type {Lesson[]} */
let lessonList = [];
/** @type {{ lesson: Lesson, started: boolean } | null} */
let current = null;

const ids = () => new Set(lessonList.map((l) => l.id));

/** The lessons of this build, read once at the start, and what of the stored progress is valid for them. */
export function loadLessons() {
  lessonList = decode(Lab.lessons_json());
  noteStorage(readProgress(stored(KEYS.lessons), ids()).dropped);
}

/** The stored progress, what is valid of it. */
const progress = () => readProgress(stored(KEYS.lessons), ids()).progress;

/** @param {import('./lib/stored.js').Progress} p */
const saveProgress = (p) => store(KEYS.lessons, JSON.stringify(p));

/** The open lesson, kept for a reload. */
function keepOpen() {
  if (current) store(KEYS.openLesson, JSON.stringify({ id: current.lesson.id, started: current.started, screen: app.screen }));
  else forget(KEYS.openLesson);
}

function renderLessonList() {
  const p = progress();
  const done = lessonList.filter((l) => p[l.id]?.done).length;
  $('lesson-progress').textContent = done === 0
    ? t('lessons.start-here', { n: lessonList.length, title: lessonList[0]?.title ?? '' })
    : t('lessons.done-of', { done, n: lessonList.length });
  renderSummary(lessonList, p, done);
  $('lessons').replaceChildren(...lessonList.map((l) => {
    const li = el('li');
    li.dataset.lesson = l.id;
    li.dataset.done = String(Boolean(p[l.id]?.done));
    const b = plainButton(`${p[l.id]?.done ? '✓ ' : ''}${l.title}`);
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
  keepOpen();
  const box = /** @type {HTMLDetailsElement} */ ($('lessons-box'));
  box.classList.add('in-lesson'); // one lesson at a time: the list folds away
  box.open = true;
  // The page's layout for a lesson (on a phone: the weight, the force and a small plot first,
  // the task and Check in a strip at the bottom), and where the lesson's task is done.
  document.body.classList.add('lesson-open');
  document.body.dataset.lessonPanel = l.panel ?? (l.screen === 'arm' ? 'arm' : 'scene');
  if (l.screen === 'arm' && app.scene !== 'arm') showScene('arm');
  if (l.screen !== 'arm' && app.scene === 'arm') showScene('winch');
  placeLessons();
  const form = el('fieldset');
  form.append(el('legend', t('lessons.your-prediction')));
  const before = progress()[l.id]?.prediction;
  l.choices.forEach((c, i) => {
    const label = el('label', '', 'switch');
    const r = el('input');
    r.type = 'radio';
    r.name = 'prediction';
    r.value = String(i);
    r.checked = c === before;
    label.append(r, ' ', ...typeset(c));
    form.append(label);
  });
  const start = plainButton(t('lessons.start'), 'lesson-start');
  start.disabled = !l.choices.includes(before ?? '');
  form.addEventListener('change', () => { start.disabled = false; });
  start.addEventListener('click', () => startLesson(l));
  const panel = $('lesson-panel');
  $('lesson-dock-host').replaceChildren();
  panel.replaceChildren(el('h2', l.title), el('p', l.question, 'question'), form, start,
    wordsOf([l.question, ...l.choices, l.task].join(' ')));
  reveal(panel, start);
}

/** Where a lesson's task is done, brought into view. @type {Record<string, string>} */
const PANEL_TARGET = { stability: 'stability-panel', bode: 'stability-panel', diagram: 'block-diagram', estimators: 'estimators-panel', plots: 'velocity-plot' };

/** @param {Lesson} l */
function startLesson(l) {
  if (l.screen === 'arm' && !app.armLab) { ensureArm().then(() => startLesson(l), () => { /* the status says why */ }); return; }
  const choice = /** @type {HTMLInputElement | null} */ (document.querySelector('input[name=prediction]:checked'));
  const p = progress();
  const prediction = choice ? l.choices[Number(choice.value)] : null;
  p[l.id] = { ...p[l.id], prediction, started_at: Date.now() };
  saveProgress(p);
  try { handle(l)?.start_lesson(l.id); showMessage(''); } catch (e) {
    showMessage(t('lessons.refused', { reason: errorText(e) }));
    return;
  }
  if (l.screen === 'arm') writeArmControls(); else showSettings();
  // The scenario menu names what the lesson set up (it still named the last one chosen).
  if (l.arm_preset) select('arm-preset').value = l.arm_preset;
  showStarted(l, prediction);
}

/**
 * The started task's panel: on the screen and panel it needs, with the Check control.
 * @param {Lesson} l
 * @param {string | null | undefined} prediction
 */
function showStarted(l, prediction) {
  // A task in one of the Lab's panels (the experiment's plots, the stability lab, the
  // estimators) is done on the Lab, whichever screen the lesson was started from: the Intro
  // runs the same winch but shows none of them.
  if (l.panel && app.screen !== 'winch') showScene('winch');
  if (l.standard_input) select('arena-scenario').value = l.standard_input; // the input its task names
  app.playing = true;
  current = { lesson: l, started: true };
  keepOpen();
  const check = plainButton(t('lessons.check'), 'lesson-check');
  check.addEventListener('click', checkLesson);
  // The task, Check and the progress in one strip: on a phone it stays at the bottom of the
  // screen wherever the task is done.
  const dock = el('div', '', 'lesson-dock');
  dock.setAttribute('role', 'region');
  dock.setAttribute('aria-label', t('lessons.your-task'));
  const row = el('div', '', 'dock-row');
  row.append(check, el('p', t('lessons.do-the-task'), 'lesson-status'));
  dock.append(el('p', l.task, 'task'), row);
  // The strip lives outside the Lessons box: a student who folds the box keeps the task.
  $('lesson-panel').replaceChildren(el('h2', l.title), el('p', t('lessons.you-predicted', { prediction: prediction ?? '' }), 'note'),
    wordsOf([l.question, l.task].join(' ')));
  $('lesson-dock-host').replaceChildren(dock);
  if (l.panel === 'estimators') reveal(/** @type {Element} */ ($('arena-run').closest('fieldset'))); // its task: run the input
  else if (l.panel) reveal($(PANEL_TARGET[l.panel]));
  else if (l.screen === 'arm') reveal($('arm-scene'));
  else reveal($('scene-panel'), $('scene')); // the force cards (sticky on a phone) at its top
}

/**
 * The lesson under way, as its model measures it from the student's run so far; with
 * `result`, also the claim beside its baseline (a replay: at Check only, not every poll).
 * @param {boolean} result
 */
function lessonNow(result) {
  const l = current?.started ? current.lesson : null;
  const h = l && handle(l);
  if (!l || !h) return null;
  /** @type {import('./boundary.js').LessonProgress} */
  const r = decode(result ? h.lesson_result() : h.lesson_progress());
  return r.id === l.id ? { l, r } : null;
}

/** The student says the task is done: the goal is checked now, from the run and the settings as they are. */
function checkLesson() {
  const now = lessonNow(true);
  if (!now) return;
  const { l, r } = now;
  const status = document.querySelector('.lesson-dock .lesson-status');
  if (!r.done) {
    if (status instanceof HTMLElement) {
      const text = t('lessons.not-yet', { text: r.observation });
      status.replaceChildren(...typeset(text));
      status.dataset.source = text;
      status.dataset.answered = 'true'; // the answer stays; its reason follows the run
    }
    return;
  }
  const p = progress();
  const started = p[l.id]?.started_at;
  p[l.id] = { ...p[l.id], done: true, observation: r.observation, value: r.value, baseline: r.baseline, unit: r.unit,
    ...(started === undefined ? {} : { task_s: Math.max(0, (Date.now() - started) / 1000) }) };
  saveProgress(p);
  current = null;
  keepOpen();
  const answer = l.choices[l.answer];
  const predicted = p[l.id].prediction;
  const verdict = predicted === answer ? t('lessons.verdict-right', { answer })
    : predicted ? t('lessons.verdict-other', { answer, predicted }) : t('lessons.verdict', { answer });
  // (The task is in the strip, fixed at the bottom of the screen: a banner above the scene
  // once emptied here under the student's pointer, and the weight jumped up by its height.)
  const observation = el('p', r.observation, 'observation');
  // The student's number and the baseline's, for a reader and the tests.
  if (r.value !== null) observation.dataset.value = String(r.value);
  if (r.baseline !== null) observation.dataset.baseline = String(r.baseline);
  if (r.unit !== null) observation.dataset.unit = r.unit;
  $('lesson-dock-host').replaceChildren();
  /** @type {HTMLDetailsElement} */ ($('lessons-box')).open = true; // a student may have folded it
  $('lesson-panel').replaceChildren(el('h2', `✓ ${l.title}`), observation,
    el('p', verdict, 'verdict'), el('p', l.explain), el('p', `${l.equation} · ${l.figure}`, 'note'),
    el('p', t('lessons.now-try', { text: l.now_try }), 'note'));
  renderLessonList();
  // On a phone the result is below the weight and its plot: brought into view.
  reveal($('lesson-panel'), observation);
}

/** Every 30 frames: what the run shows so far, under the task (never the end of it). */
export function updateLesson() {
  const now = lessonNow(false);
  const status = /** @type {HTMLElement | null} */ (document.querySelector('.lesson-dock .lesson-status'));
  if (!now || !status) return;
  // A Check's "Not yet" stays, but its reason follows the run (frozen, it told a student who had since put the probes on to put them on).
  const text = now.r.done ? t('lessons.done-press-check') : status.dataset.answered === 'true'
    ? t('lessons.not-yet', { text: now.r.observation }) : t('lessons.so-far', { text: now.r.observation });
  // Written only when it changes (the typeset text is not the source text).
  if (status.dataset.source !== text) {
    status.dataset.source = text;
    status.replaceChildren(...typeset(text));
  }
  if (now.r.done) delete status.dataset.answered;
}

/** The id of the lesson open now, or null (for a class link). */
export const openLessonId = () => current?.lesson.id ?? null;

/**
 * Opens a lesson a link names, at its question; an id of no lesson is refused by name.
 * @param {string} id
 */
export function openLessonById(id) {
  const l = lessonList.find((x) => x.id === id);
  if (!l) {
    const text = t('lessons.link-refused', { ids: lessonList.map((x) => x.id).join(', '), got: JSON.stringify(id.slice(0, 40)) });
    // After what the link's other parts said (the message may hold buttons: appended to).
    if ($('message').textContent) $('message').append(` ${text}`); else showMessage(text);
    return;
  }
  openLesson(l);
}

/** Whether a lesson is open: its box stays open on every screen. */
export const inLesson = () => $('lessons-box').classList.contains('in-lesson');

function closeLesson() {
  $('lessons-box').classList.remove('in-lesson');
  document.body.classList.remove('lesson-open');
  delete document.body.dataset.lessonPanel;
  current = null;
  keepOpen();
  $('lesson-panel').replaceChildren();
  $('lesson-dock-host').replaceChildren();
  placeLessons();
}

export function wireLessons() {
  renderLessonList();
  $('all-lessons').addEventListener('click', closeLesson);
  const name = /** @type {HTMLInputElement} */ ($('summary-name'));
  name.value = stored(KEYS.name) ?? '';
  name.addEventListener('input', () => store(KEYS.name, name.value));
  $('summary-save').addEventListener('click', () => download('power-assist-results.txt', 'text/plain',
    summaryText(summaryEntries(lessonList, progress()), lessonList.length, {
      name: name.value.trim(),
      saved: new Date().toLocaleString(undefined, { dateStyle: 'medium', timeStyle: 'short' }),
      build: $('build-label').textContent ?? '',
    })));
  wireProgress(() => lessonList, progress);
}

/** After a reload: the lesson that was open opens again; a started task is taken up where the settings were saved (nothing is reset). */
export function resumeLesson() {
  const open = readOpenLesson(stored(KEYS.openLesson), ids());
  const l = open && lessonList.find((q) => q.id === open.id);
  if (!open || !l) { forget(KEYS.openLesson); return; }
  // Back on the screen it was on (an Intro lesson came back on the Lab).
  if (open.screen && open.screen !== app.screen) showScene(open.screen);
  openLesson(l);
  // A task is started only after a prediction: a record that says started without one (or
  // with one that is not a choice) opens at the prediction ("You predicted: undefined" once).
  if (!open.started || !l.choices.includes(progress()[l.id]?.prediction ?? '')) return;
  const resume = () => {
    // The Arm's module arrives after a link's own lesson may have opened (main.js opens it
    // right after this): the stored lesson then stays closed instead of taking its place.
    if (current?.lesson !== l) return;
    try { handle(l)?.resume_lesson(l.id); } catch (e) { showMessage(t('lessons.refused', { reason: errorText(e) })); return; }
    showStarted(l, progress()[l.id]?.prediction);
  };
  if (l.screen === 'arm' && !app.armLab) ensureArm().then(resume, () => { /* the status says why */ });
  else resume();
}
