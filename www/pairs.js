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

/** All values (`key`) of a per-pose pair list as numbers, NaN where none: the column
 * itself for the columns layout (no copy), otherwise a new Float64Array of `n`. */
export function columnOf(col, key, n) {
  if (col && !Array.isArray(col)) return col[key];
  const out = new Float64Array(n).fill(NaN);
  if (col) for (let i = 0; i < n; i += 1) { const v = col[i]?.[key]; if (typeof v === 'number') out[i] = v; }
  return out;
}
