// kiteloop's service worker: the app works offline once loaded, and a new version is offered,
// not forced (the page shows a banner with a reload button; assets/page.js).
//
// The build fills in the two placeholders (scripts/trunk-post-build.mjs, a Trunk post_build
// hook): every file of dist/ (index.html as './') and a version made from their contents, so
// the cache changes exactly when some file does, including the worker's un-hashed files.
// Same idea as eframe_template's assets/sw.js (cache the app shell, answer from the cache),
// plus versioned caches, clean-up of old ones and an update the page asks for.
const VERSION = '__PRECACHE_VERSION__';
const FILES = [/* __PRECACHE_FILES__ */];
const PREFIX = 'kiteloop-';
const CACHE = PREFIX + VERSION;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) =>
      // 'no-cache': revalidate with the server (a 304 when the page just loaded the file), so
      // the cache never takes a stale copy from the HTTP cache.
      cache.addAll(FILES.map((url) => new Request(url, { cache: 'no-cache' }))),
    ),
  );
  // No skipWaiting() here: a waiting version is installed when the page says so.
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith(PREFIX) && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('message', (event) => {
  if (event.data && event.data.type === 'skip-waiting') self.skipWaiting();
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith(
    caches.open(CACHE).then(async (cache) => {
      // A visit (any #hash or ?query) gets the cached page of this version.
      const hit = (req.mode === 'navigate' && (await cache.match('./', { ignoreSearch: true })))
        || (await cache.match(req, { ignoreSearch: true }));
      return hit || fetch(req);
    }),
  );
});
