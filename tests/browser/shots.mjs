// Screenshots of each screen at a projector's and a phone's size, for the docs and for a
// person to look at (not a test): node shots.mjs [out-dir]
import { startServer, launch, JUDGED_SIZES, readyPageAt } from './harness.mjs';
import path from 'node:path';

const out = process.argv[2] || '/tmp/shots';
const server = await startServer();
const browser = await launch();
try {
  for (const [size, viewport, touch] of JUDGED_SIZES) {
    const { context, page } = await readyPageAt(browser, server.url, viewport, touch);
    await page.waitForTimeout(600);
    await page.screenshot({ path: path.join(out, `intro-${size}.png`) });
    // A lesson under way: its task strip, the weight and the force.
    await page.click('#lessons li[data-lesson="blind-spot"] button');
    await page.check('#lesson-panel input[name=prediction][value="1"]');
    await page.click('#lesson-start');
    await page.waitForTimeout(1500);
    await page.screenshot({ path: path.join(out, `lesson-${size}.png`) });
    await page.click('#all-lessons');
    await page.click('#tab-winch');
    await page.selectOption('#preset', 'fig7b');
    await page.waitForFunction(() => JSON.parse(window.__lab.preset_report()).state === 'done', null, { timeout: 30_000 });
    await page.waitForTimeout(700);
    await page.screenshot({ path: path.join(out, `lab-${size}.png`) });
    // The stability lab at α = 0.95 with its simulated map.
    await page.locator('#stability-panel').scrollIntoViewIfNeeded();
    await page.fill('#stab-alpha', '0.95');
    await page.dispatchEvent('#stab-alpha', 'input');
    await page.click('#map-run');
    await page.waitForFunction(() => document.getElementById('stability-panel').dataset.mapDone === 'true', null, { timeout: 120_000 });
    await page.waitForTimeout(400);
    await page.locator('#stability-panel').screenshot({ path: path.join(out, `stability-${size}.png`) });
    await page.click('#tab-arm');
    await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
    await page.selectOption('#arm-preset', 'collision');
    await page.waitForTimeout(2500);
    await page.screenshot({ path: path.join(out, `arm-${size}.png`) });
    const overflow = await page.evaluate((w) => Math.max(document.documentElement.scrollWidth, window.innerWidth) - w, viewport.width);
    console.log(size, 'sideways overflow px:', overflow);
    await context.close();
  }
} finally {
  await browser.close();
  server.stop();
}
