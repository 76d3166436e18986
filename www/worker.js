// Recomputations of very large inputs (a sensor log of a million samples, tens of
// megabytes) off the page's thread: the whole module's Workbench runs here, so that
// the page keeps answering while it reads and segments the log (compute.js sends the
// inputs above OFF_THREAD_CHARS; the single-file copy, which has no separate files,
// computes on the page). The answer carries the summary, every per-pose column (moved,
// not copied) and the pose rows of the tables' pages. A text the page read from a file
// comes as the file. Long links are decoded and checked here too, and large plans
// (plan-compute.js).
import init, { Workbench, checkState, plan as planOf } from './app-whole.js';
import { computePlans } from './plan-compute.js';
import { POSE_COLUMNS, MODEL_COLUMNS } from './view.js';

const ready = init({ module_or_path: new URL('pkg/inclinocal_bg.wasm', self.location.href) });
let bench = null;

self.onmessage = async (e) => {
  const { id, input, files, link, pages, pageRows, plan, planKey } = e.data;
  try {
    await ready;
    if (plan !== undefined) {
      // A large plan (planner.js): the same computation as on the page.
      self.postMessage({ planKey, plans: computePlans({ plan: planOf }, plan.params, plan.far) });
      return;
    }
    if (link !== undefined) {
      // A long link: decoded and checked here (links.js), its megabytes never on the page's
      // thread until they are shown.
      const { decodeState } = await import('./app-extras.js');
      self.postMessage({ id, checked: checkState(await decodeState(link)) });
      return;
    }
    // Texts read from files come as the files: read here.
    for (const [key, blob] of Object.entries(files ?? {})) input[key] = await blob.text();
    bench ??= new Workbench();
    const out = bench.update(input);
    const n = out.report.pose_count;
    const columns = {};
    for (const what of POSE_COLUMNS) columns[what] = bench.column(what);
    for (const m of out.report.models) for (const what of MODEL_COLUMNS) columns[`${m.id}:${what}`] = bench.column(what, m.id);
    // The pages as the pager shows them (the last one when past the end).
    const last = Math.max(0, Math.ceil(n / pageRows) - 1);
    const rows = pages.map((p) => {
      const start = Math.min(p, last) * pageRows;
      return [start, bench.poses(start, start + pageRows)];
    });
    self.postMessage({ id, out, columns, rows }, Object.values(columns).map((c) => c.buffer));
  } catch (err) {
    self.postMessage({ id, planKey, error: String(err?.message ?? err) });
  }
};
