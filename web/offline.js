// @ts-check
// Offline after the first visit (served pages only: a file:// page is already on the disk):
// the service worker (sw.js) keeps this build; a newer build is offered, never forced.
import { $, button } from './lib/dom.js';
import { t } from './lib/messages.js';
import { BUILD } from './loader.js';
import { persist } from './settings.js';
import { showMessage } from './state.js';

export function wireOffline() {
  const net = $('net-state');
  const showNet = () => { net.textContent = navigator.onLine ? '' : t('offline.running'); };
  window.addEventListener('online', showNet);
  window.addEventListener('offline', showNet);
  showNet();
  if (!('serviceWorker' in navigator) || !location.protocol.startsWith('http') || BUILD.label === 'dev') return;
  // Reload only for the update the student asked for (a first visit's worker also takes
  // control, and that must not reload the page under the student's hand).
  let asked = false;
  /** @param {ServiceWorker} worker */
  const offerUpdate = (worker) => {
    const b = button('update-ready');
    b.hidden = false;
    b.onclick = () => { asked = true; worker.postMessage('take-over'); };
  };
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (asked) { asked = false; persist(); location.reload(); }
  });
  // A worker that has installed while another controls the page is a new build.
  /** @param {ServiceWorker | null} w */
  const watch = (w) => {
    if (!w) return;
    const check = () => { if (w.state === 'installed' && navigator.serviceWorker.controller) offerUpdate(w); };
    check();
    w.addEventListener('statechange', check);
  };
  navigator.serviceWorker.register('sw.js').then((reg) => {
    watch(reg.waiting);
    watch(reg.installing);
    reg.addEventListener('updatefound', () => watch(reg.installing));
    // Ask the host for a newer build soon after the start (Chromium skips an update asked for
    // while the page is still loading), then every ten minutes while the page is open.
    const check = () => { if (navigator.onLine && navigator.serviceWorker.controller) reg.update().catch(() => { /* offline */ }); };
    setTimeout(check, 2000);
    setInterval(check, 600_000);
  }).catch((e) => { if (navigator.onLine) showMessage(t('offline.unavailable', { reason: e.message })); });
}
