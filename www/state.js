// The page state: read from and written to the form. The same object is the share
// link's payload and the autosave (see share.js, autosave.js); Rust checks it
// (checkState) before it is applied.

import { textOf, setText } from './texts.js';
import { t } from './i18n.js';

const $ = (id) => document.getElementById(id);

export const UNITS = [
  ['deg', '°'], ['gon', 'gon'], ['dms', 'd°m′s″'], ['ddd_mmss', 'DDD.MMSS'], ['mrad', 'mrad'], ['arcsec', '″'],
];

const SELECTS = {
  points_format: 'opt-points-format', columns: 'opt-columns', xy: 'opt-xy', reading_kind: 'opt-reading-kind',
  reading_unit: 'opt-reading-unit', reference_unit: 'opt-reference-unit', frame: 'opt-frame',
  readings_format: 'opt-readings-format',
};
/** A sensor log's settings (options.log), with their defaults. */
const LOG = {
  spread_deg: ['opt-spread', 0.05], min_duration_s: ['opt-min-duration', 3], interval_s: ['opt-interval', 0.1],
};
const NUMBERS = {
  tolerance_deg: 'opt-tolerance', inclinometer_sigma_deg: 'opt-incl-sigma', reference_sigma_deg: 'opt-ref-sigma',
  rigid_tolerance_mm: 'opt-rigid',
};
const SURVEY = {
  angle_sigma_arcsec: ['opt-angle-sigma', 1], distance_sigma_mm: ['opt-dist-sigma', 1],
  distance_ppm: ['opt-dist-ppm', 1.5], distance_m: ['opt-distance', 50],
};
const INSTRUMENTS = {
  site: 'inst-site', survey_date: 'inst-date',
  inclinometer: 'inst-inclinometer', total_station: 'inst-total-station', target: 'inst-target',
  operator: 'inst-operator', notes: 'inst-notes',
};

/** The random part per prism the run measured (pose 1's repeated shots; a
 * RandomPartEstimate), or null: a setting with no field of its own, kept with the others. */
let randomPartMeasured = null;
/** Sets it (the run, or a restored state). */
export function setRandomPartMeasured(e) { randomPartMeasured = e ?? null; }

function numberOf(id) {
  const v = Number.parseFloat($(id).value);
  return Number.isFinite(v) ? v : null;
}

/** Options for datasetFromText, from the form; `edits` the plateau edits of a log. */
export function readOptions(excluded, edits = []) {
  const survey = {};
  for (const [k, [id, d]] of Object.entries(SURVEY)) survey[k] = numberOf(id) ?? d;
  // Empty: all of the stated distance σ is random per prism (null).
  survey.distance_random_mm = numberOf('opt-dist-random');
  const iso = numberOf('opt-point-sigma');
  if (iso !== null) survey.point_sigma_mm = iso;
  const station = /** @type {[number, number, number]} */ (['opt-station-e', 'opt-station-n', 'opt-station-h'].map(numberOf));
  if (station.every((v) => v !== null)) survey.station_enh = station;
  const o = { reflectors: Number($('opt-reflectors').value), survey, excluded: [...excluded] };
  for (const [k, id] of Object.entries(SELECTS)) o[k] = $(id).value;
  for (const [k, id] of Object.entries(NUMBERS)) o[k] = numberOf(id);
  if ($('opt-sensor-reversed').checked) o.sensor_reversed_confirmed = true;
  if (randomPartMeasured) o.random_part_measured = randomPartMeasured;
  o.log = { frame68_decimals: $('opt-frame68').value === 'auto' ? null : Number($('opt-frame68').value), edits: [...edits] };
  for (const [k, [id, d]] of Object.entries(LOG)) o.log[k] = numberOf(id) ?? d;
  return o;
}

export function readInstruments() {
  const out = {};
  for (const [k, id] of Object.entries(INSTRUMENTS)) out[k] = $(id).value;
  return out;
}

export function currentMode() {
  return document.querySelector('input[name=mode]:checked')?.value ?? 'fit';
}

