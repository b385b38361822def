// e2e of the The shell: bad and malformed links, projector mode, the phone's zoom, a browser without SIMD, tab changes, a lesson link, French.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).

import fs from 'node:fs';
import path from 'node:path';

/** Register this file's tests with the runner. */
export function registerShellTests(deps) {
  const { test, assert, openPage, log, OUT, HERE, DESKTOP, PHONE, isNum, focusCanvas, seen } = deps;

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
      if (seen.defaultState) {
        assert(s.direction === seen.defaultState.direction, `direction ${s.direction} != default ${seen.defaultState.direction}`);
        assert(s.model === seen.defaultState.model, `model ${s.model} != default ${seen.defaultState.model}`);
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
    const context = await browser.newContext({ colorScheme: 'dark', viewport: DESKTOP, deviceScaleFactor: 1 });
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

  test('#lesson=4 opens step 4 of the lessons, set up from the defaults at ×1', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'lesson=4&path.width_deg=70', label: 'lesson' });
    try {
      const s = await p.waitState((s) => isNum(s.frames) && s.frames > 2, 'data-state.frames > 2');
      assert(s.lesson && s.lesson.step === 4 && s.lesson.of === 13, `lesson: ${JSON.stringify(s.lesson)}`);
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

  test('no theme chosen: the page follows the system light or dark setting; ?theme= wins', async ({ browser, url }) => {
    for (const [colorScheme, query, want] of [['light', '', 'light'], ['dark', '', 'dark'], ['light', '?theme=dark', 'dark']]) {
      const p = await openPage(browser, url, { query, colorScheme, label: `scheme ${colorScheme}${query}` });
      await p.waitState((s) => s.frames > 10 && s.theme === want, `theme ${want} for a ${colorScheme} system${query}`);
      await p.finish();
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

  test('class log: key A records a run\'s loop averages, the log survives a reload, a row flies again, the CSV has the columns', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'wind.speed_ref_m_s=9', label: 'class-log' });
    try {
      await p.waitState((s) => s.frames > 3 && s.log && s.log.rows === 0, 'an empty log');
      await focusCanvas(p);
      await p.page.keyboard.press('4'); // max: loops within seconds
      await p.waitState((s) => s.cycles >= 2, 'two loops averaged', 60_000);
      await p.page.keyboard.press('a');
      const s1 = await p.waitState((s) => s.log.rows === 1, 'key A adds a row');
      const row = s1.log.last;
      assert(row.tab === 'flight' && row.wind_m_s === 9 && row.loops >= 2, `row ${JSON.stringify(row)}`);
      assert(row.link.includes('wind.speed_ref_m_s=9'), `the row's link ${row.link}`);
      assert(isNum(row.traction_mean_n) && row.traction_mean_n > 0 && isNum(row.del_n), `row ${JSON.stringify(row)}`);
      await p.page.reload({ waitUntil: 'load' });
      await p.waitState((s) => s.frames > 3 && s.log.rows === 1, 'the row after a reload');
      // Defaults in the address bar, then the row's Fly button (the text layer's).
      await p.page.evaluate(() => { location.hash = ''; });
      await p.waitState((s) => !s.permalink.includes('wind.speed_ref_m_s'), 'the defaults');
      const press = async (id) => {
        const el = p.page.locator(`[id="a11y-c-${id}"]`);
        await el.focus();
        await el.press('Enter');
      };
      await press('log');
      await p.waitState((s) => s.log.window === 'open', 'the log window open');
      await press('log-fly-1');
      await p.waitState((s) => s.permalink.includes('wind.speed_ref_m_s=9'), 'row 1 flown again');
      const [download] = await Promise.all([p.page.waitForEvent('download'), press('log-csv')]);
      const csv = fs.readFileSync(await download.path(), 'utf8').split('\n');
      assert(csv[0].startsWith('tab,link,direction,model,wind_m_s') && csv[0].endsWith('del_n'), `CSV header ${csv[0]}`);
      assert(csv[1].startsWith('flight,') && csv.filter((l) => l).length === 2, `CSV ${csv.join(' / ')}`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });
}
