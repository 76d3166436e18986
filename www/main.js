// The page: wires the inputs to the wasm core and renders every report.
import init, { calibrate, datasetFromText, example } from './pkg/inclinocal.js';
import { el } from './dom.js';
import { renderProblems, renderComparison, renderParameters, renderResiduals, renderPoses } from './render.js';

const $ = (id) => document.getElementById(id);

const state = {
  excluded: new Set(),
  model: 'M2',
  last: null,
};

function options() {
  const tol = Number.parseFloat($('opt-tolerance').value);
  return {
    columns: $('opt-columns').value,
    reflectors: Number($('opt-reflectors').value),
    reading_kind: $('opt-reading-kind').value,
    frame: $('opt-frame').value,
    tolerance_deg: Number.isFinite(tol) ? tol : null,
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
  renderParameters($('parameters'), report);
  fillModelChoice(report);
  renderResiduals($('residuals'), report, state.model, (id, exclude) => {
    if (exclude) state.excluded.add(id); else state.excluded.delete(id);
    schedule();
  });
  renderPoses($('poses'), report);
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
  state.excluded.clear();
  compute();
}

async function main() {
  await init();
  for (const id of ['in-points', 'in-readings', 'in-references', 'opt-columns', 'opt-reflectors', 'opt-reading-kind', 'opt-frame', 'opt-tolerance']) {
    $(id).addEventListener('input', schedule);
    $(id).addEventListener('change', schedule);
  }
  $('model-choice').addEventListener('change', () => {
    state.model = $('model-choice').value;
    if (state.last) render(state.last);
  });
  $('load-example').addEventListener('click', () => loadExample($('example').value));
  loadExample($('example').value);
}

main();
