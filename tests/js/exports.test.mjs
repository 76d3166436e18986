// exports.js under node: the residual CSV and the coefficient file, byte for byte.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { residualCsv, coefficientJson } from '../../www/exports.js';
import { ReportView } from '../../www/view.js';
import { plainSource } from './plain-source.mjs';

const report = {
  tolerance_deg: 0.02,
  pose_count: 3,
  poses: [
    { id: '1', used: true, reading: { roll_deg: -1.4329, pitch_deg: -0.8734 }, reference: { roll_deg: -0.7486, pitch_deg: -2.1073, azimuth_deg: null } },
    { id: '=HYPERLINK("x")', used: false, reading: { roll_deg: 0.1, pitch_deg: 0.2 }, reference: null },
    { id: 'a,b', used: true, reading: null, reference: { roll_deg: 1, pitch_deg: 2, azimuth_deg: 12.5 } },
  ],
  models: [
    {
      id: 'M2', name: 'eq. 13', ok: true,
      corrected: [{ roll_deg: -0.75, pitch_deg: 2.5140000000000002 }, null, null],
      residuals: [{ roll_deg: 0.0014, pitch_deg: -0.0001 }, null, null],
      loo_residuals: [{ roll_deg: 0.002, pitch_deg: -0.0002 }, null, null],
      coefficient_set: { format: 'inclinocal-coefficients', version: 1, model: 'M2', parameters: { k1: 1.005962 } },
    },
    { id: 'M3', name: 'eq. 15', ok: false, corrected: [], residuals: [], loo_residuals: [], coefficient_set: null },
  ],
};

test('the residual CSV: a header line, one row per pose, numbers without binary noise, cells quoted and formulas neutralised', () => {
  const view = (r) => new ReportView(r, plainSource(r));
  const csv = residualCsv(view(report), 'M2');
  assert.equal(csv, [
    '# model M2: eq. 13; tolerance 0.02 deg; difference = reference - corrected',
    'pose,used,reading_roll_deg,corrected_roll_deg,reference_roll_deg,difference_roll_deg,loo_difference_roll_deg,reading_pitch_deg,corrected_pitch_deg,reference_pitch_deg,difference_pitch_deg,loo_difference_pitch_deg,reference_azimuth_deg',
    '1,true,-1.4329,-0.75,-0.7486,0.0014,0.002,-0.8734,2.514,-2.1073,-0.0001,-0.0002,',
    `"'=HYPERLINK(""x"")",false,0.1,,,,,0.2,,,,,`,
    '"a,b",true,,,1,,,,,2,,,12.5',
    '',
  ].join('\n'));
  // An unknown model id gives the first model's table; no model, nothing.
  assert.equal(residualCsv(view(report), 'M9'), csv);
  assert.equal(residualCsv(view({ ...report, models: [] }), 'M2'), '');
});

test('the coefficient file: the set with its date and instruments; none for a model that failed', () => {
  const json = coefficientJson(report, 'M2', { inclinometer: 'SST-460 #17' }, new Date('2026-12-21T08:00:00Z'));
  assert.deepEqual(JSON.parse(json), {
    format: 'inclinocal-coefficients', version: 1, model: 'M2', parameters: { k1: 1.005962 },
    created: '2026-12-21T08:00:00.000Z', instruments: { inclinometer: 'SST-460 #17' },
  });
  assert.ok(json.endsWith('}\n'));
  assert.equal(coefficientJson(report, 'M3', {}), null);
  assert.equal(coefficientJson(report, 'M4', {}), null);
});
