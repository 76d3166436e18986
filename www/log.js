// A sensor log in the readings: its time plot with the stationary plateaus shaded and
// numbered (a click in a plateau splits it there), and the pairing of plateaus with the
// surveyed poses, pose by pose, with the edits that merge, split (at the middle) or drop
// a plateau (kept in app.logEdits, sent to the core as
// options.log.edits, saved and linked with the rest of the state).
import { el, clear, num, fillTable } from './dom.js';

/** The English of this module's texts (zh.js has the Chinese); the page's lookups come
 * with each render (this bundle, fetched at the first log as app-log.js, has no copy of
 * the page's language). */
const EN = {
  log_plot_title: 'sensor log: the two axes over time, stationary plateaus shaded', log_axis_first: 'θx / α′', log_axis_second: 'θy / β′', log_seconds: 's',
  log_format: 'log', log_format_xy_frames: 'ASCII X/Y frames', log_format_frame68: '68-protocol frames', log_format_numbers: 'numbers', log_format_none: 'no samples found',
  log_times_clock: 'clock times', log_times_column: 'a time column', log_times_interval: 'no times: the sample interval setting',
  log_sent: 'frames sent to the sensor skipped', log_plateaus: 'stationary plateaus', log_surveyed: 'poses surveyed', log_paired: 'paired in order with the surveyed poses',
  log_not_paired: 'not paired: the counts differ', log_edit_count: 'plateau edit(s)', log_merge: 'merge with next', log_split: 'split', log_drop: 'drop',
  log_spread_short: 'spread', log_split_here: 'click to split this plateau here', log_time: 'time', log_lines: 'lines', log_count: 'samples', log_pose: 'pose', log_edit: 'edit',
};
let page = null;
const t = (key) => { const v = page.t(key); return v === key ? (EN[key] ?? key) : v; };
const msg = (m) => page.msg(m);
const term = (x) => page.term(x);

const NS = 'http://www.w3.org/2000/svg';
// The drawing's width in its own units: the plot box's (320–960 px), so that its text
// (12 units) shows at about 12 px at any screen width.
let W = 960;
const PANEL = 120;
const M = { l: 58, r: 12, t: 10, b: 30 };

function s(tag, attrs = {}, text) {
  const n = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) n.setAttribute(k, String(v));
  if (text !== undefined) n.textContent = text;
  return n;
}

function extent(values) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const pad = (hi - lo) * 0.06;
  return [lo - pad, hi + pad];
}

/** The time plot: the two axes in two panels over one time axis, plateaus shaded; a
 * click in a plateau's shade splits it there (`split(plateau, at_s)`). */
export function logPlot(log, split) {
  const { t_s: time, first, second } = log.series;
  const H = M.t + 2 * PANEL + 8 + M.b;
  const svg = s('svg', { xmlns: NS, viewBox: `0 0 ${W} ${H}`, role: 'img', class: 'plot' });
  svg.append(s('title', {}, t('log_plot_title')), s('rect', { x: 0, y: 0, width: W, height: H, fill: '#fff' }));
  const t1 = Math.max(log.duration_s, 1e-9);
  const px = (x) => M.l + (x / t1) * (W - M.l - M.r);
  const labels = s('g', { 'font-size': 12, fill: '#5b6673', 'font-family': 'system-ui, sans-serif' });
  for (const p of log.plateaus) {
    const x = px(p.start_s);
    const w = Math.max(1, px(p.end_s) - x);
    const shade = s('rect', { x, y: M.t, width: w, height: 2 * PANEL + 8, fill: p.pose ? '#dcefdc' : '#f6e3c7', 'data-plateau': p.number, cursor: 'col-resize' });
    shade.append(s('title', {}, t('log_split_here')));
    if (split) {
      shade.addEventListener('click', (e) => {
        const box = svg.getBoundingClientRect();
        const at = ((e.clientX - box.left) / box.width * W - M.l) / (W - M.l - M.r) * t1;
        split(p.number, Math.round(at * 1000) / 1000);
      });
    }
    svg.append(shade);
    labels.append(s('text', { x: x + w / 2, y: M.t + 12, 'text-anchor': 'middle', fill: '#1d232b' }, p.pose ? `${p.number}→${p.pose}` : String(p.number)));
  }
  [first, second].forEach((values, k) => {
    const top = M.t + k * (PANEL + 8);
    const [lo, hi] = extent(values);
    const py = (y) => top + PANEL - ((y - lo) / (hi - lo)) * PANEL;
    let d = '';
    for (let i = 0; i < time.length; i += 1) {
      if (!Number.isFinite(values[i])) continue;
      d += `${d ? 'L' : 'M'}${px(time[i]).toFixed(1)} ${py(values[i]).toFixed(1)}`;
    }
    svg.append(s('rect', { x: M.l, y: top, width: W - M.l - M.r, height: PANEL, fill: 'none', stroke: '#9aa3ad' }));
    svg.append(s('path', { d, fill: 'none', stroke: k ? '#b86e00' : '#1f5fa8', 'stroke-width': 1.2 }));
    labels.append(s('text', { x: M.l - 6, y: top + 12, 'text-anchor': 'end' }, hi.toFixed(2)));
    labels.append(s('text', { x: M.l - 6, y: top + PANEL, 'text-anchor': 'end' }, lo.toFixed(2)));
    labels.append(s('text', { x: 6, y: top + PANEL / 2 }, k ? t('log_axis_second') : t('log_axis_first')));
  });
  const step = [1, 2, 5, 10, 20, 30, 60, 120, 300, 600, 1800, 3600].find((v) => t1 / v <= 12) ?? 3600;
  for (let v = 0; v <= t1 + 1e-9; v += step) labels.append(s('text', { x: px(v), y: H - 12, 'text-anchor': 'middle' }, String(v)));
  labels.append(s('text', { x: W - M.r, y: H - 12, 'text-anchor': 'end' }, t('log_seconds')));
  svg.append(labels);
  return svg;
}

