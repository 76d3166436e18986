import { chromium } from 'playwright-core'; import { startServer } from '/work/main/scripts/serve.mjs'; import { CHROMIUM_ARGS } from '/work/main/tests/e2e/helpers.mjs';
const { server, url } = await startServer('/work/main/www', 0); const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
for (let run = 0; run < 2; run++) {
  const context = await browser.newContext(); const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  const events = []; cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
  const done = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { categories: 'devtools.timeline,disabled-by-default-devtools.timeline,disabled-by-default-devtools.timeline.stack,blink.user_timing', transferMode: 'ReportEvents' });
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
  const ready = await page.evaluate(() => performance.getEntriesByName('report-ready')[0].startTime);
  await cdp.send('Tracing.end'); await done;
  const mk = events.find((e) => e.name === 'report-ready'); const t0 = mk.ts - ready * 1000;
  console.log('--- ready', ready.toFixed(0));
  for (const e of events.filter((e) => (e.name === 'Layout' || e.name === 'UpdateLayoutTree') && e.ts < mk.ts + 50000 && e.dur > 500)) {
    const st = e.args?.beginData?.stackTrace ?? e.args?.data?.stackTrace;
    console.log(((e.ts - t0) / 1000).toFixed(0).padStart(5), e.name.padEnd(16), (e.dur / 1000).toFixed(1).padStart(6), st ? st.slice(0, 3).map((f) => `${f.functionName}@${f.lineNumber}:${f.columnNumber}`).join(' < ') : '');
  }
  const fns = events.filter((e) => (e.name === 'FunctionCall' || e.name === 'EvaluateScript' || e.name === 'v8.evaluateModule' || e.name === 'TimerFire' || e.name === 'FireAnimationFrame' || e.name === 'RunMicrotasks') && e.dur > 1000 && e.ts < mk.ts + 50000);
  for (const e of fns) console.log(((e.ts - t0) / 1000).toFixed(0).padStart(5), e.name.padEnd(16), (e.dur / 1000).toFixed(1).padStart(6), JSON.stringify(e.args?.data ?? {}).slice(0, 120));
  await context.close();
}
await browser.close(); server.close();
