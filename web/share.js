// @ts-check
// "Share with your class": a link that opens the page as it is now (the screen, the open
// lesson, present mode and the settings; a preset by its id alone), for a teacher to hand out.
import { settingsOf } from './boundary.js';
import { $, input } from './lib/dom.js';
import { language } from './lib/i18n.js';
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
  navigator.clipboard?.writeText(url).then(() => { $('class-url-note').textContent = 'Copied: paste it where your class will find it.'; },
    () => { $('class-url-note').textContent = 'Select the link and copy it.'; });
}


export function wireShare() {
  $('share-class').addEventListener('click', shareWithClass);
}
