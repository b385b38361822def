#!/usr/bin/env node
// End-to-end tests of the kiteloop web build in headless Chromium (playwright-core).
//
//   node e2e/run.mjs                  # tests dist/ (build it first: TRUNK_OFFLINE=true trunk build --release)
//   node e2e/run.mjs --selftest       # only the harness self-test (server, Chromium, WebGL, PNG decoder)
//   node e2e/run.mjs --grep phone     # only tests whose name contains "phone"
//
// Environment: KITELOOP_CHROMIUM (default /usr/bin/chromium), KITELOOP_DIST (default dist/),
// E2E_OUT (default e2e/out/, screenshots), E2E_VERBOSE=1 (print browser console as it comes),
// E2E_GREP=text (only the tests whose name contains text).
//
// Every test fails on any console error, page error (uncaught exception), failed request or
// HTTP error status, and if #panic-message became visible. The last line printed is
// "N passed, N failed"; the exit code is non-zero if anything failed.

import fs from 'node:fs';
import fsp from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { setTimeout as sleep } from 'node:timers/promises';
import { execFileSync } from 'node:child_process';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
import { decodePng, assertNotBlank } from './png.mjs';
import { registerScreenTests } from './screens.mjs';
import { registerShippingTests } from './shipping.mjs';
import { registerAccessTests } from './access.mjs';
import { registerLaptopTests } from './laptop.mjs';
import { registerShipTests } from './ship.mjs';
import { registerWindTests } from './wind.mjs';
import { registerShellTests } from './shell.mjs';
import { registerFlightTests } from './tabs/flight.mjs';
import { registerCompareTests } from './tabs/compare.mjs';
import { registerExploreTests } from './tabs/explore.mjs';
import { registerTowingTests } from './tabs/towing.mjs';
import { registerReproduceTests } from './tabs/reproduce.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..');
const DIST = path.resolve(process.env.KITELOOP_DIST || path.join(ROOT, 'dist'));
const OUT = path.resolve(process.env.E2E_OUT || path.join(HERE, 'out'));
const CHROMIUM = process.env.KITELOOP_CHROMIUM || '/usr/bin/chromium';
const VERBOSE = !!process.env.E2E_VERBOSE;

// Flags from shared/TOOLCHAIN.md. Playwright gives every launch a fresh temporary
// user-data-dir itself (it refuses --user-data-dir in args for chromium.launch).
const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

const DESKTOP = { width: 1280, height: 720 };
const PHONE = { width: 390, height: 844 };

// Swiftshader renders on the CPU of a 2-core machine that may be busy: be generous.
// A passing run takes well under a minute; these only bound a broken one.
const APP_START_TIMEOUT_MS = 60_000;
const TEST_TIMEOUT_MS = 100_000;
// A hard stop for the whole run: an idle 2-core machine needs about a third of it; a
// machine shared with other builds may need more (E2E_BUDGET_S sets it, s).
const TOTAL_BUDGET_MS = (Number(process.env.E2E_BUDGET_S) || 20 * 60) * 1000;

const REQUIRED_KEYS = [
  'sim_time_s',
  'traction_n',
  'direction',
  'model',
  'running',
  'cycles',
  'mean_traction_n',
  'crashed',
  'warnings',
  'frames',
];

// ---------------------------------------------------------------------------------------------
// tiny runner

const tests = [];
// `warmup`: an async first part that starts beside the other tests, right after the browser
// launches; the test itself then runs after all the others, with `warm` = what warmup returned.
// For a test that must wait for the browser's own clock (see the service-worker test).
function test(name, fn, { timeout = TEST_TIMEOUT_MS, selftest = false, warmup = null } = {}) {
  tests.push({ name, fn, timeout, selftest, warmup });
}

class AssertionError extends Error {}
function assert(cond, msg) {
  if (!cond) throw new AssertionError(msg);
}

function fmtMs(ms) {
  return `${(ms / 1000).toFixed(1)}s`;
}

function log(...args) {
  console.log(`[e2e ${fmtMs(performance.now())}]`, ...args);
}

// ---------------------------------------------------------------------------------------------
// page helpers

