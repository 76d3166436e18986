import { chromium } from 'playwright-core'; import { startServer } from '/work/main/scripts/serve.mjs'; import { CHROMIUM_ARGS } from '/work/main/tests/e2e/helpers.mjs';
const { server, url } = await startServer('/work/main/www', 0); const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
for (let run = 0; run < 8; run++) {
  const context = await browser.newContext(); const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
  console.log(await page.evaluate(() => {
    const n = performance.getEntriesByType('navigation')[0];
    const r = Object.fromEntries(performance.getEntriesByType('resource').map((e) => [e.name.split('/').pop(), `${e.startTime.toFixed(0)}-${e.responseEnd.toFixed(0)}`]));
    const m = performance.getEntriesByType('mark').map((e) => `${e.name}:${e.startTime.toFixed(0)}`).join(' ');
    const fp = performance.getEntriesByType('paint')[0]?.startTime.toFixed(0);
    return `domInt ${n.domInteractive.toFixed(0)} dcl ${n.domContentLoadedEventStart.toFixed(0)} fp ${fp} wasm ${r['inclinocal_bg.wasm']} app ${r['app.js']} | ${m}`;
  }));
  await context.close();
}
await browser.close(); server.close();
