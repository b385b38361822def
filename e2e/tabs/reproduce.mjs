// e2e of the Reproduce tab: the paper's eight runs and the Validation section, against the CLI.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).

import path from 'node:path';

/** Register this file's tests with the runner. */
export function registerReproduceTests(deps) {
  const { test, assert, openPage, log, OUT, PHONE, sleep, isNum, cliJson, relClose, STUDY_MEANS_N } = deps;

  test('P shows the Reproduce tab, Enter runs the paper in the page: eight runs on workers, the CLI\'s means', async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'study' });
    try {
      await p.waitState((s) => isNum(s.frames) && s.frames > 5, 'frames > 5');
      const box = await p.page.locator('#kiteloop_canvas').boundingBox();
      await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.45);
      await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
      await p.page.keyboard.press('p');
      // P only shows the tab (it used to start the runs from anywhere, stopping the flight).
      const shown = await p.waitState((s) => s.tab === 'reproduce', 'the Reproduce tab', 15_000);
      assert(shown.reproduce.state === 'idle', `P started the study: ${JSON.stringify(shown.reproduce)}`);
      // The tab's run button has the keyboard focus: Enter presses it.
      await sleep(300);
      await p.page.keyboard.press('Enter');
      const running = await p.waitState((s) => s.reproduce && s.reproduce.state !== 'idle', 'study started', 15_000);
      if (running.reproduce.state === 'running') {
        assert(running.reproduce.in_workers === true, `study not on workers: ${JSON.stringify(running.reproduce)}`);
      }
      const done = await p.waitState((s) => s.reproduce && ['done', 'failed'].includes(s.reproduce.state), 'study done', 120_000);
      const st = done.reproduce;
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
      assert(cd.fingerprint.mean_bits === '409abc1d002d99b4' && cd.fingerprint.curve_hash === '82caaa2d2f839afd',
        `centred down-loop fingerprint in the page ${JSON.stringify(cd.fingerprint)}, natively {409abc1d002d99b4, 82caaa2d2f839afd}`);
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
    await p.waitState((s) => s.tab === 'reproduce' && s.validation && s.validation.state !== 'idle', `${what}: the checks started on open`, 60_000);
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
      assert(f.steps === 1_000_000 && f.computed.mean_bits === '409abc1d002d99b4' && f.computed.curve_hash === '82caaa2d2f839afd',
        `fingerprint in the page ${JSON.stringify(f)}, natively {409abc1d002d99b4, 82caaa2d2f839afd}`);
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
      assert(f.computed.mean_bits === '409abc1d002d99b4' && f.computed.curve_hash === '82caaa2d2f839afd', `page build's fingerprint ${JSON.stringify(f)}`);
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
}
