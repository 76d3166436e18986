// The Plan mode (fetched when first used, as app-planner.js): a calibration planned before
// the target is tilted. The form is the core's PlanParams (plan() in the whole module,
// src/plan), kept in app.plan and app.planDistances so that links and autosave carry it;
// the page shows the poses each station distance needs for the tolerance, the predicted
// 95 % accuracy of a corrected reading against the number of poses at three distances,
// and the table of tilts to take to the target. The helpers that hold the page's state
// (the language, the plot size) come in `deps`: this bundle has no copy of them.
import { computePlans, LARGE_PLAN } from './plan-compute.js';

/** The form's defaults: PlanParams' own (src/plan/api.rs), at three station distances. */
export const DEFAULTS = {
  model: 'M2', frame: 'three_point', tolerance_deg: 0.02, poses: null,
  tilt_range_deg: { roll_deg: 5, pitch_deg: 5 }, readings_per_pose: 1,
  target: { width_m: 0.4, height_m: 0.3, reflectors: null },
  survey: { angle_sigma_arcsec: 1, distance_sigma_mm: 1, distance_ppm: 1.5, distance_m: 50, distance_random_mm: 0.3 },
  inclinometer_sigma_deg: 0.005,
};
export const DISTANCES = [20, 50, 100];
const COLORS = ['#11703a', '#1f5fa8', '#b86e00'];

/** [field id, label key, English label, path in PlanParams, step]. */
const NUMBERS = [
  ['plan-tolerance', 'plan_tolerance', 'Tolerance (°)', ['tolerance_deg'], 0.001],
  ['plan-poses', 'plan_poses', 'Poses (empty: as many as needed)', ['poses'], 1],
  ['plan-range-roll', 'plan_range_roll', 'Roll range ± (°)', ['tilt_range_deg', 'roll_deg'], 0.5],
  ['plan-range-pitch', 'plan_range_pitch', 'Pitch range ± (°)', ['tilt_range_deg', 'pitch_deg'], 0.5],
  ['plan-readings', 'plan_readings', 'Readings averaged per pose', ['readings_per_pose'], 1],
  ['plan-width', 'plan_width', 'Reflectors a–b (m)', ['target', 'width_m'], 0.01],
  ['plan-height', 'plan_height', 'Reflectors a–c (m)', ['target', 'height_m'], 0.01],
  ['plan-angle', 'angle_sigma', 'Total station angle σ (″)', ['survey', 'angle_sigma_arcsec'], 0.1],
  ['plan-random', 'dist_random', 'Random part per prism (mm; empty: all)', ['survey', 'distance_random_mm'], 0.05],
  ['plan-point', 'point_sigma', 'Or isotropic point σ (mm)', ['survey', 'point_sigma_mm'], 0.01],
  ['plan-incl', 'incl_sigma', 'Inclinometer σ (°)', ['inclinometer_sigma_deg'], 0.001],
  ['plan-view', 'plan_view', 'Station to the side of the target\'s axis (°; + towards b)', ['view_deg'], 5],
  ['plan-elevation', 'plan_elevation', 'Station above the target (elevation, °)', ['elevation_deg'], 1],
];
/** The fields that may be negative (the station's direction). */
const SIGNED = new Set(['plan-view', 'plan-elevation']);
const DIST_IDS = ['plan-d-near', 'plan-distance', 'plan-d-far'];
/** The plan form's fields that are the page's one set of instrument settings: each edits
 * the data's setting of the same name (and shows it). */
const SHARED = {
  'plan-tolerance': 'opt-tolerance', 'plan-angle': 'opt-angle-sigma', 'plan-random': 'opt-dist-random',
  'plan-point': 'opt-point-sigma', 'plan-incl': 'opt-incl-sigma', 'plan-distance': 'opt-distance',
};