/**
 * Opens a new browser context + page with error collection. Returns helpers; call
 * `await p.finish()` at the end of the test to assert that nothing went wrong.
 */
async function openPage(browser, baseUrl, { hash = '', query = '', viewport = DESKTOP, label = 'page', status = '#kite-status', colorScheme = 'dark' } = {}) {
  // The system's scheme: dark unless a test asks (the page follows it when no theme is chosen).
  const context = await browser.newContext({ colorScheme, viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const problems = [];
  const consoleLines = [];
  page.on('console', (msg) => {
    const line = `${msg.type()}: ${msg.text()}`;
    consoleLines.push(line);
    if (VERBOSE) log(`[${label} console] ${line}`);
    if (msg.type() === 'error') {
      const loc = msg.location();
      problems.push(`console error: ${msg.text()}${loc && loc.url ? ` (${loc.url}:${loc.lineNumber})` : ''}`);
    }
  });
  page.on('pageerror', (err) => {
    problems.push(`page error: ${err && err.stack ? err.stack : err}`);
  });
  page.on('crash', () => problems.push('page crashed'));
  page.on('requestfailed', (req) => {
    problems.push(`request failed: ${req.method()} ${req.url()} (${req.failure()?.errorText})`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()} for ${res.url()}`);
  });

  const url = baseUrl + query + (hash ? `#${hash.replace(/^#/, '')}` : '');
  await page.goto(url, { waitUntil: 'load', timeout: 60_000 });

  async function panicText() {
    return page.evaluate(() => {
      const el = document.getElementById('panic-message');
      if (!el) return null;
      const visible = !el.hidden && getComputedStyle(el).display !== 'none';
      const text = el.textContent.trim();
      return visible || text ? text || '(empty but visible)' : null;
    });
  }

  async function describeProblems() {
    const out = [...problems];
    try {
      const p = await panicText();
      if (p) out.push(`#panic-message shown: ${p}`);
    } catch (e) {
      out.push(`could not read #panic-message: ${e.message}`);
    }
    return out;
  }

  return {
    page,
    context,
    problems,
    consoleLines,
    url,
    /** Current parsed data-state JSON of #kite-status. */
    async state() {
      const raw = await page.evaluate((sel) => document.querySelector(sel)?.getAttribute('data-state') ?? null, status);
      if (raw === null) throw new AssertionError(`${status} with a data-state attribute is missing from the page`);
      try {
        return JSON.parse(raw);
      } catch (e) {
        throw new AssertionError(`${status} data-state is not JSON: ${String(raw).slice(0, 300)}`);
      }
    },
    /** Polls the state until pred(state) is truthy; fails early on errors/panic. */
    async waitState(pred, what, timeout = APP_START_TIMEOUT_MS) {
      const t0 = Date.now();
      let last;
      while (Date.now() - t0 < timeout) {
        last = await this.state();
        if (last && pred(last)) return last;
        const bad = await describeProblems();
        if (bad.length) throw new AssertionError(`while waiting for ${what}:\n  ${bad.join('\n  ')}`);
        await sleep(100);
      }
      throw new AssertionError(`timed out after ${fmtMs(timeout)} waiting for ${what}; last data-state: ${JSON.stringify(last)}`);
    },
    async screenshot(file) {
      const buf = await page.screenshot({ type: 'png' });
      if (file) {
        await fsp.mkdir(path.dirname(file), { recursive: true });
        await fsp.writeFile(file, buf);
      }
      return buf;
    },
    async finish() {
      const bad = await describeProblems();
      await context.close().catch(() => {});
      if (bad.length) throw new AssertionError(`problems on ${url}:\n  ${bad.join('\n  ')}`);
    },
    async close() {
      await context.close().catch(() => {});
    },
    tailConsole(n = 25) {
      return consoleLines.slice(-n).join('\n    ');
    },
  };
}

function isNum(x) {
  return typeof x === 'number' && Number.isFinite(x);
}

// What one test saw that another reuses: the defaults as seen on a plain load (the
// Flight tab's default-load test writes them, the bad-parameter test reads them).
const seen = { defaultState: null };

// ---------------------------------------------------------------------------------------------
// harness self-test: server MIME types, Chromium launch, WebGL via swiftshader, PNG decoding.
// Runs against a throw-away page in a temporary folder, independent of the app.

const SELFTEST_HTML = `<!DOCTYPE html><html><head><meta charset="utf-8"><title>selftest</title>
<link rel="icon" href="favicon.svg" type="image/svg+xml"></head>
<body style="margin:0;background:#fff">
<canvas id="c2d" width="200" height="120"></canvas><canvas id="cgl" width="200" height="120"></canvas>
<div id="out" data-state="{}"></div>
<script>
(async () => {
  const r = {};
  const c = document.getElementById('c2d').getContext('2d');
  const g = c.createLinearGradient(0, 0, 200, 0); g.addColorStop(0, '#f29b1d'); g.addColorStop(1, '#37a3f0');
  c.fillStyle = g; c.fillRect(0, 0, 200, 120); c.fillStyle = '#000'; c.font = '20px sans-serif'; c.fillText('kiteloop', 40, 70);
  const gl = document.getElementById('cgl').getContext('webgl2') || document.getElementById('cgl').getContext('webgl');
  r.webgl = !!gl;
  if (gl) { gl.clearColor(0.1, 0.6, 0.3, 1); gl.clear(gl.COLOR_BUFFER_BIT); r.renderer = gl.getParameter(gl.RENDERER); }
  const { instance } = await WebAssembly.instantiateStreaming(fetch('add.wasm'));
  r.wasm_add = instance.exports.add(2, 40);
  document.getElementById('out').dataset.state = JSON.stringify(r);
})();
</script></body></html>`;

// (module (func (export "add") (param i32 i32) (result i32) local.get 0 local.get 1 i32.add))
const ADD_WASM = Buffer.from(
  '0061736d0100000001070160027f7f017f030201000707010361646400000a09010700200020016a0b',
  'hex',
);

test(
  'harness self-test: static server, Chromium, WebGL, wasm MIME, PNG decoder',
  async ({ browser }) => {
    const dir = await fsp.mkdtemp(path.join(os.tmpdir(), 'kiteloop-e2e-selftest-'));
    await fsp.writeFile(path.join(dir, 'index.html'), SELFTEST_HTML);
    await fsp.writeFile(path.join(dir, 'add.wasm'), ADD_WASM);
    await fsp.copyFile(path.join(ROOT, 'assets', 'favicon.svg'), path.join(dir, 'favicon.svg')).catch(async () => {
      await fsp.writeFile(path.join(dir, 'favicon.svg'), '<svg xmlns="http://www.w3.org/2000/svg"/>');
    });
    const srv = await startServer({ root: dir, port: 0 });
    try {
      // server checks, without the browser
      const wasmRes = await fetch(srv.url + 'add.wasm');
      assert(wasmRes.headers.get('content-type') === 'application/wasm', `wasm served as ${wasmRes.headers.get('content-type')}`);
      const missing = await fetch(srv.url + 'nope.js');
      assert(missing.status === 404, `missing file gave ${missing.status}`);
      const escape = await fetch(srv.url + '..%2f..%2fetc%2fpasswd');
      assert(escape.status === 400 || escape.status === 404, `path escape gave ${escape.status}`);

      const p = await openPage(browser, srv.url, { viewport: { width: 400, height: 200 }, label: 'selftest', status: '#out' });
      const st = await p.waitState((s) => 'wasm_add' in s, 'selftest page script', 30_000);
      assert(st.wasm_add === 42, `wasm add(2, 40) gave ${st.wasm_add}`);
      assert(st.webgl, 'no WebGL context in headless Chromium (swiftshader flags?)');
      const img = decodePng(await p.screenshot());
      assert(img.width === 400 && img.height === 200, `screenshot is ${img.width}x${img.height}`);
      const px = (x, y) => Array.from(img.data.subarray((y * img.width + x) * img.channels, (y * img.width + x) * img.channels + 3));
      const [r, g, b] = px(5, 60); // left edge of the gradient: #f29b1d
      assert(Math.abs(r - 0xf2) < 12 && Math.abs(g - 0x9b) < 12 && Math.abs(b - 0x1d) < 12, `2D canvas pixel is ${[r, g, b]}`);
      const [gr, gg, gb] = px(300, 60); // WebGL clear colour (0.1, 0.6, 0.3)
      assert(Math.abs(gr - 26) < 6 && Math.abs(gg - 153) < 6 && Math.abs(gb - 77) < 6, `WebGL canvas pixel is ${[gr, gg, gb]}`);
      const [wr, wg, wb] = px(200, 180); // page background below the canvases
      assert(wr === 255 && wg === 255 && wb === 255, `background pixel is ${[wr, wg, wb]}`);
      assertNotBlank(img, 'selftest screenshot');
      log(`  selftest: WebGL renderer ${st.renderer}`);
      await p.finish();
      // a flat picture must be reported as blank
      let threw = false;
      try {
        assertNotBlank({ width: 2, height: 2, channels: 3, data: Buffer.alloc(12, 7) });
      } catch {
        threw = true;
      }
      assert(threw, 'assertNotBlank accepted a flat image');
    } finally {
      await srv.close();
      await fsp.rm(dir, { recursive: true, force: true });
    }
  },
  { timeout: 60_000, selftest: true },
);

// ---------------------------------------------------------------------------------------------
// Helpers the app tests share

// The native CLI's `kiteloop study paper` means (N, to 0.01 N; tests/study.rs checks the
// same runs natively). The page runs the same core compiled to wasm32, so the means agree to
// far better than the tolerance below (1 N, 0.05 %).
const STUDY_MEANS_N = {
  'centred down seed': 1711.03, 'centred down houska-diehl': 2745.72,
  'centred up seed': 1706.43, 'centred up houska-diehl': 2725.27,
  'off-centre down seed': 1522.32, 'off-centre down houska-diehl': 2399.04,
  'off-centre up seed': 1510.5, 'off-centre up houska-diehl': 2369.77,
};

/** Focus the canvas (eframe listens for keys on it), clicking right of a left side panel. */
async function focusCanvas(p) {
  const box = await p.page.locator('#kiteloop_canvas').boundingBox();
  assert(box, 'canvas has no bounding box');
  await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.3);
  await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
}

/**
 * `kiteloop ARGS…`, parsed as JSON. KITELOOP_CLI names a built binary (scripts/test.sh passes
 * the one its test-core stage has just built from the same tree); otherwise cargo runs it
 * from profile ci, which builds it when needed (release code without LTO, the same numbers).
 */
function cliJson(args) {
  const [cmd, argv] = process.env.KITELOOP_CLI
    ? [process.env.KITELOOP_CLI, args]
    : ['cargo', ['run', '--profile', 'ci', '--quiet', '--no-default-features', '--bin', 'kiteloop', '--', ...args]];
  return JSON.parse(execFileSync(cmd, argv, { cwd: ROOT, encoding: 'utf8', maxBuffer: 64 << 20 }));
}

function relClose(a, b, tol, what) {
  assert(isNum(a) && isNum(b), `${what}: not numbers (${a}, ${b})`);
  const rel = Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);
  assert(rel <= tol, `${what}: page ${a} vs CLI ${b} (relative ${rel.toExponential(2)} > ${tol})`);
}

// ---------------------------------------------------------------------------------------------
// app tests (dist/): one file a tab (e2e/tabs/), the shell's own, and the cross-cutting ones

const deps = {
  test, assert, openPage, log, OUT, DIST, ROOT, HERE, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs,
  CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, relClose, focusCanvas, VERBOSE,
  APP_START_TIMEOUT_MS, STUDY_MEANS_N, REQUIRED_KEYS, TEST_TIMEOUT_MS, AssertionError, seen,
};
registerFlightTests(deps);
registerShippingTests(deps);
registerReproduceTests(deps);
registerCompareTests(deps);
registerExploreTests(deps);
registerTowingTests(deps);
registerShipTests(deps);
registerShellTests(deps);
registerScreenTests(deps);
registerAccessTests(deps);
registerLaptopTests(deps);
registerWindTests(deps);

// ---------------------------------------------------------------------------------------------
// main

async function main() {
  const argv = process.argv.slice(2);
  const selftestOnly = argv.includes('--selftest');
  const gi = argv.indexOf('--grep');
  const grep = gi >= 0 ? argv[gi + 1] : null;

  let selected = tests.filter((t) => (selftestOnly ? t.selftest : true));
  // E2E_GREP=text runs only the tests whose name contains it (plus nothing else), to look
  // at one test while working on it; the test command always runs them all.
  if (process.env.E2E_GREP) selected = selected.filter((t) => t.selftest || t.name.includes(process.env.E2E_GREP));
  if (grep) selected = selected.filter((t) => t.name.includes(grep));

  const results = [];
  const hardStop = setTimeout(() => {
    console.error(`e2e: total budget of ${fmtMs(TOTAL_BUDGET_MS)} exceeded, aborting`);
    console.log(`${results.filter((r) => r.ok).length} passed, ${selected.length - results.filter((r) => r.ok).length} failed`);
    process.exit(1);
  }, TOTAL_BUDGET_MS);
  hardStop.unref();

  let srv = null;
  const needsDist = selected.some((t) => !t.selftest);
  let setupError = null;
  if (needsDist) {
    if (!fs.existsSync(path.join(DIST, 'index.html'))) {
      setupError = new AssertionError(`${DIST}/index.html not found: build first with \`TRUNK_OFFLINE=true trunk build --release\``);
    } else if (fs.readFileSync(path.join(DIST, 'index.html'), 'utf8').includes('.well-known/trunk/ws')) {
      setupError = new AssertionError(
        `${DIST} was written by \`trunk serve\` (it has the live-reload script, which fails without trunk's server): ` +
          'rebuild with `TRUNK_OFFLINE=true trunk build --release`',
      );
    } else {
      srv = await startServer({ root: DIST, port: 0 });
      log(`serving ${DIST} at ${srv.url}`);
    }
  }

  let browser = null;
  if (!fs.existsSync(CHROMIUM)) {
    setupError = new AssertionError(`Chromium not found at ${CHROMIUM} (scripts/install-tools.sh --browser installs it)`);
  } else {
    try {
      browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS, timeout: 60_000 });
      log(`launched ${CHROMIUM} ${browser.version()}`);
    } catch (e) {
      setupError = e;
    }
  }

  // Warm-ups start now and run beside the other tests; their tests go last.
  const warm = new Map();
  for (const t of selected) {
    if (t.warmup && browser && !setupError) {
      const started = t.warmup({ browser, url: srv?.url });
      started.catch(() => {}); // reported when its test runs
      warm.set(t, started);
    }
  }
  selected = [...selected.filter((t) => !t.warmup), ...selected.filter((t) => t.warmup)];

  for (const t of selected) {
    const t0 = performance.now();
    let err = null;
    if (setupError && !(t.selftest && browser)) {
      err = setupError;
    } else {
      let timer;
      try {
        await Promise.race([
          (async () => t.fn({ browser, url: srv?.url, warm: await warm.get(t) }))(),
          new Promise((_, reject) => {
            timer = setTimeout(() => reject(new Error(`test timed out after ${fmtMs(t.timeout)}`)), t.timeout);
          }),
        ]);
      } catch (e) {
        err = e;
      } finally {
        clearTimeout(timer);
      }
    }
    const ms = performance.now() - t0;
    results.push({ name: t.name, ok: !err, ms, err });
    if (err) {
      log(`not ok - ${t.name} (${fmtMs(ms)})`);
      console.log(`    ${String(err.stack && !(err instanceof AssertionError) ? err.stack : err.message).split('\n').join('\n    ')}`);
    } else {
      log(`ok - ${t.name} (${fmtMs(ms)})`);
    }
  }

  if (browser) await browser.close().catch(() => {});
  if (srv) await srv.close();

  const passed = results.filter((r) => r.ok).length;
  const failed = results.length - passed;
  if (fs.existsSync(OUT)) log(`screenshots in ${OUT}`);
  console.log(`${passed} passed, ${failed} failed`);
  process.exitCode = failed || results.length === 0 ? 1 : 0;
}

main().catch((e) => {
  console.error(e);
  console.log(`0 passed, ${tests.length} failed`);
  process.exit(1);
});
