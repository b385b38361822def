// Starts the simulation worker (src/bin/kiteloop-worker.rs) inside a Web Worker: loads
// wasm-bindgen's no-modules glue that Trunk writes next to index.html, then waits for the
// page's first message. It carries the worker's wasm module, compiled once by the page for
// all its workers (src/app/engine/worker.rs), which is instantiated without fetching or
// compiling it again; without one (`{}`) the worker loads the wasm file itself. The page
// sends nothing else until the worker answers Ready.
// (Trunk's own loader shim uses wasm-bindgen's deprecated positional argument, which logs a
// console warning in every page load.)
importScripts('../kiteloop-worker.js');
self.onmessage = function (e) {
  self.onmessage = null;
  var module = e.data && e.data.module;
  wasm_bindgen({ module_or_path: module || '../kiteloop-worker_bg.wasm' });
};
