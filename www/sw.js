// Service worker: the page opens from the cache first, without waiting for the network
// (on a slow site connection as when there is none). sw-version.js, written by the build
// (scripts/bundle.mjs), names the files and a version hashed from their contents; the
// browser checks sw.js and sw-version.js for changes in the background on every visit,
// and a changed version is installed beside the running one and waits: the page then
// says a newer version is ready and switches to it when asked (message 'skip-waiting').
importScripts('sw-version.js');

const CACHE = `inclinocal-${self.INCLINOCAL_VERSION}`;
const FILES = self.INCLINOCAL_FILES;

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(CACHE)
    .then((c) => c.addAll(FILES.map((f) => new Request(f, { cache: 'reload' }))))
    // The first worker takes over at once; a newer one waits until the page asks.
    .then(() => (self.registration.active ? undefined : self.skipWaiting())));
});

self.addEventListener('message', (event) => {
  if (event.data === 'skip-waiting') self.skipWaiting();
});

self.addEventListener('activate', (event) => {
  event.waitUntil(caches.keys()
    .then((keys) => Promise.all(keys.filter((k) => k.startsWith('inclinocal-') && k !== CACHE).map((k) => caches.delete(k))))
    .then(() => self.clients.claim()));
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith((async () => {
    const cache = await caches.open(CACHE);
    const hit = await cache.match(req, { ignoreSearch: true })
      ?? (req.mode === 'navigate' ? await cache.match('./index.html') : undefined);
    if (hit) return hit;
    try {
      return await fetch(req);
    } catch {
      return Response.error();
    }
  })());
});
