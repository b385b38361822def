// The text layer for screen readers (src/app/shell/a11y/, #a11y in index.html), registered
// into run.mjs's runner: found by accessible name as a screen reader finds it, its controls
// drive the app, and its one live region speaks at most once every 2 s.
import fs from 'node:fs';
import fsp from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';

/**
 * `deps`: the runner's helpers and settings (run.mjs passes them all).
 */
export function registerAccessTests(deps) {
  const { test, assert, openPage, log, OUT, DIST, ROOT, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs, CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, VERBOSE, APP_START_TIMEOUT_MS, STUDY_MEANS_N } = deps;
  // The text layer for screen readers (src/app/shell/a11y/, #a11y in index.html): found by
  // accessible name as a screen reader finds it, its controls drive the app, and its one
  // live region speaks at most once every 2 s.
  const A11Y_MIN_GAP_MS = 2000;

  /** Watches #a11y-live: the times (ms, page clock) its text changed, and the texts. */
  async function watchLiveRegion(page) {
    await page.evaluate(() => {
      const el = document.getElementById('a11y-live');
      window.__live = [];
      // One change of the region can reach the observer as two callbacks at the same
      // instant (the text node replaced): those are one announcement.
      new MutationObserver(() => {
        const l = window.__live;
        const t = performance.now();
        const last = l[l.length - 1];
        if (last && last[1] === el.textContent && t - last[0] < 50) return;
        l.push([t, el.textContent]);
      }).observe(el, {
        childList: true,
        characterData: true,
        subtree: true,
      });
    });
  }

  /** Presses a control of the text layer as a keyboard user does: focus, then Enter. */
  async function press(locator) {
    await locator.focus();
    await locator.press('Enter');
  }

  test('accessibility snapshot: play and direction buttons, a slider with its value, the verdict on #view=compare, the lesson on #lesson=5; DOM play pauses; the live region speaks at most once per 2 s; Tab stops', async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'a11y' });
    try {
      await p.waitState((s) => isNum(s.frames) && s.frames > 10 && s.running === true, 'running, frames > 10');
      const page = p.page;
      await page.waitForFunction(() => document.querySelectorAll('#a11y-control-list button').length > 10, null, { timeout: 10_000 });
      const snap = await page.locator('#a11y').ariaSnapshot();
      console.log(`[e2e]   aria snapshot of #a11y (first lines):\n      ${snap.split('\n').slice(0, 18).join('\n      ')}`);
      for (const want of ['heading "kiteloop: what the simulation shows"', 'button "Pause"', 'button "Down-loops" [pressed]', 'button "Up-loops"', 'slider "Size of the figure (deg)"']) {
        assert(snap.includes(want), `the accessibility snapshot has no ${want}:\n${snap}`);
      }
      const play = page.getByRole('button', { name: 'Pause', exact: true });
      assert((await play.count()) === 1, 'one Pause button');
      assert((await page.getByRole('button', { name: 'Down-loops', pressed: true }).count()) === 1, 'Down-loops is pressed');
      assert((await page.getByRole('button', { name: 'Up-loops', pressed: false }).count()) === 1, 'Up-loops is not pressed');
      const size = page.getByRole('slider', { name: 'Size of the figure (deg)' });
      const [value, valuetext] = await Promise.all([size.inputValue(), size.getAttribute('aria-valuetext')]);
      assert(Number(value) > 10 && / deg$/.test(valuetext), `the size slider says ${value} / ${JSON.stringify(valuetext)}`);
      console.log(`[e2e]   slider "Size of the figure (deg)": value ${value}, aria-valuetext ${JSON.stringify(valuetext)}`);
      // Nothing else speaks: #kite-status left the live region.
      const live = await page.evaluate(() => [...document.querySelectorAll('[aria-live], [role=status], [role=alert], [role=log]')].filter((e) => !e.closest('[hidden]')).map((e) => e.id));
      assert(JSON.stringify(live) === '["a11y-live"]', `live regions on the page: ${JSON.stringify(live)}`);
      const statusAttrs = await page.evaluate(() => {
        const el = document.getElementById('kite-status');
        return [el.getAttribute('aria-live'), el.getAttribute('role'), el.getAttribute('aria-hidden')];
      });
      assert(statusAttrs[0] === null && statusAttrs[1] === null && statusAttrs[2] === 'true', `#kite-status: ${statusAttrs}`);

      // Tab stops from the page's load (eframe focuses its text box) to the first slider.
      const stops = [];
      for (let i = 1; i <= 30; i++) {
        await page.keyboard.press('Tab');
        const a = await page.evaluate(() => {
          const e = document.activeElement;
          return { tag: e.tagName, type: e.getAttribute('type'), id: e.id, text: (e.textContent || '').trim().slice(0, 30) };
        });
        stops.push(a.id || a.tag);
        if (i === 1) {
          const box = await page.locator('#a11y-skip').boundingBox();
          assert(a.id === 'a11y-skip' && box && box.y >= 0 && box.height > 10, `the first Tab stop is the visible skip link: ${JSON.stringify(a)} ${JSON.stringify(box)}`);
          await p.screenshot(path.join(OUT, 'a11y-skip-link.png'));
        }
        if (a.type === 'range') break;
      }
      console.log(`[e2e]   Tab stops to the first slider: ${stops.length} (${stops.join(' → ')})`);
      assert(stops.length <= 5 && /^a11y-c-slider/.test(stops[stops.length - 1]), `Tab stops to the first slider: ${stops.join(' → ')}`);
      await p.screenshot(path.join(OUT, 'a11y-focused-slider.png'));
      // The skip link goes to the controls (without touching the address's hash).
      await press(page.locator('#a11y-skip'));
      const afterSkip = await page.evaluate(() => [document.activeElement.id, location.hash]);
      assert(afterSkip[0] === 'a11y-c-play' && afterSkip[1] === '', `after the skip link: ${afterSkip}`);

      // The live region over 20 s with events in it: pause, play, a direction change (a
      // restart), pause again; it changes at most once per 2 s.
      await watchLiveRegion(page);
      const t0 = Date.now();
      await press(play);
      await p.waitState((s) => s.running === false, 'running == false after the DOM Pause button', 10_000);
      await page.getByRole('button', { name: 'Play', exact: true }).waitFor({ timeout: 5_000 });
      await sleep(300);
      await press(page.getByRole('button', { name: 'Play', exact: true }));
      await p.waitState((s) => s.running === true, 'running again after the DOM Play button', 10_000);
      await sleep(700);
      const before = (await p.state()).restarts;
      await press(page.getByRole('button', { name: 'Up-loops' }));
      await p.waitState((s) => s.direction === 'up' && s.restarts > before, 'up-loops after the DOM Up-loops button', 10_000);
      await sleep(500);
      await press(page.getByRole('button', { name: 'Pause', exact: true }));
      await p.waitState((s) => s.running === false, 'paused again', 10_000);
      await press(page.getByRole('button', { name: 'Play', exact: true }));
      while (Date.now() - t0 < 20_000) await sleep(250);
      // The size slider sets the figure's size (width 50°, the height keeping the shape).
      await size.fill('50');
      const sized = await p.waitState((s) => /path\.width_deg=50(\.0)?(&|$)/.test(s.permalink), 'width 50 after the DOM slider', 10_000);
      assert(/path\.height_deg=/.test(sized.permalink), `the size slider kept the shape: ${sized.permalink}`);
      assert((await size.getAttribute('aria-valuetext')) === '50 deg', `aria-valuetext ${await size.getAttribute('aria-valuetext')}`);
      // Sound: the layer's Sound button hands tones to page.js's player (pitch from the traction).
      await page.evaluate(() => {
        const play = window.kiteloopSound;
        window.__tones = [];
        window.kiteloopSound = (on, hz, tick) => { window.__tones.push([on, hz, tick]); return play(on, hz, tick); };
      });
      await press(page.getByRole('button', { name: 'Sound' }));
      await page.getByRole('button', { name: 'Sound', pressed: true }).waitFor({ timeout: 5_000 });
      await sleep(1500);
      await press(page.getByRole('button', { name: 'Sound' }));
      await sleep(500);
      const tones = await page.evaluate(() => window.__tones);
      const sounding = tones.filter((t) => t[0]);
      assert(sounding.length > 5 && sounding.every((t) => t[1] >= 220 && t[1] <= 3520), `tones: ${JSON.stringify(tones.slice(0, 5))} (${tones.length})`);
      assert(tones[tones.length - 1][0] === false, `the second press silences it: ${JSON.stringify(tones.slice(-2))}`);
      console.log(`[e2e]   sound: ${sounding.length} tones in 1.5 s, ${Math.min(...sounding.map((t) => t[1])).toFixed(0)}–${Math.max(...sounding.map((t) => t[1])).toFixed(0)} Hz, then silence`);
      const changes = await page.evaluate(() => window.__live);
      const gaps = changes.slice(1).map((c, i) => c[0] - changes[i][0]);
      console.log(`[e2e]   live region over 20 s: ${changes.length} changes, gaps ${gaps.map((g) => (g / 1000).toFixed(2)).join(', ')} s: ${changes.map((c) => JSON.stringify(c[1])).join(' | ')}`);
      assert(changes.length >= 2, `the live region said too little: ${JSON.stringify(changes)}`);
      assert(gaps.every((g) => g >= A11Y_MIN_GAP_MS - 50), `the live region changed faster than once per 2 s: gaps ${gaps}`);
      const said = changes.map((c) => c[1]).join(' ');
      assert(/Paused at/.test(said) && /Restarted/.test(said), `the live region did not say the pause and the restart: ${said}`);
      // One adjustment of a slider by the keyboard (three arrow presses, each a restart)
      // says one short restart sentence, once the slider is still.
      await sleep(4500);
      await watchLiveRegion(page);
      await size.focus();
      const r0 = (await p.state()).restarts;
      for (let i = 0; i < 3; i++) {
        await page.keyboard.press('ArrowLeft');
        await sleep(150);
      }
      await sleep(4000);
      const heard = await page.evaluate(() => window.__live);
      const spoken = heard.map((c) => c[1]);
      console.log(`[e2e]   restarts ${r0} → ${(await p.state()).restarts}; live at ${heard.map((c) => (c[0] / 1000).toFixed(2)).join(', ')} s`);
      const restartSays = spoken.filter((t) => /Restarted/.test(t));
      console.log(`[e2e]   three arrow presses on a slider: ${JSON.stringify(spoken)}`);
      assert(restartSays.length === 1, `restart sentences for one slider adjustment: ${JSON.stringify(spoken)}`);
      assert(restartSays[0].length < 80 && /^Restarted: /.test(restartSays[0]), `a short restart sentence: ${JSON.stringify(restartSays[0])}`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }

    // The Compare verdict, read from the readouts.
    const c = await openPage(browser, url, { hash: 'view=compare', label: 'a11y-compare' });
    try {
      await c.waitState((s) => s.tab === 'compare' && s.compare && s.compare.sim_time_s > 1, 'compare flies');
      const verdict = c.page.getByRole('listitem').filter({ hasText: /^Verdict: / });
      await verdict.waitFor({ state: 'attached', timeout: 10_000 });
      const text = await verdict.textContent();
      assert(text.length > 20, `verdict readout: ${JSON.stringify(text)}`);
      assert((await c.page.getByRole('button', { name: 'Compare down/up', pressed: true }).count()) === 1, 'the Compare tab button is pressed');
      console.log(`[e2e]   #view=compare readout: ${JSON.stringify(text)}`);
      await c.finish();
    } catch (e) {
      await c.close();
      throw e;
    }

    // Lesson 5 in French: its step, question and, once asked for, its answer.
    const l = await openPage(browser, url, { hash: 'lesson=5', query: '?lang=fr', label: 'a11y-lesson' });
    try {
      await l.waitState((s) => s.lesson && s.lesson.step === 5 && s.lang === 'fr' && s.frames > 5, 'lesson 5 in French');
      const step = l.page.getByRole('listitem').filter({ hasText: /^Leçon\s: Étape 5 sur \d+\s: / });
      await step.waitFor({ state: 'attached', timeout: 10_000 });
      const q = await l.page.getByRole('listitem').filter({ hasText: /^Question\s: / }).textContent();
      assert(q.length > 20, `question readout: ${JSON.stringify(q)}`);
      assert((await l.page.locator('#a11y-skip').textContent()) === 'Aller aux réglages', 'the skip link speaks French');
      // The page's title, degrees and the slow speed in French too.
      const title = await l.page.title();
      assert(title === 'kiteloop — simulateur de cerf-volant de traction en huit', `the French page's title: ${JSON.stringify(title)}`);
      const sizeFr = l.page.getByRole('slider', { name: 'Taille de la figure (°)' });
      assert((await sizeFr.count()) === 1, 'the French size slider is named with "°"');
      assert(/^\d+(,\d+)?°$/.test(await sizeFr.getAttribute('aria-valuetext')), `its value: ${await sizeFr.getAttribute('aria-valuetext')}`);
      const slow = await l.page.locator('[id="a11y-c-speed-x0.25"]').textContent();
      assert(slow.includes('×0,25'), `the slow speed in French: ${JSON.stringify(slow)}`);
      await watchLiveRegion(l.page);
      await press(l.page.getByRole('button', { name: 'Voir la réponse' }));
      const answer = l.page.getByRole('listitem').filter({ hasText: /^Réponse\s: / });
      await answer.waitFor({ state: 'attached', timeout: 10_000 });
      // The answer is spoken, not only written.
      await l.page.waitForFunction(() => window.__live.some((c) => /^Réponse\s: /.test(c[1])), null, { timeout: 10_000 });
      console.log(`[e2e]   #lesson=5 (fr): ${JSON.stringify(await step.textContent())}; ${JSON.stringify((await answer.textContent()).slice(0, 120))}…`);
      await l.finish();
    } catch (e) {
      await l.close();
      throw e;
    }

    // Lessons 1 to 8 by the keyboard alone: "Previous" at the first step and "Next" at every
    // step keep the focus on a control of the list (the tab changes rebuild the list, and the
    // button that can no longer act stays focusable, aria-disabled), never on <body>.
    const k = await openPage(browser, url, { hash: 'lesson=1', label: 'a11y-lessons' });
    try {
      const first = await k.waitState((s) => s.lesson && s.lesson.step === 1 && s.frames > 5, 'lesson 1');
      const last = first.lesson.of;
      const focusNow = () => k.page.evaluate(() => ({ id: document.activeElement.id, tag: document.activeElement.tagName, off: document.activeElement.getAttribute('aria-disabled') }));
      const back = k.page.getByRole('button', { name: 'Previous step' });
      await press(back);
      await sleep(400);
      let f = await focusNow();
      assert(f.id === 'a11y-c-lesson-back' && f.off === 'true', `after Previous at step 1 the focus is on ${JSON.stringify(f)}`);
      const next = k.page.getByRole('button', { name: 'Next step' });
      await next.focus();
      const seen = [];
      for (let want = 2; want <= last; want++) {
        await k.page.keyboard.press('Enter');
        await k.waitState((s) => s.lesson && s.lesson.step === want, `lesson step ${want}`, 10_000);
        await sleep(400);
        f = await focusNow();
        seen.push(`${want}:${f.id || f.tag}`);
        assert(f.tag !== 'BODY' && f.id.startsWith('a11y-c-'), `after Next to step ${want} the focus is on ${JSON.stringify(f)}`);
      }
      assert(f.id === 'a11y-c-lesson-next' && f.off === 'true', `at the last step Next keeps the focus, aria-disabled: ${JSON.stringify(f)}`);
      console.log(`[e2e]   lessons 1→${last} by keyboard, focus after each Next: ${seen.join(' ')}`);
      await k.finish();
    } catch (e) {
      await k.close();
      throw e;
    }
  }, { timeout: 180_000 });
}
