// The ship at sea on the Towing tab: the force matrix from a link (its heat map, its status,
// its JSON and CSV files against `kiteloop matrix`'s), and the ship panel's status.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).
// `MATRIX_MEASURE=1 node e2e/run.mjs --grep matrix` also prints the page's and the CLI's
// time for the same 182 runs (a measurement for BENCHMARKS.md, never an assertion).

import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';

/** Register this file's tests with the runner. */
export function registerShipTests(deps) {
  const { test, assert, openPage, log, OUT, ROOT, sleep, cliJson, isNum } = deps;

  /** Press a control of the text layer as a keyboard user does: focus, then Enter. */
  async function press(p, id) {
    const el = p.page.locator(`[id="a11y-c-${id}"]`);
    await el.focus();
    await el.press('Enter');
  }

  /** A CSV field as a number where it is one (`no-flight` and the header's name stay). */
  const num = (x) => (x !== '' && Number.isFinite(Number(x)) ? Number(x) : x);

  /**
   * `a` and `b` are the same document: the same keys, words and layout, numbers within 1e-9
   * (relative; the browser's libm and the CLI's differ in the last bits of a sin or an exp).
   */
  function same(a, b, where) {
    if (typeof a === 'number' && typeof b === 'number') {
      const rel = Math.abs(a - b) / Math.max(Math.abs(b), 1e-12);
      assert(rel <= 1e-9, `${where}: page ${a}, CLI ${b}`);
    } else if (Array.isArray(a) && Array.isArray(b)) {
      assert(a.length === b.length, `${where}: ${a.length} items, CLI ${b.length}`);
      a.forEach((x, i) => same(x, b[i], `${where}[${i}]`));
    } else if (a && b && typeof a === 'object' && typeof b === 'object') {
      const [ka, kb] = [Object.keys(a).join(), Object.keys(b).join()];
      assert(ka === kb, `${where}: keys ${ka}, CLI ${kb}`);
      for (const k of Object.keys(a)) same(a[k], b[k], `${where}.${k}`);
    } else {
      assert(a === b, `${where}: page ${JSON.stringify(a)}, CLI ${JSON.stringify(b)}`);
    }
  }

  /** Press a text-layer button that saves a file; the file's text. */
  async function download(p, id) {
    const [dl] = await Promise.all([p.page.waitForEvent('download', { timeout: 15_000 }), press(p, id)]);
    return fs.readFileSync(await dl.path(), 'utf8');
  }

  test('#view=towing&preset=michael-a&matrix=on starts the force matrix at 10 kn; the ship panel\'s status', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'view=towing&preset=michael-a&matrix=on', label: 'ship-michael-a' });
    try {
      const s = await p.waitState((s) => s.towing && s.towing.matrix && s.towing.matrix.state === 'running', 'the matrix running');
      assert(s.warnings.length === 0, `warnings: ${JSON.stringify(s.warnings)}`);
      const m = s.towing.matrix;
      assert(m.runs === 182 && m.cells_all === 91, `runs ${m.runs}, cells ${m.cells_all}`);
      assert(Math.abs(m.v_ref_kn - 10) < 1e-9, `V_ref ${m.v_ref_kn} kn`);
      // The similarity law's λ = √(160/5): 120 λ s runs.
      assert(Math.abs(m.duration_s - 120 * Math.sqrt(32)) < 1e-6, `run length ${m.duration_s} s`);
      const ship = s.towing.ship;
      for (const k of ['preset', 'mode', 'forward_mean_n', 'resistance_n', 'power_saved_w', 'fuel_saved_kg_per_day', 'speed_kn', 'speed_with_kite_kn']) {
        assert(k in ship, `towing.ship has no ${k}: ${JSON.stringify(ship)}`);
      }
      assert(ship.preset === 'michael-a' && ship.mode === 'fuel', JSON.stringify(ship));
      assert(Math.abs(ship.speed_kn - 10) < 1e-9 && Math.abs(ship.resistance_n - 107910) < 1e-6, JSON.stringify(ship));
      assert(ship.speed_with_kite_kn === null, 'no speed with the kite in fuel mode');
      await p.waitState((s) => s.towing.matrix.runs_done > 0, 'a first run ended', 120_000);
      await p.screenshot(path.join(OUT, 'ship-michael-a.png'));
      await press(p, 'towing-matrix-cancel');
      await p.waitState((s) => s.towing.matrix.state === 'cancelled', 'cancelled');
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: 240_000 });

  test('#view=towing&matrix=on: the heat map fills; the JSON and CSV files are kiteloop matrix\'s (numbers to 1e-9)', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'view=towing&matrix=on', label: 'ship-matrix' });
    try {
      const s0 = await p.waitState((s) => s.towing && s.towing.matrix && s.towing.matrix.state === 'running', 'the matrix running');
      const t0 = Date.now();
      const s = await p.waitState((s) => s.towing.matrix.state !== 'running', 'the matrix done', 300_000);
      const m = s.towing.matrix;
      assert(m.state === 'done', `state ${m.state}`);
      assert(m.cells === 91 && m.runs_done === 182, `${m.cells} cells, ${m.runs_done} runs`);
      assert(m.flown > 0 && m.flown < 91, `flown ${m.flown}`);
      assert(m.feff_peff_kw === 0, `f_eff·P_eff at 0 kn: ${m.feff_peff_kw}`);
      assert(isNum(m.elapsed_s) && m.elapsed_s > 0, `elapsed ${m.elapsed_s}`);
      log(`  matrix 7 × 13 × 2 (182 runs of 30 s) in the page: ${m.elapsed_s.toFixed(2)} s on ${s0.towing.matrix.workers} workers (page clock; ${((Date.now() - t0) / 1e3).toFixed(1)} s seen by the test)`);
      await p.screenshot(path.join(OUT, 'ship-matrix.png'));
      const json = await download(p, 'towing-matrix-json');
      const csv = await download(p, 'towing-matrix-csv');
      const cli = process.env.KITELOOP_CLI
        ? process.env.KITELOOP_CLI
        : null;
      // The page's runs: 30 s, the first 10 s not averaged (a ship at rest, the paper's kite).
      const args = ['matrix', '--threads', '2', '--set', 'sim.duration_s=30', '--set', 'sim.discard_s=10',
        '--wind-matrix', 'wind/illustrative-weibull.csv'];
      const run = (fmt) => {
        const argv = [...args, '--format', fmt];
        const [cmd, all] = cli ? [cli, argv] : ['cargo', ['run', '--profile', 'ci', '--quiet', '--no-default-features', '--bin', 'kiteloop', '--', ...argv]];
        const t = Date.now();
        const out = execFileSync(cmd, all, { cwd: ROOT, encoding: 'utf8', maxBuffer: 64 << 20 });
        return [out, (Date.now() - t) / 1e3];
      };
      const [cliJsonText] = run('json');
      fs.writeFileSync(path.join(OUT, 'ship-matrix-page.json'), json);
      same(JSON.parse(json), JSON.parse(cliJsonText), 'matrix JSON');
      const [cliCsv, cliS] = run('csv');
      const cells = (t) => t.trim().split('\n').map((l) => l.split(','));
      same(cells(csv).map((r) => r.map(num)), cells(cliCsv).map((r) => r.map(num)), 'matrix CSV');
      assert(csv.includes('no-flight'), 'an unflyable cell is marked');
      log(`  kiteloop matrix --threads 2 (same 182 runs): ${cliS.toFixed(2)} s wall, process start included`);
      // The text layer's button of a flown cell on the beam flies that wind: the angle from
      // astern is 180° − the angle off the bow.
      const cell = JSON.parse(json).cells.find((c) => c.flew && c.angle_off_bow_deg >= 60 && c.angle_off_bow_deg <= 150);
      assert(cell, 'a flown cell abeam');
      await press(p, `towing-cell-${cell.index}`);
      const want = 180 - cell.angle_off_bow_deg;
      const f = await p.waitState((s) => s.towing.wind_angle_deg === want, `the cell flown (wind angle ${want}°)`);
      assert(f.towing.matrix.state === 'done', 'the matrix is kept');
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: 420_000 });

  if (!process.env.MATRIX_MEASURE) return;
  // A measurement, not a test: the page's matrix on 2 warm workers against the CLI on 2
  // threads, the same 182 runs of 30 s, each timed MATRIX_MEASURE times (BENCHMARKS.md).
  test('matrix measure: 7 × 13 × 2 runs of 30 s on 2 warm workers against kiteloop matrix --threads 2', async ({ browser, url }) => {
    const n = Number(process.env.MATRIX_MEASURE) || 3;
    const p = await openPage(browser, url, { hash: 'view=towing', query: '?workers=2', label: 'ship-measure' });
    try {
      await p.waitState((s) => s.tab === 'towing' && s.frames > 10, 'the towing tab');
      await sleep(5000); // the pool's workers load while the tab shows
      const page = [];
      for (let i = 0; i < n; i++) {
        const before = (await p.state()).towing.matrix.elapsed_s;
        await press(p, 'towing-matrix');
        await p.waitState((s) => s.towing.matrix.state === 'running' || s.towing.matrix.elapsed_s !== before, 'started', 30_000);
        const s = await p.waitState((s) => s.towing.matrix.state === 'done' && s.towing.matrix.runs_done === 182, 'done', 300_000);
        page.push(s.towing.matrix.elapsed_s);
        log(`  page run ${i + 1}: ${s.towing.matrix.elapsed_s.toFixed(2)} s on ${s.towing.matrix.workers || 2} workers`);
      }
      await p.finish();
      const cli = [];
      for (let i = 0; i < n; i++) {
        const t = Date.now();
        execFileSync(process.env.KITELOOP_CLI, ['matrix', '--threads', '2', '--set', 'sim.duration_s=30', '--set', 'sim.discard_s=10', '--format', 'json'],
          { cwd: ROOT, encoding: 'utf8', maxBuffer: 64 << 20 });
        cli.push((Date.now() - t) / 1e3);
        log(`  CLI run ${i + 1}: ${cli[i].toFixed(2)} s`);
      }
      const med = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
      log(`  median: page ${med(page).toFixed(2)} s, CLI ${med(cli).toFixed(2)} s, ratio ${(med(page) / med(cli)).toFixed(2)}`);
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: 900_000 });
}
