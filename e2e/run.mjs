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
import zlib from 'node:zlib';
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
import { registerWindTests } from './wind.mjs';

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
const TOTAL_BUDGET_MS = 12 * 60_000; // hard stop for the whole run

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
async function openPage(browser, baseUrl, { hash = '', query = '', viewport = DESKTOP, label = 'page', status = '#kite-status' } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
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

// Defaults as seen on a plain load, reused by the bad-parameter test.
let defaultState = null;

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
// app tests (dist/)

test('default load: state keys, time advances, traction plausible, canvas rendered (desktop + phone)', async ({ browser, url }) => {
  const p = await openPage(browser, url, { viewport: DESKTOP, label: 'desktop' });
  try {
    const first = await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'data-state.frames > 10');
    const missing = REQUIRED_KEYS.filter((k) => !(k in first));
    assert(missing.length === 0, `data-state lacks keys ${missing.join(', ')}: ${JSON.stringify(first)}`);
    assert(Array.isArray(first.warnings), `warnings is not an array: ${JSON.stringify(first.warnings)}`);
    assert(first.warnings.length === 0, `default load has warnings: ${JSON.stringify(first.warnings)}`);
    assert(first.running === true, `running is ${first.running} on a default load`);
    assert(first.crashed === null, `crashed is ${JSON.stringify(first.crashed)} on a default load`);
    for (const k of ['sim_time_s', 'traction_n', 'cycles', 'mean_traction_n', 'frames']) {
      assert(isNum(first[k]), `${k} is not a finite number: ${JSON.stringify(first[k])}`);
    }
    assert(typeof first.direction === 'string' && first.direction, `direction: ${JSON.stringify(first.direction)}`);
    assert(typeof first.model === 'string' && first.model, `model: ${JSON.stringify(first.model)}`);
    const text = (await p.page.textContent('#kite-status')).trim();
    assert(text && text !== 'Loading…', `#kite-status text not updated: ${JSON.stringify(text)}`);
    defaultState = first;

    const t0 = first.sim_time_s;
    await sleep(2000);
    const later = await p.state();
    assert(later.sim_time_s > t0, `sim_time_s did not advance over 2 s: ${t0} -> ${later.sim_time_s}`);
    // The live run is stepped in the Web Worker, not on the drawing thread.
    assert(later.worker === true, `the simulation worker is not in use: worker = ${JSON.stringify(later.worker)}`);
    assert(later.baseline_steps === later.steps, `baseline not in lockstep: ${later.baseline_steps} vs ${later.steps} steps`);
    assert(later.frames > first.frames, `frames did not advance: ${first.frames} -> ${later.frames}`);

    // The kite may need a moment to power up after launch: allow some seconds to get into range.
    const inRange = (s) => isNum(s.traction_n) && s.traction_n >= 500 && s.traction_n <= 4000;
    await p.waitState(inRange, 'traction_n within 500..4000 N', 20_000);

    const desk = decodePng(await p.screenshot(path.join(OUT, 'desktop.png')));
    assert(desk.width === DESKTOP.width && desk.height === DESKTOP.height, `desktop screenshot ${desk.width}x${desk.height}`);
    const ds = assertNotBlank(desk, 'desktop screenshot');
    log(`  desktop.png: ${ds.distinctColors} colours, luma sd ${ds.lumaStd.toFixed(1)}`);
    await p.finish();
  } catch (e) {
    if (VERBOSE || !(e instanceof AssertionError)) log(`  console tail:\n    ${p.tailConsole()}`);
    await p.close();
    throw e;
  }

  const ph = await openPage(browser, url, { viewport: PHONE, label: 'phone' });
  try {
    await ph.waitState((s) => isNum(s.frames) && s.frames > 10, 'phone: data-state.frames > 10');
    const img = decodePng(await ph.screenshot(path.join(OUT, 'phone.png')));
    assert(img.width === PHONE.width && img.height === PHONE.height, `phone screenshot ${img.width}x${img.height}`);
    const s = assertNotBlank(img, 'phone screenshot');
    log(`  phone.png: ${s.distinctColors} colours, luma sd ${s.lumaStd.toFixed(1)}`);
    await ph.finish();
  } catch (e) {
    await ph.close();
    throw e;
  }
});

// ---------------------------------------------------------------------------------------------
// The native CLI's `kiteloop study paper` means (N, to 0.01 N; tests/study.rs checks the
// same runs natively). The page runs the same core compiled to wasm32, so the means agree to
// far better than the tolerance below (1 N, 0.05 %).
const STUDY_MEANS_N = {
  'centred down seed': 1711.03, 'centred down houska-diehl': 2745.72,
  'centred up seed': 1706.43, 'centred up houska-diehl': 2725.27,
  'off-centre down seed': 1522.32, 'off-centre down houska-diehl': 2399.04,
  'off-centre up seed': 1510.5, 'off-centre up houska-diehl': 2369.77,
};

registerShippingTests({ test, assert, openPage, log, OUT, DIST, ROOT, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs, CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, VERBOSE, APP_START_TIMEOUT_MS, STUDY_MEANS_N });

