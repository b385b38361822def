// The school laptop (issue #32), registered into run.mjs's runner: a CPU six times slower
// than this one (Chromium's CPU throttling through the DevTools protocol) must not make the
// page take its healthy but slow live worker for dead (src/app/engine/heartbeat.rs).

/**
 * `deps`: the runner's helpers and settings (run.mjs passes them all).
 */
export function registerLaptopTests(deps) {
  const { test, assert, openPage, log, sleep } = deps;
  // Seconds of Flight at x1 under throttling, and the throttling rate.
  const FLY_S = 60;
  const RATE = 6;

  test(`laptop: ${FLY_S} s of Flight at x1 with the CPU throttled ${RATE}x replace no worker`, async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'laptop' });
    try {
      const s0 = await p.waitState((s) => s.worker === true && s.sim_time_s > 0.5, 'flying on the worker');
      assert(s0.speed === 'x1', `speed ${s0.speed}, not x1`);
      assert(s0.worker_replaced_reason === null, `a reason already: ${s0.worker_replaced_reason}`);
      assert(typeof s0.hidden_s === 'number' && s0.hidden_s >= 0, `hidden_s ${s0.hidden_s}`);
      const cdp = await p.page.context().newCDPSession(p.page);
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: RATE });
      const t0 = Date.now();
      let s = s0;
      while (Date.now() - t0 < FLY_S * 1000) {
        await sleep(5000);
        s = await p.state();
        assert(s.worker_restarts === 0,
          `a worker was replaced (${s.worker_replaced_reason}) after ${((Date.now() - t0) / 1e3).toFixed(0)} s`);
      }
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
      const flown = s.sim_time_s - s0.sim_time_s;
      assert(flown > FLY_S / 4, `only ${flown.toFixed(1)} s flown in ${FLY_S} s`);
      assert(s.worker === true, 'no longer on a worker');
      log(`  ${RATE}x throttled: ${flown.toFixed(1)} s flown in ${FLY_S} s, 0 workers replaced`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: (FLY_S + 60) * 1000 });
}