/** The English of the texts written by this module (zh.js has the Chinese). */
const EN = {
  plan_layout_pose: 'Reflector layout: as measured in pose', plan_layout_rectangle: 'Reflector layout: the rectangle',
  plan_poses_at: 'poses, station at', plan_corrected_reading: 'one corrected reading', plan_within: 'within', plan_beyond: 'beyond',
  plan_reference_sigma: 'Reference σ per pose', plan_psi: 'smallest heading error ψ detected', plan_se: 'standard errors',
  plan_needed: 'Poses needed for', plan_plot_title: 'predicted 95 % of a corrected reading (worse angle)', plan_plot_x: 'poses',
  plan_plot_y: '95 % (°)', plan_done: 'done', plan_tilts_caption: 'Tilts to set, in this order',
  plan_reading_x: 'reading 1', plan_reading_y: 'reading 2',
  plan_side: 'to the side', plan_above: 'above', plan_station_data: 'where the data\'s station stands',
  plan_views: 'Poses needed from the side', 
  plan_signs: 'Signs (docs/method.md): +roll α, the top of the screen leans toward the station (the side the prisms face); +pitch β, the top leans toward prisms b and d (right, seen from the station). Write the inclinometer\'s two values as it shows them, then tick.',
};

let deps = null;
/** A text in the page's language: zh.js's, else this module's English. */
const tr = (key) => { const v = deps.t(key); return v === key ? (EN[key] ?? key) : v; };
const $ = (id) => document.getElementById(id);
const get = (o, path) => path.reduce((v, k) => (v == null ? v : v[k]), o);
function put(o, path, v) {
  let x = o;
  for (const k of path.slice(0, -1)) x = x[k] ??= {};
  x[path[path.length - 1]] = v;
}
const copy = (o) => JSON.parse(JSON.stringify(o));

/** app.plan completed with the defaults (a saved plan may hold only some members); the
 * calibration run (run.js) takes its poses from it too. The instruments are the page's
 * one set of settings (`options`, the data's: the survey's precision and the station's
 * distance, the inclinometer σ, the tolerance), the same the fit and its verdict use:
 * the plan form shows and edits those. */
export function planParams(app, options = null) {
  const p = copy(DEFAULTS);
  const saved = app.plan ?? {};
  for (const k of Object.keys(saved)) {
    p[k] = saved[k] !== null && typeof saved[k] === 'object' && !Array.isArray(saved[k]) ? { ...p[k], ...saved[k] } : saved[k];
  }
  if (options) {
    const s = { ...options.survey };
    // The data's station position is used with the data's reflectors (the same frame);
    // otherwise the plan's station stands at the distance in the form's direction.
    if (!p.target?.reflectors) delete s.station_enh;
    p.survey = s;
    if (options.inclinometer_sigma_deg != null) p.inclinometer_sigma_deg = options.inclinometer_sigma_deg;
    // The run's measured random part per prism: the plan says whether it plans with it.
    if (options.random_part_measured) p.random_part_measured = options.random_part_measured;
    else delete p.random_part_measured;
    if (options.tolerance_deg != null) p.tolerance_deg = options.tolerance_deg;
  }
  return p;
}

/** Builds the form in `root` and the places of the results in `out` once; `edited` is
 * called after each change. */
