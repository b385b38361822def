// e2e of the Explore tab: a sweep from a link on workers, against `kiteloop sweep`; a bad vary.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).

import path from 'node:path';

/** Register this file's tests with the runner. */
export function registerExploreTests(deps) {
  const { test, assert, openPage, log, OUT, DESKTOP, PHONE, sleep, isNum, cliJson, relClose } = deps;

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
}
