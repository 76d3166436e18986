// Benchmark (not a test): wasm timings under node and in Chromium, cold load, and the
// page's recompute+render time for 1,000 poses. Prints JSON lines; ./scripts/bench
// turns them into the table. Usage: node bench.mjs
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { setup, teardown, WWW } from './helpers.mjs';

const SIZES = [10, 1000, 100000];
const RUNS = { 10: 200, 1000: 30, 100000: 9 };
const out = (o) => console.log(JSON.stringify(o));

// --- node ---
const pkg = await import(path.join(WWW, 'pkg/inclinocal.js'));
pkg.initSync({ module: fs.readFileSync(path.join(WWW, 'pkg/inclinocal_bg.wasm')) });
// Warm-up: V8 first runs wasm in its baseline tier and optimises hot functions later;
// the budgets compare steady-state speed, so every size is measured after this.
pkg.benchCalibrate(1000, 20);
for (const n of SIZES) {
  const r = pkg.benchCalibrate(n, RUNS[n]);
  out({ layer: 'wasm-node', poses: n, median_ms: r.median_ms, min_ms: r.min_ms, runs: r.runs });
}
// The JS API round trips: calibrate(dataset object) and calibrateText (the page's path).
for (const n of [10, 1000, 100000]) {
  const sim = pkg.simulate({ poses: n, seed: 1 });
  const input = { points: sim.data.points_text, readings: sim.data.readings_text, options: { reading_kind: 'tilts' } };
  const parsed = pkg.datasetFromText(input);
  for (const [layer, fn] of [['js-api-calibrate-node', () => pkg.calibrate(parsed.dataset)], ['js-api-calibrateText-node', () => pkg.calibrateText(input)]]) {
    const times = [];
    for (let i = 0; i < Math.min(RUNS[n], 20); i += 1) {
      const t0 = performance.now();
      fn();
      times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    out({ layer, poses: n, median_ms: times[times.length >> 1], runs: times.length });
  }
}

// --- Chromium ---
const env = await setup();
try {
  const colds = [];
  for (let i = 0; i < 9; i += 1) {
    const context = await env.browser.newContext();
    const page = await context.newPage();
    await page.goto(env.url);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForFunction(() => performance.getEntriesByName('report-ready').length > 0);
    colds.push(await page.evaluate(() => performance.getEntriesByName('report-ready')[0].startTime));
    if (i === 0) {
      // The page's own copy of the glue is inside app.js: this is a second instance of
      // the same module, initialised here.
      await page.evaluate(() => import('./pkg/inclinocal.js').then(async (m) => { await m.default(); m.benchCalibrate(1000, 20); }));
      for (const n of SIZES) {
        const r = await page.evaluate(([k, runs]) => import('./pkg/inclinocal.js').then((m) => m.benchCalibrate(k, runs)), [n, RUNS[n]]);
        out({ layer: 'wasm-chromium', poses: n, median_ms: r.median_ms, min_ms: r.min_ms, runs: r.runs });
      }
      // Page recompute + render after an edit, 1,000 poses.
      await page.evaluate(async () => {
        const m = await import('./pkg/inclinocal.js');
        await m.default();
        const d = m.simulate({ poses: 1000, seed: 2 }).data;
        document.getElementById('opt-reading-kind').value = 'tilts';
        document.getElementById('in-references').value = '';
        document.getElementById('in-readings').value = d.readings_text;
        document.getElementById('in-points').value = d.points_text;
        document.getElementById('in-points').dispatchEvent(new Event('input'));
      });
      await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 100);
      // Each edit: the work of the recomputation ('refresh': mode, compute, render,
      // autosave) and the latency from the input event to its end (scheduling included).
      const edit = (kind, k) => page.evaluate(([which, kk]) => new Promise((resolve) => {
        performance.clearMeasures('refresh');
        let box;
        if (which === 'setting') {
          box = document.getElementById('opt-tolerance');
          box.value = String(0.02 + kk * 0.001);
        } else {
          box = document.getElementById('in-readings');
          const lines = box.value.split('\n');
          lines[5] = lines[5].replace(/\d(?=\s*$)/, String(kk));
          box.value = lines.join('\n');
        }
        const t0 = performance.now();
        box.dispatchEvent(new Event('input'));
        const poll = () => {
          const e = performance.getEntriesByName('refresh')[0];
          if (e) resolve({ work: e.duration, latency: e.startTime + e.duration - t0 });
          else setTimeout(poll, 1);
        };
        poll();
      }), [kind, k]);
      for (const kind of ['setting', 'text']) {
        const work = [];
        const latency = [];
        for (let k = 0; k < 10; k += 1) {
          const r = await edit(kind, k);
          work.push(r.work);
          latency.push(r.latency);
        }
        for (const [suffix, v] of [['', work], [', edit to done', latency]]) {
          v.sort((x, y) => x - y);
          out({ layer: `page-render (${kind} edit${suffix})`, poses: 1000, median_ms: v[v.length >> 1], min_ms: v[0], runs: v.length });
        }
      }
    }
    await context.close();
  }
  colds.sort((a, b) => a - b);
  out({ layer: 'cold-load', poses: 10, median_ms: colds[colds.length >> 1], min_ms: colds[0], runs: colds.length });
} finally {
  await teardown(env);
}