export function mount(root, out, app, d, edited) {
  deps = d;
  if ($('plan-form')) return;
  const { el } = deps;
  const label = (key, text, input) => el('label', {}, [el('span', { 'data-i18n': key, text }), input]);
  const select = (id, options) => el('select', { id }, options.map(([v, key, text]) => el('option', { value: v, 'data-i18n': key, text })));
  const fields = [
    label('plan_model', 'Model to fit', select('plan-model', [['M2', 'plan_m2', 'M2 per-axis linear (the paper\'s)'], ['M3', 'plan_m3', 'M3 coupled affine'], ['M4', 'plan_m4', 'M4 mounting rotation'], ['M0', 'plan_m0', 'M0 mean offset']])),
    label('plan_frame', 'Frame', select('plan-frame', [['three_point', 'plan_three', 'three-point (a, b, c)'], ['four_point', 'plan_four', 'four-point plane (a, b, c, d)']])),
    ...NUMBERS.map(([id, key, text, , step]) => label(key, text, el('input', { id, type: 'number', step, min: SIGNED.has(id) ? undefined : 0 }))),
    ...DIST_IDS.map((id, i) => label(`plan_d${i}`, ['Compare: nearer station (m)', 'Station to target (m)', 'Compare: farther station (m)'][i], el('input', { id, type: 'number', step: 1, min: 1 }))),
  ];
  const layout = el('p', { id: 'plan-layout', class: 'note' });
  const fill = el('button', { id: 'plan-fill', type: 'button', class: 'secondary', 'data-i18n': 'plan_fill', text: 'Take the settings and a pose\'s reflectors from the data' });
  const rect = el('button', { id: 'plan-rectangle', type: 'button', class: 'secondary', 'data-i18n': 'plan_use_rectangle', text: 'Use the rectangle' });
  const print = el('button', { id: 'plan-print', type: 'button', class: 'secondary', 'data-i18n': 'plan_print', text: 'Print the tilt table' });
  root.append(
    el('h2', { 'data-i18n': 'plan_title', text: 'Plan a calibration' }),
    el('p', { class: 'note', 'data-i18n': 'plan_about', text: 'Before the target is tilted: how precisely a calibration of these poses will correct a reading (95 %), how many poses the tolerance needs at each station distance, and the tilts to set. The same error model as the report\'s verdict.' }),
    el('div', { id: 'plan-form', class: 'options' }, fields),
    el('div', { class: 'toolbar' }, [fill, rect, print]),
    layout,
  );
  out.append(
    el('h2', { 'data-i18n': 'plan_result', text: 'What this plan shows' }),
    el('div', { id: 'plan-summary', class: 'note' }),
    el('div', { id: 'plan-plot', class: 'plots' }),
    el('div', { id: 'plan-tilts-pager', class: 'pager' }),
    el('div', { class: 'scroll' }, el('table', { id: 'plan-tilts' })),
  );
  deps.translate(root);
  deps.translate(out);
  for (const node of root.querySelectorAll('#plan-form input, #plan-form select')) {
    const shared = () => { if (SHARED[node.id]) $(SHARED[node.id]).value = node.value; };
    node.addEventListener('input', () => { shared(); read(app); pending(); edited(); });
    node.addEventListener('change', () => { shared(); read(app); pending(); edited(); });
  }
  fill.addEventListener('click', () => { pending(); fillFromData(app).then(edited); });
  rect.addEventListener('click', () => { pending(); app.plan = { ...planParams(app, deps.readOptions()), target: { ...planParams(app).target, reflectors: null } }; write(app); edited(); });
  print.addEventListener('click', () => window.print());
  write(app);
}

/** The plan shown is not yet for the form as it is (the page's `data-plan` signal). */
const pending = () => { document.body.dataset.plan = 'pending'; };

/** The shared fields show the page's settings as they are (one being typed in is left as
 * typed: it is the one writing them). */
function syncShared() {
  for (const [id, opt] of Object.entries(SHARED)) {
    if ($(id) && document.activeElement !== $(id)) {
      $(id).value = $(opt).value;
      // An empty setting is its default: shown as the settings field shows it.
      $(id).placeholder = $(opt).placeholder || '';
    }
  }
}

/** The form into app.plan and app.planDistances (the instruments are the page's settings,
 * which the shared fields have just written). */
function read(app) {
  const p = planParams(app, deps.readOptions());
  const value = (id) => { const v = Number.parseFloat($(id).value); return Number.isFinite(v) ? v : null; };
  p.model = $('plan-model').value;
  p.frame = $('plan-frame').value;
  for (const [id, , , path] of NUMBERS) {
    const v = value(id);
    const optional = id === 'plan-poses' || id === 'plan-random' || id === 'plan-point';
    // Counts are whole and not negative (the core refuses fewer than it needs, by name).
    const whole = id === 'plan-poses' || id === 'plan-readings';
    if (v !== null || optional) put(p, path, whole && v !== null ? Math.max(0, Math.round(v)) : v);
  }
  if (p.survey.point_sigma_mm === null) delete p.survey.point_sigma_mm;
  app.planDistances = DIST_IDS.map((id, i) => value(id) ?? app.planDistances?.[i] ?? DISTANCES[i]);
  app.planDistances[1] = p.survey.distance_m;
  app.plan = p;
}