/** Renders `log` (the preview's) into the log section; `edit(e)` adds an edit, null
 * clears them; `lookups`: the page's `{ t, msg, term }`. */
export function renderLog(log, edits, edit, lookups) {
  page = lookups;
  const section = document.getElementById('log-section');
  section.hidden = !log;
  if (!log) return;
  const c = t('colon');
  document.getElementById('log-summary').textContent = [
    `${t('log_format')}${c}${t(`log_format_${log.format ?? 'none'}`)}${log.frame68_decimals ? ` (${log.frame68_decimals === 3 ? 'SXX.XXX' : 'SXXX.XX'})` : ''}`,
    `${log.samples} ${t('log_samples')}${c}${num(log.duration_s, 1)} s (${t(`log_times_${log.times}`)})`,
    log.sent_skipped ? `${log.sent_skipped} ${t('log_sent')}` : null,
    `${log.plateaus.length} ${t('log_plateaus')} (${t('log_spread_short')} ≤ ${log.spread_deg}°, ≥ ${log.min_duration_s} s)`,
    `${log.surveyed.length} ${t('log_surveyed')}`,
    log.paired ? t('log_paired') : t('log_not_paired'),
    ...(log.notes ?? []).map(msg),
  ].filter(Boolean).join(' · ');
  const plot = document.getElementById('log-plot');
  W = Math.round(Math.min(960, Math.max(320, plot.clientWidth || 960)));
  clear(plot).append(logPlot(log, (plateau, at) => edit({ op: 'split', plateau, at_s: at })));
  document.getElementById('log-edits').textContent = edits.length ? `${edits.length} ${t('log_edit_count')}` : '';
  document.getElementById('log-edits-clear').disabled = edits.length === 0;
  const last = log.plateaus.length;
  const button = (text, label, e, disabled = false) => {
    const b = el('button', { type: 'button', class: 'secondary', text, 'aria-label': label, onclick: () => edit(e) });
    b.disabled = disabled;
    return { node: b };
  };
  const rows = log.plateaus.map((p) => ({
    class: p.pose ? undefined : 'unpaired',
    // The pose and the edits first: in view whatever the table's width.
    cells: [
      String(p.number),
      p.pose ?? '–',
      { node: el('span', { class: 'edit-buttons' }, [
        button(t('log_merge'), `${t('log_merge')} ${p.number}`, { op: 'merge', plateau: p.number }, p.number === last).node,
        button(t('log_split'), `${t('log_split')} ${p.number}`, { op: 'split', plateau: p.number }).node,
        button(t('log_drop'), `${t('log_drop')} ${p.number}`, { op: 'drop', plateau: p.number }).node,
      ]) },
      `${num(p.start_s, 1)}–${num(p.end_s, 1)}`,
      `${p.first_line}–${p.last_line}`,
      `${p.count}${p.rejected ? ` (−${p.rejected})` : ''}`,
      `${num(p.mean_deg[0])} ± ${num(p.se_deg[0])}`,
      `${num(p.mean_deg[1])} ± ${num(p.se_deg[1])}`,
    ],
  }));
  fillTable(document.getElementById('log-plateaus'), [[
    '#', t('log_pose'), t('log_edit'), `${t('log_time')} (s)`, t('log_lines'), t('log_count'), `${term(t('log_axis_first'))} (°)`, `${term(t('log_axis_second'))} (°)`,
  ]], rows);
}
