// e2e of the Flight tab (the home tab) and its live run: the default load on desktop and phone, a link's direction, a lost worker, a crash, flying by hand, Space.
// Registered into run.mjs's runner, which passes its helpers and settings (`deps`).

import path from 'node:path';

/** Register this file's tests with the runner. */
export function registerFlightTests(deps) {
  const { test, assert, openPage, log, OUT, DESKTOP, PHONE, sleep, isNum, decodePng, assertNotBlank, focusCanvas, VERBOSE, REQUIRED_KEYS, AssertionError, seen } = deps;

  test('default load: state keys, time advances, traction plausible, canvas rendered (desktop + phone)', async ({ browser, url }) => {
    const p = await openPage(browser, url, { viewport: DESKTOP, label: 'desktop' });
    try {
      const first = await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'data-state.frames > 10');
      const missing = REQUIRED_KEYS.filter((k) => !(k in first));
      assert(missing.length === 0, `data-state lacks keys ${missing.join(', ')}: ${JSON.stringify(first)}`);
      assert(Array.isArray(first.warnings), `warnings is not an array: ${JSON.stringify(first.warnings)}`);
      assert(first.warnings.length === 0, `default load has warnings: ${JSON.stringify(first.warnings)}`);
      assert(first.running === true, `running is ${first.running} on a default load`);
      assert(first.crashed === null, `crashed is ${JSON.stringify(first.crashed)} on a default load`);
      for (const k of ['sim_time_s', 'traction_n', 'cycles', 'mean_traction_n', 'frames']) {
        assert(isNum(first[k]), `${k} is not a finite number: ${JSON.stringify(first[k])}`);
      }
      assert(typeof first.direction === 'string' && first.direction, `direction: ${JSON.stringify(first.direction)}`);
      assert(typeof first.model === 'string' && first.model, `model: ${JSON.stringify(first.model)}`);
      const text = (await p.page.textContent('#kite-status')).trim();
      assert(text && text !== 'Loading…', `#kite-status text not updated: ${JSON.stringify(text)}`);
      seen.defaultState = first;

      const t0 = first.sim_time_s;
      await sleep(2000);
      const later = await p.state();
      assert(later.sim_time_s > t0, `sim_time_s did not advance over 2 s: ${t0} -> ${later.sim_time_s}`);
      // The live run is stepped in the Web Worker, not on the drawing thread.
      assert(later.worker === true, `the simulation worker is not in use: worker = ${JSON.stringify(later.worker)}`);
      assert(later.baseline_steps === later.steps, `baseline not in lockstep: ${later.baseline_steps} vs ${later.steps} steps`);
      assert(later.frames > first.frames, `frames did not advance: ${first.frames} -> ${later.frames}`);

      // The kite may need a moment to power up after launch: allow some seconds to get into range.
      const inRange = (s) => isNum(s.traction_n) && s.traction_n >= 500 && s.traction_n <= 4000;
      await p.waitState(inRange, 'traction_n within 500..4000 N', 20_000);

      const desk = decodePng(await p.screenshot(path.join(OUT, 'desktop.png')));
      assert(desk.width === DESKTOP.width && desk.height === DESKTOP.height, `desktop screenshot ${desk.width}x${desk.height}`);
      const ds = assertNotBlank(desk, 'desktop screenshot');
      log(`  desktop.png: ${ds.distinctColors} colours, luma sd ${ds.lumaStd.toFixed(1)}`);
      await p.finish();
    } catch (e) {
      if (VERBOSE || !(e instanceof AssertionError)) log(`  console tail:\n    ${p.tailConsole()}`);
      await p.close();
      throw e;
    }

    const ph = await openPage(browser, url, { viewport: PHONE, label: 'phone' });
    try {
      await ph.waitState((s) => isNum(s.frames) && s.frames > 10, 'phone: data-state.frames > 10');
      const img = decodePng(await ph.screenshot(path.join(OUT, 'phone.png')));
      assert(img.width === PHONE.width && img.height === PHONE.height, `phone screenshot ${img.width}x${img.height}`);
      const s = assertNotBlank(img, 'phone screenshot');
      log(`  phone.png: ${s.distinctColors} colours, luma sd ${s.lumaStd.toFixed(1)}`);
      await ph.finish();
    } catch (e) {
      await ph.close();
      throw e;
    }
  });

  test('#path.direction=up selects up-loops', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'path.direction=up', label: 'up' });
    try {
      const s = await p.waitState((s) => isNum(s.frames) && s.frames > 2, 'data-state.frames > 2');
      assert(s.direction === 'up', `direction is ${JSON.stringify(s.direction)}, expected "up"`);
      assert(Array.isArray(s.warnings) && s.warnings.length === 0, `warnings: ${JSON.stringify(s.warnings)}`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });

  // A closed worker raises no error event: the page takes it for stalled once it has not
  // advanced for its deadline (at least 2 s, src/app/engine/heartbeat.rs), never sooner.
  test('a terminated simulation worker is noticed within its deadline and the run goes on', async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'worker-dies' });
    try {
      const s0 = await p.waitState((s) => s.worker === true && s.sim_time_s > 0.5, 'flying on the worker');
      const workers = p.page.workers();
      assert(workers.length >= 1, 'no worker to terminate');
      // The deadline adapts to the round trips the page saw (src/app/engine/heartbeat.rs): the
      // page must notice within it, plus the status's own 250 ms and this test's polling.
      const deadline = (await p.state()).worker_deadline_ms;
      assert(typeof deadline === 'number' && deadline >= 2000, `worker_deadline_ms ${deadline}`);
      await workers[0].evaluate(() => self.close()).catch(() => {});
      const t0 = Date.now();
      const s1 = await p.waitState((s) => s.worker_restarts >= 1, 'the page noticing the dead worker', 20_000);
      const noticed = Date.now() - t0;
      const most = deadline + 1500;
      // Not sooner than the 2 s floor either (one late answer is not a death).
      assert(noticed >= 1500 && noticed <= most, `noticed after ${noticed} ms (its deadline was ${deadline.toFixed(0)} ms; 1500 to ${most.toFixed(0)} ms)`);
      assert(s1.worker_replaced_reason === 'stalled', `reason ${JSON.stringify(s1.worker_replaced_reason)}`);
      assert(s0.worker_replaced_reason === null, `a reason before: ${s0.worker_replaced_reason}`);
      // It goes on from its latest checkpoint (src/sim/live/resume.rs; e2e/laptop.mjs checks
    // the averages are kept), not from a restart.
    assert(s1.restarts === s0.restarts, `the run restarted: ${s0.restarts} -> ${s1.restarts}`);
    assert(typeof s1.resumed_from_s === 'number', `resumed_from_s ${s1.resumed_from_s}`);
      const t = s1.sim_time_s;
      await p.waitState((s) => s.worker === true && s.sim_time_s > t + 0.5, 'flying again on a new worker', 20_000);
      console.log(`[e2e]   dead worker noticed after ${noticed} ms (deadline ${deadline.toFixed(0)} ms)`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });

  test('a link whose kite crashes shows the crash and its reason; R restarts', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'path.width_deg=110', label: 'crash' });
    try {
      await p.waitState((s) => s.frames > 3, 'frames > 3');
      await focusCanvas(p);
      await p.page.keyboard.press('4');
      const s = await p.waitState((s) => s.crashed !== null, 'the crash', 60_000);
      assert(typeof s.crashed.reason === 'string' && s.crashed.reason.length > 5, `reason: ${JSON.stringify(s.crashed)}`);
      assert(s.running === false, 'still running after the crash');
      await p.screenshot(path.join(OUT, 'crash.png'));
      // The page repaints twice a second while stopped: focus the view again and give each
      // press a few frames to land.
      let restarted = null;
      for (let k = 0; k < 3 && !restarted; k++) {
        await focusCanvas(p);
        await p.page.keyboard.press('r');
        restarted = await p.waitState((x) => x.crashed === null && x.restarts > s.restarts, 'restarted after R', 4_000).catch(() => null);
      }
      assert(restarted, `R did not restart the crashed run: ${JSON.stringify(await p.state())}`);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });

  test('Fly it yourself: a link steers the worker\'s run by hand; a mouse held on the view rolls it, the other arrow rolls it back the other way', async ({ browser, url }) => {
    const p = await openPage(browser, url, { hash: 'steering=manual', label: 'hand' });
    try {
      await p.waitState((s) => s.frames > 3 && s.steering === 'manual' && s.worker === true, 'steered by hand in the worker');
      // The text layer reads the roll out (which way, in whole degrees).
      const said = async () => (await p.page.textContent('#a11y-r-steering').catch(() => '')) || '';
      const until = async (words) => {
        const t0 = Date.now();
        while (!(await said()).includes(words) && Date.now() - t0 < 6000) await sleep(150);
        assert((await said()).includes(words), `${words}? the readout: ${JSON.stringify(await said())}`);
      };
      // A mouse (or finger) held on the view for 0.3 s rolls the kite towards that half at up
      // to 0.4 rad/s (the press also gives the canvas the keys); which half is the layout's.
      const box = await p.page.locator('#kiteloop_canvas').boundingBox();
      await p.page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.45);
      await p.page.mouse.down();
      await sleep(300);
      await p.page.mouse.up();
      await until('° to the');
      const right = (await said()).includes('to the right');
      // The other arrow held for 0.8 s rolls it back past level, the other way.
      await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
      const key = right ? 'ArrowLeft' : 'ArrowRight';
      await p.page.keyboard.down(key);
      await sleep(800);
      await p.page.keyboard.up(key);
      await until(right ? 'to the left' : 'to the right');
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });

  test('Space pauses and resumes the simulation', async ({ browser, url }) => {
    const p = await openPage(browser, url, { label: 'pause' });
    try {
      await p.waitState((s) => isNum(s.frames) && s.frames > 10 && s.running === true, 'running, frames > 10');
      const box = await p.page.locator('#kiteloop_canvas').boundingBox();
      assert(box, 'canvas has no bounding box');
      // Focus the canvas (eframe listens for keys on it), clicking right of a left side panel.
      await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.45);
      const focused = await p.page.evaluate(() => {
        const c = document.getElementById('kiteloop_canvas');
        if (document.activeElement !== c) c.focus();
        return document.activeElement === c;
      });
      assert(focused, 'canvas did not take keyboard focus');
      await sleep(200);
      const clicked = await p.state();
      assert(clicked.running === true, `the focusing click itself paused the simulation: ${JSON.stringify(clicked)}`);
      await p.page.keyboard.press('Space');
      await p.waitState((s) => s.running === false, 'running == false after Space', 15_000);
      // The worker may be a frame or two ahead of the view when Space is pressed: wait until it
      // confirmed the pause (worker_settled; null when the page simulates itself), then the view
      // shows where it stopped.
      await p.waitState((s) => s.worker_settled !== false, 'the worker confirmed the pause', 15_000);
      await sleep(300);
      const a = (await p.state()).sim_time_s;
      await sleep(1000);
      const b = (await p.state()).sim_time_s;
      assert(isNum(a) && isNum(b) && Math.abs(b - a) <= 1e-9, `paused sim_time_s moved: ${a} -> ${b}`);

      await p.page.keyboard.press('Space');
      await p.waitState((s) => s.running === true, 'running == true after second Space', 15_000);
      const c = (await p.state()).sim_time_s;
      await p.waitState((s) => s.sim_time_s > c, 'sim_time_s advancing again', 15_000);
      await p.finish();
    } catch (e) {
      await p.close();
      throw e;
    }
  });
}
