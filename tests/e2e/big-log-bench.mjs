// The benchmark's long sensor logs (scripts/bench; not a test): calibrateText on logs of
// 10⁴, 10⁵ and 10⁶ samples under node, and in Chromium a 10⁶-sample log opened as a file
// into the page: the time until its plateaus and report are shown, and the longest task
// on the page's thread meanwhile (the log is read and segmented in a worker).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { bigLog, LOG_POINTS } from './big-log.mjs';
import { setup, teardown, openPage, SITE } from './helpers.mjs';

const out = (o) => console.log(JSON.stringify(o));
const pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
const logs = {};
// (The core keeps its last parse: each run reads a text of its own, its first line a
// comment that differs.)
pkg.calibrateText({ points: LOG_POINTS, readings: bigLog(1000), options: { reading_kind: 'tilts' } });
for (const n of [10_000, 100_000, 1_000_000]) {
  logs[n] = bigLog(n);
  const times = [];
  for (let k = 0; k < 3; k += 1) {
    const input = { points: LOG_POINTS, readings: `# run ${k}\n${logs[n]}`, options: { reading_kind: 'tilts' } };
    const t = performance.now();
    const r = pkg.calibrateText(input);
    times.push(performance.now() - t);
    if (!r.preview.log.paired) throw new Error(`${n} samples: not paired`);
  }
  times.sort((a, b) => a - b);
  out({ layer: 'log-wasm-node (calibrateText)', samples: n, mb: +(logs[n].length / 1e6).toFixed(1), median_ms: +times[1].toFixed(1) });
}

const file = path.join(os.tmpdir(), 'inclinocal-log-1e6.log');
fs.writeFileSync(file, logs[1_000_000]);
const env = await setup();
for (let k = 0; k < 3; k += 1) {
  const { page, context } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  await page.fill('#in-references', '');
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-points', LOG_POINTS);
  await page.waitForFunction(() => !document.getElementById('problems').textContent.includes('Loading'));
  await page.evaluate(() => {
    window.longest = 0;
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.longest = Math.max(window.longest, e.duration); }).observe({ type: 'longtask' });
    window.started = performance.now();
  });
  await page.setInputFiles('input[type=file][data-target="in-readings"]', file);
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('12 stationary plateaus'), null, { timeout: 120_000 });
  const r = await page.evaluate(() => ({ shown: performance.now() - window.started, longest: window.longest }));
  out({ layer: 'log-page (10⁶ samples opened as a file: until shown; longest main-thread task)', samples: 1_000_000, shown_ms: Math.round(r.shown), longest_task_ms: Math.round(r.longest) });
  await context.close();
}
await teardown(env);
fs.rmSync(file);
