// @ts-check
// Downloads: residual table as CSV, coefficient set as JSON; the print report.

export function download(name, mime, text) {
  const url = URL.createObjectURL(new Blob([text], { type: mime }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(url); a.remove(); }, 0);
}

function csvCell(v) {
  if (v === null || v === undefined) return '';
  // Numbers to 12 significant digits: the binary noise of a computed value (a difference
  // 2.5140000000000002) is gone, far below any angle or coordinate the report shows.
  const s = typeof v === 'number' ? String(Number(v.toPrecision(12))) : String(v);
  // Quote, and neutralise spreadsheet formulas from pose ids.
  const safe = /^[=+\-@\t\r]/.test(s) && typeof v !== 'number' ? `'${s}` : s;
  return /[",\n\r]/.test(safe) ? `"${safe.replace(/"/g, '""')}"` : safe;
}

/** The residual table of one model as CSV (degrees), from a ReportView (view.js). */
export function residualCsv(view, modelId) {
  const { report } = view;
  const m = report.models.find((x) => x.id === modelId) ?? report.models[0];
  if (!m) return '';
  const head = ['pose', 'used', 'reading_roll_deg', 'corrected_roll_deg', 'reference_roll_deg', 'difference_roll_deg', 'loo_difference_roll_deg',
    'reading_pitch_deg', 'corrected_pitch_deg', 'reference_pitch_deg', 'difference_pitch_deg', 'loo_difference_pitch_deg', 'reference_azimuth_deg'];
  const lines = [`# model ${m.id}: ${m.name}; tolerance ${report.tolerance_deg} deg; difference = reference - corrected`, head.join(',')];
  view.poses(0, view.count).forEach((p, i) => {
    const c = view.pair('corrected', m.id, i);
    const r = view.pair('residual', m.id, i);
    const l = view.pair('loo_residual', m.id, i);
    lines.push([p.id, p.used, p.reading?.roll_deg, c?.roll_deg, p.reference?.roll_deg, r?.roll_deg, l?.roll_deg,
      p.reading?.pitch_deg, c?.pitch_deg, p.reference?.pitch_deg, r?.pitch_deg, l?.pitch_deg, p.reference?.azimuth_deg].map(csvCell).join(','));
  });
  return lines.join('\n') + '\n';
}

/** The coefficient-set file of one model with date and instrument ids. */
export function coefficientJson(report, modelId, instruments, now = new Date()) {
  const m = report.models.find((x) => x.id === modelId && x.ok);
  if (!m?.coefficient_set) return null;
  return JSON.stringify({ ...m.coefficient_set, created: now.toISOString(), instruments }, null, 2) + '\n';
}
