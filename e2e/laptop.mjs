// The school laptop (issue #32), registered into run.mjs's runner: a CPU six times slower
// than this one (Chromium's CPU throttling through the DevTools protocol) must not make the
// page take its healthy but slow live worker for dead (src/app/engine/heartbeat.rs), and a
// worker that does die loses nothing: its run goes on from the page's latest checkpoint
// (src/sim/live/resume.rs), and a pool worker's items run again elsewhere
// (src/app/engine/job/queue.rs).

import { registerBudgetTests } from './budget.mjs';

/** Click the canvas and give it the keyboard (the speed keys act on it). */
async function focusCanvas(p) {
  const box = await p.page.locator('#kiteloop_canvas').boundingBox();
  if (!box) throw new Error('canvas has no bounding box');
  await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.3);
  await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
}

/**
 * `deps`: the runner's helpers and settings (run.mjs passes them all).
 */
export function registerLaptopTests(deps) {
  const { test, assert, openPage, log, sleep, cliJson, relClose } = deps;
  // The throttled budget (the figures at 6x and 4x): e2e/budget.mjs.
  registerBudgetTests(deps);

  test('laptop: a terminated live worker\'s run goes on from its checkpoint with its averages', async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'laptop-resume' });
    try {
      await p.waitState((s) => s.worker === true && s.frames > 3, 'flying on the worker');
      await focusCanvas(p);
      await p.page.keyboard.press('2'); // x10: loops averaged within seconds
      const s0 = await p.waitState((s) => s.speed === 'x10' && s.cycles >= 2, 'two loops averaged', 60_000);
      const workers = p.page.workers();
      assert(workers.length >= 1, 'no worker to terminate');
      // The live worker is the one that started first (the pool's start later, for jobs).
      await workers[0].evaluate(() => self.close()).catch(() => {});
      const killed = (await p.state()).sim_time_s;
      // The status lags the worker by a quarter second (2.5 s of flight at x10): the
      // latest time before the loss is the last one shown before the page noticed.
      let before = killed;
      const s1 = await p.waitState((s) => {
        if (s.worker_restarts >= 1) return true;
        before = Math.max(before, s.sim_time_s);
        return false;
      }, 'the page noticing the dead worker', 20_000);
      const seen = [s1.sim_time_s];
      assert(s1.worker_replaced_reason === 'stalled', `reason ${JSON.stringify(s1.worker_replaced_reason)}`);
      assert(s1.restarts === s0.restarts, `the run restarted: ${s0.restarts} -> ${s1.restarts}`);
      const from = s1.resumed_from_s;
      // Checkpoints come about once a second of wall time: 10 s of flight at x10.
      // (The status's time is the latest outputs', of the state one 1 ms step before.)
      assert(typeof from === 'number' && from > 0 && from <= before + 0.0015 && from >= killed - 15,
        `resumed from ${from} s; the worker was closed at ${killed.toFixed(1)} s, last seen at ${before.toFixed(1)} s`);
      const s2 = await p.waitState((s) => {
        seen.push(s.sim_time_s);
        return s.worker === true && s.sim_time_s > killed + 5;
      }, 'flying on past the loss on a new worker', 30_000);
      const lowest = Math.min(...seen);
      assert(lowest >= from - 0.0015, `the time went back to ${lowest.toFixed(2)} s (resumed from ${from.toFixed(2)} s)`);
      assert(s2.cycles >= s0.cycles, `averages lost: ${s0.cycles} loops before, ${s2.cycles} after`);
      assert(s2.worker_restarts === 1, `${s2.worker_restarts} workers replaced`);
      log(`  worker closed at ${killed.toFixed(1)} s, resumed from ${from.toFixed(1)} s; ${s0.cycles} -> ${s2.cycles} loops`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: 150_000 });

  // Every worker is closed as soon as the sweep runs, so that some closed pool worker surely
  // holds items (which one the pool fed is not observable here) and some may not have loaded
  // yet (pool.rs replaces those after its start deadline, 30 s).
  test('laptop: the pool workers closed mid-sweep lose no row: their items run again and the rows equal kiteloop sweep\'s', async ({ browser, url }) => {
    // Enough work that the pool still holds items when its workers are closed: 32 runs of
    // 300 s (with 60 s runs an idle machine had flown them all before the close reached a
    // worker).
    const vary = 'path.width_deg:30:60:16';
    const p = await openPage(browser, url, { hash: `view=explore&vary=${vary}&sim.duration_s=300&sim.discard_s=20`, label: 'laptop-pool' });
    try {
      const s0 = await p.waitState((s) => s.explore && s.explore.state === 'running' && s.explore.workers >= 1, 'the sweep running on workers', 60_000);
      // Playwright learns of the pool's workers as they start: wait for the live run's and two.
      let workers = p.page.workers();
      for (let i = 0; i < 100 && workers.length < 3; i++) {
        await sleep(50);
        workers = p.page.workers();
      }
      assert(workers.length >= 2, `${workers.length} workers`);
      // Close every worker, the live run's too: which is which is not observable here (all
      // load worker-loader.js, in no fixed order), and a pool worker left open could fly
      // every item before a closed one's loss is noticed.
      for (const w of workers) await w.evaluate(() => self.close()).catch(() => {});
      const done = await p.waitState((s) => s.explore.state === 'done', 'the sweep done', 120_000);
      const rows = done.explore.rows;
      assert(rows.length === 32, `${rows.length} rows, expected 16 widths x 2 directions`);
      const rerun = p.consoleLines.filter((l) => l.includes('its items run again'));
      const cli = cliJson(['sweep', '--format', 'json', '--vary', 'path.width_deg=30:60:16', '--set', 'sim.duration_s=300', '--set', 'sim.discard_s=20']);
      assert(cli.rows.length === rows.length, `CLI ${cli.rows.length} rows, page ${rows.length}`);
      for (let i = 0; i < rows.length; i++) {
        const [a, b] = [rows[i], cli.rows[i]];
        assert(a.direction === b.direction && a.crashed === b.crashed && JSON.stringify(a.values) === JSON.stringify(b.values), `row ${i} differs`);
        for (const k of ['mean_traction_n', 'amplitude_pct', 'del_n']) relClose(a[k], b[k], 1e-9, `row ${i} ${k}`);
      }
      log(`  closed ${workers.length} workers (the live run's and the pool's) with ${s0.explore.rows.length} of 32 rows in; ${rerun.length ? rerun[0] : 'it held no item'}; 32 rows equal the CLI's`);
      assert(rerun.length >= 1, 'the closed worker was not replaced (it held no item?)');
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: 240_000 });
}
