// The run's saved progress read back field by field (www/run-state.js): the issue's
// damaged states (`samples: "x"`, `prisms.a: "abc"`, `directions: "xyzw"`) keep the rest
// and name what was dropped; a whole state passes unchanged.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { checkRun } from '../../www/run-state.js';

const whole = {
  settings: { protocol: 'geocom', baud: 9600, parity: 'none', terminator: '\r\n', timeout_s: 8, attempts: 3, atr: true, coordinates: false, repeat: true, repeats: 3 },
  directions: [[0.1, 1.5], [0.2, 1.5], [0.3, 1.6], [0.4, 1.6]],
  partial: { pose: 2, prisms: { a: [1, 2, 3], b: [4, 5, 6] }, samples: [[0.1, 0.2]], from: 12.5, polar: { a: [0.1, 1.5] }, repeatsFirst: { a: 25.1 }, repeats: { a: [25.1, 25.1002] } },
  transaction: 412,
  poses: 12,
};

test('a whole run state passes unchanged', () => {
  const { run, dropped } = checkRun(structuredClone(whole));
  assert.deepEqual(dropped, []);
  assert.deepEqual(run, whole);
});

test('wrong types are dropped one by one and named; the rest is kept', () => {
  const bad = structuredClone(whole);
  bad.partial.samples = 'x';
  bad.partial.prisms.a = 'abc';
  bad.directions = 'xyzw';
  bad.settings.attempts = 'many';
  bad.transaction = -3;
  const { run, dropped } = checkRun(bad);
  assert.deepEqual(dropped.sort(), ['directions', 'partial.prisms.a', 'partial.samples', 'settings.attempts', 'transaction']);
  assert.deepEqual(run.partial.prisms, { b: [4, 5, 6] }, 'prism b kept, a to be measured again');
  assert.deepEqual(run.partial.samples, []);
  assert.equal(run.directions, null, 'pose 1 directions gone: later poses are aimed by hand');
  assert.equal(run.settings.attempts, undefined);
  assert.equal(run.settings.baud, 9600);
  assert.equal(run.transaction, 0);
});

test('states that are not objects, or a partial pose without a number, start clean', () => {
  for (const raw of [42, 'run', [1, 2]]) assert.deepEqual(checkRun(raw).dropped, ['run']);
  const { run, dropped } = checkRun({ partial: { pose: 'one', prisms: {} }, directions: [[NaN, 1], [0, 1], [0, 1]] });
  assert.equal(run.partial, null);
  assert.deepEqual(dropped, ['directions', 'partial']);
  assert.deepEqual(checkRun(null), { run: { settings: null, directions: null, partial: null, transaction: 0 }, dropped: [] });
});