/** app.plan into the form. */
export function write(app) {
  if (!$('plan-form')) return;
  const p = planParams(app, deps.readOptions());
  $('plan-model').value = p.model;
  $('plan-frame').value = p.frame;
  for (const [id, , , path] of NUMBERS) $(id).value = get(p, path) ?? '';
  const d = app.planDistances?.length === 3 ? [...app.planDistances] : [DISTANCES[0], DISTANCES[1], DISTANCES[2]];
  d[1] = p.survey.distance_m ?? DISTANCES[1];
  DIST_IDS.forEach((id, i) => { $(id).value = d[i]; });
}

/** The Fit form's settings (tolerance, frame, survey, inclinometer) and the first pose's
 * reflectors of the data entered, into the plan. */
async function fillFromData(app) {
  const api = await deps.loadWhole();
  const o = deps.readOptions();
  const p = planParams(app, o);
  p.frame = o.frame;
  const { dataset } = api.datasetFromText({ points: deps.textOf('in-points'), readings: deps.textOf('in-readings'), references: deps.textOf('in-references'), options: o });
  const pose = dataset?.poses?.find((x) => x.reflectors);
  const r = pose?.reflectors;
  p.target = { ...p.target, reflectors: r ? { a: r.a, b: r.b, c: r.c, d: r.d ?? null } : null };
  app.planLayoutFrom = pose?.id ?? null;
  app.plan = p;
  app.planDistances = [app.planDistances?.[0] ?? DISTANCES[0], p.survey.distance_m, app.planDistances?.[2] ?? DISTANCES[2]];
  write(app);
}

const worse = (p) => (p ? Math.max(p.roll_deg, p.pitch_deg) : null);

/** The plan being computed in the worker: its params' JSON (a newer one supersedes it). */
let planPending = null;
let planWorker = null;

/**
 * Computes the plan at the three distances with `api` (the whole module) and shows it;
 * a large plan (more than LARGE_PLAN poses) is computed in the worker and shown when it
 * comes (null meanwhile), the form answering all the while.
 */
export function render(app, api) {
  const p = planParams(app, deps.readOptions());
  syncShared();
  const near = app.planDistances?.[0] ?? DISTANCES[0];
  const far = app.planDistances?.[2] ?? DISTANCES[2];
  const poses = p.tilts_deg?.length ?? p.poses ?? 0;
  if (poses > LARGE_PLAN && offThread(app, p, [near, far])) return null;
  // A large plan still in the worker is superseded by this one.
  planPending = null;
  return draw(app, p, computePlans(api, p, [near, far]));
}

/** Sends a large plan to the worker; false where there is none (the single-file copy). */
function offThread(app, p, far) {
  if (globalThis.INCLINOCAL_SINGLE || typeof Worker === 'undefined') return false;
  try {
    planWorker ??= new Worker('worker.js', { type: 'module' });
  } catch {
    return false;
  }
  const key = JSON.stringify([p, far]);
  planPending = key;
  document.body.dataset.plan = 'computing';
  planWorker.onmessage = (e) => {
    if (e.data.planKey !== planPending) return;
    planPending = null;
    if (e.data.error) { document.body.dataset.plan = 'ready'; return; }
    draw(app, p, e.data.plans);
  };
  planWorker.postMessage({ plan: { params: p, far }, planKey: key });
  return true;
}