test('#path.direction=up selects up-loops', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'path.direction=up', label: 'up' });
  try {
    const s = await p.waitState((s) => isNum(s.frames) && s.frames > 2, 'data-state.frames > 2');
    assert(s.direction === 'up', `direction is ${JSON.stringify(s.direction)}, expected "up"`);
    assert(Array.isArray(s.warnings) && s.warnings.length === 0, `warnings: ${JSON.stringify(s.warnings)}`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('bad URL parameters give warnings, defaults stay, no console error', async ({ browser, url }) => {
  const hash = 'bogus.key=1&path.width_deg=banana&wind.speed_ref_m_s=9999';
  const p = await openPage(browser, url, { hash, label: 'bad-params' });
  try {
    const s = await p.waitState((s) => isNum(s.frames) && s.frames > 2, 'data-state.frames > 2');
    assert(Array.isArray(s.warnings) && s.warnings.length > 0, `expected warnings, got ${JSON.stringify(s.warnings)}`);
    const all = JSON.stringify(s.warnings);
    for (const key of ['bogus.key', 'path.width_deg', 'wind.speed_ref_m_s']) {
      assert(all.includes(key), `warnings do not mention ${key}: ${all}`);
    }
    if (defaultState) {
      assert(s.direction === defaultState.direction, `direction ${s.direction} != default ${defaultState.direction}`);
      assert(s.model === defaultState.model, `model ${s.model} != default ${defaultState.model}`);
    } else {
      assert(typeof s.direction === 'string' && typeof s.model === 'string', 'direction/model missing');
    }
    assert(s.crashed === null, `crashed after bad parameters: ${JSON.stringify(s.crashed)}`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('P shows the Reproduce tab, Enter runs the paper in the page: eight runs on workers, the CLI\'s means', async ({ browser, url }) => {
  const p = await openPage(browser, url, { label: 'study' });
  try {
    await p.waitState((s) => isNum(s.frames) && s.frames > 5, 'frames > 5');
    const box = await p.page.locator('#kiteloop_canvas').boundingBox();
    await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.45);
    await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
    await p.page.keyboard.press('p');
    // P only shows the tab (it used to start the runs from anywhere, stopping the flight).
    const shown = await p.waitState((s) => s.tab === 'study', 'the Reproduce tab', 15_000);
    assert(shown.study.state === 'idle', `P started the study: ${JSON.stringify(shown.study)}`);
    // The tab's run button has the keyboard focus: Enter presses it.
    await sleep(300);
    await p.page.keyboard.press('Enter');
    const running = await p.waitState((s) => s.study && s.study.state !== 'idle', 'study started', 15_000);
    if (running.study.state === 'running') {
      assert(running.study.in_workers === true, `study not on workers: ${JSON.stringify(running.study)}`);
    }
    const done = await p.waitState((s) => s.study && ['done', 'failed'].includes(s.study.state), 'study done', 120_000);
    const st = done.study;
    assert(st.state === 'done', `study failed: ${JSON.stringify(st)}`);
    assert(st.findings_reproduced === 4, `findings reproduced ${st.findings_reproduced}, expected 4 (as the CLI)`);
    assert(st.rows_within_3pct === 0, `rows within 3 % ${st.rows_within_3pct}, expected 0 (as the CLI)`);
    assert(Array.isArray(st.runs) && st.runs.length === 8, `runs: ${JSON.stringify(st.runs)}`);
    for (const r of st.runs) {
      const key = `${r.case} ${r.direction} ${r.model}`;
      const want = STUDY_MEANS_N[key];
      assert(isNum(want), `unexpected run ${key}`);
      assert(Math.abs(r.mean_traction_n - want) <= 1.0, `${key}: mean ${r.mean_traction_n} N, CLI ${want} N (tolerance 1 N)`);
    }
    // The same bits as natively and in wasm under Node (tests/core.rs pins them).
    const cd = st.runs.find((r) => r.case === 'centred' && r.direction === 'down' && r.model === 'seed');
    assert(cd.fingerprint.mean_bits === '409abc1d002d99b4' && cd.fingerprint.curve_hash === 'e6f8e57b45ae613f',
      `centred down-loop fingerprint in the page ${JSON.stringify(cd.fingerprint)}, natively {409abc1d002d99b4, e6f8e57b45ae613f}`);
    console.log(`[e2e]   study in the page: ${st.wall_s.toFixed(2)} s`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

/** Scroll the central panel by `dy` pixels (mouse wheel over the canvas). */
async function scrollCanvas(p, dy) {
  const box = await p.page.locator('#kiteloop_canvas').boundingBox();
  await p.page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.6);
  await p.page.mouse.wheel(0, dy);
  await sleep(600);
}

/** Open `hash` (and `query`), wait for the Validation section's two checks, return the status. */
async function validated(p, what) {
  await p.waitState((s) => s.tab === 'study' && s.validation && s.validation.state !== 'idle', `${what}: the checks started on open`, 60_000);
  const done = await p.waitState((s) => ['done', 'failed'].includes(s.validation.state), `${what}: both checks done`, 240_000);
  assert(done.validation.state === 'done', `${what}: the checks failed: ${done.validation.error}`);
  return done.validation;
}

test('#view=reproduce&validate runs the Validation section in the page: ACADO\'s orbit as the CLI replays it, the pinned fingerprint, on workers (English) and on the page (French, ?worker=0): both builds', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'view=reproduce&validate', label: 'validate' });
  try {
    const v = await validated(p, 'English');
    assert(v.passed === true && v.acado.passed === true && v.fingerprint.passed === true, `validation: ${JSON.stringify(v)}`);
    const cli = cliJson(['validate', 'acado', '--format', 'json']);
    assert(cli.passed === true, `CLI: ${JSON.stringify(cli.max_abs_dev)}`);
    for (const k of Object.keys(cli.max_abs_dev)) {
      relClose(v.acado.max_abs_dev[k], cli.max_abs_dev[k], 1e-12, `worst |Δ ${k}|`);
    }
    relClose(v.acado.mean_power_nodes_w, cli.mean_power_nodes_w, 1e-12, 'mean power at the nodes');
    relClose(v.acado.peak_tension_n, cli.peak_tension_n, 1e-12, 'peak tension');
    assert(v.acado.steps === cli.steps && v.acado.nodes === cli.nodes.length, `steps ${v.acado.steps}/${cli.steps}, nodes ${v.acado.nodes}/${cli.nodes.length}`);
    // The same bits as the native build, not only the same numbers to 1e-12.
    assert(v.acado.state_hash === cli.state_hash, `replay's bits: page ${v.acado.state_hash}, CLI ${cli.state_hash}`);
    const f = v.fingerprint;
    assert(f.steps === 1_000_000 && f.computed.mean_bits === '409abc1d002d99b4' && f.computed.curve_hash === 'e6f8e57b45ae613f',
      `fingerprint in the page ${JSON.stringify(f)}, natively {409abc1d002d99b4, e6f8e57b45ae613f}`);
    assert(f.workers > 0, `the checks ran on ${f.workers} workers, not on the pool`);
    console.log(`[e2e]   validation on ${f.workers} workers: ACADO replay ${v.acado.wall_ms.toFixed(1)} ms (CLI ${(cli.wall_time_s * 1e3).toFixed(1)} ms); ` +
      `fingerprint ${f.wall_s.toFixed(1)} s wall, ${f.compute_s.toFixed(1)} s flying`);
    await scrollCanvas(p, 3000);
    await p.screenshot(path.join(OUT, 'validation-desktop-en.png'));
    await p.page.setViewportSize(PHONE);
    await sleep(800);
    await scrollCanvas(p, 1400);
    await p.screenshot(path.join(OUT, 'validation-phone-en.png'));
    await scrollCanvas(p, 1400);
    await p.screenshot(path.join(OUT, 'validation-phone-en-2.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
  // The page's own build (opt-level z) computes the same bits as the workers' (opt-level 3).
  const fr = await openPage(browser, url, { query: '?lang=fr&worker=0', hash: 'view=reproduce&validate', label: 'validate-fr' });
  try {
    const v = await validated(fr, 'French');
    assert(v.passed === true, `validation in French: ${JSON.stringify(v)}`);
    const f = v.fingerprint;
    assert(f.workers === 0, `?worker=0: the checks ran on ${f.workers} workers`);
    assert(f.computed.mean_bits === '409abc1d002d99b4' && f.computed.curve_hash === 'e6f8e57b45ae613f', `page build's fingerprint ${JSON.stringify(f)}`);
    console.log(`[e2e]   validation on the page: ACADO replay ${v.acado.wall_ms.toFixed(1)} ms; fingerprint ${f.wall_s.toFixed(1)} s wall, ${f.compute_s.toFixed(1)} s flying`);
    await scrollCanvas(fr, 3000);
    await fr.screenshot(path.join(OUT, 'validation-desktop-fr.png'));
    await fr.page.setViewportSize(PHONE);
    await sleep(800);
    await scrollCanvas(fr, 1400);
    await fr.screenshot(path.join(OUT, 'validation-phone-fr.png'));
    await scrollCanvas(fr, 1400);
    await fr.screenshot(path.join(OUT, 'validation-phone-fr-2.png'));
    await fr.finish();
  } catch (e) {
    await fr.close();
    throw e;
  }
}, { timeout: 600_000 });

// ---------------------------------------------------------------------------------------------
// Compare, faults and malformed links

/** Focus the canvas (eframe listens for keys on it), clicking right of a left side panel. */
async function focusCanvas(p) {
  const box = await p.page.locator('#kiteloop_canvas').boundingBox();
  assert(box, 'canvas has no bounding box');
  await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.3);
  await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
}

/** `kiteloop compare --format json` with these --set values (the CLI the study stage built). */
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

function cliCompare(sets) {
  return cliJson(['compare', '--format', 'json', ...sets.flatMap((kv) => ['--set', kv])]);
}

function relClose(a, b, tol, what) {
  assert(isNum(a) && isNum(b), `${what}: not numbers (${a}, ${b})`);
  const rel = Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);
  assert(rel <= tol, `${what}: page ${a} vs CLI ${b} (relative ${rel.toExponential(2)} > ${tol})`);
}

test('#view=compare flies both directions in lockstep; its numbers equal the CLI compare\'s', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'view=compare', label: 'compare' });
  try {
    const s0 = await p.waitState((s) => s.tab === 'compare' && s.compare && s.frames > 3, 'the compare tab');
    assert(s0.workers >= 1, `workers: ${s0.workers}`);
    await focusCanvas(p);
    await p.page.keyboard.press('4'); // max
    const s1 = await p.waitState(
      (s) => s.compare && s.compare.down.cycles >= 3 && s.compare.up.cycles >= 3,
      'three loops in each direction',
      90_000,
    );
    assert(/^After /.test(s1.compare.verdict), `verdict: ${s1.compare.verdict}`);
    await p.page.keyboard.press('Space');
    await p.waitState((s) => s.running === false && s.worker_settled !== false, 'paused and settled', 15_000);
    await sleep(400);
    const s = await p.state();
    const c = s.compare;
    assert(c.steps[0] === c.steps[1], `runs not in lockstep: steps ${JSON.stringify(c.steps)}`);
    const seconds = c.steps[0] * 0.001;
    const cli = cliCompare([`sim.discard_s=${s.discard_s}`, `sim.duration_s=${seconds}`]);
    assert(cli.down.steps === c.steps[0], `CLI took ${cli.down.steps} steps, the page ${c.steps[0]}`);
    relClose(c.down.mean_traction_n, cli.down.mean_traction_n, 1e-9, 'down-loops mean');
    relClose(c.up.mean_traction_n, cli.up.mean_traction_n, 1e-9, 'up-loops mean');
    relClose(c.difference_pct, cli.difference_pct, 1e-9, 'difference %');
    relClose(c.standard_error_pct, cli.standard_error_pct, 1e-9, 'standard error %');
    assert(c.down.cycles === cli.down.cycles && c.up.cycles === cli.up.cycles, `loops: page ${c.down.cycles}/${c.up.cycles}, CLI ${cli.down.cycles}/${cli.up.cycles}`);
    assert(c.verdict === cli.verdict, `verdicts differ:\n  page ${c.verdict}\n  CLI  ${cli.verdict}`);
    console.log(`[e2e]   compare after ${seconds.toFixed(1)} s: ${c.verdict}`);
    await p.screenshot(path.join(OUT, 'compare-desktop.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

/** `kiteloop sweep --format json` with these arguments. */
function cliSweep(args) {
  return cliJson(['sweep', '--format', 'json', ...args]);
}

test('#view=explore&vary=… runs the sweep on workers at once; its rows equal kiteloop sweep\'s; a bad vary is named', async ({ browser, url }) => {
  const hash = 'view=explore&vary=path.width_deg:30:50:3&sim.duration_s=60&sim.discard_s=20';
  const t0 = Date.now();
  const p = await openPage(browser, url, { hash, label: 'explore' });
  try {
    const s0 = await p.waitState((s) => s.tab === 'explore' && s.explore && s.explore.state !== 'idle', 'the sweep to start');
    assert(s0.warnings.length === 0, `warnings: ${JSON.stringify(s0.warnings)}`);
    if (s0.explore.state === 'running') {
      assert(s0.explore.workers >= 1, `sweep not on workers: ${JSON.stringify({ ...s0.explore, rows: undefined })}`);
    }
    // Rows arrive while it runs; progress only grows.
    let last = 0;
    let sawPartial = false;
    const done = await p.waitState((s) => {
      const e = s.explore;
      assert(e.progress >= last - 1e-12, `progress fell from ${last} to ${e.progress}`);
      last = e.progress;
      if (e.state === 'running' && e.rows.length > 0 && e.rows.length < 6) sawPartial = true;
      return e.state === 'done';
    }, 'explore.state == "done"', 90_000);
    const pageS = (Date.now() - t0) / 1000;
    const rows = done.explore.rows;
    assert(done.explore.progress === 1, `progress at the end: ${done.explore.progress}`);
    assert(rows.length === 6, `rows: ${rows.length}, expected 3 widths × 2 directions`);
    const t1 = Date.now();
    const cli = cliSweep(['--vary', 'path.width_deg=30:50:3', '--set', 'sim.duration_s=60', '--set', 'sim.discard_s=20']);
    const cliS = (Date.now() - t1) / 1000;
    assert(cli.rows.length === rows.length, `CLI ${cli.rows.length} rows, page ${rows.length}`);
    for (let i = 0; i < rows.length; i++) {
      const [a, b] = [rows[i], cli.rows[i]];
      const what = `row ${i}`;
      assert(a.direction === b.direction && a.model === b.model && a.crashed === b.crashed,
        `${what}: page ${a.direction}/${a.model}/crashed ${a.crashed}, CLI ${b.direction}/${b.model}/crashed ${b.crashed}`);
      assert(JSON.stringify(a.values) === JSON.stringify(b.values), `${what}: values ${JSON.stringify(a.values)} vs ${JSON.stringify(b.values)}`);
      for (const k of ['mean_traction_n', 'amplitude_pct', 'del_n']) relClose(a[k], b[k], 1e-9, `${what} ${k}`);
    }
    console.log(`[e2e]   sweep of ${rows.length} runs: page ${pageS.toFixed(1)} s from load (rows seen while running: ${sawPartial}), CLI ${cliS.toFixed(1)} s`);
    await p.screenshot(path.join(OUT, 'explore-desktop.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
  const bad = await openPage(browser, url, { hash: 'view=explore&vary=path.width_deg:30:50:1', label: 'explore-bad' });
  try {
    const s = await bad.waitState((s) => isNum(s.frames) && s.frames > 2, 'frames > 2');
    const all = JSON.stringify(s.warnings);
    assert(/vary path\.width_deg: N = 1 points; allowed 2 to 200/.test(all), `warnings do not name the bad vary: ${all}`);
    assert(s.tab === 'explore' && s.explore.state === 'idle', `a bad vary started a sweep: ${JSON.stringify(s.explore)}`);
    await bad.finish();
  } catch (e) {
    await bad.close();
    throw e;
  }
  // A two-key grid draws a heat map: screenshots at desktop and phone width (to look at).
  const grid = 'view=explore&vary=path.width_deg:30:50:3&vary=path.height_deg:10:20:3&directions=down&sim.duration_s=40&sim.discard_s=15';
  for (const [viewport, name] of [[DESKTOP, 'explore-heat-desktop.png'], [PHONE, 'explore-heat-phone.png']]) {
    const g = await openPage(browser, url, { hash: grid, viewport, label: `explore-grid-${viewport.width}` });
    try {
      const s = await g.waitState((s) => s.explore && s.explore.state === 'done', 'the grid sweep done', 90_000);
      assert(s.explore.rows.length === 9, `grid rows: ${s.explore.rows.length}, expected 3 × 3`);
      await g.screenshot(path.join(OUT, name));
      if (viewport === DESKTOP) {
        // Hover the top-right cell: its numbers show (a screenshot to look at).
        await g.page.mouse.move(1000, 240);
        await sleep(600);
        await g.screenshot(path.join(OUT, 'explore-heat-hover.png'));
      }
      await g.finish();
    } catch (e) {
      await g.close();
      throw e;
    }
  }
}, { timeout: 400_000 });

// ---------------------------------------------------------------------------------------------
// Towing

test('#view=towing&wind.angle_deg=60 flies; towing.forward_mean_n equals kiteloop run\'s for the same steps', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'view=towing&wind.angle_deg=60', label: 'towing' });
  try {
    const s0 = await p.waitState((s) => s.tab === 'towing' && s.towing && s.frames > 3, 'the towing tab');
    assert(s0.warnings.length === 0, `warnings: ${JSON.stringify(s0.warnings)}`);
    assert(s0.towing.wind_angle_deg === 60, `wind angle ${s0.towing.wind_angle_deg}`);
    await focusCanvas(p);
    await p.page.keyboard.press('4'); // max
    await p.waitState((s) => s.towing && s.towing.cycles >= 3, 'three loops averaged', 90_000);
    await p.page.keyboard.press('Space');
    await p.waitState((s) => s.running === false && s.worker_settled !== false, 'paused and settled', 15_000);
    await sleep(400);
    const t = (await p.state()).towing;
    const seconds = t.steps * 0.001;
    const cli = cliJson(['run', '--format', 'json', '--set', 'wind.angle_deg=60',
      '--set', `sim.discard_s=${t.discard_s}`, '--set', `sim.duration_s=${seconds}`]);
    assert(cli.steps === t.steps, `CLI took ${cli.steps} steps, the page ${t.steps}`);
    relClose(t.forward_mean_n, cli.forward_mean_n, 1e-9, 'forward mean');
    relClose(t.side_mean_n, cli.side_mean_n, 1e-9, 'sideways mean');
    relClose(t.theory_mean_n, cli.theory_mean_n, 1e-9, 'crosswind law mean');
    relClose(t.heel_moment_nm, cli.heel_moment_mean_nm, 1e-9, 'heeling moment');
    console.log(`[e2e]   towing at 60° after ${seconds.toFixed(1)} s: forward ${(t.forward_mean_n / 1e3).toFixed(3)} kN, sideways ${(t.side_mean_n / 1e3).toFixed(3)} kN (CLI equal)`);
    await p.screenshot(path.join(OUT, 'towing-desktop.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('#view=towing&polar=on computes the polar in the page; its rows equal kiteloop polar\'s; no console error', async ({ browser, url }) => {
  const runs = [['on', 32, []]];
  // E2E_POLAR_BEST=1 then times the 416-run polar with the best placement in the same page
  // (its workers warm), asked for by the link's hash.
  if (process.env.E2E_POLAR_BEST) runs.push(['best', 416, ['--best', 'path.offset_azimuth_deg=-60:60:13']]);
  const p = await openPage(browser, url, { hash: 'view=towing&polar=on', label: 'towing-polar' });
  try {
    for (const [how, n, best] of runs) {
      if (how !== 'on') {
        await p.page.evaluate((h) => { window.location.hash = h; }, `view=towing&polar=${how}`);
      }
      const mine = (q) => q.runs === n && q.best === (how === 'best');
      await p.waitState((s) => s.towing && s.towing.polar.state !== 'idle' && mine(s.towing.polar), `the ${how} polar to start`);
      let last = 0;
      let workers = 0;
      const done = await p.waitState((s) => {
        const q = s.towing.polar;
        assert(q.progress >= last - 1e-12, `progress fell from ${last} to ${q.progress}`);
        last = q.progress;
        workers = Math.max(workers, q.workers);
        return q.state === 'done';
      }, 'towing.polar.state == "done"', how === 'best' ? 600_000 : 120_000);
      const q = done.towing.polar;
      assert(q.runs === n && q.runs_done === n, `runs ${q.runs_done}/${q.runs}, expected ${n}`);
      // The polar is a job of the worker pool, not stepped on the page's thread.
      assert(workers >= 1, `the polar ran on ${workers} batch workers`);
      assert(q.rows.length === 32, `rows: ${q.rows.length}, expected 16 angles × 2 directions`);
      const t0 = Date.now();
      const cli = cliJson(['polar', '--format', 'json', '--wind-angles', '0:150:16', ...best,
        '--set', 'sim.duration_s=120', '--set', 'sim.discard_s=40']);
      const cliS = (Date.now() - t0) / 1000;
      assert(cli.rows.length === q.rows.length, `CLI ${cli.rows.length} rows, page ${q.rows.length}`);
      for (let i = 0; i < q.rows.length; i++) {
        const [a, b] = [q.rows[i], cli.rows[i]];
        assert(a.wind_angle_deg === b.wind_angle_deg && a.direction === b.direction && a.flew === b.flew && a.placement === b.placement,
          `row ${i}: page ${JSON.stringify(a)}, CLI ${JSON.stringify(b)}`);
        if (!a.flew) {
          assert(a.forward_mean_n === null, `row ${i}: no flight with a number ${a.forward_mean_n}`);
        } else {
          relClose(a.forward_mean_n, b.forward_mean_n, 1e-9, `row ${i} forward`);
        }
      }
      const warm = how === 'on' ? 'workers starting with the page' : 'warm workers';
      console.log(`[e2e]   polar (${how}) of ${n} runs in the page on ${workers} workers (${warm}): ${q.elapsed_s.toFixed(1)} s; kiteloop polar: ${cliS.toFixed(1)} s`);
      await p.screenshot(path.join(OUT, `towing-polar-${how}.png`));
    }
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
}, { timeout: 700_000 });

// A closed worker raises no error event: the page takes it for stalled once it has not
// advanced for its deadline (at least 2 s, src/app/engine/heartbeat.rs), never sooner.
test('a terminated simulation worker is noticed within its deadline and the run restarts', async ({ browser, url }) => {
  const p = await openPage(browser, url, { label: 'worker-dies' });
  try {
    const s0 = await p.waitState((s) => s.worker === true && s.sim_time_s > 0.5, 'flying on the worker');
    const workers = p.page.workers();
    assert(workers.length >= 1, 'no worker to terminate');
    // The deadline adapts to the round trips the page saw (src/app/engine/heartbeat.rs): the
    // page must notice within it, plus the status's own 250 ms and this test's polling.
    const deadline = (await p.state()).worker_deadline_ms;
    assert(typeof deadline === 'number' && deadline >= 2000, `worker_deadline_ms ${deadline}`);
    await workers[0].evaluate(() => self.close()).catch(() => {});
    const t0 = Date.now();
    const s1 = await p.waitState((s) => s.worker_restarts >= 1, 'the page noticing the dead worker', 20_000);
    const noticed = Date.now() - t0;
    const most = deadline + 1500;
    // Not sooner than the 2 s floor either (one late answer is not a death).
    assert(noticed >= 1500 && noticed <= most, `noticed after ${noticed} ms (its deadline was ${deadline.toFixed(0)} ms; 1500 to ${most.toFixed(0)} ms)`);
    assert(s1.worker_replaced_reason === 'stalled', `reason ${JSON.stringify(s1.worker_replaced_reason)}`);
    assert(s0.worker_replaced_reason === null, `a reason before: ${s0.worker_replaced_reason}`);
    assert(s1.restarts > s0.restarts, `the run did not restart: ${s0.restarts} -> ${s1.restarts}`);
    const t = s1.sim_time_s;
    await p.waitState((s) => s.worker === true && s.sim_time_s > t + 0.5, 'flying again on a new worker', 20_000);
    console.log(`[e2e]   dead worker noticed after ${noticed} ms (deadline ${deadline.toFixed(0)} ms)`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('a link whose kite crashes shows the crash and its reason; R restarts', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'path.width_deg=110', label: 'crash' });
  try {
    await p.waitState((s) => s.frames > 3, 'frames > 3');
    await focusCanvas(p);
    await p.page.keyboard.press('4');
    const s = await p.waitState((s) => s.crashed !== null, 'the crash', 60_000);
    assert(typeof s.crashed.reason === 'string' && s.crashed.reason.length > 5, `reason: ${JSON.stringify(s.crashed)}`);
    assert(s.running === false, 'still running after the crash');
    await p.screenshot(path.join(OUT, 'crash.png'));
    // The page repaints twice a second while stopped: focus the view again and give each
    // press a few frames to land.
    let restarted = null;
    for (let k = 0; k < 3 && !restarted; k++) {
      await focusCanvas(p);
      await p.page.keyboard.press('r');
      restarted = await p.waitState((x) => x.crashed === null && x.restarts > s.restarts, 'restarted after R', 4_000).catch(() => null);
    }
    assert(restarted, `R did not restart the crashed run: ${JSON.stringify(await p.state())}`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('25 malformed links: defaults for the bad keys, each named, the page keeps running', async ({ browser, url }) => {
  const { cases } = JSON.parse(fs.readFileSync(path.join(HERE, 'fuzz-hashes.json'), 'utf8'));
  assert(cases.length === 25, `fuzz-hashes.json has ${cases.length} cases`);
  const p = await openPage(browser, url, { label: 'fuzz-links' });
  try {
    await p.waitState((s) => s.frames > 2, 'the first load');
    for (const [i, c] of cases.entries()) {
      // Leaving a page may abort its last requests (a worker still loading): not a fault.
      await p.page.goto('about:blank');
      for (let k = p.problems.length - 1; k >= 0; k--) {
        if (p.problems[k].includes('net::ERR_ABORTED')) p.problems.splice(k, 1);
      }
      // A case's hash may come without its '#' (the parser takes both).
      const hash = c.hash.startsWith('#') ? c.hash : `#${c.hash}`;
      await p.page.goto(url + hash, { waitUntil: 'load', timeout: 60_000 });
      await p.page.waitForFunction(() => document.querySelector('#kite-status')?.getAttribute('data-state'), null, { timeout: 30_000 });
      const s = await p.waitState((s) => s.frames > 2 && (s.sim_time_s > 0 || s.crashed !== null), `case ${i}: flying`, 30_000);
      const all = JSON.stringify(s.warnings);
      for (const k of c.warned_keys) assert(all.includes(k), `case ${i}: no warning names ${k}: ${all.slice(0, 400)}`);
      assert(s.permalink === c.permalink.replace(/^#/, ''), `case ${i}: permalink ${s.permalink} != ${c.permalink}`);
      assert(s.crashed === null || typeof s.crashed.reason === 'string', `case ${i}: crashed without a reason`);
    }
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
}, { timeout: 240_000 });

test('projector mode at 1920x1080: on from the start there, the smallest text at 18 px or more; "off" is remembered', async ({ browser, url }) => {
  const viewport = { width: 1920, height: 1080 };
  const p = await openPage(browser, url, { viewport, label: 'projector' });
  try {
    // No choice stored: a screen 1600 px wide or more starts in large-text mode.
    const s = await p.waitState((s) => s.frames > 3 && isNum(s.text_px_min), 'the first frames');
    assert(s.projector === true, `projector off at the start on a 1920 px screen: ${s.projector}`);
    // text_px_min: the smallest text style (points) times pixels per point (zoom included).
    assert(s.text_px_min >= 18, `smallest text ${s.text_px_min} px in projector mode (want >= 18)`);
    await p.screenshot(path.join(OUT, 'projector-1920x1080.png'));
    // Turned off as the "Large text" button leaves it: the stored preference, then a reload.
    await p.page.evaluate(() => localStorage.setItem('kiteloop.projector', 'off'));
    await p.page.reload({ waitUntil: 'load', timeout: 60_000 });
    for (let k = p.problems.length - 1; k >= 0; k--) {
      if (p.problems[k].includes('net::ERR_ABORTED')) p.problems.splice(k, 1);
    }
    const off = await p.waitState((s) => s.frames > 3 && isNum(s.text_px_min), 'the first frames after the reload');
    assert(off.projector === false, `projector still on after choosing off: ${off.projector}`);
    assert(off.text_px_min < s.text_px_min, `projector mode did not enlarge the text: ${off.text_px_min} -> ${s.text_px_min}`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

registerScreenTests({ test, assert, openPage, log, OUT, CHROMIUM, CHROMIUM_ARGS, sleep });

test('phone: the viewport allows pinch-zoom (no user-scalable=no, no maximum-scale)', async ({ browser, url }) => {
  const p = await openPage(browser, url, { viewport: PHONE, label: 'phone-zoom' });
  try {
    await p.waitState((s) => s.frames > 3, 'the first frames');
    const vp = await p.page.evaluate(() => document.querySelector('meta[name=viewport]')?.getAttribute('content') || '');
    assert(!/user-scalable\s*=\s*no|maximum-scale/.test(vp), `the viewport blocks pinch-zoom: ${vp}`);
    await p.screenshot(path.join(OUT, 'phone-start.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('a browser without WebAssembly SIMD is told why the app cannot start', async ({ browser, url }) => {
  // Such a browser (before Chrome 91, Firefox 89, Safari 16.4) fails WebAssembly.validate on
  // a SIMD module and cannot compile the app's wasm: play both parts.
  const context = await browser.newContext({ viewport: DESKTOP, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    await page.addInitScript(() => {
      const validate = WebAssembly.validate.bind(WebAssembly);
      WebAssembly.validate = (bytes) => {
        const b = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
        return b.includes(0xfd) ? false : validate(bytes); // 0xfd: the SIMD opcode prefix
      };
    });
    await page.route('**/*.wasm', (route) => route.abort());
    await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
    await page.waitForFunction(() => !document.getElementById('panic-message').hidden, null, { timeout: 10_000 });
    const shown = await page.evaluate(() => ({
      text: document.getElementById('panic-message').textContent,
      loading: getComputedStyle(document.getElementById('loading')).display !== 'none',
    }));
    assert(/WebAssembly SIMD/.test(shown.text) && /Chrome 91, Firefox 89, Safari 16\.4/.test(shown.text),
      `the message does not say what is missing and which browsers work: ${shown.text}`);
    assert(!shown.loading, '"Loading kiteloop…" still shows beside the message');
    await page.screenshot({ path: path.join(OUT, 'no-simd.png') });
  } finally {
    await context.close().catch(() => {});
  }
});

test('Space pauses and resumes the simulation', async ({ browser, url }) => {
  const p = await openPage(browser, url, { label: 'pause' });
  try {
    await p.waitState((s) => isNum(s.frames) && s.frames > 10 && s.running === true, 'running, frames > 10');
    const box = await p.page.locator('#kiteloop_canvas').boundingBox();
    assert(box, 'canvas has no bounding box');
    // Focus the canvas (eframe listens for keys on it), clicking right of a left side panel.
    await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.45);
    const focused = await p.page.evaluate(() => {
      const c = document.getElementById('kiteloop_canvas');
      if (document.activeElement !== c) c.focus();
      return document.activeElement === c;
    });
    assert(focused, 'canvas did not take keyboard focus');
    await sleep(200);
    const clicked = await p.state();
    assert(clicked.running === true, `the focusing click itself paused the simulation: ${JSON.stringify(clicked)}`);
    await p.page.keyboard.press('Space');
    await p.waitState((s) => s.running === false, 'running == false after Space', 15_000);
    // The worker may be a frame or two ahead of the view when Space is pressed: wait until it
    // confirmed the pause (worker_settled; null when the page simulates itself), then the view
    // shows where it stopped.
    await p.waitState((s) => s.worker_settled !== false, 'the worker confirmed the pause', 15_000);
    await sleep(300);
    const a = (await p.state()).sim_time_s;
    await sleep(1000);
    const b = (await p.state()).sim_time_s;
    assert(isNum(a) && isNum(b) && Math.abs(b - a) <= 1e-9, `paused sim_time_s moved: ${a} -> ${b}`);

    await p.page.keyboard.press('Space');
    await p.waitState((s) => s.running === true, 'running == true after second Space', 15_000);
    const c = (await p.state()).sim_time_s;
    await p.waitState((s) => s.sim_time_s > c, 'sim_time_s advancing again', 15_000);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('a tab change and the Learn panel keep the runs: #view=compare, then F, C, L, L', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'view=compare', label: 'tabs-keep-runs' });
  try {
    await p.waitState((s) => s.tab === 'compare' && s.compare && s.compare.sim_time_s > 2, 'compare flies 2 s');
    await focusCanvas(p);
    const seen = [];
    let last = (await p.state()).compare.sim_time_s;
    for (const [key, tab] of [['f', 'flight'], ['c', 'compare'], ['l', 'compare'], ['l', 'compare']]) {
      await p.page.keyboard.press(key);
      const s = await p.waitState(
        (s) => s.tab === tab && s.compare && s.compare.sim_time_s > last + 0.5,
        `after ${key.toUpperCase()}: tab ${tab}, compare.sim_time_s past ${last.toFixed(2)} s`,
        20_000,
      );
      assert(s.restarts === 0, `${key.toUpperCase()} restarted a run: restarts ${s.restarts}`);
      seen.push(`${key.toUpperCase()} ${s.compare.sim_time_s.toFixed(1)} s`);
      last = s.compare.sim_time_s;
    }
    const end = await p.state();
    assert(end.restarts === 0, `restarts ${end.restarts}`);
    assert(end.lesson === null, `the second L closes the lessons: ${JSON.stringify(end.lesson)}`);
    console.log(`[e2e]   compare.sim_time_s grew across ${seen.join(' → ')}, no restart`);
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

// ---------------------------------------------------------------------------------------------
// main

test('#lesson=4 opens step 4 of the lessons, set up from the defaults at ×1', async ({ browser, url }) => {
  const p = await openPage(browser, url, { hash: 'lesson=4&path.width_deg=70', label: 'lesson' });
  try {
    const s = await p.waitState((s) => isNum(s.frames) && s.frames > 2, 'data-state.frames > 2');
    assert(s.lesson && s.lesson.step === 4 && s.lesson.of === 8, `lesson: ${JSON.stringify(s.lesson)}`);
    assert(s.tab === 'flight', `tab ${s.tab}`);
    assert(s.speed === 'x1', `speed ${s.speed}`);
    assert(s.permalink === 'lesson=4', `the step starts from the defaults: permalink ${JSON.stringify(s.permalink)}`);
    const later = await p.waitState((s) => s.sim_time_s > 1, 'the lesson flies');
    assert(isNum(later.phase_now) && later.phase_now >= 0 && later.phase_now < 1, `phase_now ${later.phase_now}`);
    await p.screenshot(path.join(OUT, 'lesson-4.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

test('?lang=fr: the status sentence and state are French, numbers with a decimal comma', async ({ browser, url }) => {
  const p = await openPage(browser, url, { query: '?lang=fr', label: 'fr' });
  try {
    const s = await p.waitState((s) => s.sim_time_s > 0.5 && s.lang === 'fr', 'French page flying');
    const text = await p.page.evaluate(() => document.querySelector('#kite-status')?.textContent ?? '');
    assert(/^En vol/.test(text), `status sentence not French: ${JSON.stringify(text)}`);
    assert(/\d,\d+ kN/.test(text), `no decimal comma in ${JSON.stringify(text)}`);
    assert(s.tracking_rms_m === null || isNum(s.tracking_rms_m), `tracking_rms_m ${s.tracking_rms_m}`);
    assert(s.restarts === 0, `a page opened without a hash restarted ${s.restarts} time(s) by itself`);
    await p.screenshot(path.join(OUT, 'french.png'));
    await p.finish();
  } catch (e) {
    await p.close();
    throw e;
  }
});

registerAccessTests({ test, assert, openPage, log, OUT, DIST, ROOT, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs, CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, VERBOSE, APP_START_TIMEOUT_MS, STUDY_MEANS_N });
registerLaptopTests({ test, assert, openPage, log, OUT, DIST, ROOT, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs, CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, VERBOSE, APP_START_TIMEOUT_MS, STUDY_MEANS_N });
registerWindTests({ test, assert, openPage, log, OUT, DIST, ROOT, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs, CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, VERBOSE, APP_START_TIMEOUT_MS, STUDY_MEANS_N });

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
