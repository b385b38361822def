#!/usr/bin/env node
// Measures the live app's speed and memory in headless Chromium (a benchmark, not a test):
// loads dist/, presses "4" (speed max), and samples the status element once a second.
//
//   node e2e/measure.mjs              # 60 s at max: sim_rate_x, fps, wasm memory
//   MEASURE_S=600 node e2e/measure.mjs  # the 10-minute memory check
//   MEASURE=study node e2e/measure.mjs  # wall time of "Reproduce the paper" (key P)
//   MEASURE=explore node e2e/measure.mjs  # wall time of the figure-size sweep (9 × 5 × 2 quick runs)
//   MEASURE_S=20 MEASURE_HASH='#lesson=4' node e2e/measure.mjs  # the rate with the Learn panel open
//
// Prints one JSON object per sample window and a summary; figures go to BENCHMARKS.md.

import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { setTimeout as sleep } from 'node:timers/promises';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const DIST = path.resolve(process.env.KITELOOP_DIST || path.join(HERE, '..', 'dist'));
const SECONDS = Number(process.env.MEASURE_S || 60);
const SPEED_KEY = process.env.MEASURE_SPEED_KEY || '4';

const server = await startServer({ root: DIST });
const browser = await chromium.launch({
  executablePath: process.env.KITELOOP_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: Number(process.env.MEASURE_W || 1280), height: Number(process.env.MEASURE_H || 720) } });
  // The explore sweep starts from its link as the page opens; its clock starts at goto.
  const t0 = Date.now();
  const hash = process.env.MEASURE_HASH
    || (process.env.MEASURE === 'explore' ? '#view=explore&vary=path.width_deg:20:60:9&vary=path.height_deg:5:25:5' : '');
  await page.goto(server.url + (process.env.MEASURE_QUERY || '') + hash);
  const state = async () => JSON.parse(await page.getAttribute('#kite-status', 'data-state'));
  for (let i = 0; i < 120; i++) {
    if ((await state()).frames > 10) break;
    await sleep(500);
  }
  await page.click('#kiteloop_canvas', { position: { x: 300, y: 200 } });
  if (process.env.MEASURE === 'explore') await measureExplore(page, state, t0, browser);
  else if (process.env.MEASURE === 'study') await measureStudy(page, state);
  else await measureSpeed(page, state);
} finally {
  await browser.close();
  await server.close();
}

async function measureExplore(page, state, t0, browser) {
  // Three starts of the same sweep: from its link as the page opens (cold: the page is still
  // loading and the pool's workers start with the sweep); again from the text layer's Run
  // button once it is done (warm: the same workers); and on a second page, opened on the
  // Explore tab without a sweep, from the text layer's "figure size" preset 3 s after its
  // first frames (a loaded page, the way a user starts one).
  const sweeps = [];
  const press = async (p, id) => {
    await p.focus(id);
    await p.keyboard.press('Enter');
  };
  const until = async (get, which, t) => {
    let s = await get();
    while ((!s.explore || s.explore.state === 'idle') && Date.now() - t < 10_000) {
      await sleep(20);
      s = await get();
    }
    while ((!s.explore || s.explore.state !== 'done') && Date.now() - t < 600_000) {
      await sleep(200);
      s = await get();
    }
    const e = s.explore || {};
    sweeps.push({ which, state: e.state, rows: (e.rows || []).length, sweep_wall_s: e.elapsed_s,
      first_result_s: e.timing && e.timing.first_result_s,
      compute_s: e.timing && e.timing.compute_s, timing_workers: e.timing && e.timing.workers,
      workers_ready_s: e.timing && e.timing.workers_ready_s, fps: s.fps });
  };
  await until(state, 'cold', t0);
  const before = (await state()).explore.elapsed_s;
  await press(page, '#a11y-c-sweep-run');
  let t = Date.now();
  while ((await state()).explore.elapsed_s === before && Date.now() - t < 10_000) await sleep(20);
  await until(state, 'warm', Date.now());

  // The first page (its workers, its live flight) closes first.
  const url = page.url().split('#')[0];
  const viewport = page.viewportSize();
  await page.close();
  const second = await browser.newPage({ viewport });
  await second.goto(url + '#view=explore');
  const state2 = async () => JSON.parse(await second.getAttribute('#kite-status', 'data-state'));
  for (let i = 0; i < 120 && !((await state2()).frames > 10); i++) await sleep(500);
  await sleep(3000);
  await press(second, '#a11y-c-sweep-preset-0');
  await until(state2, 'loaded', Date.now());
  console.log(JSON.stringify({ page_wall_s_from_load: (Date.now() - t0) / 1000, sweeps }, null, 2));
}

async function measureStudy(page, state) {
  const t = Date.now();
  await page.keyboard.press('p'); // shows the Reproduce tab, its run button focused
  await sleep(300);
  await page.keyboard.press('Enter');
  let s = await state();
  while (s.reproduce.state !== 'done' && Date.now() - t < 300_000) {
    await sleep(500);
    s = await state();
  }
  console.log(JSON.stringify({ reproduce: s.reproduce, page_wall_s: (Date.now() - t) / 1000, fps: s.fps }, null, 2));
}

async function measureSpeed(page, state) {
  await page.keyboard.press(SPEED_KEY);
  await sleep(5000); // let the adaptive budget settle
  const t0 = Date.now();
  const first = await state();
  const rows = [];
  let memAt60 = null;
  while ((Date.now() - t0) / 1000 < SECONDS) {
    await sleep(1000);
    const s = await state();
    rows.push(s);
    if (memAt60 === null && (Date.now() - t0) / 1000 >= 60) memAt60 = [s.wasm_memory_bytes, s.worker_memory_bytes];
  }
  const last = rows[rows.length - 1];
  const wall = (Date.now() - t0) / 1000;
  const avg = (k) => rows.reduce((a, r) => a + (r[k] || 0), 0) / rows.length;
  console.log(JSON.stringify({
    speed: last.speed,
    seconds: wall,
    sim_rate_x_mean: avg('sim_rate_x'),
    sim_rate_x_from_clock: (last.sim_time_s - first.sim_time_s) / wall,
    fps_mean: avg('fps'),
    fps_from_frames: (last.frames - first.frames) / wall,
    worker: last.worker,
    // [page, worker] wasm memory
    wasm_memory_bytes_start: [first.wasm_memory_bytes, first.worker_memory_bytes],
    wasm_memory_bytes_60s: memAt60,
    wasm_memory_bytes_end: [last.wasm_memory_bytes, last.worker_memory_bytes],
    steps_main_baseline: [last.steps, last.baseline_steps],
    crashed: last.crashed,
    warnings: last.warnings,
    frame_ms: last.frame_ms,
  }, null, 2));
}
