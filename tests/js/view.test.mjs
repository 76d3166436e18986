// view.js under node: a ReportView reads the same poses and numbers from a whole report
// (plainSource), from what a worker posts (postedSource) and says which rows it holds.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { ReportView, postedSource, POSE_COLUMNS, MODEL_COLUMNS } from '../../www/view.js';
import { plainSource } from './plain-source.mjs';

const poses = [
  { id: 'P1', used: true, reading: { roll_deg: 1, pitch_deg: 2 }, reference: { roll_deg: 1.1, pitch_deg: 2.2, azimuth_deg: null } },
  { id: 'P2', used: false, reading: null, reference: { roll_deg: -1, pitch_deg: 0, azimuth_deg: 30 } },
  { id: 'P3', used: true, reading: { roll_deg: 3, pitch_deg: -4 }, reference: null },
];
const report = {
  pose_count: 3, poses,
  models: [
    { id: 'M2', ok: true, corrected: [{ roll_deg: 1.09, pitch_deg: 2.21 }, null, { roll_deg: 3.1, pitch_deg: -4.1 }], residuals: [{ roll_deg: 0.01, pitch_deg: -0.01 }, null, null], loo_residuals: [null, null, null] },
    { id: 'M3', ok: false, corrected: [], residuals: [], loo_residuals: [] },
  ],
};
const nan = (xs) => xs.map((x) => (Number.isNaN(x) ? 'NaN' : x));

test('a whole report: columns NaN where none, pairs null where none, an unfitted model has none', () => {
  const view = new ReportView(report, plainSource(report));
  assert.equal(view.count, 3);
  assert.deepEqual(nan([...view.column('reading_roll_deg')]), [1, 'NaN', 3]);
  assert.deepEqual(nan([...view.column('reference_azimuth_deg')]), ['NaN', 30, 'NaN']);
  assert.deepEqual([...view.column('used')], [1, 0, 1]);
  assert.deepEqual(view.pair('corrected', 'M2', 2), { roll_deg: 3.1, pitch_deg: -4.1 });
  assert.equal(view.pair('corrected', 'M2', 1), null);
  assert.equal(view.pair('residual', 'M3', 0), null);
  assert.deepEqual(view.poses(1, 10).map((p) => p.id), ['P2', 'P3']);
  assert.equal(view.has(0, 3), true);
  // A column is asked of the source once per view.
  assert.equal(view.column('used'), view.column('used'));
});

test('what a worker posts: the same numbers; rows outside the posted pages are missing, and said so', () => {
  const whole = plainSource(report);
  const columns = Object.fromEntries([
    ...POSE_COLUMNS.map((w) => [w, whole.column(w)]),
    ...report.models.flatMap((m) => MODEL_COLUMNS.map((w) => [`${m.id}:${w}`, whole.column(w, m.id)])),
  ]);
  const view = new ReportView(report, postedSource(columns, [[1, poses.slice(1, 2)]]));
  assert.deepEqual(nan([...view.column('residual_pitch_deg', 'M2')]), [-0.01, 'NaN', 'NaN']);
  assert.deepEqual(view.pair('corrected', 'M2', 0), { roll_deg: 1.09, pitch_deg: 2.21 });
  assert.equal(view.has(1, 2), true);
  assert.equal(view.has(0, 2), false);
  assert.equal(view.has(2, 3), false);
  assert.deepEqual(view.poses(1, 2).map((p) => p.id), ['P2']);
  assert.deepEqual(view.poses(0, 3), []);
  // A column the worker did not send: NaN for every pose, not a throw.
  assert.deepEqual(nan([...view.column('corrected_roll_deg', 'M4')]), ['NaN', 'NaN', 'NaN']);
});
