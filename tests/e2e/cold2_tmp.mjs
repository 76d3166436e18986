import { chromium } from 'playwright-core';
import { startServer } from '/work/main/scripts/serve.mjs';
import { CHROMIUM_ARGS } from '/work/main/tests/e2e/helpers.mjs';
const root = process.argv[2]; const files = process.argv.slice(3);
const { server, url } = await startServer(root, 0);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const res = Object.fromEntries(files.map((f) => [f, []]));
for (let i = 0; i < 15; i++) for (const f of files) {
  const context = await browser.newContext(); const page = await context.newPage();
  await page.goto(url + f);
  await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
  res[f].push(await page.evaluate(() => performance.getEntriesByName('report-ready')[0].startTime));
  await context.close();
}
for (const f of files) { const v = res[f].sort((a, b) => a - b); console.log(f.padEnd(14), 'median', v[v.length >> 1].toFixed(0), 'min', v[0].toFixed(0), 'q1', v[3].toFixed(0), 'q3', v[11].toFixed(0)); }
await browser.close(); server.close();
