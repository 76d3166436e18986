// state.js under node, on a stand-in of the page's form made from www/index.html: what
// is read is what was written, field by field, and what the form cannot hold is not set.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { installForm } from './form.mjs';

const document = installForm();
const { readState, applyState, fillUnitSelects } = await import('../../www/state.js');
fillUnitSelects();

const state = {
  v: 1,
  mode: 'verify',
  points: '1a 10 20 30\n1b 11 20 30\n1c 10 21 30\n',
  readings: '1 0.1 0.2\n',
  references: '',
  options: {
    reflectors: 3, excluded: ['4', '7'], points_format: 'gsi', columns: 'NEH', xy: 'x_east', reading_kind: 'tilts',
    reading_unit: 'gon', reference_unit: 'dms', frame: 'four_point', readings_format: 'log',
    tolerance_deg: 0.05, inclinometer_sigma_deg: 0.003, reference_sigma_deg: null, rigid_tolerance_mm: 2,
    sensor_reversed_confirmed: true,
    survey: { angle_sigma_arcsec: 1, distance_sigma_mm: 1, distance_ppm: 1.5, distance_m: 8, distance_random_mm: 0.2, point_sigma_mm: 0.3, station_enh: [1, 2, 3] },
    log: { frame68_decimals: 3, edits: [{ op: 'merge', plateau: 7 }], spread_deg: 0.04, min_duration_s: 2, interval_s: 0.2 },
  },
  model: 'M4',
  model_chosen: true,
  coefficients: { format: 'inclinocal-coefficients', version: 1, model: 'M2' },
  apply_text: '0.1 0.2\n',
  lang: 'zh-CN',
  instruments: { site: 'Line 3, shaft 2', survey_date: '2026-12-21', inclinometer: 'SST-460 #17', total_station: 'TS16', target: 'T1', operator: 'Li', notes: 'calm' },
  apply_kind: 'tilts',
  apply_unit: 'mrad',
  plan: { model: 'M4', frame: 'four_point', tolerance_deg: 0.05, poses: 16, tilt_range_deg: { roll_deg: 4, pitch_deg: 3 }, readings_per_pose: 2,
    target: { width_m: 0.5, height_m: 0.3, reflectors: null }, survey: { angle_sigma_arcsec: 2, distance_random_mm: 0.5, distance_m: 30 }, inclinometer_sigma_deg: 0.002 },
  plan_distances_m: [10, 30, 60],
};

test('a state written into the form reads back the same', () => {
  const app = { lang: 'zh-CN' };
  applyState(app, state);
  assert.deepEqual(app.excluded, new Set(['4', '7']));
  assert.equal(app.model, 'M4');
  assert.deepEqual(readState(app), state);
  // The random distance part left empty is null (all of the distance σ per prism); a state
  // without it has the default 0.3 mm.
  document.getElementById('opt-dist-random').value = '';
  assert.equal(readState(app).options.survey.distance_random_mm, null);
  applyState(app, { v: 1, options: { survey: { angle_sigma_arcsec: 2 } } });
  assert.equal(readState(app).options.survey.distance_random_mm, 0.3);
});

test('what the form has no option for is left as it was; a coefficient box that is not JSON is kept as typed', () => {
  const app = { lang: 'en' };
  applyState(app, state);
  applyState(app, { ...state, options: { ...state.options, reading_unit: 'furlongs', reflectors: 5 }, coefficients: null, coefficients_text: '{ not json' });
  const back = readState(app);
  assert.equal(back.options.reading_unit, 'gon');
  assert.equal(back.options.reflectors, 3);
  assert.equal(back.coefficients, null);
  assert.equal(back.coefficients_text, '{ not json');
  // An unknown mode is read as fit; a missing tolerance gets the page's 0.02.
  applyState(app, { v: 1, mode: 'nonsense' });
  assert.equal(readState(app).mode, 'fit');
  assert.equal(document.getElementById('opt-tolerance').value, '0.02');
});
