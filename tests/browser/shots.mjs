// Screenshots of the page for a person to look at (not a test): node shots.mjs [out-dir]
import { startServer, launch } from './harness.mjs';
import path from 'node:path';

const out = process.argv[2] || '/tmp/shots';
const server = await startServer();
const browser = await launch();
try {
  for (const [name, viewport, touch] of [['desktop', { width: 1280, height: 720 }, false], ['phone', { width: 390, height: 844 }, true]]) {
    const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch });
    const page = await context.newPage();
    await page.goto(server.url);
    await page.waitForSelector('body[data-ready=true]');
    await page.selectOption('#preset', 'fig7a');
    await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 30_000 });
    await page.waitForTimeout(700);
    await page.screenshot({ path: path.join(out, `${name}-fig7a.png`) });
    await page.screenshot({ path: path.join(out, `${name}-fig7a-full.png`), fullPage: true });
    const scroll = await page.evaluate((w) => Math.max(document.documentElement.scrollWidth, window.innerWidth) - w, viewport.width);
    console.log(name, 'horizontal overflow px:', scroll);
    await context.close();
  }
  const svg = await (await browser.newContext({ viewport: { width: 960, height: 600 } })).newPage();
  await svg.goto('file:///tmp/svg/fig7.svg');
  await svg.screenshot({ path: path.join(out, 'fig7-svg.png') });
} finally {
  await browser.close();
  server.stop();
}
