// SVG plots built with DOM APIs (no library, no HTML parsing): reading vs reference with
// the chosen model (the paper's Fig. 12–13), and residual per pose for all models
// (Fig. 14–15).
import { el, clear } from './dom.js';
import { t } from './i18n.js';

const NS = 'http://www.w3.org/2000/svg';
// The drawing's size in its own units: the width of the box a plot is shown in (320–640
// px), so that its text (12 units) shows at about 12 px on a phone as on a desktop.
let W = 640;
let H = 360;
/** Sizes the next plots for a box `px` wide (clamped to 320–640). */
export function setPlotWidth(px) {
  W = Math.round(Math.min(640, Math.max(320, px || 640)));
  H = Math.round(W * 0.5625);
}
const M = { l: 64, r: 16, t: 28, b: 46 };
export const MODEL_COLORS = { M0: '#8a8f98', M1: '#b86e00', M2: '#1f5fa8', M3: '#7a3db8', M4: '#11703a' };

/** An SVG element with attributes and text (exported for the planner's plot). */
export function s(tag, attrs = {}, text) {
  const n = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) n.setAttribute(k, String(v));
  if (text !== undefined) n.textContent = text;
  return n;
}

function niceTicks(lo, hi, count = 6) {
  if (!(hi > lo)) { hi = lo + 1; lo -= 1; }
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((f) => f * mag).find((v) => v >= raw) ?? raw;
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { ticks, step };
}

/** An empty plot: its svg and the maps from data to drawing coordinates. */
export function frame(title, xLabel, yLabel, xr, yr) {
  const svg = s('svg', { xmlns: NS, viewBox: `0 0 ${W} ${H}`, role: 'img', class: 'plot' });
  svg.append(s('title', {}, title));
  svg.append(s('rect', { x: 0, y: 0, width: W, height: H, fill: '#fff' }));
  const px = (x) => M.l + ((x - xr[0]) / (xr[1] - xr[0])) * (W - M.l - M.r);
  const py = (y) => H - M.b - ((y - yr[0]) / (yr[1] - yr[0])) * (H - M.t - M.b);
  const grid = s('g', { stroke: '#e3e7ec', 'stroke-width': 1 });
  const labels = s('g', { 'font-size': 12, fill: '#5b6673', 'font-family': 'system-ui, sans-serif' });
  const xt = niceTicks(xr[0], xr[1], W < 480 ? 4 : 6);
  const yt = niceTicks(yr[0], yr[1], W < 480 ? 4 : 6);
  const dec = (step) => Math.max(0, -Math.floor(Math.log10(step)));
  for (const v of xt.ticks) {
    grid.append(s('line', { x1: px(v), x2: px(v), y1: M.t, y2: H - M.b }));
    labels.append(s('text', { x: px(v), y: H - M.b + 16, 'text-anchor': 'middle' }, v.toFixed(dec(xt.step))));
  }
  for (const v of yt.ticks) {
    grid.append(s('line', { x1: M.l, x2: W - M.r, y1: py(v), y2: py(v) }));
    labels.append(s('text', { x: M.l - 6, y: py(v) + 4, 'text-anchor': 'end' }, v.toFixed(dec(yt.step))));
  }
  labels.append(s('text', { x: (M.l + W - M.r) / 2, y: H - 8, 'text-anchor': 'middle' }, xLabel));
  labels.append(s('text', { x: 14, y: (M.t + H - M.b) / 2, 'text-anchor': 'middle', transform: `rotate(-90 14 ${(M.t + H - M.b) / 2})` }, yLabel));
  labels.append(s('text', { x: M.l, y: 18, 'font-size': 14, fill: '#1d232b' }, title));
  svg.append(grid, labels, s('rect', { x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b, fill: 'none', stroke: '#9aa3ad' }));
  return { svg, px, py };
}

/** [lo, hi] of the finite values of one or more number lists, padded by `pad`. */
function range(lists, pad = 0.08) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const values of lists) {
    for (let i = 0; i < values.length; i += 1) {
      const v = values[i];
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  if (!(lo <= hi)) return [-1, 1];
  if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
  const p = (hi - lo) * pad;
  return [lo - p, hi + p];
}

const KEY = { roll: 'roll_deg', pitch: 'pitch_deg' };
/** Above this many poses, marks are drawn as one path per series (fast for 10⁵ poses). */
const MANY = 200;
const name = (angle) => t(angle === 'roll' ? 'plot_roll' : 'plot_pitch');

// The last plot drawn per slot with the numbers it was drawn from: an edit that leaves a
// plot's numbers unchanged (e.g. the tolerance, for the fit plots) reuses it as it is.
const memo = new Map();

function sameNumbers(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i += 1) if (!Object.is(a[i], b[i])) return false;
  return true;
}

function memoized(slot, label, numbers, build) {
  const prev = memo.get(slot);
  if (prev && prev.label === label && sameNumbers(prev.numbers, numbers)) return prev.svg;
  const svg = build();
  memo.set(slot, { label, numbers, svg });
  return svg;
}

