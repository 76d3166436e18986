// The paper's §2.1 in the page: generate a full data set with known mounting errors
// and noise, push it through the same pipeline, and compare true vs recovered values.
// Fetched at the first Generate (as app-simulator.js); the page's language and its whole
// module come in the call (this bundle has no copy of their state).
import { fillTable, num } from './dom.js';

/** The English of this module's texts (zh.js has the Chinese; the page's `t` gives the
 * key back for a text it does not hold). */
const EN = {
  sim_about_x: 'about target X',
  sim_about_y: 'about target Y',
  sim_about_z: 'heading, about the vertical',
  sim_from: 'from',
  sim_from_k: 'implied by K',
  sim_parameter: 'parameter',
  sim_recovered: 'recovered',
  sim_scale_row: 'scale error (k − 1),',
  sim_true: 'true',
  seed_word: 'seed',
};

let t = (key) => key;
let msg = (m) => String(m?.message ?? m);

const FIELDS = [
  ['sim-poses', 'poses', 'int'],
  ['sim-range', 'tilt_range_deg'],
  ['sim-da', 'delta_alpha_deg'],
  ['sim-db', 'delta_beta_deg'],
  ['sim-psi', 'psi_deg'],
  ['sim-scale', 'scale'],
  ['sim-reflectors', 'reflectors', 'int'],
  ['sim-point-sigma', 'point_sigma_mm'],
  ['sim-reading-sigma', 'reading_sigma_deg'],
  ['sim-seed', 'seed', 'int'],
];

export function simulatorParams(doc = document) {
  const params = { raw_tilts: true };
  for (const [id, key, kind] of FIELDS) {
    const v = doc.getElementById(id).value;
    params[key] = kind === 'int' ? Number.parseInt(v, 10) : Number.parseFloat(v);
  }
  return params;
}


/** True vs recovered parameters. */
export function renderTruth(table, params, report) {
  const find = (id) => report.models.find((m) => m.id === id && m.ok)?.parameters;
  const m2 = find('M2');
  const m3 = find('M3');
  const m4 = find('M4');
  const rows = [
    [`δα (${t('sim_about_x')}), °`, params.delta_alpha_deg, m4?.delta_alpha_deg, 'M4'],
    [`δβ (${t('sim_about_y')}), °`, params.delta_beta_deg, m4?.delta_beta_deg, 'M4'],
    [`ψ (${t('sim_about_z')}), °`, params.psi_deg, m4?.psi_deg, 'M4'],
    [`ψ ${t('sim_from_k')}, °`, params.psi_deg, m3?.psi_deg, 'M3'],
    [`${t('sim_scale_row')} α`, params.scale, m2 ? 1 / m2.k1 - 1 : null, 'M2 (1/k₁ − 1)'],
    [`${t('sim_scale_row')} β`, params.scale, m2 ? 1 / m2.k2 - 1 : null, 'M2 (1/k₂ − 1)'],
  ].map(([name, truth, got, from]) => ({ cells: [name, num(truth, 4), num(got, 4), num(got === null || got === undefined ? null : got - truth, 4), from] }));
  fillTable(table, [[t('sim_parameter'), t('sim_true'), t('sim_recovered'), `${t('sim_recovered')} − ${t('sim_true')}`, t('sim_from')]], rows);
}

/** Generates a data set from the simulator's settings and shows it: `current()` is the
 * page's state, `replace(state)` shows the new one (the old kept for Undo), `label(key,
 * suffix)` names it, `report()` is the report computed on it; `loadWhole()` the whole
 * module, `text` and `message` the page's t and msg. */
export async function runSimulation({ current, replace, label, report, loadWhole, text, message }) {
  t = (key) => { const v = text(key); return v === key ? (EN[key] ?? key) : v; };
  msg = message;
  const params = simulatorParams();
  const line = document.getElementById('sim-status');
  const say = (text, ok = true) => {
    line.textContent = text;
    line.className = ok ? 'note' : 'note fail';
  };
  let out;
  try {
    say(t('loading_whole'));
    out = (await loadWhole()).simulate(params);
  } catch (e) {
    say(`${t('loading_whole_failed')}: ${e.message}`, false);
    return;
  }
  if (!out.data) {
    say(out.problems.map((p) => msg(p)).join('; '), false);
    return;
  }
  const s = current();
  replace({ ...s, mode: 'fit', points: out.data.points_text, readings: out.data.readings_text, references: '',
    options: { ...s.options, reading_kind: 'tilts', reading_unit: 'deg', points_format: 'auto', reflectors: params.reflectors, excluded: [], log: { ...s.options.log, edits: [] }, readings_format: 'auto',
      inclinometer_sigma_deg: params.reading_sigma_deg, survey: { ...s.options.survey, point_sigma_mm: params.point_sigma_mm } } });
  label('simulated_label', ` (${t('seed_word')} ${params.seed}, ${params.poses} ${t('preview_poses')})`);
  renderTruth(document.getElementById('sim-truth'), params, report());
  say(`${params.poses} ${t('preview_poses')}`);
}
