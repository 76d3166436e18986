import { chromium } from 'playwright-core'; import { startServer } from '/work/main/scripts/serve.mjs'; import { CHROMIUM_ARGS } from '/work/main/tests/e2e/helpers.mjs';
const { server, url } = await startServer(process.env.ROOT, 0); const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
for (let run = 0; run < (+process.env.RUNS || 2); run++) {
  const context = await browser.newContext(); const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  const events = []; cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
  const done = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { categories: 'devtools.timeline,disabled-by-default-devtools.timeline,fonts,v8,v8.wasm,blink,loading,toplevel,blink.user_timing', transferMode: 'ReportEvents' });
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
  const ready = await page.evaluate(() => performance.getEntriesByName('report-ready')[0].startTime);
  await cdp.send('Tracing.end'); await done;
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain' && events.some((x) => x.pid === e.pid && x.name === 'ParseHTML'));
  const mine = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur);
  
  const mk = events.find((e) => e.name === 'report-ready'); const end = mk.ts; const t0 = end - ready * 1000;
  console.log('--- ready', ready.toFixed(0)); const cnt = {}; for (const e of mine) cnt[e.name] = (cnt[e.name] ?? 0) + 1; if (run === 0) console.log(Object.entries(cnt).sort((a, b) => b[1] - a[1]).slice(0, 15).map(([k,v]) => k + ':' + v).join(' '));
  const tasks = mine.filter((e) => (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask') && e.ts < end && e.ts >= t0 - 50000 && e.dur > 1500);
  for (const t of tasks) {
    const kids = mine.filter((e) => e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur && !/RunTask/.test(e.name) && e.dur > (t.dur > 40000 ? 200 : 1000));
    const agg = {}; for (const k of kids) agg[k.name] = (agg[k.name] ?? 0) + k.dur / 1000;
    const top = Object.entries(agg).sort((a, b) => b[1] - a[1]).slice(0, t.dur > 40000 ? 30 : 6).map(([k, v]) => `${k}=${v.toFixed(1)}`).join(' ');
    console.log(((t.ts - t0) / 1000).toFixed(0).padStart(5), (t.dur / 1000).toFixed(1).padStart(6), top);
  }
  // other threads busy (wasm compile workers)
  const wasm = events.filter((e) => e.pid === main.pid && e.ph === 'X' && /wasm|Wasm/.test(e.name) && e.ts < end && e.dur > 1000);
  const byName = {}; for (const e of wasm) { const k = `${e.name}@${e.tid === main.tid ? 'main' : 'bg'}`; byName[k] = (byName[k] ?? 0) + e.dur / 1000; }
  console.log('wasm:', JSON.stringify(Object.fromEntries(Object.entries(byName).map(([k, v]) => [k, +v.toFixed(1)]))));
  await context.close();
}
await browser.close(); server.close();
