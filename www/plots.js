// SVG plots built with DOM APIs (no library, no HTML parsing): reading vs reference with
// the chosen model (the paper's Fig. 12–13), and residual per pose for all models
// (Fig. 14–15).
import { el, clear } from './dom.js';
import { t } from './i18n.js';
import { valueAt } from './pairs.js';

const NS = 'http://www.w3.org/2000/svg';
const W = 640;
const H = 360;
const M = { l: 64, r: 16, t: 28, b: 46 };
export const MODEL_COLORS = { M0: '#8a8f98', M1: '#b86e00', M2: '#1f5fa8', M3: '#7a3db8', M4: '#11703a' };

function s(tag, attrs = {}, text) {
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

function frame(title, xLabel, yLabel, xr, yr) {
  const svg = s('svg', { xmlns: NS, viewBox: `0 0 ${W} ${H}`, role: 'img', class: 'plot' });
  svg.append(s('title', {}, title));
  svg.append(s('rect', { x: 0, y: 0, width: W, height: H, fill: '#fff' }));
  const px = (x) => M.l + ((x - xr[0]) / (xr[1] - xr[0])) * (W - M.l - M.r);
  const py = (y) => H - M.b - ((y - yr[0]) / (yr[1] - yr[0])) * (H - M.t - M.b);
  const grid = s('g', { stroke: '#e3e7ec', 'stroke-width': 1 });
  const labels = s('g', { 'font-size': 12, fill: '#5b6673', 'font-family': 'system-ui, sans-serif' });
  const xt = niceTicks(xr[0], xr[1]);
  const yt = niceTicks(yr[0], yr[1]);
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

function range(values, pad = 0.08) {
  const v = values.filter(Number.isFinite);
  if (!v.length) return [-1, 1];
  let lo = Math.min(...v);
  let hi = Math.max(...v);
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

const f1 = (v) => (Math.round(v * 10) / 10);

/** Reading vs reference per pose, with the chosen model's corrected values as its line. */
export function fitPlot(report, modelId, angle) {
  const k = KEY[angle];
  const m = report.models.find((x) => x.id === modelId);
  const n = report.poses.length;
  const numbers = new Float64Array(3 * n);
  report.poses.forEach((p, i) => {
    numbers[3 * i] = p.reading?.[k] ?? NaN;
    numbers[3 * i + 1] = p.reference?.[k] ?? NaN;
    numbers[3 * i + 2] = (p.used ? 1 : -1) * (m ? valueAt(m.corrected, i, k) ?? NaN : NaN);
  });
  return memoized(`fit-${angle}`, `${t('plot_fit_title')} ${modelId}`, numbers, () => drawFit(report, m, modelId, k, angle));
}

function drawFit(report, m, modelId, k, angle) {
  const pts = report.poses.map((p, i) => ({ x: p.reading?.[k], y: p.reference?.[k], c: m ? valueAt(m.corrected, i, k) : null, used: p.used }))
    .filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  const xr = range(pts.map((p) => p.x));
  const yr = range(pts.flatMap((p) => [p.y, p.c]));
  const { svg, px, py } = frame(`${name(angle)}: ${t('plot_fit_title')} (${modelId})`, `${t('reading')} ${angle === 'roll' ? 'α′' : 'β′'} (°)`, `${t('reference')} ${angle === 'roll' ? 'α' : 'β'} (°)`, xr, yr);
  const line = pts.filter((p) => Number.isFinite(p.c)).sort((a, b) => a.x - b.x);
  if (line.length > 1) {
    svg.append(s('polyline', { points: line.map((p) => `${f1(px(p.x))},${f1(py(p.c))}`).join(' '), fill: 'none', stroke: MODEL_COLORS[modelId] ?? '#333', 'stroke-width': 2 }));
  }
  if (pts.length > MANY) {
    // One path of small squares instead of thousands of circles, one per half-pixel
    // position (points on the same spot are drawn once).
    const seen = new Set();
    let d = '';
    for (const p of pts) {
      const x = Math.round(px(p.x) * 2);
      const y = Math.round(py(p.y) * 2);
      const key = x * 8192 + y;
      if (seen.has(key)) continue;
      seen.add(key);
      d += `M${x / 2} ${y / 2}h2v2h-2z`;
    }
    svg.append(s('path', { d, fill: '#1d232b' }));
    return svg;
  }
  for (const p of pts) {
    svg.append(s('circle', { cx: px(p.x), cy: py(p.y), r: 4.5, fill: p.used ? '#1d232b' : '#fff', stroke: '#1d232b', 'stroke-width': 1.5 }));
  }
  return svg;
}

/** Residual per pose for every fitted model, side by side, with the tolerance band. */
export function residualPlot(report, angle) {
  const k = KEY[angle];
  const models = report.models.filter((m) => m.ok);
  const n = report.poses.length;
  const numbers = new Float64Array((models.length + 1) * n + 3);
  report.poses.forEach((p, i) => { numbers[3 + i] = p.used ? 1 : 0; });
  models.forEach((m, j) => { for (let i = 0; i < n; i += 1) numbers[3 + (j + 1) * n + i] = valueAt(m.residuals, i, k) ?? NaN; });
  const tol = report.tolerance_deg;
  const yr = range([...numbers.subarray(3 + n), tol, -tol]);
  [numbers[1], numbers[2]] = yr;
  const label = `${t('plot_residuals')} ${models.map((m) => m.id).join()} ${n <= 40 ? report.poses.map((p) => p.id).join('\u0000') : ''}`;
  // The bars depend on the residuals and the y range only: a new tolerance inside the
  // range redraws the band, not the thousands of bars.
  const bars = memoized(`res-bars-${angle}`, label, numbers, () => drawBars(report, models, n, k, yr));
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

/** The residual bars (and pose labels for small sets) in the plot's coordinates. */
function drawBars(report, models, n, k, yr) {
  const px = (x) => M.l + (x / Math.max(n, 1)) * (W - M.l - M.r);
  const py = (y) => H - M.b - ((y - yr[0]) / (yr[1] - yr[0])) * (H - M.t - M.b);
  const svg = s('g');
  const slot = models.length ? 0.8 / models.length : 0.8;
  if (n > MANY) {
    // One path per model with one vertical segment per half-pixel column, spanning the
    // bars (0 to residual) that fall in it: what drawing every bar shows, with at most
    // ~1,150 segments however many poses.
    const bins = 2 * (W - M.l - M.r);
    models.forEach((m, j) => {
      const lo = new Float64Array(bins).fill(Infinity);
      const hi = new Float64Array(bins).fill(-Infinity);
      for (let i = 0; i < n; i += 1) {
        const v = valueAt(m.residuals, i, k);
        if (v === null) continue;
        const b = Math.min(bins - 1, Math.max(0, Math.floor((px(i + 0.1 + slot * j) - M.l) * 2)));
        if (Math.min(v, 0) < lo[b]) lo[b] = Math.min(v, 0);
        if (Math.max(v, 0) > hi[b]) hi[b] = Math.max(v, 0);
      }
      let d = '';
      for (let b = 0; b < bins; b += 1) {
        if (lo[b] <= hi[b]) d += `M${f1(M.l + (b + 0.5) / 2)} ${f1(py(hi[b]))}V${f1(py(lo[b]))}`;
      }
      svg.append(s('path', { d, stroke: MODEL_COLORS[m.id], 'stroke-width': 1, fill: 'none', 'stroke-opacity': 0.8 }));
    });
  }
  if (n <= MANY) models.forEach((m, j) => {
    report.poses.forEach((_, i) => {
      const v = valueAt(m.residuals, i, k);
      if (!Number.isFinite(v)) return;
      const x = px(i + 0.1 + slot * j);
      const wdt = Math.max(1, px(i + 0.1 + slot * (j + 1)) - x - 1);
      const y0 = py(0);
      const y1 = py(v);
      svg.append(s('rect', { x, y: Math.min(y0, y1), width: wdt, height: Math.max(0.5, Math.abs(y1 - y0)), fill: MODEL_COLORS[m.id], 'fill-opacity': report.poses[i].used ? 0.9 : 0.3 }));
    });
  });
  if (n <= 40) {
    const g = s('g', { 'font-size': 11, fill: '#5b6673', 'text-anchor': 'middle', 'font-family': 'system-ui, sans-serif' });
    report.poses.forEach((p, i) => g.append(s('text', { x: px(i + 0.5), y: H - M.b + 30 }, p.id)));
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
