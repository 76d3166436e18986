// @ts-check
// One recomputation: parse, fit / verify / apply, render. Pure wiring over the wasm API.
import { firstApi, wholeApi, loadWhole } from './engine.js';
import { renderProblems, renderComparison, renderParameters, renderResiduals, renderPoses, renderAccuracy, renderPreview, renderApply, renderPager, renderSuggestion, PAGE_ROWS } from './render.js';
import { fitPlot, residualPlot, showPlot, setPlotWidth } from './plots.js';
import { readOptions, currentMode } from './state.js';
import { el, num } from './dom.js';
import { ReportView, postedSource } from './view.js';
import { t, msg, term } from './i18n.js';
import { renderSummary, coefficientTerms, termText } from './summary.js';
import { readInstruments } from './state.js';
import { textOf, blobOf } from './texts.js';

/** The element of `id` (any: the page's elements are checked by the browser tests, the calls into the core by TypeScript). */
const $ = (id) => /** @type {any} */ (document.getElementById(id));

/** The apply section's reading kind and unit; each left out ("as the coefficient set
 * says") unless chosen. */
function applyOptions() {
  const o = {};
  if ($('apply-kind').value) o.reading_kind = $('apply-kind').value;
  if ($('apply-unit').value) o.reading_unit = $('apply-unit').value;
  return o;
}

function coefficientsFromText() {
  const text = $('in-coefficients').value.trim();
  if (!text) return { coef: null, problem: { input: 'coefficients', message: t('no_coefficients') } };
  try {
    return { coef: JSON.parse(text), problem: null };
  } catch (e) {
    return { coef: null, problem: { input: 'coefficients', message: `${t('coef_invalid')}: ${e.message}` } };
  }
}

/** @returns {import('./pkg-core/inclinocal.js').TextInput} */
function textInput(app) {
  return {
    points: textOf('in-points'),
    readings: textOf('in-readings'),
    references: textOf('in-references'),
    options: readOptions(app.excluded, app.logEdits),
  };
}

function fillModelChoice(app, report) {
  const select = $('model-choice');
  const ids = report.models.map((m) => m.id).join();
  if (select.dataset.ids !== ids) {
    select.replaceChildren(...report.models.map((m) => el('option', { value: m.id, text: m.id })));
    select.dataset.ids = ids;
  }
  // Until the user picks a model, show the paper's (M2, the k and b of its eq. 13) when it
  // could be fitted, else the recommended one; the recommendation is a suggestion beside
  // it, never a silent switch (renderSuggestion).
  if (!app.modelChosen) {
    const m2 = report.models.find((m) => m.id === 'M2' && m.ok);
    app.model = m2 ? 'M2' : (report.recommended ?? app.model);
  }
  if (!report.models.some((m) => m.id === app.model) && report.models[0]) app.model = report.models[0].id;
  select.value = app.model;
}

/** Above this many poses the plots are drawn in the frame after the tables and numbers
 * (each frame then stays within its 16 ms); smaller reports draw them at once. */
const DEFER_PLOTS_ABOVE = 200;
let plotFrame = 0;
let plotJob = null;

/**
 * The plots are drawn only while their section is within a quarter of a screen height
 * of the viewport (an IntersectionObserver keeps `plotsNear`), else when it comes near, or
 * before printing. They sit screens below the first view (under the tables in the
 * results column): at load, and while the inputs are edited, drawing four plots nobody
 * sees was the largest part of the page's script after the wasm (with a whole screen of
 * margin they were drawn at load in the two-column layout: 14 ms of its first paint).
 */
let plotsNear = false;
let watching = false;

function watchPlots() {
  if (watching) return;
  watching = true;
  if (typeof IntersectionObserver === 'undefined') {
    plotsNear = true;
    return;
  }
  new IntersectionObserver((entries) => {
    plotsNear = entries[entries.length - 1].isIntersecting;
    if (plotsNear) plotJob?.();
  }, { rootMargin: '25% 0px' }).observe($('plots-section'));
}

