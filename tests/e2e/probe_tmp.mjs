import { chromium } from 'playwright-core';
import { startServer } from '/work/main/scripts/serve.mjs';
import { CHROMIUM_ARGS } from '/work/main/tests/e2e/helpers.mjs';
const { server, url } = await startServer(process.argv[2], 0);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
for (let i = 0; i < 6; i++) {
  const context = await browser.newContext(); const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
  const r = await page.evaluate(() => {
    const n = performance.getEntriesByType('navigation')[0];
    const res = performance.getEntriesByType('resource').map((e) => `${e.name.split('/').pop()}:${e.startTime.toFixed(0)}-${e.responseEnd.toFixed(0)}`);
    const marks = performance.getEntriesByType('mark').map((e) => `${e.name}:${e.startTime.toFixed(0)}`);
    const paint = performance.getEntriesByType('paint').map((e) => `${e.name}:${e.startTime.toFixed(0)}`);
    return `reqStart ${n.requestStart.toFixed(0)} respStart ${n.responseStart.toFixed(0)} respEnd ${n.responseEnd.toFixed(0)} domInt ${n.domInteractive.toFixed(0)} dcl ${n.domContentLoadedEventEnd.toFixed(0)} | ${res.join(' ')} | ${marks.join(' ')} | ${paint.join(' ')}`;
  });
  console.log(r);
  await context.close();
}
await browser.close(); server.close();
