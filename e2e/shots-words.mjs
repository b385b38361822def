// Temporary: screenshots for the words branch (not committed).
import path from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
const srv = await startServer({ port: 0 });
const browser = await chromium.launch({
  executablePath: process.env.KITELOOP_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const shots = JSON.parse(process.argv[2]);
try {
  for (const s of shots) {
    const [width, height] = s.size.split('x').map(Number);
    const page = await browser.newPage({ viewport: { width, height } });
    page.on('console', (m) => { if (m.type() === 'error') console.error('console:', m.text()); });
    await page.goto(`${srv.url.replace(/\/$/, '')}/${s.query || ''}${s.hash || ''}`);
    await page.waitForFunction(() => document.querySelector('#kite-status')?.textContent?.length > 0, null, { timeout: 60_000 });
    await page.waitForTimeout((s.wait || 4) * 1000);
    for (const k of (s.keys || [])) { await page.keyboard.press(k); await page.waitForTimeout(500); }
    if (s.click) { for (const [x, y] of s.click) { await page.mouse.click(x, y); await page.waitForTimeout(700); } }
    await page.screenshot({ path: `/tmp/shots/${s.name}.png` });
    console.log(s.name, (await page.locator('#kite-status').textContent()).slice(0, 200));
    await page.close();
  }
} finally {
  await browser.close();
  await srv.close();
}
