// English and Chinese (zh-CN). Static labels carry data-i18n keys (English is read from
// the page itself); dynamic texts use t(); messages from the core are translated by
// code (messages.zh.js), falling back to English for anything not listed. The
// Chinese texts (zh.js) are loaded when first needed: `useLang`.
/** zh.js once loaded: `{ ZH, translateMessage }`. */
let zh = null;
const EN_DYNAMIC = {
  as_set: 'as the coefficient set says', coef_reads_as: 'the readings are now read as the set was fitted',
  plot_roll: 'α roll', plot_pitch: 'β pitch', plot_fit_title: 'reading vs reference', plot_residuals: 'residual per pose', plot_pose: 'pose', download_svg: 'Download SVG',
  extras_failed: 'Links and exports could not be loaded (offline, and never cached?)', part_failed: 'This part of the page could not be loaded (offline, and never cached?)',
  large_text_mchars: 'million characters', large_text_lines: 'lines', large_text_pasted: 'pasted text', large_text_saved: 'saved text',
  large_text_kept: 'kept out of this box (too large to show here) and used as it is; Clear inputs, an example or another file replaces it',
  input_points: 'points', input_readings: 'readings', input_references: 'references', input_options: 'options', input_dataset: 'dataset', input_coefficients: 'coefficients', input_link: 'link', input_simulator: 'simulator',
  where_pose: 'pose', where_field: 'field', four_vs_three: '4 vs 3', rigid: 'rigid',
  'label_paper-table2': "The paper's Table 2 (reference angles and readings as printed)", label_synthetic: 'Synthetic reflector data made by the built-in generator (not measured)', simulated_label: 'Simulated data, not measured',
  no_problems: 'No problems found.', recommended: 'Recommended', shown_model: 'Shown', suggestion: 'Suggestion', show_model: 'Show', download_model: 'Download', download_model_after: 'coefficients (JSON)', none_fitted: 'No model could be fitted.', pass: 'pass', fail: 'fail', no_verdict: 'no verdict', not_valid: 'not valid', not_fitted: 'not fitted',
  col_model: 'Model', col_rms: 'RMS', col_max: 'max |·|', col_loo_rms: 'LOO RMS', col_loo_max: 'LOO max', caution_loo_short: 'leave-one-out beyond the tolerance', col_verdict: 'verdict', col_caution: 'caution', caution: 'caution',
  col_gof: 'goodness of fit', col_flags: 'flags', reading: 'reading', corrected: 'corrected', reference: 'reference', difference: 'difference', loo_diff: 'LOO diff.', use: 'use',
  roll: 'α roll (滚转角, about target X)', pitch: 'β pitch (俯仰角, about target Y)', status: 'status', used: 'used', excluded: 'excluded', against_tol: 'against tolerance',
  leave_one_out: 'leave-one-out', page_rows: 'rows', prev: 'previous', next: 'next', link_copied: 'Link copied', link_chars: 'characters', link_failed: 'Could not make a link',
  link_loaded_only: 'Loaded from the link.', link_loaded: 'Loaded from the link. Your previous local work is kept: Undo brings it back.', link_refused: 'Link refused', restored: 'Restored your last work (autosave).', typed_kept: 'Kept what you typed while the page was loading. Your earlier work in this tab: Undo brings it back.',
  model_M0: 'Mean offset (the paper\'s existing method)', model_M1: 'Error matrix δ (eqs. 9–12)', model_M2: 'Per-axis linear (eq. 13, the paper\'s model)',
  model_M3: 'Coupled affine K·[α′, β′] + b', model_M4: 'Mounting rotation Q (Wahba, exact)',
  grouping_by_id: 'grouped by point id', grouping_by_order: 'grouped by order', preview_points: 'points read', preview_poses: 'poses', preview_format: 'format', preview_columns: 'columns',
  preview_readings: 'reading lines', preview_reading_poses: 'poses after averaging', preview_separator: 'separator', preview_header: 'header', unit: 'unit',
  verify_pass: 'This coefficient set passes the tolerance on these poses', verify_fail: 'This coefficient set fails the tolerance on these poses',
  apply_id: 'id', apply_reading: 'reading α′, β′ (°)', apply_corrected: 'corrected α, β (°)', loading_whole: 'Loading the rest of the calculator (reflector points, verify, apply, simulator)…', loading_whole_failed: 'The rest of the calculator (reflector points, verify, apply, simulator) could not be loaded (offline, and never cached?)',
  log_samples: 'samples',
  live_record: 'Record pose', live_unsupported: 'This browser has no Web Serial (Chrome and Edge on a computer, and recent Chrome on Android, have it; Firefox and Safari do not): open or paste the sensor\'s log instead.',
  live_insecure: 'The live connection needs the page over https (or opened on this computer): this page came over plain http, so the browser gives it no Web Serial and no offline use. Open it from an https:// address or use the offline file; or open or paste the sensor\'s log.',
  live_supported: 'Choose the port the sensor\'s USB adapter is on; nothing leaves this computer.',
  offthread_running: 'Reading the large input in the background…', offthread_failed: 'The background computation failed',
  print_rows: 'The first {shown} of {total} poses are printed; the CSV export holds them all.', no_coefficients: 'no coefficient set: load a file, paste one, or use the last fit',
  coef_loaded: 'Coefficient set loaded', coef_invalid: 'The coefficient set is not valid JSON',
  line_n: 'line {n}', list_sep: ', ', colon: ': ', angle_roll: 'roll', angle_pitch: 'pitch',
  test_studentized: 'externally studentized residual', test_loo_ratio: 'leave-one-out residual over the others\' RMS',
  tolerance_short: 'tolerance', print_verdict_model: 'model', flagged_1: '1 pose flagged', flagged_n: '{n} poses flagged', problems_1: '1 problem', problems_n: '{n} problems',
  job_site: 'Site / job', job_survey_date: 'Survey date', job_inclinometer: 'Inclinometer', job_total_station: 'Total station', job_target: 'Target', job_operator: 'Operator', job_notes: 'Notes',
  print_data: '{poses} poses ({used} used; {reflectors} from reflectors, {angles} from reference angles), {frame}, tolerance {tolerance}°, readings in {reading_unit} ({reading_columns}), reference angles in {reference_unit}',
  frame_name_three_point: 'three-point frame (a, b, c)', frame_name_four_point: 'four-point plane (a, b, c, d)',
  model_why_chosen: 'chosen by the user', model_why_paper: 'shown by default', model_why_recommended: 'recommended: M2 could not be fitted',
  line_not_in_box: 'that text is kept out of its box (too large to show), so the line cannot be selected',
  link_file_only: 'This offline file cannot make a link others can open (file://): enter the served page\'s address below, then Copy link again',
  recent_failed: 'That data set could not be opened', recent_opened: 'Recent work opened (Undo brings back what was there)', untitled: 'untitled',
  recent_lines: 'lines', recent_this_tab: 'this tab',
  storage_full: 'The browser storage is full: your latest change is not saved (the last complete save is kept). Download the coefficients or copy a link to keep it, or close other tabs of this page.',
  storage_evicted: 'Another tab removed this tab\'s saved work to make room: it was saved again.',
  restored_damaged: 'Restored your last work, but part of the save was damaged and is lost:', save_damaged: 'Your last save in this tab was damaged and could not be restored: the example is shown.',
  piece_settings: 'the settings', piece_points: 'the reflector points', piece_readings: 'the inclinometer readings', piece_references: 'the reference angles', piece_apply_text: 'the readings to correct',
  storage_unavailable: 'The browser storage is not available (private mode?): work is not saved.',
  storage_too_large: 'This data set is too large for the browser\'s storage: it is not autosaved; keep the file it came from.',
  storage_trimmed: 'The browser storage was full: the oldest recent data sets were removed to save this one.',
  sample_stats: 'samples', all_poses: 'all poses', print_summary: 'Data', undo_done: 'Undone', cleared: 'Cleared (Undo brings it back)', encoding_guessed: '{file} is not UTF-8: read as {encoding}.', encoding_other: 'Read as {encoding} instead', restored_repaired: 'Set right while restoring:', link_not_made: 'No link made, it would not open as it is', example_replaced: 'Your data replaced the example: its other boxes were cleared (Undo brings the example back).', example_loaded: 'Example loaded (Undo brings back what was there)',
};
const EN_STATIC = {};
let lang = 'en';
export function currentLang() {
  return lang;
}
/** Dynamic text by key. */
export function t(key) {
  return (lang === 'zh-CN' ? zh?.ZH[key] : undefined) ?? EN_DYNAMIC[key] ?? EN_STATIC[key] ?? key;
}
/** A message (`{ code, params, message }`, from the core or the page) in the current
 * language; a plain string as it is. */
