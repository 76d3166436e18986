// Per-pose (roll, pitch) values of a model report: an array of `{ roll_deg, pitch_deg }`
// or null (the JS API's shape), or, as the page asks `calibrateText` for with
// `layout: 'columns'`, `{ roll_deg: Float64Array, pitch_deg: Float64Array }` with NaN
// where a pose has none (no per-pose objects to build and collect on every edit).

/** The pair of pose `i`, or null. */
export function pairAt(col, i) {
  if (Array.isArray(col)) return col[i] ?? null;
  const r = col.roll_deg[i];
  const p = col.pitch_deg[i];
  return Number.isNaN(r) && Number.isNaN(p) ? null : { roll_deg: r, pitch_deg: p };
}

/** One value (`key` 'roll_deg' or 'pitch_deg') of pose `i`, or null. */
export function valueAt(col, i, key) {
  if (Array.isArray(col)) return col[i]?.[key] ?? null;
  const v = col[key][i];
  return Number.isNaN(v) ? null : v;
}
