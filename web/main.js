// @ts-check
// Power Assist Lab page: HTML owns the controls, the Rust crates (web/pkg, web/pkg-on-demand) own
// the model and the drawing. This file is the boot order only; ARCHITECTURE.md maps the rest.
import { language, languageProblem, t, wireLanguagePicker } from './lib/i18n.js'; // first: it fills the page's texts
import { startClock } from './clock.js';
import { $, plainButton } from './lib/dom.js';
import { errorText } from './lib/messages.js';
import { loadLessons, openLessonById, resumeLesson, updateLesson, wireLessons } from './lessons.js';
import { applyTextScale, loadModel } from './loader.js';
import { wireOffline } from './offline.js';
import { wireEstimators, wireArmObserver } from './panels/estimators.js';
import { wireDiagram } from './panels/diagram.js';
import { wireStability } from './panels/stability.js';
import { advanceShown, renderShown, showScene, wireScenes } from './scenes.js';
import { wireArm } from './screens/arm.js';
import { updateReport, wireWinch } from './screens/winch.js';
import { bootSettings, persist, wirePresetMenu, wireSettings } from './settings.js';
import { wireShare } from './share.js';
import { app, forget, KEYS, reportStorage, showMessage, store, stored } from './state.js';

// Forgets what this browser saved and starts again with every default. Wired before anything
// that can fail, so that it is the way out of any start-up failure.
function resetAll() {
  for (const k of Object.values(KEYS)) forget(k);
  location.href = location.pathname; // every default, no settings in the address
}
$('reset-all').addEventListener('click', () => {
  if (window.confirm(t('main.reset-confirm'))) resetAll();
});

/** A start that fails says so once, with the way out, instead of leaving live-looking controls. @param {unknown} e */
function bootFailed(e) {
  const p = $('panic');
  if (typeof WebAssembly === 'undefined') return; // its message says what to do; a reset cannot help
  const b = plainButton(t('main.reset-again'));
  b.addEventListener('click', resetAll);
  // The model's own refusal (a wrong build, no WebAssembly) has already said why.
  if (p.hidden) p.replaceChildren(`${t('main.could-not-start', { reason: errorText(e) })} `, b);
  else p.append(' ', b);
  p.hidden = false;
}

// The wasm modules' panic hook hands its message here (Rust writes to no element but its
// canvases).
Object.assign(globalThis, {
  powerAssistPanic: (/** @type {string} */ message) => {
    const p = $('panic');
    p.textContent = message;
    p.hidden = false;
  },
});

// A first visit starts on the Intro; a returning student or a shared link, on the Lab (read
// before the settings are written into the address).
const firstVisit = !location.search && stored(KEYS.visited) === null;
store(KEYS.visited, '1');
try {
  await loadModel();
  loadLessons(); // the lessons, and what of the stored progress is valid for them
  bootSettings();
  wireLanguagePicker(/** @type {HTMLSelectElement} */ ($('language')), () => app.lab.recorded_force());
  if (languageProblem) showMessage(languageProblem);
  // A link's language is remembered, as the picker's choice is.
  if (app.link.lang !== undefined) store(KEYS.language, language);
  const present = /** @type {HTMLInputElement} */ ($('present-mode'));
  const setPresent = (/** @type {boolean} */ on) => {
    present.checked = on;
    document.documentElement.classList.toggle('present', on);
    applyTextScale();
  };
  // Present mode is remembered, and a link may set it (`?present=1`), which is remembered too.
  if (app.link.present !== undefined) store(KEYS.present, app.link.present ? '1' : '0');
  setPresent(app.link.present ?? stored(KEYS.present) === '1');
  persist(); // the address says present=1 while it is on
  present.addEventListener('change', () => {
    setPresent(present.checked);
    store(KEYS.present, present.checked ? '1' : '0');
    persist();
  });
  wireSettings();
  wireShare();
  wirePresetMenu(updateReport);
  wireScenes();
  const winchHand = wireWinch();
  const armHand = wireArm();
  wireStability();
  wireDiagram();
  wireEstimators();
  wireArmObserver();
  wireLessons();
  updateReport();
  showScene(app.link.screen ?? (firstVisit ? 'intro' : 'winch'));
  resumeLesson();
  if (app.link.lesson !== undefined) openLessonById(app.link.lesson); // a link's lesson wins
  reportStorage();
  startClock({ advance: advanceShown, render: renderShown, busy: () => winchHand() || armHand(), every30: updateLesson });
  wireOffline();
  // For the end-to-end tests' measurements, and their model time without a hand (the lesson
  // walker's "10 s untouched" in model seconds, not wall-clock ones).
  Object.assign(window, { __lab: app.lab, __shown: () => (app.scene === 'arm' ? app.armLab : app.lab) });
  document.body.dataset.ready = 'true';
} catch (e) {
  bootFailed(e);
}