// Large plots write their paths in quarter pixels, as integers inside a group scaled by
// 1/4: printing small integers is several times cheaper than printing fractions, and
// thousands of coordinates are printed per plot on every edit.
const Q = 4;
const q = (v) => Math.round(v * Q);
const quarterGroup = () => s('g', { transform: `scale(${1 / Q})` });

/** Reading vs reference per pose, with the chosen model's corrected values as its line. */
export function fitPlot(view, modelId, angle) {
  const k = KEY[angle];
  const m = view.report.models.find((x) => x.id === modelId);
  const n = view.count;
  // x (reading), y (reference), c (the model's corrected reading, NaN where none),
  // and whether the pose is used: the plot's numbers, memo key and drawing input.
  const numbers = new Float64Array(4 * n).fill(NaN);
  numbers.set(view.column(`reading_${k}`), 0);
  numbers.set(view.column(`reference_${k}`), n);
  if (m) numbers.set(view.column(`corrected_${k}`, m.id), 2 * n);
  numbers.set(view.column('used'), 3 * n);
  return memoized(`fit-${angle}`, `${t('plot_fit_title')} ${modelId}`, numbers, () => drawFit(numbers, n, modelId, angle));
}

function drawFit(numbers, n, modelId, angle) {
  const xs = numbers.subarray(0, n);
  const ys = numbers.subarray(n, 2 * n);
  const cs = numbers.subarray(2 * n, 3 * n);
  // Poses with both a reading and a reference.
  const shown = [];
  for (let i = 0; i < n; i += 1) if (Number.isFinite(xs[i]) && Number.isFinite(ys[i])) shown.push(i);
  const pick = (values) => Float64Array.from(shown, (i) => values[i]);
  const xr = range([pick(xs)]);
  const yr = range([pick(ys), pick(cs)]);
  const { svg, px, py } = frame(`${name(angle)}: ${t('plot_fit_title')} (${modelId})`, `${t('reading')} ${angle === 'roll' ? 'α′' : 'β′'} (°)`, `${t('reference')} ${angle === 'roll' ? 'α' : 'β'} (°)`, xr, yr);
  const line = shown.filter((i) => Number.isFinite(cs[i])).sort((a, b) => xs[a] - xs[b]);
  const g = quarterGroup();
  if (line.length > 1) {
    let points = '';
    for (const i of line) points += `${q(px(xs[i]))},${q(py(cs[i]))} `;
    g.append(s('polyline', { points: points.trimEnd(), fill: 'none', stroke: MODEL_COLORS[modelId] ?? '#333', 'stroke-width': 2 * Q }));
  }
  svg.append(g);
  if (shown.length > MANY) {
    // One path of small squares instead of thousands of circles, one per half-pixel
    // position (points on the same spot are drawn once).
    const seen = new Set();
    let d = '';
    for (const i of shown) {
      const x = Math.round(px(xs[i]) * 2) * (Q / 2);
      const y = Math.round(py(ys[i]) * 2) * (Q / 2);
      const key = x * 8192 + y;
      if (seen.has(key)) continue;
      seen.add(key);
      d += `M${x} ${y}h${2 * Q}v${2 * Q}h${-2 * Q}z`;
    }
    g.append(s('path', { d, fill: '#1d232b' }));
    return svg;
  }
  const used = numbers.subarray(3 * n);
  for (const i of shown) {
    svg.append(s('circle', { cx: px(xs[i]), cy: py(ys[i]), r: 4.5, fill: used[i] ? '#1d232b' : '#fff', stroke: '#1d232b', 'stroke-width': 1.5 }));
  }
  return svg;
}

/** Residual per pose for every fitted model, side by side, with the tolerance band. */
export function residualPlot(view, angle) {
  const { report } = view;
  const k = KEY[angle];
  const models = report.models.filter((m) => m.ok);
  const n = view.count;
  const ids = n <= 40 ? view.poses(0, n).map((p) => p.id) : [];
  const numbers = new Float64Array((models.length + 1) * n + 3);
  numbers.set(view.column('used'), 3);
  models.forEach((m, j) => numbers.set(view.column(`residual_${k}`, m.id), 3 + (j + 1) * n));
  const tol = report.tolerance_deg;
  const yr = range([numbers.subarray(3 + n), [tol, -tol]]);
  [numbers[1], numbers[2]] = yr;
  const label = `${t('plot_residuals')} ${models.map((m) => m.id).join()} ${ids.join('\u0000')}`;
  // The bars depend on the residuals and the y range only: a new tolerance inside the
  // range redraws the band, not the thousands of bars.
  const bars = memoized(`res-bars-${angle}`, label, numbers, () => drawBars(ids, models, numbers, n, yr));
  const withTol = numbers.slice();
  withTol[0] = tol;
  return memoized(`res-${angle}`, label, withTol, () => {
    const { svg, px, py } = frame(`${name(angle)}: ${t('plot_residuals')}`, t('plot_pose'), `${t('difference')} (°)`, [0, Math.max(n, 1)], yr);
    svg.append(s('rect', { x: px(0), y: py(tol), width: px(n) - px(0), height: Math.max(0, py(-tol) - py(tol)), fill: '#11703a', 'fill-opacity': 0.08 }));
    svg.append(s('line', { x1: px(0), x2: px(n), y1: py(0), y2: py(0), stroke: '#5b6673' }));
    svg.append(bars);
    const legend = s('g', { 'font-size': 12, 'font-family': 'system-ui, sans-serif' });
    models.forEach((m, j) => {
      legend.append(s('rect', { x: W - M.r - 60 * (models.length - j), y: 8, width: 12, height: 12, fill: MODEL_COLORS[m.id] }));
      legend.append(s('text', { x: W - M.r - 60 * (models.length - j) + 16, y: 19 }, m.id));
    });
    svg.append(legend);
    return svg;
  });
}

