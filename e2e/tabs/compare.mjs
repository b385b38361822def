// e2e of the Compare tab: both directions in lockstep, against `kiteloop compare`.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).

import path from 'node:path';

/** Register this file's tests with the runner. */
export function registerCompareTests(deps) {
  const { test, assert, openPage, log, OUT, sleep, cliJson, relClose, focusCanvas } = deps;


  function cliCompare(sets) {
    return cliJson(['compare', '--format', 'json', ...sets.flatMap((kv) => ['--set', kv])]);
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

  test('#view=compare&a=…&b=… flies two settings in lockstep; each equals its own `kiteloop run`', async ({ browser, url }) => {
    const hash = 'view=compare&a=model:seed&b=model:houska-diehl';
    const p = await openPage(browser, url, { hash, label: 'compare-ab' });
    try {
      const s0 = await p.waitState((s) => s.tab === 'compare' && s.compare && s.frames > 3, 'the compare tab');
      assert(s0.compare.a === 'model:seed' && s0.compare.b === 'model:houska-diehl', `a, b: ${s0.compare.a}, ${s0.compare.b}`);
      assert(s0.compare.quantity === 'traction' && s0.warnings.length === 0, `${s0.compare.quantity} ${s0.warnings}`);
      await focusCanvas(p);
      await p.page.keyboard.press('4'); // max
      await p.waitState((s) => s.compare.down.cycles >= 3 && s.compare.up.cycles >= 3, 'three loops each', 90_000);
      await p.page.keyboard.press('Space');
      await p.waitState((s) => s.running === false && s.worker_settled !== false, 'paused and settled', 15_000);
      await sleep(400);
      const c = (await p.state()).compare;
      const s = await p.state();
      assert(c.steps[0] === c.steps[1], `not in lockstep: ${JSON.stringify(c.steps)}`);
      const seconds = c.steps[0] * 0.001;
      const sets = (model) => ['run', '--format', 'json', '--set', `model=${model}`, '--set', `sim.discard_s=${s.discard_s}`, '--set', `sim.duration_s=${seconds}`];
      const a = cliJson(sets('seed'));
      const b = cliJson(sets('houska-diehl'));
      relClose(c.down.mean_traction_n, a.mean_traction_n, 1e-9, 'A (the paper\'s model) mean');
      relClose(c.up.mean_traction_n, b.mean_traction_n, 1e-9, 'B (Houska-Diehl) mean');
      assert(/^After \d+ loops each: [AB] gives /.test(c.verdict), `verdict: ${c.verdict}`);
      console.log(`[e2e]   A/B after ${seconds.toFixed(1)} s: ${c.verdict}`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });
}
