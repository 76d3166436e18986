// Per-pose (roll, pitch) values of a model report: an array of `{ roll_deg, pitch_deg }`
// or null (the JS API's shape), or, as the page asks `calibrateText` for with
// `layout: 'columns'`, `{ roll_deg: Float64Array, pitch_deg: Float64Array }` with NaN
// where a pose has none (no per-pose objects to build and collect on every edit). With
// that layout the report's poses are a list built on demand and `pose_columns` holds
// what the plots need of every pose.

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

const POSE_COLUMNS = ['reading_roll_deg', 'reading_pitch_deg', 'reference_roll_deg', 'reference_pitch_deg', 'reference_azimuth_deg', 'used'];

/** The report's per-pose numbers for plots: `report.pose_columns` when the core sent
 * them, otherwise the same Float64Arrays built from `report.poses` (NaN where none,
 * `used` 1 or 0). */
export function poseColumns(report) {
  if (report.pose_columns) return report.pose_columns;
  const n = report.poses.length;
  const out = Object.fromEntries(POSE_COLUMNS.map((k) => [k, new Float64Array(n).fill(NaN)]));
  report.poses.forEach((p, i) => {
    const put = (k, v) => { if (typeof v === 'number') out[k][i] = v; };
    put('reading_roll_deg', p.reading?.roll_deg);
    put('reading_pitch_deg', p.reading?.pitch_deg);
    put('reference_roll_deg', p.reference?.roll_deg);
    put('reference_pitch_deg', p.reference?.pitch_deg);
    put('reference_azimuth_deg', p.reference?.azimuth_deg);
    out.used[i] = p.used ? 1 : 0;
  });
  return out;
}