/** The residual bars (and pose labels for small sets) in the plot's coordinates;
 * `numbers` as residualPlot lays them out (used flags, then each model's residuals). */
function drawBars(ids, models, numbers, n, yr) {
  const px = (x) => M.l + (x / Math.max(n, 1)) * (W - M.l - M.r);
  const py = (y) => H - M.b - ((y - yr[0]) / (yr[1] - yr[0])) * (H - M.t - M.b);
  const used = numbers.subarray(3, 3 + n);
  const residuals = (j) => numbers.subarray(3 + (j + 1) * n, 3 + (j + 2) * n);
  const svg = s('g');
  const slot = models.length ? 0.8 / models.length : 0.8;
  if (n > MANY) {
    // One path per model with one vertical segment per half-pixel column, spanning the
    // bars (0 to residual) that fall in it: what drawing every bar shows, with at most
    // ~1,150 segments however many poses.
    const bins = 2 * (W - M.l - M.r);
    const g = quarterGroup();
    const lo = new Float64Array(bins);
    const hi = new Float64Array(bins);
    models.forEach((m, j) => {
      const v = residuals(j);
      lo.fill(Infinity);
      hi.fill(-Infinity);
      const scale = (2 * (W - M.l - M.r)) / n;
      for (let i = 0; i < n; i += 1) {
        const r = v[i];
        if (r !== r) continue; // NaN: no residual
        const b = Math.min(bins - 1, Math.max(0, Math.floor((i + 0.1 + slot * j) * scale)));
        const a = r < 0 ? r : 0;
        const z = r > 0 ? r : 0;
        if (a < lo[b]) lo[b] = a;
        if (z > hi[b]) hi[b] = z;
      }
      let d = '';
      // Bin b's centre, M.l + (b + 0.5) / 2 px, in quarter pixels.
      for (let b = 0; b < bins; b += 1) {
        if (lo[b] <= hi[b]) d += `M${Q * M.l + 2 * b + 1} ${q(py(hi[b]))}V${q(py(lo[b]))}`;
      }
      g.append(s('path', { d, stroke: MODEL_COLORS[m.id], 'stroke-width': Q, fill: 'none', 'stroke-opacity': 0.8 }));
    });
    svg.append(g);
  } else {
    models.forEach((m, j) => {
      const v = residuals(j);
      for (let i = 0; i < n; i += 1) {
        if (!Number.isFinite(v[i])) continue;
        const x = px(i + 0.1 + slot * j);
        const wdt = Math.max(1, px(i + 0.1 + slot * (j + 1)) - x - 1);
        const y0 = py(0);
        const y1 = py(v[i]);
        svg.append(s('rect', { x, y: Math.min(y0, y1), width: wdt, height: Math.max(0.5, Math.abs(y1 - y0)), fill: MODEL_COLORS[m.id], 'fill-opacity': used[i] ? 0.9 : 0.3 }));
      }
    });
  }
  if (n <= 40) {
    const g = s('g', { 'font-size': 12, fill: '#5b6673', 'text-anchor': 'middle', 'font-family': 'system-ui, sans-serif' });
    ids.forEach((id, i) => g.append(s('text', { x: px(i + 0.5), y: H - M.b + 30 }, id)));
    svg.append(g);
  }
  return svg;
}

/** Puts a plot in a figure with a "Download SVG" button. */
export function showPlot(container, svg, filename) {
  if (container.querySelector('svg') === svg) return;
  clear(container);
  const button = el('button', { type: 'button', class: 'secondary', text: t('download_svg') });
  button.addEventListener('click', () => {
    const blob = new Blob([new XMLSerializer().serializeToString(svg)], { type: 'image/svg+xml' });
    const a = el('a', { href: URL.createObjectURL(blob), download: filename });
    document.body.append(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 0);
  });
  container.append(el('figure', {}, [svg, el('figcaption', {}, [button])]));
}