/** Shows the plans `computed` (computePlans's answer) for the params `p`. */
function draw(app, p, computed) {
  const { msg, el } = deps;
  const t = tr;
  const { main, distances, plans, curves } = computed;
  const summary = $('plan-summary');
  summary.replaceChildren();
  const line = (text, cls = '') => summary.append(el('span', { class: `verdict-line ${cls}`, text }));
  $('plan-layout').textContent = p.target.reflectors
    ? `${t('plan_layout_pose')} ${app.planLayoutFrom ?? ''}`.trim()
    : `${t('plan_layout_rectangle')} ${p.target.width_m} × ${p.target.height_m} m`;
  if (main.problems.length) {
    for (const pr of main.problems) line(msg(pr), 'fail');
    $('plan-plot').replaceChildren();
    $('plan-tilts').replaceChildren();
    $('plan-tilts-pager').replaceChildren();
    document.body.dataset.plan = 'ready';
    return main;
  }
  const f = (v) => v.toFixed(4);
  const pr = main.predicted_95_deg;
  const within = pr.roll_deg <= p.tolerance_deg && pr.pitch_deg <= p.tolerance_deg;
  const r1 = (v) => Math.round(v * 10) / 10;
  const where = [main.view_deg ? `${r1(Math.abs(main.view_deg))}° ${t('plan_side')}` : '', main.elevation_deg ? `${r1(main.elevation_deg)}° ${t('plan_above')}` : '', p.survey.station_enh && p.target.reflectors ? t('plan_station_data') : ''].filter(Boolean).join(', ');
  line(`${main.model}, ${main.poses} ${t('plan_poses_at')} ${r1(distances[1])} m${where ? ` (${where})` : ''}: ±${f(pr.roll_deg)}° ${t('angle_roll')}, ±${f(pr.pitch_deg)}° ${t('angle_pitch')} (95 %, ${t('plan_corrected_reading')}) — ${within ? t('plan_within') : t('plan_beyond')} ${p.tolerance_deg}°`, within ? 'pass' : 'fail');
  const rs = main.reference_sigma_deg;
  line(`${t('plan_reference_sigma')} ±${f(rs.roll_deg)}° ${t('angle_roll')}, ±${f(rs.pitch_deg)}° ${t('angle_pitch')}; ${t('plan_psi')} ${main.detectable_psi_deg.toFixed(3)}°; ${t('plan_se')} ${main.standard_errors.map((e) => `${e.parameter} ${e.se.toPrecision(2)}${e.unit === 'deg' ? '°' : ''}`).join(', ')}`, 'advice');
  // The poses each distance needs, and the curves up to about twice the most of them.
  const needed = plans.map((x) => x.poses_needed);
  line(`${t('plan_needed')} ${p.tolerance_deg}°: ${distances.map((d, i) => `${d} m → ${needed[i] ?? `— (${msg(plans[i].poses_needed_reason)})`}`).join('; ')}`, needed[1] ? 'advice' : 'fail');
  // The term that decides the number (a third of it, and what that would need).
  if (main.random_part) line(msg(main.random_part), 'advice random-part');
  if (main.decided_by) line(msg(main.decided_by), 'advice decided-by');
  // Where a station would need fewer poses (seen from the side, the angles measure part of
  // each prism's depth), with the poses from each view.
  if (main.views.length) line(`${t('plan_views')}: ${main.views.map((v) => `${v.view_deg}° → ${v.poses_needed ?? '—'}`).join('; ')}`, 'advice plan-views');
  if (main.fewer_poses_view) line(msg(main.fewer_poses_view), 'advice fewer-poses-view');
  $('plan-plot').replaceChildren();
  deps.showPlot($('plan-plot'), plot(curves, distances, p.tolerance_deg, needed[1]), 'plan.svg');
  tiltTable(main);
  document.body.dataset.plan = 'ready';
  return main;
}

/** The predicted 95 % (the worse angle) against the number of poses, one line per
 * distance, with the tolerance and the poses needed at the plan's distance. */
