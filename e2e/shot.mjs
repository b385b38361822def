#!/usr/bin/env node
// Screenshot the built page (dist/) in headless Chromium, to look at what was built.
//
//   node e2e/shot.mjs [--size 1280x720] [--hash '#view=compare'] [--query '?lang=fr']
//                     [--wait 4] [--out e2e/out/shot.png] [--keys 'Shift+Slash'] [--scheme light]
//
// Waits for the status element (#kite-status) and then `--wait` seconds, presses the
// listed keys (comma-separated Playwright key names), and writes the PNG.
import path from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';

const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : dflt;
};
const [width, height] = opt('size', '1280x720').split('x').map(Number);
const out = path.resolve(opt('out', 'e2e/out/shot.png'));
const srv = await startServer({ port: 0 });
const browser = await chromium.launch({
  executablePath: process.env.KITELOOP_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  // The system's scheme (the page follows it when no theme is chosen): dark unless --scheme light.
  const page = await browser.newPage({ viewport: { width, height }, colorScheme: opt('scheme', 'dark') });
  page.on('console', (m) => { if (m.type() === 'error') console.error('console:', m.text()); });
  await page.goto(`${srv.url.replace(/\/$/, "")}/${opt('query', '')}${opt('hash', '')}`);
  await page.waitForFunction(() => document.querySelector('#kite-status')?.textContent?.length > 0, null, { timeout: 60_000 });
  await page.waitForTimeout(Number(opt('wait', '4')) * 1000);
  for (const k of (opt('keys', '') || '').split(',').filter(Boolean)) {
    await page.keyboard.press(k);
    await page.waitForTimeout(500);
  }
  await page.screenshot({ path: out });
  console.log(out);
  if (args.includes('--status')) console.log(await page.locator('#kite-status').textContent());
} finally {
  await browser.close();
  await srv.close();
}
