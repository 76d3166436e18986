// @ts-check
// What the page reads of a fit or verify report: the summary (`report`: everything but the
// per-pose lists, `report.pose_count` poses) and the per-pose values on demand from its
// source, the core's Workbench (`poses(start, end)`, `column(what, model)`) or what a
// worker sent of its own (`postedSource`).

/** The per-pose numbers `column` gives without a model. */
export const POSE_COLUMNS = ['reading_roll_deg', 'reading_pitch_deg', 'reference_roll_deg', 'reference_pitch_deg', 'reference_azimuth_deg', 'used'];
/** And with a model id. */
export const MODEL_COLUMNS = ['corrected', 'residual', 'loo_residual'].flatMap((k) => [`${k}_roll_deg`, `${k}_pitch_deg`]);

/**
 * @typedef {import('./pkg-core/inclinocal.js').PoseColumn | import('./pkg-core/inclinocal.js').ModelColumn} Column
 * @typedef {import('./pkg-core/inclinocal.js').ModelId} ModelId
 * @typedef {{ poses(start: number, end: number): import('./pkg-core/inclinocal.js').PoseReport[], column(what: Column, model?: ModelId): Float64Array | undefined, has?(start: number, end: number): boolean }} PoseSource
 */

export class ReportView {
  /** @param {import('./pkg-core/inclinocal.js').Report} report the summary  @param {PoseSource} source */
  constructor(report, source) {
    this.report = report;
    this.source = source;
    /** @type {Map<string, Float64Array>} */
    this.columns = new Map();
  }

  /** Number of poses. */
  get count() {
    return this.report.pose_count;
  }

  /** Whether the source holds the pose records `start` to `end` (a worker's answer holds
   * the rows the tables showed when it was asked). */
  has(start, end) {
    return this.source.has ? this.source.has(start, Math.min(end, this.count)) : true;
  }

  /** The pose records `start` to `end` (fewer past the end). */
  poses(start, end) {
    return this.source.poses(start, Math.min(end, this.count));
  }

  /** One number per pose (NaN where none; see POSE_COLUMNS and MODEL_COLUMNS), fetched
   * once per view.
   * @param {Column} what  @param {ModelId} [model] */
  column(what, model) {
    const key = model ? `${model}:${what}` : what;
    let col = this.columns.get(key);
    if (!col) {
      col = this.source.column(what, model) ?? new Float64Array(this.count).fill(NaN);
      this.columns.set(key, col);
    }
    return col;
  }

  /** Pose `i`'s `{ roll_deg, pitch_deg }` of `kind` under `model`, or null.
   * @param {'corrected' | 'residual' | 'loo_residual'} kind  @param {ModelId} model  @param {number} i */
  pair(kind, model, i) {
    const r = this.column(`${kind}_roll_deg`, model)[i];
    const p = this.column(`${kind}_pitch_deg`, model)[i];
    // (A model that was not fitted has empty columns: undefined, as NaN.)
    const none = (v) => v === undefined || Number.isNaN(v);
    return none(r) && none(p) ? null : { roll_deg: r ?? NaN, pitch_deg: p ?? NaN };
  }
}

/** The columns a worker computed and the pose rows it was asked for
 * (`rows: [[start, records], …]`), as a source. */
export function postedSource(columns, rows) {
  const find = (start, end) => rows.find(([s, list]) => s <= start && end <= s + list.length);
  return {
    has: (start, end) => end <= start || Boolean(find(start, end)),
    poses(start, end) {
      const hit = find(start, end);
      return hit ? hit[1].slice(start - hit[0], end - hit[0]) : [];
    },
    column: (what, model) => columns[model ? `${model}:${what}` : what],
  };
}