/** @param {any} app  @param {ReportViewT} view */
function plotsNow(app, view) {
  plotJob = null;
  if (!view.report.models.length) return;
  performance.mark('plots-start');
  // The figure's border and padding (10 px) are not the drawing's.
  setPlotWidth($('plot-fit-roll').clientWidth - 10);
  showPlot($('plot-fit-roll'), fitPlot(view, app.model, 'roll'), 'fit-roll.svg');
  showPlot($('plot-fit-pitch'), fitPlot(view, app.model, 'pitch'), 'fit-pitch.svg');
  showPlot($('plot-res-roll'), residualPlot(view, 'roll'), 'residuals-roll.svg');
  showPlot($('plot-res-pitch'), residualPlot(view, 'pitch'), 'residuals-pitch.svg');
  document.body.dataset.plots = 'drawn';
  performance.measure('plots', 'plots-start');
}

/** @param {any} app  @param {ReportViewT} view */
function drawPlots(app, view) {
  cancelAnimationFrame(plotFrame);
  watchPlots();
  plotJob = () => plotsNow(app, view);
  if (plotsNear && view.count <= DEFER_PLOTS_ABOVE) {
    plotJob();
    return;
  }
  document.body.dataset.plots = 'pending';
  if (plotsNear) plotFrame = requestAnimationFrame(() => plotJob?.());
}

/** Poses printed at most (the tables show pages of 100 on screen). */
export const PRINT_ROWS = 2000;

/**
 * Before printing: both tables with every pose (up to PRINT_ROWS; the print says how
 * many of how many), from a report of every pose when the page holds only its rows.
 * `afterPrint` puts the pages back.
 */
export function beforePrint(app) {
  const view = fullView(app);
  if (!view || currentMode() === 'apply') return;
  renderResiduals($('residuals'), view, app.model, 0, () => {}, PRINT_ROWS);
  renderPoses($('poses'), view, 0, PRINT_ROWS);
  const n = view.count;
  $('print-rows').textContent = n > PRINT_ROWS ? t('print_rows').replace('{shown}', PRINT_ROWS).replace('{total}', n) : '';
}

export function afterPrint(app) {
  if (app.view && currentMode() !== 'apply') renderReport(app, app.view);
}

/** Draws plots still waiting (for their frame, or to come near the viewport) now:
 * before printing. */
export function flushPlots() {
  cancelAnimationFrame(plotFrame);
  plotJob?.();
}

/** Renders a fit or verify report (a ReportView). */
/** @param {any} app  @param {ReportViewT} view */
export function renderReport(app, view) {
  const { report } = view;
  renderProblems($('problems'), report.problems, app.goTo);
  renderComparison($('comparison'), report);
  fillModelChoice(app, report);
  renderParameters($('parameters'), report, app.model);
  const show = (id) => {
    app.model = id;
    app.modelChosen = true;
    renderReport(app, view);
  };
  renderSummary($('summary-body'), currentMode(), report, app.model, show);
  renderSuggestion($('recommendation'), report, app.model, show);
  renderAccuracy($('accuracy'), report, app.model);
  $('export-json').textContent = `${t('download_model')} ${app.model} ${t('download_model_after')}`.trim();
  const n = view.count;
  // A worker's answer holds the rows shown when it was asked: another page asks again.
  const rerender = () => (rowsMissing(app, view) ? app.schedule() : renderReport(app, view));
  app.residualPage = renderPager($('residual-pager'), n, app.residualPage, (p) => { app.residualPage = p; rerender(); });
  renderResiduals($('residuals'), view, app.model, app.residualPage, (id, exclude) => {
    if (exclude) app.excluded.add(id); else app.excluded.delete(id);
    app.edited();
  });
  app.posePage = renderPager($('poses-pager'), n, app.posePage, (p) => { app.posePage = p; rerender(); });
  renderPoses($('poses'), view, app.posePage);
  drawPlots(app, view);
  renderPrintHead(app, view);
  const verdict = $('verify-verdict');
  const m = report.models[0];
  verdict.textContent = m ? `${t(m.pass ? 'verify_pass' : 'verify_fail')} (${report.tolerance_deg}°)` : '';
  verdict.className = `mode-verify ${m?.pass ? 'pass' : 'fail'}`;
}

