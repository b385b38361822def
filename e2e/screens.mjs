// Screen-size and colour checks, registered into run.mjs's runner: the light theme's text
// and marks measured from screenshots (WCAG 2 contrast), and the page at a device pixel
// ratio of 2 (Chromium's --force-device-scale-factor against Playwright's emulation).
import path from 'node:path';
import { chromium } from 'playwright-core';
import { decodePng } from './png.mjs';
import { hueContrast } from './pixels.mjs';

/**
 * `deps`: the runner's { test, assert, openPage, log, OUT, CHROMIUM, CHROMIUM_ARGS, sleep }.
 */
export function registerScreenTests({ test, assert, openPage, log, OUT, CHROMIUM, CHROMIUM_ARGS, sleep }) {
  /** Opens `hash` on the light theme (remembered in localStorage, as the theme button does). */
  async function openLight(browser, url, hash, label) {
    const p = await openPage(browser, url, { hash, label });
    await p.waitState((s) => s.frames > 3, 'the first frames');
    await p.page.evaluate(() => localStorage.setItem('kiteloop.theme', 'light'));
    await p.page.reload({ waitUntil: 'load' });
    await p.waitState((s) => s.frames > 10 && s.theme === 'light', 'the light theme after the reload');
    return p;
  }

  test('light theme: text reaches 4.5:1 and marks 3:1, measured from screenshots (legends, restart notice, best point)', async ({ browser, url }) => {
    const rows = [];
    const measure = async (p, file, what, spec, min) => {
      const png = decodePng(await p.screenshot(path.join(OUT, file)));
      const m = hueContrast(png, spec);
      rows.push({ what, min, ...m });
      log(`contrast ${what}: ${m.ratio.toFixed(2)}:1 (ink ${JSON.stringify(m.ink)} on ${JSON.stringify(m.background)}, ${m.count} px) want >= ${min}`);
    };
    // Compare: the down-loops' green and the up-loops' magenta (legend text, table header, curves).
    const cmp = await openLight(browser, url, 'view=compare', 'light-compare');
    try {
      await sleep(1500);
      await measure(cmp, 'light-compare.png', 'down-loops green (legend text)', { hue: [90, 170] }, 4.5);
      await measure(cmp, 'light-compare.png', 'up-loops magenta (legend text)', { hue: [280, 335] }, 4.5);
      await cmp.finish();
    } finally {
      await cmp.close();
    }
    // Flight after R: the orange restart notice under the phase plot's title (and the paper
    // model's orange curves and legend).
    const fl = await openLight(browser, url, '', 'light-flight');
    try {
      await fl.page.mouse.click(640, 400);
      await fl.page.keyboard.press('r');
      await sleep(1500);
      await measure(fl, 'light-flight-restart.png', 'orange text (restart notice, the paper model legend)', { hue: [22, 42], minSat: 0.75 }, 4.5);
      await fl.finish();
    } finally {
      await fl.close();
    }
    // Explore after a small sweep: the best point's yellow ring.
    const ex = await openLight(browser, url, 'view=explore&vary=path.width_deg:30:50:3&sim.duration_s=40&sim.discard_s=10', 'light-explore');
    try {
      await ex.waitState((s) => s.explore?.state === 'done', 'the sweep', 90_000);
      await sleep(1000);
      await measure(ex, 'light-explore.png', 'best point ring (mark)', { hue: [43, 62], minSat: 0.6 }, 3);
      await ex.finish();
    } finally {
      await ex.close();
    }
    const bad = rows.filter((r) => r.count < 20 || r.ratio < r.min);
    assert(!bad.length, `below WCAG AA or not found:\n  ${bad.map((r) => `${r.what}: ${r.ratio.toFixed(2)}:1 from ${r.count} px (want ${r.min})`).join('\n  ')}`);
  }, { timeout: 240_000 });

  test('device pixel ratio 2 (--force-device-scale-factor=2): a canvas of twice the pixels, the UI the same size in CSS px as at 1', async ({ url }) => {
    // The UI's size in CSS pixels: the bounding box of the bright top-left heading
    // ("kiteloop") in a screenshot, divided by the ratio the screenshot was taken at.
    const heading = (png, dpr) => {
      let [x0, y0, x1, y1] = [1e9, 1e9, -1, -1];
      for (let y = 0; y < 40 * dpr; y++) {
        for (let x = 0; x < 110 * dpr; x++) {
          const i = (y * png.width + x) * png.channels;
          if (png.data[i] + png.data[i + 1] + png.data[i + 2] > 600) {
            x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
          }
        }
      }
      return { w: (x1 - x0 + 1) / dpr, h: (y1 - y0 + 1) / dpr };
    };
    const look = async (page, dpr, label) => {
      await page.goto(url, { waitUntil: 'load' });
      await page.waitForFunction(() => JSON.parse(document.querySelector('#kite-status')?.dataset.state || '{}').frames > 10, null, { timeout: 60_000 });
      const m = await page.evaluate(() => {
        const c = document.querySelector('canvas');
        const r = c.getBoundingClientRect();
        const s = JSON.parse(document.querySelector('#kite-status').dataset.state);
        return { dpr: devicePixelRatio, css: [r.width, r.height], backing: [c.width, c.height], inner: [innerWidth, innerHeight], text_px_min: s.text_px_min };
      });
      const png = decodePng(await page.screenshot({ path: path.join(OUT, `dpr-${label}.png`) }));
      m.shot = [png.width, png.height];
      m.heading = heading(png, dpr);
      log(`dpr ${label}: ${JSON.stringify(m)}`);
      return m;
    };
    const one = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
    let base, emulated;
    try {
      const ctx = await one.newContext({ colorScheme: 'dark', viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
      base = await look(await ctx.newPage(), 1, '1');
      const ctx2 = await one.newContext({ colorScheme: 'dark', viewport: { width: 1280, height: 720 }, deviceScaleFactor: 2 });
      emulated = await look(await ctx2.newPage(), 2, 'emulated-2');
    } finally {
      await one.close();
    }
    const two = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: [...CHROMIUM_ARGS, '--force-device-scale-factor=2', '--window-size=1280,720'],
    });
    let forced;
    try {
      // No viewport: Playwright would emulate one at ratio 1 over the flag.
      const ctx = await two.newContext({ colorScheme: 'dark', viewport: null });
      forced = await look(await ctx.newPage(), 2, 'forced-2');
    } finally {
      await two.close();
    }
    // Playwright's deviceScaleFactor emulation is not what a Retina screen does: the page
    // reads devicePixelRatio 2 but the canvas keeps a backing store of its CSS size, so egui
    // lays out half as many points (the phone layout at 1280 px) and the UI looks doubled.
    // Logged, not asserted: it is the emulation's behaviour, not the page's.
    log(`dpr: emulation gives a ${emulated.backing} canvas for ${emulated.css} CSS px ` +
      `(heading ${emulated.heading.w}×${emulated.heading.h} CSS px against ${base.heading.w}×${base.heading.h} at 1): ` +
      `${emulated.backing[0] === emulated.css[0] ? 'doubled UI, an emulation artifact' : 'as the flag'}`);
    const m = forced;
    assert(m.dpr === 2, `devicePixelRatio ${m.dpr}`);
    assert(m.backing[0] === Math.round(m.css[0] * 2) && m.backing[1] === Math.round(m.css[1] * 2),
      `canvas backing ${m.backing} for a CSS size of ${m.css} (want twice: sharp, not upscaled)`);
    assert(Math.abs(m.text_px_min - 2 * base.text_px_min) < 0.01,
      `smallest text ${m.text_px_min} device px, want twice ${base.text_px_min} (the same size in CSS px)`);
    assert(Math.abs(m.heading.w - base.heading.w) <= 2 && Math.abs(m.heading.h - base.heading.h) <= 2,
      `the heading is ${m.heading.w}×${m.heading.h} CSS px, at ratio 1 ${base.heading.w}×${base.heading.h}`);
  }, { timeout: 180_000 });
}
