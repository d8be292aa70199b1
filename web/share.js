// @ts-check
// "Share with your class": a link that opens the page as it is now (the screen, the open
// lesson, present mode and the settings; a preset by its id alone), for a teacher to hand out.
import { settingsOf } from './boundary.js';
import { $, input } from './lib/dom.js';
import { language, t } from './lib/i18n.js';
import { classLink } from './lib/stored.js';
import { openLessonId } from './lessons.js';
import { app } from './state.js';

/** The link for a class, from what the page shows now, into its box (and the clipboard). */
export function shareWithClass() {
  const url = classLink({
    base: location.href.split(/[?#]/)[0],
    screen: app.screen,
    lesson: openLessonId(),
    present: document.documentElement.classList.contains('present'),
    lang: language,
    settings: settingsOf(app.lab),
  });
  const box = input('class-url');
  box.value = url;
  box.hidden = false;
  box.select();
  const note = $('class-url-note');
  // A page opened from a file makes a link to this computer's disk, which no student can open.
  if (location.protocol === 'file:') { note.textContent = t('share.from-file'); return; }
  navigator.clipboard?.writeText(url).then(() => { note.textContent = t('share.copied'); },
    () => { note.textContent = t('share.copy-it'); });
}


export function wireShare() {
  $('share-class').addEventListener('click', shareWithClass);
}
