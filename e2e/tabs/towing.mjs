// e2e of the Towing tab: the pull at the ship and the polar, against `kiteloop run` and `kiteloop polar`.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).

import path from 'node:path';

/** Register this file's tests with the runner. */
export function registerTowingTests(deps) {
  const { test, assert, openPage, log, OUT, sleep, cliJson, relClose, focusCanvas } = deps;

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
}
