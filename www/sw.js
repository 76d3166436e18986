// Service worker: keeps the page usable without network after the first visit.
// Network first (always fresh online), falling back to the versioned cache offline.
const VERSION = 'inclinocal-v11';
// app.js is the page's modules bundled (scripts/bundle.mjs) with the first wasm module's
// glue; app-zh.js (the Chinese texts) and app-whole.js with pkg/ (the whole module, for
// reflector points, verify, apply, links and autosaved work) and app-extras.js (links,
// exports) are cached too, so that they work offline without a visit first.
const FILES = ['./', './index.html', './style.css', './app.js', './icon.svg', './pkg-core/inclinocal_bg.wasm',
  './app-zh.js', './app-whole.js', './pkg/inclinocal_bg.wasm', './app-extras.js'];

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(VERSION).then((c) => c.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
  event.waitUntil(caches.keys()
    .then((keys) => Promise.all(keys.filter((k) => k.startsWith('inclinocal-') && k !== VERSION).map((k) => caches.delete(k))))
    .then(() => self.clients.claim()));
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith(fetch(req).then((res) => {
    if (res.ok) {
      const copy = res.clone();
      caches.open(VERSION).then((c) => c.put(req, copy));
    }
    return res;
  }).catch(() => caches.match(req, { ignoreSearch: true })
    .then((hit) => hit ?? (req.mode === 'navigate' ? caches.match('./index.html') : Response.error()))));
});