/** The printed report's head: the job fields as typed, the data, the model used and why. */
/** @param {any} app  @param {ReportViewT} view */
function renderPrintHead(app, view) {
  const { report } = view;
  const dl = $('print-job');
  const fields = readInstruments();
  dl.replaceChildren(...Object.entries(fields).flatMap(([k, v]) => [el('dt', { text: t(`job_${k}`) }), el('dd', { 'data-field': k, text: v })]));
  const withRefl = view.column('reference_azimuth_deg').reduce((c, v) => c + (Number.isNaN(v) ? 0 : 1), 0);
  $('print-summary').textContent = t('print_data')
    .replace('{poses}', report.pose_count).replace('{used}', report.used_count).replace('{reflectors}', withRefl)
    .replace('{angles}', report.pose_count - withRefl).replace('{frame}', t(`frame_name_${report.frame}`))
    .replace('{tolerance}', report.tolerance_deg).replace('{reading_unit}', term(app.preview?.reading_unit ?? '–'))
    .replace('{reading_columns}', app.preview?.reading_columns?.map(term).join(t('list_sep')) ?? '–').replace('{reference_unit}', term(app.preview?.reference_unit ?? '–'));
  const m = report.models.find((x) => x.id === app.model);
  const why = app.modelChosen ? t('model_why_chosen') : app.model === 'M2' ? t('model_why_paper') : t('model_why_recommended');
  const terms = m ? coefficientTerms(m).map(termText).join(', ') : '';
  const rec = report.recommended && report.recommended !== app.model ? ` ${t('suggestion')}${t('colon')}${report.recommended}: ${msg(report.recommendation)}` : '';
  $('print-model').textContent = m ? `${m.id} ${t(`model_${m.id}`)} (${why}): ${terms}. ${m.verdict ? `${msg(m.verdict)}.` : ''}${rec}` : t('none_fitted');
  // Page 1's verdict line: PASS / FAIL / NOT VALID, the model, its 95 % and the tolerance.
  const line = $('print-verdict');
  if (!m || !m.ok) {
    line.textContent = `${t('fail').toUpperCase()}: ${t('none_fitted')}`;
    line.className = 'print-verdict fail';
  } else {
    const verify = currentMode() === 'verify';
    const ok = !m.implausible && !m.insufficient && (verify ? m.pass : m.verdict?.code === 'verdict_within');
    const status = m.implausible ? t('not_valid') : m.insufficient ? t('no_verdict') : t(ok ? 'pass' : 'fail');
    const p95 = m.predicted_95_deg;
    const acc = p95 && !verify ? ` · 95 % ±${num(p95.roll_deg, 4)}° / ±${num(p95.pitch_deg, 4)}°` : '';
    line.textContent = `${status.toUpperCase()} · ${t('print_verdict_model')} ${m.id}${acc} · ${t('tolerance_short')} ${report.tolerance_deg}°${m.implausible || m.insufficient ? ` · ${msg(m.implausible ?? m.insufficient)}` : ''}`;
    line.className = `print-verdict ${ok ? 'pass' : 'fail'}`;
  }
}

/** The row ranges of the residual and pose tables' current pages, for `n` poses. */
function windowsFor(app, n) {
  const page = (p) => Math.min(p ?? 0, Math.max(0, Math.ceil(n / PAGE_ROWS) - 1));
  return [app.residualPage, app.posePage].map((p) => [page(p) * PAGE_ROWS, (page(p) + 1) * PAGE_ROWS]);
}

/** Whether the tables' current pages need pose rows `view` does not hold. */
/** @param {any} app  @param {ReportViewT} view */
function rowsMissing(app, view) {
  return windowsFor(app, view.count).some(([start, end]) => !view.has(start, end));
}

/** @typedef {import('./pkg-core/inclinocal.js').Workbench | import('./pkg/inclinocal.js').Workbench} Bench */
/** @typedef {import('./view.js').ReportView} ReportViewT */

/** One Workbench (the core's state: texts, data set, last report) per wasm module.
 * @type {WeakMap<object, Bench>} */
const benches = new WeakMap();
/** @param {{ Workbench: new () => Bench }} api  @returns {Bench} */
function benchOf(api) {
  let bench = benches.get(api);
  if (!bench) {
    bench = new api.Workbench();
    benches.set(api, bench);
  }
  return bench;
}

/** The fit or verify of `mode` on the Workbench of `api`: `{ problems, preview, view }`,
 * the parser's problems before the report's. */
