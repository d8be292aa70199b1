import { startServer, launch } from '/work/main/tests/browser/harness.mjs';
const server = await startServer();
const browser = await launch();
for (const tab of ['winch', 'arm']) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready=true]');
  await page.click(`#tab-${tab}`);
  await page.waitForTimeout(500);
  await page.addScriptTag({ path: '/work/main/tests/browser/node_modules/axe-core/axe.min.js' });
  const res = await page.evaluate(async () => { const r = await window.axe.run(document); return r.violations.map((v) => ({ id: v.id, impact: v.impact, n: v.nodes.length, help: v.help, targets: v.nodes.slice(0, 4).map((n) => n.target.join(' ')) })); });
  console.log(tab, JSON.stringify(res, null, 1));
  await context.close();
}
await browser.close(); server.stop();
