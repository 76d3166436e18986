import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/serve.mjs';
import { CHROMIUM_ARGS } from './helpers.mjs';
const { server, url } = await startServer(process.argv[2] ?? '../../www', 0);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const t = [];
for (let i = 0; i < Number(process.argv[3] ?? 9); i++) {
  const context = await browser.newContext(); const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
  t.push(await page.evaluate(() => performance.getEntriesByName('report-ready')[0].startTime));
  await context.close();
}
t.sort((a, b) => a - b);
console.log('median', t[t.length >> 1].toFixed(0), 'all', t.map((x) => x.toFixed(0)).join(' '));
await browser.close(); server.close();
