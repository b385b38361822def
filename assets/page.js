// The page's own script (a file, not inline, for the Content-Security-Policy in index.html).
(function () {
  'use strict';

  // Hide the loading text once the app has written its first state, or once it panicked.
  var status = document.getElementById('kite-status');
  var panic = document.getElementById('panic-message');
  var loading = document.getElementById('loading');
  var observer = new MutationObserver(check);
  function check() {
    var started = status.getAttribute('data-state') !== '{}';
    var panicked = !panic.hidden || panic.textContent.trim() !== '';
    if (started || panicked) {
      loading.hidden = true;
      observer.disconnect();
    }
  }
  observer.observe(status, { attributes: true, attributeFilter: ['data-state'] });
  observer.observe(panic, { attributes: true, childList: true, characterData: true, subtree: true });

  // Offline use: the service worker (sw.js) caches this version of the app. When a newer
  // version has been installed and waits, say so and offer to switch to it.
  if (!('serviceWorker' in navigator)) return;
  var banner = document.getElementById('update-banner');
  var button = document.getElementById('update-reload');
  var waiting = null;
  var reloading = false;
  function offer(worker) {
    waiting = worker;
    banner.hidden = false;
  }
  button.addEventListener('click', function () {
    if (!waiting) return;
    reloading = true;
    button.disabled = true;
    waiting.postMessage({ type: 'skip-waiting' });
  });
  navigator.serviceWorker.addEventListener('controllerchange', function () {
    // Only after the button: the first visit's worker also takes control (clients.claim).
    if (reloading) window.location.reload();
  });
  window.addEventListener('load', function () {
    navigator.serviceWorker.register('./sw.js').then(function (reg) {
      if (reg.waiting && navigator.serviceWorker.controller) offer(reg.waiting);
      reg.addEventListener('updatefound', function () {
        var worker = reg.installing;
        if (!worker) return;
        worker.addEventListener('statechange', function () {
          if (worker.state === 'installed' && navigator.serviceWorker.controller) offer(worker);
        });
      });
    }, function (err) {
      // Not an error of the app: it runs without offline support (e.g. file:// or http://).
      console.warn('kiteloop: no offline support (service worker not registered): ' + err);
    });
  });
})();
