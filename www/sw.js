// Offline cache of the hosted page: every file the page loads is cached on install; requests are
// answered from the cache first and refreshed from the network in the background, so a reload
// with no network shows the calculator. scripts/dist.sh stamps VERSION with the bundle's hash, so
// a new build replaces the old cache. Not used by the single-file build or on file://.
const VERSION = 'dev';
const CACHE = 'vitreous-' + VERSION;
const FILES = [
  './', 'index.html', 'css/app.css', 'vendor/uplot/uPlot.esm.js', 'vendor/uplot/uPlot.min.css',
  'pkg/vitreous.js', 'pkg/vitreous_bg.wasm', 'data/manifest.json',
  'js/main.js', 'js/app.js', 'js/platform.js', 'js/catalog.js', 'js/state.js', 'js/compute.js', 'js/sweeps.js',
  'js/views.js', 'js/charts.js', 'js/eye-view.js', 'js/colormap.js', 'js/export.js', 'js/svg-context.js',
  'js/result-card.js', 'js/glossary.js', 'js/gallery-data.js', 'js/test-hook.js', 'js/messages.js',
  'js/sweep-worker.js', 'js/solver-worker.js',
];

self.addEventListener('install', event => {
  event.waitUntil(caches.open(CACHE).then(c => c.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', event => {
  event.waitUntil(caches.keys().then(keys => Promise.all(keys.filter(k => k.startsWith('vitreous-') && k !== CACHE).map(k => caches.delete(k))))
    .then(() => self.clients.claim()));
});

self.addEventListener('fetch', event => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== location.origin) return;
  event.respondWith(caches.open(CACHE).then(async cache => {
    // the page with any query string is the same file
    const key = req.mode === 'navigate' ? new URL('index.html', self.registration.scope).href : req;
    const hit = await cache.match(key, { ignoreSearch: req.mode === 'navigate' });
    const fresh = fetch(req).then(r => { if (r.ok && r.type === 'basic') cache.put(key, r.clone()); return r; });
    if (hit) { fresh.catch(() => {}); return hit; }
    return fresh;
  }));
});