function textReport(app, api, mode) {
  const bench = benchOf(api);
  const input = textInput(app);
  let parsed;
  if (mode === 'verify') {
    const { coef, problem } = coefficientsFromText();
    // (Verify mode runs on the whole module.)
    parsed = /** @type {import('./pkg/inclinocal.js').Workbench} */ (bench).verify(input, coef);
    if (problem) parsed.problems.unshift(problem);
  } else {
    parsed = bench.update(input);
  }
  return { problems: parsed.problems, preview: parsed.preview, view: new ReportView(parsed.report, bench) };
}

/** A view of the current fit or verify with every pose at hand (for exports and print):
 * the one shown, unless a worker computed it (then computed again here). */
export function fullView(app) {
  if (!app.view || !app.view.source.has) return app.view;
  const needsWhole = currentMode() !== 'fit' || textOf('in-points').trim() !== '' || app.logSeen;
  return textReport(app, needsWhole ? wholeApi() : firstApi(), currentMode()).view;
}

/** The sensor log's section (log.js, fetched at the first log, as app-log.js). */
let logView = null;
function showLog(app, log) {
  if (!log) { $('log-section').hidden = true; return; }
  if (!logView) {
    import('./log.js').then((m) => { logView = m; app.schedule(); }, (e) => { $('log-summary').textContent = `${t('part_failed')}: ${e.message}`; $('log-section').hidden = false; });
    return;
  }
  logView.renderLog(log, app.logEdits, (e) => {
    app.logEdits = e ? [...app.logEdits, e] : [];
    app.edited();
  }, { t, msg, term });
}

/** Shows a parsed fit or verify (`{ problems, preview, view }`); returns the view. */
function showParsed(app, parsed, mode) {
  renderPreview($('preview-summary'), $('preview'), parsed.preview);
  app.preview = parsed.preview;
  showLog(app, parsed.preview?.log ?? null);
  const { view } = parsed;
  const { report } = view;
  report.problems = [...parsed.problems, ...report.problems];
  if (mode === 'fit') app.lastFit = report;
  app.last = report;
  app.view = view;
  renderReport(app, view);
  return view;
}

/** Above this many lines of input a fit is computed in a worker (worker.js): the core's
 * work grows with the lines (a few microseconds each, good or bad), so 20,000 lines are
 * about the 50 ms a task of the page may take, whatever the characters (a link of
 * 950,000 lines of "x" is 1.9 MB). Counting the lines costs about a millisecond per
 * million characters. */
export const OFF_THREAD_LINES = 20_000;
/** Or above this many characters (a sensor log's long lines). */
export const OFF_THREAD_CHARS = 2_000_000;
const TEXT_BOXES = ['in-points', 'in-readings', 'in-references'];
const textChars = () => TEXT_BOXES.reduce((n, id) => n + textOf(id).length, 0);

/** Lines of the three texts, counted up to `limit` (then it stops: enough to decide). */
function textLines(limit) {
  let n = 0;
  for (const id of TEXT_BOXES) {
    const text = textOf(id);
    for (let i = text.indexOf('\n'); i >= 0 && n <= limit; i = text.indexOf('\n', i + 1)) n += 1;
  }
  return n;
}

/** Whether the fit costs more than a task of the page may take. */
export const costly = () => textChars() > OFF_THREAD_CHARS || textLines(OFF_THREAD_LINES) > OFF_THREAD_LINES;
let worker = null;
let workerFailed = false;
let asked = 0;
/** Requests sent to the worker and answers back: the body's `data-worker` is "busy" while
 * one is outstanding, else "idle" (a signal tests wait for). */
let posted = 0;
let answered = 0;

/**
 * Sends the fit to the worker; the answer to the latest request is shown when it comes
 * (earlier ones are dropped). False when there is no worker (the single-file copy, an
 * old browser), and the page computes itself.
 */
