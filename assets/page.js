// The page's own script (a file, not inline, for the Content-Security-Policy in index.html).
(function () {
  'use strict';

  var status = document.getElementById('kite-status');
  var panic = document.getElementById('panic-message');
  var loading = document.getElementById('loading');

  // The wasm is built with WebAssembly SIMD (.cargo/config.toml: +simd128; it makes the page's
  // wasm a quarter smaller). A browser without it (before Chrome 91, Firefox 89, Safari 16.4)
  // would fail to compile the app with no word to the user: say why instead. The bytes are a
  // minimal module using one SIMD instruction (i8x16.splat), as in wasm-feature-detect.
  var SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0,
    10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);
  var hasWasm = typeof WebAssembly === 'object' && typeof WebAssembly.validate === 'function';
  if (!hasWasm || !WebAssembly.validate(SIMD_PROBE)) {
    var fr = /^fr\b/i.test(navigator.language || '');
    panic.textContent = fr
      ? 'kiteloop ne peut pas démarrer : ce navigateur ne gère pas ' +
        (hasWasm ? 'le SIMD de WebAssembly' : 'WebAssembly') +
        '. Ouvrez la page dans un navigateur récent (Chrome 91, Firefox 89, Safari 16.4 ou plus).'
      : 'kiteloop cannot start: this browser does not support ' +
        (hasWasm ? 'WebAssembly SIMD' : 'WebAssembly') +
        '. Open the page in a current browser (Chrome 91, Firefox 89, Safari 16.4 or later).';
    panic.hidden = false;
    loading.hidden = true;
  }

  // Hide the loading text once the app has written its first state, or once it panicked.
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

  // The traction as sound (key S; src/app/shell/a11y/sound.rs decides what to play): the app
  // calls kiteloopSound(on, frequency in Hz, tick) every frame while the sound is on, and
  // once with on = false when it is turned off. A sine tone follows the pitch smoothly; a
  // tick is a short higher blip. The AudioContext is made on the first call, which follows
  // the key press or button that turned the sound on (browsers allow audio after a gesture).
  var audio = null;
  var tone = null;
  var level = null;
  window.kiteloopSound = function (on, hz, tick) {
    var Ctx = window.AudioContext || window.webkitAudioContext;
    if (!Ctx) return;
    if (!audio) {
      if (!on) return;
      audio = new Ctx();
      tone = audio.createOscillator();
      level = audio.createGain();
      tone.type = 'sine';
      level.gain.value = 0;
      tone.connect(level).connect(audio.destination);
      tone.start();
    }
    if (audio.state === 'suspended' && on) audio.resume();
    var now = audio.currentTime;
    tone.frequency.setTargetAtTime(hz, now, 0.05);
    level.gain.setTargetAtTime(on ? 0.06 : 0, now, 0.05);
    if (on && tick) {
      var blip = audio.createOscillator();
      var env = audio.createGain();
      blip.frequency.value = 1760;
      env.gain.setValueAtTime(0.12, now);
      env.gain.exponentialRampToValueAtTime(0.001, now + 0.06);
      blip.connect(env).connect(audio.destination);
      blip.start(now);
      blip.stop(now + 0.07);
    }
  };

  // Offline use: the service worker (sw.js) caches this version of the app. When a newer
  // version has been installed and waits, say so and offer to switch to it.
  if (!('serviceWorker' in navigator)) return;
  var banner = document.getElementById('update-banner');
  // Embedded in a course page (?embed=1): offline use stays, the update prompt does not (the
  // next visit gets the new version anyway).
  var embedded = /^(1|true)$/.test(new URLSearchParams(window.location.search).get('embed') || '');
  var button = document.getElementById('update-reload');
  var waiting = null;
  var reloading = false;
  function offer(worker) {
    waiting = worker;
    if (!embedded) banner.hidden = false;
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
