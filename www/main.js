// The page: wires the inputs to the wasm core and renders every report.
import init, { calibrate, datasetFromText, example } from './pkg/inclinocal.js';
import { el } from './dom.js';
import { renderProblems, renderComparison, renderParameters, renderResiduals, renderPoses, renderAccuracy } from './render.js';
import { fitPlot, residualPlot, showPlot } from './plots.js';
import { simulatorParams, runSimulator, renderTruth } from './simulator.js';

const $ = (id) => document.getElementById(id);

const state = {
  excluded: new Set(),
  model: 'M2',
  last: null,
};

const OPTION_IDS = ['opt-columns', 'opt-reflectors', 'opt-reading-kind', 'opt-frame', 'opt-tolerance',
  'opt-angle-sigma', 'opt-dist-sigma', 'opt-dist-ppm', 'opt-distance', 'opt-point-sigma', 'opt-incl-sigma', 'opt-ref-sigma', 'opt-rigid'];

/** A number input's value, or null when empty or not a number. */
function numberOf(id) {
  const v = Number.parseFloat($(id).value);
  return Number.isFinite(v) ? v : null;
}

function options() {
  const survey = {
    angle_sigma_arcsec: numberOf('opt-angle-sigma') ?? 2,
    distance_sigma_mm: numberOf('opt-dist-sigma') ?? 1,
    distance_ppm: numberOf('opt-dist-ppm') ?? 1.5,
    distance_m: numberOf('opt-distance') ?? 12,
  };
  const iso = numberOf('opt-point-sigma');
  if (iso !== null) survey.point_sigma_mm = iso;
  return {
    columns: $('opt-columns').value,
    reflectors: Number($('opt-reflectors').value),
    reading_kind: $('opt-reading-kind').value,
    frame: $('opt-frame').value,
    tolerance_deg: numberOf('opt-tolerance'),
    survey,
    inclinometer_sigma_deg: numberOf('opt-incl-sigma'),
    reference_sigma_deg: numberOf('opt-ref-sigma'),
    rigid_tolerance_mm: numberOf('opt-rigid'),
    excluded: [...state.excluded],
  };
}

function compute() {
  const parsed = datasetFromText({
    points: $('in-points').value,
    readings: $('in-readings').value,
    references: $('in-references').value,
    options: options(),
  });
  const report = calibrate(parsed.dataset);
  report.problems = [...parsed.problems, ...report.problems];
  state.last = report;
  render(report);
  document.body.dataset.ready = 'true';
  return report;
}

function fillModelChoice(report) {
  const select = $('model-choice');
  if (select.options.length !== report.models.length) {
    select.replaceChildren(...report.models.map((m) => el('option', { value: m.id, text: `${m.id}: ${m.name}` })));
  }
  select.value = state.model;
}

function render(report) {
  renderProblems($('problems'), report.problems);
  renderComparison($('comparison'), $('recommendation'), report);
  renderAccuracy($('accuracy'), report);
  renderParameters($('parameters'), report);
  fillModelChoice(report);
  renderResiduals($('residuals'), report, state.model, (id, exclude) => {
    if (exclude) state.excluded.add(id); else state.excluded.delete(id);
    schedule();
  });
  renderPoses($('poses'), report);
  showPlot($('plot-fit-roll'), fitPlot(report, state.model, 'roll'), 'fit-roll.svg');
  showPlot($('plot-fit-pitch'), fitPlot(report, state.model, 'pitch'), 'fit-pitch.svg');
  showPlot($('plot-res-roll'), residualPlot(report, 'roll'), 'residuals-roll.svg');
  showPlot($('plot-res-pitch'), residualPlot(report, 'pitch'), 'residuals-pitch.svg');
}

let pending = false;
function schedule() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => {
    pending = false;
    compute();
  });
}

function loadExample(name) {
  const ex = example(name);
  if (!ex) return;
  $('in-points').value = ex.points;
  $('in-readings').value = ex.readings;
  $('in-references').value = ex.references;
  $('opt-reading-kind').value = ex.options.reading_kind;
  $('opt-columns').value = ex.options.columns;
  $('opt-reflectors').value = String(ex.options.reflectors);
  $('example-label').textContent = ex.label;
  const o = ex.options;
  $('opt-point-sigma').value = o.survey?.point_sigma_mm ?? '';
  $('opt-incl-sigma').value = String(o.inclinometer_sigma_deg ?? 0.005);
  state.excluded.clear();
  compute();
}

function runSimulation() {
  const params = simulatorParams();
  const out = runSimulator(params);
  if (!out.data) {
    $('sim-status').textContent = out.problems.map((p) => p.message).join('; ');
    $('sim-status').className = 'note fail';
    return;
  }
  $('in-points').value = out.data.points_text;
  $('in-readings').value = out.data.readings_text;
  $('in-references').value = '';
  $('opt-reading-kind').value = 'tilts';
  $('opt-reflectors').value = String(params.reflectors);
  $('opt-point-sigma').value = String(params.point_sigma_mm);
  $('opt-incl-sigma').value = String(params.reading_sigma_deg);
  $('example-label').textContent = `Simulated data (seed ${params.seed}, ${params.poses} poses): not measured`;
  state.excluded.clear();
  const report = compute();
  renderTruth($('sim-truth'), params, report);
  $('sim-status').textContent = `Generated ${params.poses} poses; the inputs above now hold the simulated data.`;
  $('sim-status').className = 'note';
}

async function main() {
  await init();
  for (const id of ['in-points', 'in-readings', 'in-references', ...OPTION_IDS]) {
    $(id).addEventListener('input', schedule);
    $(id).addEventListener('change', schedule);
  }
  $('model-choice').addEventListener('change', () => {
    state.model = $('model-choice').value;
    if (state.last) render(state.last);
  });
  $('load-example').addEventListener('click', () => loadExample($('example').value));
  $('sim-run').addEventListener('click', runSimulation);
  loadExample($('example').value);
}

main();