function offThread(app) {
  if (workerFailed || globalThis.INCLINOCAL_SINGLE || typeof Worker === 'undefined') return false;
  try {
    worker ??= new Worker('worker.js', { type: 'module' });
  } catch {
    workerFailed = true;
    return false;
  }
  const id = asked;
  const input = textInput(app);
  // A text read from a file goes as the file (the worker reads it), not as a copy.
  const files = {};
  for (const [key, box] of [['points', 'in-points'], ['readings', 'in-readings'], ['references', 'in-references']]) {
    const blob = blobOf(box);
    if (blob) {
      files[key] = blob;
      input[key] = '';
    }
  }
  worker.onmessage = (e) => {
    answered += 1;
    document.body.dataset.worker = answered === posted ? 'idle' : 'busy';
    if (e.data.id !== asked) return;
    performance.mark('offthread-end');
    if (e.data.error) {
      renderProblems($('problems'), [{ message: `${t('offthread_failed')}: ${e.data.error}` }]);
      // The summary says it too, not "Reading …" for ever.
      document.getElementById('summary-body').textContent = `${t('offthread_failed')}: ${e.data.error}`;
      document.body.dataset.ready = 'true';
      reportIs('current');
      return;
    }
    const { out, columns, rows } = e.data;
    const view = showParsed(app, { ...out, view: new ReportView(out.report, postedSource(columns, rows)) }, 'fit');
    // (The pages moved meanwhile: asked again for their rows.)
    const again = rowsMissing(app, view);
    if (again) app.schedule();
    document.body.dataset.ready = 'true';
    reportIs(again ? 'pending' : 'current');
  };
  worker.onerror = () => {
    workerFailed = true;
    answered = posted;
    document.body.dataset.worker = 'idle';
    app.schedule();
  };
  worker.postMessage({ id, input, files, pages: [app.residualPage ?? 0, app.posePage ?? 0], pageRows: PAGE_ROWS });
  posted += 1;
  document.body.dataset.worker = 'busy';
  document.getElementById('summary-body').textContent = t('offthread_running');
  return true;
}

/** The body's `data-report`: "pending" from an edit until the report shown is for the
 * inputs as they are, then "current" (the signal tests wait for). */
export function reportIs(state) {
  document.body.dataset.report = state;
}

/** Recomputes for the current mode; returns the ReportView (fit/verify) or the corrections (apply). */
export function compute(app) {
  const mode = currentMode();
  performance.mark('compute-start');
  let out;
  // A later computation, whichever way it is made, supersedes an answer the worker has
  // not given yet (a large paste replaced by an example must not come back over it).
  asked += 1;
  // Reflector points, verify, apply and sensor logs (once the first module has seen one)
  // are in the whole module.
  const needsWhole = mode !== 'fit' || textOf('in-points').trim() !== '' || app.logSeen;
  const whole = needsWhole ? wholeApi() : null;
  if (needsWhole && !whole) {
    // Fetched once, then this runs again.
    // Nothing of the last fit may pass for a verdict or corrections meanwhile.
    $('verify-verdict').textContent = '';
    $('apply-result').replaceChildren();
    renderProblems($('problems'), [{ message: t('loading_whole') }]);
    loadWhole().then(() => app.schedule(), (e) => renderProblems($('problems'), [{ message: `${t('loading_whole_failed')}: ${e.message}` }]));
    out = null;
  } else if (mode === 'plan') {
    // Nothing of the fit is shown beside a plan; a plan, or null while planner.js loads.
    renderSummary($('summary-body'), 'plan', null);
    out = app.showPlan(whole);
  } else if (mode === 'apply') {
    const { coef, problem } = coefficientsFromText();
    const result = coef
      ? whole.correct(coef, $('in-apply').value, applyOptions())
      : { model: null, corrected: [], problems: [problem] };
    renderProblems($('problems'), result.problems, app.goTo);
    renderApply($('apply-result'), result);
    renderSummary($('summary-body'), 'apply', result);
    out = result;
  } else if (mode === 'fit' && costly() && offThread(app)) {
    out = null;
  } else {
    const parsed = textReport(app, whole ?? firstApi(), mode);
    out = showParsed(app, parsed, mode);
    // A sensor log is read by the whole module: fetched once, then this runs again.
    if (!whole && parsed.problems.some((p) => p.code === 'log_needs_whole_module')) {
      app.logSeen = true;
      out = null;
      loadWhole().then(() => app.schedule(), (e) => renderProblems($('problems'), [{ message: `${t('loading_whole_failed')}: ${e.message}` }]));
    }
  }
  performance.mark('compute-end');
  performance.measure('compute', 'compute-start', 'compute-end');
  document.body.dataset.ready = 'true';
  // Null: the worker or the whole module answers later.
  reportIs(out === null ? 'pending' : 'current');
  return out;
}