/** The whole state. */
export function readState(app) {
  // The box as a set when it parses as JSON; as typed when it does not (kept either way).
  let coefficients = null;
  const boxText = $('in-coefficients').value;
  try { coefficients = boxText.trim() ? JSON.parse(boxText) : null; } catch { coefficients = null; }
  return {
    v: 1,
    mode: currentMode(),
    points: textOf('in-points'),
    readings: textOf('in-readings'),
    references: textOf('in-references'),
    options: readOptions(app.excluded, app.logEdits),
    model: app.model,
    model_chosen: app.modelChosen,
    coefficients,
    ...(coefficients === null && boxText.trim() ? { coefficients_text: boxText } : {}),
    apply_text: $('in-apply').value,
    lang: app.lang,
    instruments: readInstruments(),
    // Empty: as the coefficient set says.
    apply_kind: $('apply-kind').value || null,
    apply_unit: $('apply-unit').value || null,
    ...(app.plan ? { plan: app.plan } : {}),
    ...(app.planDistances ? { plan_distances_m: app.planDistances } : {}),
  };
}

function setSelect(id, value) {
  const el = $(id);
  if ([...el.options].some((o) => o.value === String(value))) el.value = String(value);
}

/** Writes a (checked) state into the form and the app. */
export function applyState(app, s) {
  setText('in-points', s.points ?? '', t('large_text_saved'));
  setText('in-readings', s.readings ?? '', t('large_text_saved'));
  setText('in-references', s.references ?? '', t('large_text_saved'));
  const o = s.options ?? {};
  for (const [k, id] of Object.entries(SELECTS)) if (o[k] !== undefined) setSelect(id, o[k]);
  setSelect('opt-reflectors', o.reflectors ?? 4);
  for (const [k, id] of Object.entries(NUMBERS)) $(id).value = o[k] ?? '';
  $('opt-sensor-reversed').checked = o.sensor_reversed_confirmed === true;
  setRandomPartMeasured(o.random_part_measured);
  for (const [k, [id, d]] of Object.entries(SURVEY)) $(id).value = o.survey?.[k] ?? d;
  // Absent (an older state): the default; null: all of the distance σ per prism.
  const random = o.survey === undefined || !('distance_random_mm' in o.survey) ? 0.3 : o.survey.distance_random_mm;
  $('opt-dist-random').value = random ?? '';
  $('opt-point-sigma').value = o.survey?.point_sigma_mm ?? '';
  ['opt-station-e', 'opt-station-n', 'opt-station-h'].forEach((id, k) => { $(id).value = o.survey?.station_enh?.[k] ?? ''; });
  if (!$('opt-tolerance').value) $('opt-tolerance').value = '0.02';
  for (const [k, id] of Object.entries(INSTRUMENTS)) $(id).value = s.instruments?.[k] ?? '';
  $('in-coefficients').value = s.coefficients ? JSON.stringify(s.coefficients, null, 2) : (s.coefficients_text ?? '');
  $('in-apply').value = s.apply_text ?? '';
  setSelect('apply-kind', s.apply_kind ?? '');
  setSelect('apply-unit', s.apply_unit ?? '');
  app.excluded = new Set(o.excluded ?? []);
  setSelect('opt-frame68', o.log?.frame68_decimals ?? 'auto');
  for (const [k, [id, d]] of Object.entries(LOG)) $(id).value = o.log?.[k] ?? d;
  app.logEdits = Array.isArray(o.log?.edits) ? [...o.log.edits] : [];
  app.plan = s.plan ?? null;
  app.planDistances = s.plan_distances_m?.length === 3 ? [...s.plan_distances_m] : null;
  app.planWritten = false;
  app.model = s.model || 'M2';
  app.modelChosen = Boolean(s.model_chosen);
  const mode = document.querySelector(`input[name=mode][value="${['fit', 'verify', 'apply', 'plan'].includes(s.mode) ? s.mode : 'fit'}"]`);
  if (mode) mode.checked = true;
}

export function fillUnitSelects() {
  for (const sel of document.querySelectorAll('select.unit')) {
    const units = UNITS.map(([v, label]) => {
      const o = document.createElement('option');
      o.value = v;
      o.textContent = label;
      return o;
    });
    if (sel.id === 'apply-unit') {
      // The readings to correct are read as the coefficient set says unless a unit is chosen.
      const o = document.createElement('option');
      o.value = '';
      o.dataset.i18n = 'as_set';
      o.textContent = t('as_set');
      units.unshift(o);
    }
    sel.replaceChildren(...units);
  }
}
