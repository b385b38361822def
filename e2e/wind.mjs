// The real wind in the built page, registered into run.mjs's runner: a link's gustiness and
// gust pattern reach the live run and its status, the true wind at the kite
// (`wind.speed_at_kite_m_s`) moves, the "Gust now" button of the text layer fires the IEC
// extreme operating gust at the worker's time now, and the gusts lesson at both screen sizes
// in both languages (screenshots in e2e/out/wind-lesson-*.png).

import path from 'node:path';

/**
 * `deps`: the runner's helpers and settings (run.mjs passes them all).
 */
export function registerWindTests(deps) {
  const { test, assert, openPage, log, sleep, OUT, DESKTOP, PHONE, isNum } = deps;
  // A text-layer button as a keyboard user presses it (the canvas covers the layer).
  async function press(locator) {
    await locator.focus();
    await locator.press('Enter');
  }

  test('wind: a link with gustiness and a gust pattern sets the wind, and the wind at the kite moves', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'wind.turbulence_intensity=0.15&wind.seed=4', label: 'wind-link' });
    try {
      const s0 = await p.waitState((s) => s.sim_time_s > 1 && s.frames > 10, 'the gusty run flying');
      assert(s0.warnings.length === 0, `warnings: ${JSON.stringify(s0.warnings)}`);
      assert(s0.wind.turbulence_intensity === 0.15 && s0.wind.seed === 4, `wind ${JSON.stringify(s0.wind)}`);
      const seen = [];
      for (let i = 0; i < 8; i++) {
        const s = await p.state();
        assert(isNum(s.wind.speed_at_kite_m_s), `speed_at_kite_m_s ${s.wind.speed_at_kite_m_s}`);
        seen.push(s.wind.speed_at_kite_m_s);
        await sleep(500);
      }
      const lo = Math.min(...seen);
      const hi = Math.max(...seen);
      assert(lo > 2 && hi < 14, `wind at the kite ${lo}–${hi} m/s`);
      assert(hi - lo > 0.05, `the wind at the kite did not move: ${seen.join(', ')}`);
      log(`  wind at the kite ${lo.toFixed(2)}–${hi.toFixed(2)} m/s over 4 s`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });

  test('wind: "Gust now" in the text layer fires the IEC gust at the worker\'s time now, and the wind at the kite rises', async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'wind-gust' });
    try {
      const s0 = await p.waitState((s) => s.sim_time_s > 2 && s.worker === true, 'flying on the worker');
      assert(s0.wind.gust_time_s === null, `a gust before the button: ${s0.wind.gust_time_s}`);
      const button = p.page.locator('#a11y-c-gust-now');
      const before = (await p.state()).wind.speed_at_kite_m_s;
      await press(button);
      const s1 = await p.waitState((s) => isNum(s.wind.gust_time_s), 'the gust fired');
      assert(s1.wind.gust_time_s >= s0.sim_time_s && s1.wind.gust_time_s <= s1.sim_time_s + 0.5,
        `gust at ${s1.wind.gust_time_s} s, run at ${s0.sim_time_s} → ${s1.sim_time_s} s`);
      assert(s1.restarts === s0.restarts, 'the run restarted');
      let peak = 0;
      const t0 = s1.wind.gust_time_s;
      await p.waitState((s) => {
        if (s.sim_time_s < t0 + 10.5) peak = Math.max(peak, s.wind.speed_at_kite_m_s);
        return s.sim_time_s > t0 + 7;
      }, 'the gust passing', 30_000);
      assert(peak > before + 2, `wind at the kite ${before.toFixed(2)} → peak ${peak.toFixed(2)} m/s`);
      log(`  gust at ${t0.toFixed(2)} s: wind at the kite ${before.toFixed(2)} → ${peak.toFixed(2)} m/s`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  }, { timeout: 90_000 });

  for (const lang of ['en', 'fr']) {
    for (const [size, viewport] of [['desktop', DESKTOP], ['phone', PHONE]]) {
      test(`wind: the gusts lesson (${lang}, ${viewport.width}×${viewport.height}) opens Compare in its gusty wind`, async ({ browser, url }) => {
        const p = await openPage(browser, url, { hash: 'lesson=9', query: `?lang=${lang}`, viewport, label: `wind-lesson-${lang}-${size}` });
        try {
          const s = await p.waitState((s) => s.lesson && s.lesson.step === 9 && s.lang === lang && s.frames > 10 && s.sim_time_s > 1,
            'the gusts lesson');
          assert(s.tab === 'compare', `tab ${s.tab}`);
          assert(s.wind.turbulence_intensity === 0.1 && s.wind.seed === 1, `wind ${JSON.stringify(s.wind)}`);
          await p.screenshot(path.join(OUT, `wind-lesson-${lang}-${size}.png`));
          // Fly some loops faster, then ask for the answer (the layer's focus let go, so the
          // screenshot shows the page, not the focused text layer).
          await press(p.page.locator('[id="a11y-c-speed-x100"]'));
          await p.waitState((s) => s.cycles >= 8, 'eight loops averaged', 60_000);
          await press(p.page.locator('[id="a11y-c-speed-x1"]'));
          await press(p.page.locator('#a11y-c-lesson-answer'));
          await p.page.evaluate(() => document.activeElement && document.activeElement.blur());
          await sleep(1500);
          const answer = p.page.getByRole('listitem').filter({ hasText: lang === 'fr' ? /^Réponse\s: / : /^Answer: / });
          await answer.waitFor({ state: 'attached', timeout: 10_000 });
          const said = await answer.textContent();
          assert(/61400|gust pattern|motif de rafales/.test(said), `the answer: ${said}`);
          await p.screenshot(path.join(OUT, `wind-lesson-${lang}-${size}-answer.png`));
          await p.finish();
        } catch (e) {
          await p.close();
          throw e;
        }
      });
    }
  }
}
