// The run's saved progress (localStorage `inclinocal.run`), checked field by field when it
// is read back: a field of the wrong type or out of range is dropped (its default used)
// and named, so a damaged save never leaves Measure disabled or a press silently doing
// nothing. Pure: tested under node (tests/js/run-state.test.mjs).

const LETTERS = ['a', 'b', 'c', 'd'];
const finite = (v) => typeof v === 'number' && Number.isFinite(v);
const point = (v, n) => Array.isArray(v) && v.length === n && v.every(finite);
const intIn = (v, lo, hi) => Number.isInteger(v) && v >= lo && v <= hi;

/** Per letter, the values that pass `ok`; the letters dropped are named in `bad`. */
function byLetter(v, ok, name, bad) {
  if (v === undefined || v === null) return undefined;
  if (typeof v !== 'object' || Array.isArray(v)) { bad.push(name); return undefined; }
  const out = {};
  for (const [k, x] of Object.entries(v)) {
    if (LETTERS.includes(k) && ok(x)) out[k] = x;
    else bad.push(`${name}.${k}`);
  }
  return out;
}

/** The settings: each one of its kind, else left out (the panel's default is used). */
function settings(v, bad) {
  if (v === undefined || v === null) return null;
  if (typeof v !== 'object' || Array.isArray(v)) { bad.push('settings'); return null; }
  const rules = {
    protocol: (x) => ['geocom', 'gsi_online', 'typed'].includes(x),
    baud: (x) => intIn(x, 300, 1_000_000),
    parity: (x) => ['none', 'even', 'odd'].includes(x),
    terminator: (x) => ['\r\n', '\r', '\n'].includes(x),
    timeout_s: (x) => finite(x) && x > 0 && x <= 600,
    attempts: (x) => intIn(x, 1, 10),
    repeats: (x) => intIn(x, 1, 10),
    atr: (x) => typeof x === 'boolean',
    coordinates: (x) => typeof x === 'boolean',
    repeat: (x) => typeof x === 'boolean',
  };
  const out = {};
  for (const [k, x] of Object.entries(v)) {
    if (rules[k]?.(x)) out[k] = x;
    else bad.push(`settings.${k}`);
  }
  return out;
}

/**
 * The run state `raw` (as parsed from storage, any value) checked: `{ run, dropped }`, the
 * run with only well-formed fields and the names of those dropped.
 */
export function checkRun(raw) {
  const bad = [];
  const run = { settings: null, directions: null, partial: null, transaction: 0 };
  if (raw === null || raw === undefined) return { run, dropped: bad };
  if (typeof raw !== 'object' || Array.isArray(raw)) return { run, dropped: ['run'] };
  run.settings = settings(raw.settings, bad);
  if (raw.transaction !== undefined) {
    if (intIn(raw.transaction, 0, 65_535)) run.transaction = raw.transaction;
    else bad.push('transaction');
  }
  if (raw.poses !== undefined && raw.poses !== null) {
    if (intIn(raw.poses, 3, 10_000)) run.poses = raw.poses;
    else bad.push('poses');
  }
  if (raw.directions !== undefined && raw.directions !== null) {
    const d = raw.directions;
    if (Array.isArray(d) && (d.length === 3 || d.length === 4) && d.every((x) => point(x, 2))) run.directions = d;
    else bad.push('directions');
  }
  const p = raw.partial;
  if (p !== undefined && p !== null) {
    if (typeof p !== 'object' || Array.isArray(p) || !intIn(p.pose, 1, 10_000)) {
      bad.push('partial');
    } else {
      const part = { pose: p.pose, prisms: byLetter(p.prisms, (x) => point(x, 3), 'partial.prisms', bad) ?? {}, samples: [], from: null };
      if (Array.isArray(p.samples)) {
        part.samples = p.samples.filter((x) => point(x, 2));
        if (part.samples.length !== p.samples.length) bad.push('partial.samples');
      } else if (p.samples !== undefined) {
        bad.push('partial.samples');
      }
      if (finite(p.from)) part.from = p.from;
      else if (p.from !== undefined && p.from !== null) bad.push('partial.from');
      const polar = byLetter(p.polar, (x) => point(x, 2), 'partial.polar', bad);
      if (polar) part.polar = polar;
      const first = byLetter(p.repeatsFirst, finite, 'partial.repeatsFirst', bad);
      if (first) part.repeatsFirst = first;
      const repeats = byLetter(p.repeats, (x) => Array.isArray(x) && x.every(finite), 'partial.repeats', bad);
      if (repeats) part.repeats = repeats;
      run.partial = part;
    }
  }
  return { run, dropped: bad };
}
