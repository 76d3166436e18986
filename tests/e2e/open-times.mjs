// The benchmark's open times on a site connection (scripts/bench): a first visit and a
// return visit (the service worker's cache) with the network throttled to a slow site
// link, and a return visit with the network off. Times from navigation start to the
// report on screen (the page's 'report-painted' mark), three runs each. Not a test.
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, SITE, marksOf } from './helpers.mjs';
import { serveApart } from './cold-load.mjs';

/** 400 ms round trip, 400 kbit/s each way (Chrome's throttling is per request). */
const SLOW = { offline: false, latency: 400, downloadThroughput: 400_000 / 8, uploadThroughput: 400_000 / 8 };
const OFF = { offline: true, latency: 0, downloadThroughput: -1, uploadThroughput: -1 };
const RUNS = 3;

const painted = async (page) => (await marksOf(page, ['report-painted']))[0];

async function visit(browser, url, conditions, warm) {
  const context = await browser.newContext();
  const page = await context.newPage();
  if (warm) {
    // The first visit installs the service worker and its cache.
    await page.goto(url);
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 60_000 });
  }
  if (conditions) {
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.emulateNetworkConditions', conditions);
    if (conditions.offline) await context.setOffline(true);
  }
  await page.goto(url, { timeout: 120_000 });
  const ms = await painted(page);
  await context.close();
  return ms;
}

const server = await serveApart(SITE);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const cases = [
  ['open, first visit, 400 ms RTT 400 kbit/s', SLOW, false],
  ['open, return visit, 400 ms RTT 400 kbit/s', SLOW, true],
  ['open, return visit, network off', OFF, true],
  ['open, return visit, local network (for comparison)', null, true],
];
for (const [name, conditions, warm] of cases) {
  const ms = [];
  for (let k = 0; k < RUNS; k += 1) ms.push(await visit(browser, server.url, conditions, warm));
  console.log(JSON.stringify({ bench: name, unit: 'ms', runs: ms.map((v) => Math.round(v)) }));
}
await browser.close();
server.stop();
