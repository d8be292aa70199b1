// Power Assist Lab's service worker: the page works offline after its first visit.
//
// `cargo xtask dist` writes the build's cache name and asset list below. One cache holds one
// whole build (the page and the assets it names, all content-hashed but the page), so a page
// and a wasm from different builds are never served together: the page is answered from the
// cache of the worker that controls it, and a new build's worker fills its own cache, waits
// until the page asks it to take over, and then deletes the older caches.
const CACHE = 'power-assist-lab-dev';
const ASSETS = [];
const PREFIX = 'power-assist-lab-';
// The caches of one host are shared by every page on it: two labs served from two folders
// (two course pages, two projects' GitHub Pages) each keep their own offline copy, named by
// the build and by the folder, and a new build deletes only its own folder's older ones.
const SCOPE = new URL(self.registration.scope).pathname;
const NAME = `${CACHE}@${SCOPE}`;

self.addEventListener('install', (event) => {
  // `cache: 'reload'` so a browser's HTTP cache cannot hand in a file of another build.
  event.waitUntil(caches.open(NAME).then((c) => c.addAll(ASSETS.map((a) => new Request(a, { cache: 'reload' })))));
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    for (const k of await caches.keys()) {
      // This folder's older builds, and the caches of builds before caches were named by
      // their folder (no '@').
      const ours = k.endsWith(`@${SCOPE}`) || !k.includes('@');
      if (k.startsWith(PREFIX) && ours && k !== NAME) await caches.delete(k);
    }
    await self.clients.claim();
  })());
});

self.addEventListener('message', (event) => {
  if (event.data === 'take-over') self.skipWaiting();
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith((async () => {
    const cache = await caches.open(NAME);
    // The page is one document whatever its query (the settings travel in the address).
    const path = new URL(req.url).pathname;
    const scope = new URL(self.registration.scope).pathname;
    const page = path === scope || path === `${scope}index.html`;
    const hit = page ? await cache.match('./') : await cache.match(req);
    return hit || fetch(req);
  })());
});
