// Deterministic screenshots for comparing the page's pixels before and after a change that
// should not change them (not a test: a refactor's check). Every state is reached paused,
// with the model advanced through its handle by fixed steps, so two runs of the same build
// give the same pixels: node pixels.mjs OUT-DIR, then compare two folders with
// node pixels.mjs --compare A B.
import { startServer, launch, JUDGED_SIZES, readyPageAt } from './harness.mjs';
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';

if (process.argv[2] === '--compare') {
  const [a, b] = process.argv.slice(3);
  let differ = 0;
  for (const f of readdirSync(a).filter((n) => n.endsWith('.png'))) {
    const same = readFileSync(path.join(a, f)).equals(readFileSync(path.join(b, f)));
    if (!same) differ += 1;
    console.log(same ? 'same  ' : 'DIFFER', f);
  }
  process.exit(differ ? 1 : 0);
}

const out = process.argv[2] || '/tmp/pixels';
const server = await startServer();
const browser = await launch();
/** Lets the page draw two seconds of frames while paused (every 30th frame's text included,
 * the winch's camera settled), with nothing focused. */
const settle = async (page) => {
  await page.evaluate(() => /** @type {HTMLElement | null} */ (document.activeElement)?.blur());
  await page.mouse.move(1, 1);
  await page.waitForTimeout(2000);
};
// The link's address names the server's port and the footer the build's commit: both masked.
const snap = (page, file) => page.screenshot({ path: path.join(out, file), fullPage: true, animations: 'disabled', caret: 'hide', mask: [page.locator('#share-url'), page.locator('#site-footer')] });
const advance = (page, seconds) => page.evaluate((s) => {
  const lab = window.__shown();
  for (let left = s; left > 1e-9; left -= 0.25) lab.advance(Math.min(0.25, left));
}, seconds);
try {
  for (const [size, viewport, touch] of JUDGED_SIZES) {
    const { context, page } = await readyPageAt(browser, server.url, viewport, touch);
    await page.click('#pause');
    await page.evaluate(() => window.__lab.reset());
    await settle(page);
    await snap(page, `intro-${size}.png`);
    await page.click('#tab-winch');
    await page.click('#pause');
    await page.evaluate(() => window.__lab.reset());
    await advance(page, 2);
    await settle(page);
    await snap(page, `winch-${size}.png`);
    await page.selectOption('#preset', 'fig7b');
    await page.click('#pause');
    await page.evaluate(() => { const lab = window.__lab; for (let i = 0; i < 400 && !lab.advance(0.25); i += 1); });
    await settle(page);
    await snap(page, `fig7b-${size}.png`);
    await page.click('#tab-arm');
    await page.waitForSelector('#arm-panel[data-loaded=true]', { timeout: 20_000 });
    await page.click('#pause');
    await page.selectOption('#arm-preset', 'collision');
    await page.click('#pause');
    await page.evaluate(() => window.__shown().reset());
    await advance(page, 3);
    await settle(page);
    await snap(page, `arm-${size}.png`);
    await context.close();
  }
} finally {
  await browser.close();
  server.stop();
}
