// A test source for view.js: a whole report as the JS API's `calibrateText` gives it
// (the page reads the core's Workbench or a worker's answer, never this shape).
/** A whole report as the JS API's `calibrateText` gives it (every pose, per-pose lists of
 * `{ roll_deg, pitch_deg }` or null) as a source. */
export function plainSource(report) {
  const lists = { corrected: 'corrected', residual: 'residuals', loo_residual: 'loo_residuals' };
  const get = {
    reading_roll_deg: (p) => p.reading?.roll_deg, reading_pitch_deg: (p) => p.reading?.pitch_deg,
    reference_roll_deg: (p) => p.reference?.roll_deg, reference_pitch_deg: (p) => p.reference?.pitch_deg,
    reference_azimuth_deg: (p) => p.reference?.azimuth_deg, used: (p) => (p.used ? 1 : 0),
  };
  const numbers = (values) => Float64Array.from(values, (v) => (typeof v === 'number' ? v : NaN));
  return {
    poses: (start, end) => report.poses.slice(start, end),
    column(what, model) {
      if (!model) return get[what] ? numbers(report.poses.map(get[what])) : undefined;
      const m = report.models.find((x) => x.id === model);
      const [, kind, angle] = /^(corrected|residual|loo_residual)_(roll_deg|pitch_deg)$/.exec(what) ?? [];
      return m && kind ? numbers(m[lists[kind]].map((pair) => pair?.[angle])) : undefined;
    },
  };
}
