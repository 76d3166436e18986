// The page's path for 100,000 (and 1,000) poses under node in two or more built sites,
// interleaved (not a test): node path-ab.mjs DIR DIR… A site whose module has a Workbench
// runs the page's path on it (update, the plots' columns, a table page of poses); an older
// one calibrateText with its columns layout and pose windows, as that page called it.
// Beside them the whole report inside wasm (the benchmark build of the first DIR).
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';

const roots = process.argv.slice(2);
const load = async (dir, name) => {
  const m = await import(path.resolve(dir, `${name}/inclinocal.js`));
  m.initSync({ module: fs.readFileSync(path.resolve(dir, `${name}/inclinocal_bg.wasm`)) });
  return m;
};
const mods = [];
for (const r of roots) mods.push(await load(r, 'pkg'));
const benchPkg = await load(roots[0], 'bench-pkg');
const COLS = ['reading_roll_deg', 'reading_pitch_deg', 'reference_roll_deg', 'reference_pitch_deg', 'reference_azimuth_deg', 'used'];
const paths = (m, input) => {
  if (m.Workbench) {
    const columns = (b, report) => {
      for (const w of COLS) b.column(w);
      for (const k of ['roll_deg', 'pitch_deg']) {
        b.column(`corrected_${k}`, 'M2');
        for (const x of report.models.filter((y) => y.ok)) b.column(`residual_${k}`, x.id);
      }
      b.poses(0, 100);
    };
    const kept = new m.Workbench();
    kept.update(input);
    let tol = 0.02;
    return {
      new_texts: () => { const b = new m.Workbench(); columns(b, b.update(input).report); b.free(); },
      settings_edit: () => { tol += 0.001; columns(kept, kept.update({ ...input, options: { ...input.options, tolerance_deg: tol } }).report); },
    };
  }
  let tol = 0.02;
  return {
    // A new text: a JS string the module has not seen (its cache compares the values).
    new_texts: () => m.calibrateText({ ...input, points: `${input.points}\n`, layout: 'columns', rows: [[0, 100], [0, 100]] }),
    settings_edit: () => { tol += 0.001; m.calibrateText({ ...input, options: { ...input.options, tolerance_deg: tol }, layout: 'columns', rows: [[0, 100], [0, 100]] }); },
  };
};
for (const n of [1000, 100000]) {
  const sim = mods[0].simulate({ poses: n, seed: 1 });
  const input = { points: sim.data.points_text, readings: sim.data.readings_text, options: { reading_kind: 'tilts' } };
  const runs = mods.map((m) => paths(m, input));
  const times = mods.map(() => ({ new_texts: [], settings_edit: [] }));
  for (let k = 0; k < 7; k += 1) {
    for (let i = 0; i < mods.length; i += 1) {
      for (const kind of ['new_texts', 'settings_edit']) {
        const t0 = performance.now();
        runs[i][kind]();
        times[i][kind].push(performance.now() - t0);
      }
    }
  }
  const wasm = benchPkg.benchCalibrate(n, n > 10000 ? 7 : 30).median_ms;
  const med = (v) => v.sort((a, b) => a - b)[v.length >> 1];
  for (let i = 0; i < mods.length; i += 1) {
    for (const kind of ['new_texts', 'settings_edit']) {
      const m = med(times[i][kind]);
      console.log(`| ${roots[i]} | ${n} | ${kind} | ${m.toFixed(1)} ms | whole report in wasm ${wasm.toFixed(1)} ms | ratio ${(m / wasm).toFixed(2)} |`);
    }
  }
}