function plot(curves, distances, tolerance, needed) {
  const { frame, s } = deps;
  const t = tr;
  const xs = curves[0].map((c) => c.poses);
  const ys = curves.flatMap((c) => c.map((q) => worse(q.predicted_95_deg))).filter((v) => v !== null);
  // Up to 4 × the tolerance (the first poses' values can be far above it), and always above it.
  const top = Math.max(Math.min(Math.max(...ys), tolerance * 4), tolerance * 1.25);
  const { svg, px, py } = frame(t('plan_plot_title'), t('plan_plot_x'), t('plan_plot_y'), [xs[0], xs[xs.length - 1]], [0, top * 1.05]);
  const clip = `plan-clip-${Math.random().toString(36).slice(2)}`;
  svg.append(s('clipPath', { id: clip }, undefined));
  svg.lastChild.append(s('rect', { x: px(xs[0]), y: py(top * 1.05), width: px(xs[xs.length - 1]) - px(xs[0]), height: py(0) - py(top * 1.05) }));
  const lines = s('g', { 'clip-path': `url(#${clip})`, fill: 'none', 'stroke-width': 2 });
  // The plan's distance first and widest, the others over it (dashed): a curve that
  // coincides with the plan's (roll, set by the distance's random part, decides) shows.
  for (const i of [1, 0, 2]) {
    const pts = curves[i].filter((q) => q.predicted_95_deg).map((q) => `${px(q.poses).toFixed(1)},${py(worse(q.predicted_95_deg)).toFixed(1)}`);
    const dashed = i === 1 ? {} : { 'stroke-dasharray': '7 4' };
    lines.append(s('polyline', { points: pts.join(' '), stroke: COLORS[i], 'stroke-width': i === 1 ? 4 : 2, ...dashed }));
  }
  lines.append(s('line', { x1: px(xs[0]), x2: px(xs[xs.length - 1]), y1: py(tolerance), y2: py(tolerance), stroke: '#b3261e', 'stroke-dasharray': '6 4' }));
  if (needed && needed <= xs[xs.length - 1]) lines.append(s('line', { x1: px(needed), x2: px(needed), y1: py(0), y2: py(top * 1.05), stroke: COLORS[1], 'stroke-dasharray': '2 3' }));
  svg.append(lines);
  const legend = s('g', { 'font-size': 12, 'font-family': 'system-ui, sans-serif' });
  const x0 = px(xs[xs.length - 1]) - 170;
  distances.forEach((d, i) => {
    legend.append(s('line', { x1: x0, x2: x0 + 22, y1: py(top) + 14 + i * 16, y2: py(top) + 14 + i * 16, stroke: COLORS[i], 'stroke-width': 3 }));
    legend.append(s('text', { x: x0 + 28, y: py(top) + 18 + i * 16 }, `${d} m`));
  });
  legend.append(s('text', { x: x0 + 28, y: py(top) + 18 + 3 * 16, fill: '#b3261e' }, `${t('tolerance_short')} ${tolerance}°`));
  svg.append(legend);
  return svg;
}

/** The tilt table's page on screen (the print shows them all), and its plan. */
let tiltPage = 0;
let tiltPlan = null;
addEventListener('beforeprint', () => { if (tiltPlan) tiltTable(tiltPlan, true); });
addEventListener('afterprint', () => { if (tiltPlan) tiltTable(tiltPlan); });

/** The tilts to set, numbered, with a column to tick on site: a page of PAGE_ROWS rows
 * on screen (a plan of 10,000 poses stays quick to edit), every row when printed. */
function tiltTable(plan, printing = false) {
  const { el } = deps;
  const t = tr;
  const table = $('plan-tilts');
  tiltPlan = plan;
  tiltPage = deps.renderPager($('plan-tilts-pager'), printing ? 0 : plan.tilts_deg.length, tiltPage, (p) => { tiltPage = p; tiltTable(plan); });
  const from = printing ? 0 : tiltPage * deps.PAGE_ROWS;
  const shown = printing ? plan.tilts_deg : plan.tilts_deg.slice(from, from + deps.PAGE_ROWS);
  // On site: the planned tilt, empty columns for the reading, a box to tick.
  const head = el('tr', {}, [el('th', { text: '#' }), el('th', { text: `${t('angle_roll')} α (°)` }), el('th', { text: `${t('angle_pitch')} β (°)` }), el('th', { class: 'write', text: t('plan_reading_x') }), el('th', { class: 'write', text: t('plan_reading_y') }), el('th', { text: t('plan_done') })]);
  const rows = shown.map((x, k) => el('tr', {}, [el('td', { text: String(from + k + 1) }), el('td', { text: x.roll_deg.toFixed(2) }), el('td', { text: x.pitch_deg.toFixed(2) }), el('td', { class: 'write' }), el('td', { class: 'write' }), el('td', { text: '☐' })]));
  table.replaceChildren(el('caption', {}, [`${t('plan_tilts_caption')} (${plan.poses})`, el('span', { class: 'plan-signs', text: t('plan_signs') })]), el('thead', {}, head), el('tbody', {}, rows));
}
