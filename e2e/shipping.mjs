// Shipping, registered into run.mjs's runner: the first visit's size and first frame over a
// throttled network, the Content-Security-Policy, no other origin, the service worker's
// update prompt and offline use, and the page embedded in a course page's iframe.
import fs from 'node:fs';
import fsp from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';

/**
 * `deps`: the runner's helpers and settings (run.mjs passes them all).
 */
export function registerShippingTests(deps) {
  const { test, assert, openPage, log, OUT, DIST, ROOT, DESKTOP, PHONE, sleep, startServer, isNum, fmtMs, CHROMIUM, CHROMIUM_ARGS, chromium, decodePng, assertNotBlank, cliJson, VERBOSE, APP_START_TIMEOUT_MS, STUDY_MEANS_N } = deps;
  // ---------------------------------------------------------------------------------------------
  // Shipping: the first visit's size and first frame over a throttled network, the
  // Content-Security-Policy, no other origin, the service worker's update prompt and offline use.

  // The goals, reported on every run; not met yet (BENCHMARKS.md), so the assertions
  // below guard the figures reached against regressions instead.
  const FIRST_LOAD_GOAL_GZ = 1.45e6; // bytes, everything a first visit fetches, gzipped
  const FIRST_FRAME_GOAL_MS = 2500; // at 10 Mbit/s down, 40 ms latency
  const FIRST_LOAD_BUDGET_GZ = 1.91e6; // bytes: today's ~1.866 MB (egui 0.38's text stack, the ship's presets, hull, panel and force matrix, the real wind, the live run's checkpoint in the worker, every control in the text layer, and the teacher's kit: the class log, the teacher's link and challenges, two settings compared, flying by hand, two more lessons in two languages, ~75 kB; CI skips wasm-opt, which gains 0.2 %) plus 2.5 % (BENCHMARKS.md, "egui 0.38")
  const FIRST_FRAME_BUDGET_MS = 4500; // today's ~2.1 s idle (2026-12-15), with room for a loaded CI machine
  // Chromium's network emulation (CDP Network.emulateNetworkConditions), bytes per second.
  const THROTTLE = { offline: false, latency: 40, downloadThroughput: 10e6 / 8, uploadThroughput: 5e6 / 8 };

  function kb(n) {
    return `${(n / 1000).toFixed(1)} kB`;
  }

  /**
   * A page with the same error rules as openPage plus the shipping checks: any CSP violation
   * (a `securitypolicyviolation` listener installed before the page's scripts, and any console
   * message about the Content Security Policy) and any request to another origin fail the test.
   * Does not navigate: `beforeGoto(p)` may set up CDP first, then `p.goto()`.
   */
  async function openShipPage(browser, baseUrl, { label = 'ship', viewport = DESKTOP } = {}) {
    const context = await browser.newContext({ colorScheme: 'dark', viewport, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const origin = new URL(baseUrl).origin;
    const problems = [];
    const responses = [];
    await page.addInitScript(() => {
      window.__kiteloopCsp = [];
      document.addEventListener('securitypolicyviolation', (e) => {
        window.__kiteloopCsp.push(`${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'} (${e.sourceFile}:${e.lineNumber})`);
      });
      // The first frame: the first time the app writes #kite-status's data-state (it does after
      // drawing a frame), in ms since navigation start; polled once per animation frame.
      const poll = () => {
        const el = document.getElementById('kite-status');
        if (el && el.getAttribute('data-state') !== '{}') {
          window.__kiteloopFirstStatus = { ms: performance.now(), state: el.getAttribute('data-state') };
        } else {
          requestAnimationFrame(poll);
        }
      };
      requestAnimationFrame(poll);
    });
    page.on('console', (msg) => {
      const text = msg.text();
      if (VERBOSE) log(`[${label} console] ${msg.type()}: ${text}`);
      if (msg.type() === 'error') problems.push(`console error: ${text}`);
      else if (/Content.Security.Policy/i.test(text)) problems.push(`CSP console message: ${text}`);
    });
    page.on('pageerror', (err) => problems.push(`page error: ${err && err.stack ? err.stack : err}`));
    page.on('crash', () => problems.push('page crashed'));
    page.on('requestfailed', (req) => problems.push(`request failed: ${req.method()} ${req.url()} (${req.failure()?.errorText})`));
    context.on('request', (req) => {
      const u = new URL(req.url());
      if (!['data:', 'blob:'].includes(u.protocol) && u.origin !== origin) problems.push(`request to another origin: ${req.url()}`);
    });
    page.on('response', (res) => {
      if (res.status() >= 400) problems.push(`HTTP ${res.status()} for ${res.url()}`);
      responses.push(res);
    });
    const p = {
      page,
      context,
      problems,
      responses,
      async goto(url = baseUrl) {
        await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
      },
      async state() {
        const raw = await page.evaluate(() => document.getElementById('kite-status')?.getAttribute('data-state') ?? null);
        if (raw === null) throw new AssertionError('#kite-status with a data-state attribute is missing from the page');
        return JSON.parse(raw);
      },
      async check(what) {
        const csp = await page.evaluate(() => window.__kiteloopCsp || []).catch(() => []);
        const bad = [...problems, ...csp.map((v) => `CSP violation: ${v}`)];
        const panic = await page
          .evaluate(() => {
            const el = document.getElementById('panic-message');
            return el && (!el.hidden || el.textContent.trim()) ? el.textContent.trim() || '(visible)' : null;
          })
          .catch(() => null);
        if (panic) bad.push(`#panic-message shown: ${panic}`);
        if (bad.length) throw new AssertionError(`${what}:\n  ${bad.join('\n  ')}`);
      },
      async waitState(pred, what, timeout = APP_START_TIMEOUT_MS) {
        const t0 = Date.now();
        let last;
        while (Date.now() - t0 < timeout) {
          last = await this.state();
          if (pred(last)) return last;
          await this.check(`while waiting for ${what}`);
          await sleep(100);
        }
        throw new AssertionError(`timed out after ${fmtMs(timeout)} waiting for ${what}; last data-state: ${JSON.stringify(last)}`);
      },
      async close() {
        await context.close().catch(() => {});
      },
    };
    return p;
  }

  test('first visit: its gzipped size and first frame at 10 Mbit/s (goals 1.45 MB, 2.5 s), strict CSP, one origin', async ({ browser }) => {
    // A server of our own that gzips like a static host, to count what it sends (the service
    // worker's precache included, which the page's events do not show).
    const sent = [];
    const srv = await startServer({ root: DIST, port: 0, gzip: true, onResponse: (r) => sent.push(r) });
    const p = await openShipPage(browser, srv.url, { label: 'first-visit' });
    try {
      const cdp = await p.context.newCDPSession(p.page);
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', THROTTLE);
      await p.goto();
      await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'frames > 10');
      const first = await p.page.evaluate(() => window.__kiteloopFirstStatus);
      // Let the worker's files arrive and the service worker install (it precaches everything).
      await p.waitState((s) => s.worker === true && s.sim_time_s > 1, 'the worker stepping');
      const swReady = await p.page.evaluate(() =>
        Promise.race([navigator.serviceWorker.ready.then(() => true), new Promise((r) => setTimeout(() => r(false), 30_000))]),
      );
      await sleep(500);

      // Every response the page and its workers got, gzipped here (zlib's default level).
      const rows = [];
      for (const res of p.responses) {
        if (res.fromServiceWorker()) continue;
        const body = await res.body().catch(() => null);
        if (!body) continue;
        const name = new URL(res.url()).pathname.replace(/^\//, '') || 'index.html';
        rows.push({ name, raw: body.length, gz: zlib.gzipSync(body).length });
      }
      rows.sort((a, b) => b.gz - a.gz);
      const total = rows.reduce((a, r) => a + r.gz, 0);
      const totalRaw = rows.reduce((a, r) => a + r.raw, 0);
      log(`  first visit: ${rows.length} responses, ${kb(totalRaw)} raw, ${kb(total)} gzipped (budget ${kb(FIRST_LOAD_BUDGET_GZ)}):`);
      for (const r of rows) log(`    ${r.name.padEnd(44)} ${kb(r.raw).padStart(10)} raw ${kb(r.gz).padStart(10)} gz`);
      const onWire = sent.reduce((a, r) => a + r.bytes, 0);
      for (const r of sent.filter((r) => r.bytes > 0 && !rows.some((x) => `/${x.name}` === r.path.split('?')[0]))) {
        log(`    (server only) ${r.path.padEnd(30)} ${kb(r.bytes).padStart(10)} sent`);
      }
      const revalidated = sent.filter((r) => r.status === 304).length;
      log(`  server sent ${kb(onWire)} in ${sent.length} responses (${revalidated} of them 304: the service worker revalidating its precache)`);
      log(`  first frame (first #kite-status update, ms since navigation start): ${first ? first.ms.toFixed(0) : 'none'} ms at 10 Mbit/s + 40 ms` +
        (first ? ` (frames = ${JSON.parse(first.state).frames})` : ''));
      await p.check('first visit');
      assert(swReady, 'no active service worker 30 s after the first frame');
      assert(rows.some((r) => r.name.endsWith('_bg.wasm')), `the page's wasm is not among the responses: ${rows.map((r) => r.name).join(', ')}`);
      // The service worker fetches the worker's files for its precache before the worker asks
      // for them, so they reach the page from the cache and only the server sees them: the
      // budget is checked against the larger of the two sums.
      const firstLoad = Math.max(total, onWire);
      log(`  first load: ${kb(firstLoad)} gzipped (the larger of the page's sum and the server's)`);
      log(`  goals: first visit ${kb(firstLoad)} vs ${kb(FIRST_LOAD_GOAL_GZ)} (${firstLoad <= FIRST_LOAD_GOAL_GZ ? 'met' : 'NOT met'}), first frame ${first ? first.ms.toFixed(0) : '-'} ms vs ${FIRST_FRAME_GOAL_MS} ms (${first && first.ms <= FIRST_FRAME_GOAL_MS ? 'met' : 'NOT met'})`);
      assert(firstLoad <= FIRST_LOAD_BUDGET_GZ, `first visit is ${kb(firstLoad)} gzipped, over the budget of ${kb(FIRST_LOAD_BUDGET_GZ)}`);
      assert(first && first.ms <= FIRST_FRAME_BUDGET_MS, `first frame after ${first ? first.ms.toFixed(0) : '∞'} ms, over ${FIRST_FRAME_BUDGET_MS} ms`);
      const csp = await p.page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content || '');
      assert(/default-src 'none'/.test(csp) && !/unsafe-inline/.test(csp) && !/__[A-Z_]*_HASHES__/.test(csp), `CSP not strict or not filled in: ${csp}`);
      const manifest = await p.page.evaluate(() => fetch('manifest.webmanifest').then((r) => r.json()));
      assert(manifest.display === 'standalone' && manifest.start_url === './' && manifest.icons.some((i) => i.purpose === 'maskable' && i.type === 'image/png'),
        `manifest: ${JSON.stringify(manifest)}`);
      await p.check('after the checks');
    } finally {
      await p.close();
      await srv.close();
    }
  });

  // The first visit, started beside the other tests: Chromium 156 here held an update() asked
  // within about a minute of the service worker's first activation for the rest of that minute
  // (57 s of a 71 s test when run in line; 0.2 s when asked 62 s later). The page then leaves
  // for about:blank, so it uses no CPU while the other tests run.
  async function serviceWorkerFirstVisit({ browser }) {
    // A copy of dist/ on a server of its own (a new origin: no service worker from other tests),
    // so a "new version" can be made by editing sw.js and the server can go away.
    const dir = await fsp.mkdtemp(path.join(os.tmpdir(), 'kiteloop-e2e-sw-'));
    await fsp.cp(DIST, dir, { recursive: true });
    const srv = await startServer({ root: dir, port: 0 });
    const p = await openShipPage(browser, srv.url, { label: 'offline' });
    const controlled = async () => p.page.evaluate(async () => {
      const reg = await navigator.serviceWorker.ready;
      for (let i = 0; i < 100 && !navigator.serviceWorker.controller; i++) await new Promise((r) => setTimeout(r, 100));
      return { active: reg.active && reg.active.state, controlled: !!navigator.serviceWorker.controller };
    });
    const first = { dir, srv, p, controlled, error: null, t0: Date.now() };
    try {
      await p.goto();
      await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'frames > 10');
      const sw = await controlled();
      assert(sw.active === 'activated' && sw.controlled, `service worker not active and controlling: ${JSON.stringify(sw)}`);
      assert(await p.page.locator('#update-banner').isHidden(), 'update banner shown on a first visit');
      await p.check('first visit');
      await p.page.goto('about:blank');
    } catch (e) {
      first.error = e;
    }
    return first;
  }

  test('service worker: offers a new version with a button, then runs offline (flies, reproduces the paper)', async ({ warm }) => {
    const { dir, srv, p, controlled } = warm;
    try {
      if (warm.error) throw warm.error;
      log(`  first visit ${((Date.now() - warm.t0) / 1000).toFixed(0)} s ago: service worker active and controlling`);
      await p.goto();
      await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'frames > 10 on the second visit');
      const sw = await controlled();
      assert(sw.active === 'activated' && sw.controlled, `second visit: service worker not active and controlling: ${JSON.stringify(sw)}`);
      assert(await p.page.locator('#update-banner').isHidden(), 'update banner shown with no new version');

      // A new version: the next build's sw.js differs (its version is the hash of every file).
      const swFile = path.join(dir, 'sw.js');
      const text = await fsp.readFile(swFile, 'utf8');
      const m = /const VERSION = "([0-9a-f]+)"/.exec(text);
      assert(m, 'sw.js has no filled-in VERSION (post_build hook not run?)');
      await fsp.writeFile(swFile, text.replace(m[0], `const VERSION = "${m[1]}-next"`));
      await p.page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r.update()));
      log('  sw.js changed, registration updated');
      const button = p.page.getByRole('button', { name: 'Reload to update' });
      await button.waitFor({ state: 'visible', timeout: 30_000 });
      const bannerText = (await p.page.textContent('#update-banner')).trim().replace(/\s+/g, ' ');
      log(`  update banner: "${bannerText}"`);
      await Promise.all([p.page.waitForEvent('load', { timeout: 30_000 }), button.click()]);
      await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'frames > 10 after the update');
      const version = await p.page.evaluate(async () => {
        const keys = await caches.keys();
        return { keys, banner: document.getElementById('update-banner').hidden };
      });
      assert(version.keys.length === 1 && version.keys[0].endsWith('-next') && version.banner,
        `after the update: caches ${JSON.stringify(version.keys)}, banner hidden ${version.banner}`);

      // Offline: no server, no network.
      await srv.close();
      await p.context.setOffline(true);
      p.responses.length = 0;
      await p.page.reload({ waitUntil: 'load', timeout: 60_000 });
      const s0 = await p.waitState((s) => isNum(s.frames) && s.frames > 10, 'offline: frames > 10');
      await p.waitState((s) => s.sim_time_s > s0.sim_time_s + 0.5, 'offline: sim_time_s advancing');
      const fromSw = p.responses.filter((r) => r.fromServiceWorker()).length;
      assert(fromSw >= 3 && fromSw === p.responses.length, `offline: ${fromSw} of ${p.responses.length} responses from the service worker`);

      const box = await p.page.locator('#kiteloop_canvas').boundingBox();
      await p.page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.45);
      await p.page.evaluate(() => document.getElementById('kiteloop_canvas').focus());
      // P shows the Reproduce tab with its run button focused; Enter runs the study.
      await p.page.keyboard.press('p');
      await p.waitState((s) => s.tab === 'reproduce', 'offline: P shows the Reproduce tab');
      // The run button takes the keyboard focus in the tab's first frames (as in the study
      // test); a loaded machine may draw them late, so Enter is pressed again while the study
      // has not started (at most 5 times, 2 s apart).
      await sleep(500);
      for (let i = 0; i < 5; i++) {
        await p.page.keyboard.press('Enter');
        const started = await p.waitState((s) => s.reproduce && s.reproduce.state !== 'idle', 'offline: Enter starts the study', 2_000).catch(() => null);
        if (started) break;
      }
      const done = await p.waitState((s) => s.reproduce && ['done', 'failed'].includes(s.reproduce.state), 'offline: study done', 120_000);
      const st = done.reproduce;
      assert(st.state === 'done' && st.findings_reproduced === 4, `offline study: ${JSON.stringify(st)}`);
      for (const r of st.runs) {
        const want = STUDY_MEANS_N[`${r.case} ${r.direction} ${r.model}`];
        assert(isNum(want) && Math.abs(r.mean_traction_n - want) <= 1.0, `offline study: ${r.case} ${r.direction} ${r.model} mean ${r.mean_traction_n} N, CLI ${want} N`);
      }
      log(`  offline: ${fromSw} responses from the service worker; study in ${st.wall_s.toFixed(2)} s`);
      await p.check('offline');
    } finally {
      await p.close();
      await srv.close().catch(() => {});
      await fsp.rm(dir, { recursive: true, force: true });
    }
    // 180 s, not the default 100 s: when run alone (E2E_GREP), the update still waits out the
    // browser's minute (see serviceWorkerFirstVisit).
  }, { timeout: 180_000, warmup: serviceWorkerFirstVisit });

  // Embedding: a teacher's course page on another origin holds the app in a 360×480 iframe.
  test('?embed=1 in an iframe of a course page (another origin, 360×480): flies, French from the address, no console errors', async ({ browser, url }) => {
    const dir = await fsp.mkdtemp(path.join(os.tmpdir(), 'kiteloop-e2e-embed-'));
    const src = `${url}?embed=1&lang=fr&theme=light#path.direction=up`;
    await fsp.writeFile(path.join(dir, 'index.html'), `<!doctype html><html lang="fr"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Cours : le cerf-volant</title></head>
  <body style="margin:16px;font-family:sans-serif"><h1>Cours : le cerf-volant tracteur</h1>
  <iframe id="sim" src="${src}" width="360" height="480" title="kiteloop" style="border:1px solid #888" allow="clipboard-write"></iframe>
  </body></html>`);
    const course = await startServer({ root: dir, port: 0 });
    const context = await browser.newContext({ colorScheme: 'dark', viewport: { width: 420, height: 600 }, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e}`));
    try {
      await page.goto(course.url, { waitUntil: 'load', timeout: 60_000 });
      const frame = await (await page.waitForSelector('#sim')).contentFrame();
      const state = async () => JSON.parse(await frame.evaluate(() => document.getElementById('kite-status')?.getAttribute('data-state') ?? '{}'));
      const t0 = Date.now();
      let s = {};
      while (Date.now() - t0 < APP_START_TIMEOUT_MS && !(s.frames > 10 && s.sim_time_s > 1)) {
        await sleep(250);
        s = await state();
      }
      assert(s.frames > 10 && s.sim_time_s > 1, `the embedded app does not fly: ${JSON.stringify(s)}`);
      assert(s.direction === 'up', `the embedded app's link was not read: direction ${s.direction}`);
      const box = await frame.evaluate(() => { const c = document.getElementById('kiteloop_canvas').getBoundingClientRect(); return [c.width, c.height, document.documentElement.lang]; });
      assert(box[0] === 360 && box[1] <= 480 && box[1] >= 400, `canvas ${box[0]}×${box[1]} in a 360×480 frame`);
      assert(await frame.locator('#update-banner').isHidden(), 'an update prompt in the embedded app');
      await sleep(1500);
      const s2 = await state();
      assert(s2.sim_time_s > s.sim_time_s, `not flying on: ${s.sim_time_s} -> ${s2.sim_time_s}`);
      await page.screenshot({ path: path.join(OUT, 'embed-360x480-fr.png') });
      assert(problems.length === 0, problems.join('\n'));
      log(`  embedded at 360×480: t = ${s2.sim_time_s.toFixed(1)} s, ${s2.frames} frames, canvas ${box[0]}×${box[1]}`);
    } finally {
      await context.close();
      await course.close();
      await fsp.rm(dir, { recursive: true, force: true });
    }
  });
}