export function msg(m) {
  if (m === null || typeof m !== 'object') return String(m ?? '');
  return lang === 'zh-CN' && zh ? zh.translateMessage(m) : String(m.message ?? '');
}
/** A term of the core's (a column, unit, separator or format name) in the current language. */
export function term(text) {
  return lang === 'zh-CN' && zh ? zh.translateTerm(text) : String(text ?? '');
}
/**
 * Sets the page language and remembers it, loading the Chinese texts first when they
 * are asked for. Resolves to the language set: English if they could not be loaded
 * (offline before they were ever cached).
 */
export async function useLang(value) {
  if (value === 'zh-CN' && !zh) {
    try {
      zh = await import('./zh.js');
    } catch {
      // Shown in English for now; the choice itself is kept for the next visit.
      setLang('en', false);
      return lang;
    }
  }
  setLang(value, true);
  return lang;
}
/** The static texts (`data-i18n`) under `root` in the current language: the page's at a
 * language change, or elements added later (the glossary), which must not put back the
 * static texts of elements the page has since written (the export button's model). */
export function translate(root) {
  for (const el of root.querySelectorAll('[data-i18n]')) {
    const key = el.dataset.i18n;
    if (!(key in EN_STATIC)) EN_STATIC[key] = el.textContent;
    const text = lang === 'zh-CN' ? (zh?.ZH[key] ?? EN_STATIC[key]) : EN_STATIC[key];
    // Unchanged text is left alone (no style or layout work for English at start-up).
    if (el.textContent !== text) el.textContent = text;
  }
}
/** Sets the page language (the Chinese texts must be loaded: see `useLang`). */
function setLang(value, remember) {
  lang = value === 'zh-CN' && zh ? 'zh-CN' : 'en';
  document.documentElement.lang = lang;
  translate(document);
  // Accessible names: data-i18n-aria keys, English read from the page like the texts.
  for (const el of document.querySelectorAll('[data-i18n-aria]')) {
    const key = el.dataset.i18nAria;
    if (!(key in EN_STATIC)) EN_STATIC[key] = el.getAttribute('aria-label');
    const text = lang === 'zh-CN' ? (zh?.ZH[key] ?? EN_STATIC[key]) : EN_STATIC[key];
    if (el.getAttribute('aria-label') !== text) el.setAttribute('aria-label', text);
  }
  if (remember) try { localStorage.setItem('inclinocal.lang', lang); } catch { /* private mode */ }
}
export function rememberedLang() {
  try { return localStorage.getItem('inclinocal.lang'); } catch { return null; }
}
