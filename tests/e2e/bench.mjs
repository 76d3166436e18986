// Benchmark (not a test): wasm timings under node and in Chromium, cold load, and the
// page's recompute+render time for 1,000 poses. Prints JSON lines; ./scripts/bench
// turns them into the table. Usage: node bench.mjs
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { performance } from 'node:perf_hooks';
import { setup, teardown, SITE } from './helpers.mjs';
import { serveApart, coldLoad } from './cold-load.mjs';
import { editFrames } from './edit-frames.mjs';

const SIZES = [10, 1000, 100000];
const RUNS = { 10: 400, 1000: 30, 100000: 9 };
const out = (o) => console.log(JSON.stringify(o));

// --- node ---
// The shipped module (dist/pkg) for the JS API; the benchmark's build (dist/bench-pkg:
// the same code plus benchCalibrate, see scripts/lib.sh) for the timings inside wasm.
const pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
const benchPkg = await import(path.join(SITE, 'bench-pkg/inclinocal.js'));
benchPkg.initSync({ module: fs.readFileSync(path.join(SITE, 'bench-pkg/inclinocal_bg.wasm')) });
// Warm-up: V8 first runs wasm in its baseline tier and optimises hot functions later;
// the budgets compare steady-state speed, so each size is measured once two rounds in a
// row agree within 5 % (at most 12 rounds; the 10-pose path keeps tiering up long after
// the 1,000-pose one: in Chromium its first rounds took 24 µs per report, later 14–16).
const STEADY = `(run) => { let last = Infinity; for (let k = 0; k < 12; k += 1) { const m = run(); if (Math.abs(m - last) <= 0.05 * last) return k + 1; last = m; } return 12; }`;
// eslint-disable-next-line no-eval
const steady = eval(STEADY);
steady(() => benchPkg.benchCalibrate(1000, 20).median_ms);
steady(() => benchPkg.benchCalibrate(10, 400).median_ms);
for (const n of SIZES) {
  const r = benchPkg.benchCalibrate(n, RUNS[n]);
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
// The page's path on its handle (compute.js): update, the plots' columns of every pose
// (six of the poses, the fit plot's corrected values and every fitted model's residuals
// per angle) and a table page of pose records; with new texts (a new Workbench: parsed
// and fitted) and after a settings edit (the texts kept: fitted only).
const pageColumns = (bench, report) => {
  for (const what of ['reading_roll_deg', 'reading_pitch_deg', 'reference_roll_deg', 'reference_pitch_deg', 'reference_azimuth_deg', 'used']) bench.column(what);
  for (const k of ['roll_deg', 'pitch_deg']) {
    bench.column(`corrected_${k}`, 'M2');
    for (const m of report.models.filter((x) => x.ok)) bench.column(`residual_${k}`, m.id);
  }
  bench.poses(0, 100);
};
for (const n of [1000, 100000]) {
  const sim = pkg.simulate({ poses: n, seed: 1 });
  const input = { points: sim.data.points_text, readings: sim.data.readings_text, options: { reading_kind: 'tilts' } };
  const kept = new pkg.Workbench();
  kept.update(input);
  let tolerance = 0.02;
  const paths = [
    ['page-path-new-texts-node', () => { const b = new pkg.Workbench(); pageColumns(b, b.update(input).report); b.free(); }],
    ['page-path-settings-edit-node', () => { tolerance += 0.001; pageColumns(kept, kept.update({ ...input, options: { ...input.options, tolerance_deg: tolerance } }).report); }],
  ];
  for (const [layer, fn] of paths) {
    const times = [];
    for (let i = 0; i < Math.min(RUNS[n], 9); i += 1) {
      const t0 = performance.now();
      fn();
      times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    out({ layer, poses: n, median_ms: times[times.length >> 1], min_ms: times[0], runs: times.length });
  }
}

// --- Chromium ---
const env = await setup();
// Cold loads are served by a server in a process of its own, as a real one would be (the
// one in this process shares its event loop with Playwright's protocol traffic).
const coldServer = await serveApart(SITE);
const blank = fs.mkdtempSync(path.join(os.tmpdir(), 'inclinocal-blank-'));
fs.writeFileSync(path.join(blank, 'index.html'), '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>blank</title></head><body><p>One paragraph.</p></body></html>');
const blankServer = await serveApart(blank);
try {
  {
    const context = await env.browser.newContext();
    const page = await context.newPage();
    await page.goto(env.url);
    await page.waitForSelector('body[data-ready="true"]');
    // The benchmark's build of the module (dist/bench-pkg), initialised here.
    // (An expression text: evaluated by the DevTools protocol, so the page's CSP, which
    // has no 'unsafe-eval', does not apply to it.)
    await page.evaluate(`(async () => {
      const m = await import('./bench-pkg/inclinocal.js');
      await m.default();
      const steady = ${STEADY};
      steady(() => m.benchCalibrate(1000, 20).median_ms);
      steady(() => m.benchCalibrate(10, 400).median_ms);
    })()`);
    for (const n of SIZES) {
      const r = await page.evaluate(([k, runs]) => import('./bench-pkg/inclinocal.js').then((m) => m.benchCalibrate(k, runs)), [n, RUNS[n]]);
      out({ layer: 'wasm-chromium', poses: n, median_ms: r.median_ms, min_ms: r.min_ms, runs: r.runs });
    }
    // Page recompute + render after an edit, 1,000 poses.
    await editFrames(page, out);
    await context.close();
  }
  // Cold loads, each in a fresh browser context (no cache, storage or service worker),
  // interleaved with loads of a one-paragraph page from the same kind of server: its
  // first paint is this machine's floor at that moment.
  const colds = [];
  const painted = [];
  const floor = [];
  for (let i = 0; i < 15; i += 1) {
    const [ready, shown] = await coldLoad(env.browser, coldServer.url, ['report-ready', 'report-painted']);
    colds.push(ready);
    painted.push(shown);
    floor.push((await coldLoad(env.browser, blankServer.url, ['first-contentful-paint']))[0]);
  }
  colds.sort((a, b) => a - b);
  painted.sort((a, b) => a - b);
  floor.sort((a, b) => a - b);
  // From navigation start: the report in the page ('report-ready'), and the frame showing
  // it produced ('report-painted': its style, layout and paint done, see www/main.js).
  out({ layer: 'cold-load (report ready)', poses: 10, median_ms: colds[colds.length >> 1], min_ms: colds[0], runs: colds.length });
  out({ layer: 'cold-load (report painted)', poses: 10, median_ms: painted[painted.length >> 1], min_ms: painted[0], runs: painted.length });
  out({ layer: 'cold-load reference: a one-paragraph page, first paint', poses: 0, median_ms: floor[floor.length >> 1], min_ms: floor[0], runs: floor.length });
} finally {
  coldServer.stop();
  blankServer.stop();
  fs.rmSync(blank, { recursive: true, force: true });
  await teardown(env);
}
