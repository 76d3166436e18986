// Renders a report (from the wasm core) into the page. Long tables are paged.
import { el, clear, num, fillTable } from './dom.js';
import { t, msg, term } from './i18n.js';

export const PAGE_ROWS = 100;

/** "line 31" in the current language ("第 31 行"). */
export function lineText(line) {
  return t('line_n').replace('{n}', line);
}

/** Where a problem is, as text parts: input, line, pose, field. */
function whereParts(p) {
  const where = [];
  if (p.input) where.push(t(`input_${p.input}`));
  if (p.line) where.push(lineText(p.line));
  if (p.pose) where.push(`${t('where_pose')} ${p.pose}`);
  if (p.field) where.push(`${t('where_field')} ${term(p.field)}`);
  return where;
}

export function describeProblem(p) {
  const where = whereParts(p);
  return (where.length ? where.join(t('list_sep')) + t('colon') : '') + msg(p);
}

/** A problem as a list item; its line, when it is in a text box, is a button that selects
 * that line (`goTo(input, line)`). */
function problemItem(p, goTo) {
  const li = el('li', { class: 'problem' });
  const where = whereParts(p);
  if (p.line && goTo && ['points', 'readings', 'references'].includes(p.input)) {
    const k = where.indexOf(lineText(p.line));
    const link = el('button', { type: 'button', class: 'line-link', 'data-input': p.input, 'data-line': p.line, text: where[k], onclick: () => goTo(p.input, p.line) });
    li.append(where.slice(0, k).map((w) => w + t('list_sep')).join(''), link, where.slice(k + 1).map((w) => t('list_sep') + w).join(''), t('colon') + msg(p));
  } else {
    li.textContent = describeProblem(p);
  }
  return li;
}

export function renderProblems(ul, problems, goTo) {
  clear(ul);
  if (!problems.length) {
    ul.append(el('li', { class: 'ok', text: t('no_problems') }));
    return;
  }
  const shown = problems.slice(0, 500);
  for (const p of shown) ul.append(problemItem(p, goTo));
  if (problems.length > shown.length) ul.append(el('li', { class: 'problem', text: `… +${problems.length - shown.length}` }));
}

function pair(stat) {
  return stat ? [num(stat.roll_deg), num(stat.pitch_deg)] : ['–', '–'];
}

function verdict(ok) {
  return { text: t(ok ? 'pass' : 'fail'), class: ok ? 'pass' : 'fail' };
}

export function modelName(m) {
  return t(`model_${m.id}`);
}

/** The class of a model's verdict: pass, fail, or a fit the target cannot have. */
export function verdictClass(m) {
  if (m?.implausible || m?.insufficient) return 'fail implausible';
  return m?.pass ? 'pass' : 'fail';
}

/** One accuracy statement for the model shown: what its corrected readings achieve (95 %)
 * against the tolerance, in pass/fail colour (a fit the target cannot have says so and
 * why); one sentence reconciling the residuals' noise with the settings'; and the
 * reference's measurability only when it adds something: in red only when neither the
 * settings nor the residuals can show the tolerance, with what would. */
export function renderAccuracy(p, report, shown) {
  clear(p);
  const a = report.accuracy;
  const m = report.models.find((x) => x.id === shown && x.ok);
  const lines = [];
  if (m?.verdict) lines.push({ text: msg(m.verdict), class: verdictClass(m) });
  // A valid model that passes where this one fails: what it found, before any "more poses".
  if (m?.better) lines.push({ text: msg(m.better), class: 'advice better' });
  for (const c of m?.cautions ?? []) lines.push({ text: `⚠ ${msg(c)}`, class: 'caution' });
  // As you go: shown, or how many more poses (and where) would show it.
  const more = m?.more_poses;
  if (more) {
    const tilts = more.tilts_deg.slice(0, 24).map((x) => `${x.roll_deg.toFixed(1)}/${x.pitch_deg.toFixed(1)}`).join(' · ');
    const rest = more.tilts_deg.length > 24 ? ' …' : '';
    lines.push({ text: tilts ? `${msg(more.message)} (α/β °: ${tilts}${rest})` : msg(more.message), class: 'advice' });
  }
  if (m?.implausible) lines.push({ text: msg(m.implausible), class: 'fail' });
  if (m?.insufficient) lines.push({ text: msg(m.insufficient), class: 'fail' });
  if (m?.noise_check) lines.push({ text: msg(m.noise_check), class: 'advice' });
  const red = a.message.code === 'accuracy_not_measurable' || a.message.code === 'accuracy_needs_poses';
  // The settings' prediction is in the noise line; the report's line is added when it says
  // more: that the reference σ is unknown, or (in red) that nothing can show the tolerance.
  const says = red || a.message.code === 'accuracy_reference_unknown' || !m?.noise_check;
  if (says) lines.push({ text: msg(a.message), class: red ? 'fail' : 'advice' });
  // The random part per prism the run measured: whether this verdict uses it.
  if (a.random_part) lines.push({ text: msg(a.random_part), class: 'advice random-part' });
  p.className = 'note';
  for (const l of lines) p.append(el('span', { class: `verdict-line ${l.class}`, text: l.text }));
}

/** Why a pose was flagged: "pose 3 roll: studentized residual 4.2 > 3". */
export function flagReason(f) {
  return `${t('where_pose')} ${f.pose} ${t(`angle_${f.angle}`)}${t('colon')}${t(`test_${f.test}`)} ${f.statistic.toFixed(1)} > 3`;
}

/** The glossary entry of each comparison column (tap a heading to read it). */
const COLUMN_TERMS = ['models', 'p95', 'loo', 'studentized', null, null, 'loo', 'loo', 'gof'];

/** Opens the glossary at the entry of the comparison column tapped (once per table). */
function wireGlossary(table) {
  if (table.dataset.glossary) return;
  table.dataset.glossary = '1';
  table.addEventListener('click', (e) => {
    const th = e.target.closest?.('thead th');
    const term = th && COLUMN_TERMS[th.cellIndex];
    if (!term) return;
    const gl = document.getElementById('glossary');
    gl.dataset.want = term;
    // Opening fills it (main.js) and scrolls to the entry; if open already, scroll now.
    if (gl.open) document.getElementById(`gl-${term}`)?.scrollIntoView({ block: 'center' });
    gl.open = true;
  });
}

export function renderComparison(table, report) {
  wireGlossary(table);
  const head = [[
    t('col_model'), `${t('col_verdict')} (95 % ≤ ${report.tolerance_deg}°)`, t('col_caution'), t('col_flags'),
    // Roll and pitch in one cell each: the table fits its pane beside the inputs.
    `${t('col_rms')} α / β (°)`, `${t('col_max')} α / β`, `${t('col_loo_rms')} α / β`, `${t('col_loo_max')} α / β`, t('col_gof'),
  ]];
  const rows = report.models.map((m) => ({
    class: m.id === report.recommended ? 'recommended' : undefined,
    cells: [
      // The pass/fail beside the name too, shown on narrow screens where the table scrolls.
      { node: el('span', {}, [`${m.id} ${modelName(m)}`, el('span', { class: `narrow-verdict ${m.ok && m.pass ? 'pass' : 'fail'}`, text: ` ${m.ok ? (m.implausible ? t('not_valid') : m.insufficient ? t('no_verdict') : t(m.pass ? 'pass' : 'fail')) : t('not_fitted')}` })]) },
      m.ok ? (m.implausible ? { text: t('not_valid'), class: 'fail', title: msg(m.implausible) } : m.insufficient ? { text: t('no_verdict'), class: 'fail', title: msg(m.insufficient) } : verdict(m.pass)) : { text: t('not_fitted'), class: 'fail', title: m.notes.map(msg).join('; ') },
      m.cautions?.length ? { text: `⚠ ${t('caution')}`, class: 'caution', title: m.cautions.map(msg).join('; ') } : '–',
      { text: String(m.flags.length), title: m.flags.map(flagReason).join('; ') || undefined },
      ...[m.rms_deg, m.max_abs_deg, m.loo_rms_deg, m.loo_max_abs_deg].map((x) => pair(x).join(' / ')),
      { text: num(m.gof, 2), class: m.gof > 2 ? 'over' : undefined },
    ],
  }));
  fillTable(table, head, rows);
}

/** The recommendation beside the model shown: when another model predicts better, it
 * says so with a button that shows it (`onShow(id)`); nothing is switched silently. */
export function renderSuggestion(p, report, shown, onShow) {
  clear(p);
  if (!report.recommended) {
    p.textContent = report.recommendation ? msg(report.recommendation) : report.models.length ? t('none_fitted') : '';
    return;
  }
  if (report.recommended === shown) {
    p.textContent = `${t('recommended')}: ${report.recommended}. ${msg(report.recommendation)}`;
    return;
  }
  const show = el('button', { type: 'button', class: 'secondary', text: `${t('show_model')} ${report.recommended}` });
  show.addEventListener('click', () => onShow(report.recommended));
  p.append(`${t('shown_model')}: ${shown}. ${t('suggestion')}: ${msg(report.recommendation)} `, show);
}

function value(label, v, se, unit, digits, id, all) {
  const text = se === null || se === undefined ? `${num(v, digits)}${unit}` : `${num(v, digits)}${unit} ± ${num(se, digits)}`;
  const shown = [el('span', { class: 'pval', 'data-param': id, text })];
  if (all !== undefined && all !== null) shown.push(el('span', { class: 'allposes', 'data-all-param': id, text: ` (${t('all_poses')}: ${num(all, digits)}${unit})` }));
  return el('div', { class: 'param' }, [el('span', { class: 'pname', text: label }), el('span', {}, shown)]);
}

function matrix(title, rows, digits = 6) {
  const tbl = el('table', { class: 'matrix' });
  fillTable(tbl, [], rows.map((r) => ({ cells: r.map((v) => num(v, digits)) })));
  return el('div', { class: 'matrix-block' }, [el('div', { class: 'pname', text: title }), tbl]);
}

function paramBody(m) {
  const p = m.parameters;
  const q = m.parameters_all_poses ?? {};
  switch (m.id) {
    case 'M0':
      return [value('b₁', p.b1_deg, p.se_b1_deg, '°', 4, 'M0-b1', q.b1_deg), value('b₂', p.b2_deg, p.se_b2_deg, '°', 4, 'M0-b2', q.b2_deg)];
    case 'M1':
      return [
        value('δα', p.delta_alpha_deg, p.se_delta_alpha_deg, '°', 4, 'M1-da', q.delta_alpha_deg),
        value('δβ', p.delta_beta_deg, p.se_delta_beta_deg, '°', 4, 'M1-db', q.delta_beta_deg),
        matrix('δ, 误差补偿矩阵 (eq. 11)', p.delta),
        matrix('Ry(δβ)·Rx(δα) (eq. 10)', p.delta_exact),
      ];
    case 'M2':
      return [
        value('k₁', p.k1, p.se_k1, '', 6, 'M2-k1', q.k1),
        value('b₁', p.b1_deg, p.se_b1_deg, '°', 6, 'M2-b1', q.b1_deg),
        value('R² α', p.r2_roll, null, '', 6, 'M2-r2-roll', q.r2_roll),
        value('k₂', p.k2, p.se_k2, '', 6, 'M2-k2', q.k2),
        value('b₂', p.b2_deg, p.se_b2_deg, '°', 6, 'M2-b2', q.b2_deg),
        value('R² β', p.r2_pitch, null, '', 6, 'M2-r2-pitch', q.r2_pitch),
      ];
    case 'M3':
      return [
        matrix('K', p.K),
        value('b α', p.b_deg[0], p.se_b_deg[0], '°', 4, 'M3-b1', q.b_deg?.[0]),
        value('b β', p.b_deg[1], p.se_b_deg[1], '°', 4, 'M3-b2', q.b_deg?.[1]),
        value('ψ', p.psi_deg, null, '°', 4, 'M3-psi', q.psi_deg),
      ];
    case 'M4':
      return [
        value('δα (X)', p.delta_alpha_deg, p.se_delta_alpha_deg, '°', 4, 'M4-da', q.delta_alpha_deg),
        value('δβ (Y)', p.delta_beta_deg, p.se_delta_beta_deg, '°', 4, 'M4-db', q.delta_beta_deg),
        value('ψ (Z)', p.psi_deg, p.se_psi_deg, '°', 4, 'M4-psi', q.psi_deg),
      ];
    default:
      return [];
  }
}

export function renderParameters(div, report, shown) {
  clear(div);
  for (const m of report.models) {
    const body = m.ok && m.parameters ? paramBody(m) : [];
    const notes = [m.implausible, m.insufficient, ...m.notes].filter(Boolean).map((n) => el('p', { class: n === m.implausible || n === m.insufficient ? 'note fail' : 'note', text: msg(n) }));
    div.append(el('article', { class: m.id === shown ? 'card shown' : 'card', 'data-model': m.id }, [el('h3', { text: `${m.id}: ${modelName(m)}` }), ...body, ...notes]));
  }
}

/** Pager: "‹ 1–100 of 1000 ›". Returns the clamped page. */
export function renderPager(div, total, page, onPage) {
  clear(div);
  const pages = Math.max(1, Math.ceil(total / PAGE_ROWS));
  const p = Math.min(Math.max(0, page), pages - 1);
  if (pages <= 1) return p;
  const prev = el('button', { type: 'button', class: 'secondary', text: `‹ ${t('prev')}` });
  const next = el('button', { type: 'button', class: 'secondary', text: `${t('next')} ›` });
  prev.disabled = p === 0;
  next.disabled = p === pages - 1;
  prev.addEventListener('click', () => onPage(p - 1));
  next.addEventListener('click', () => onPage(p + 1));
  div.append(prev, el('span', { class: 'note', text: ` ${p * PAGE_ROWS + 1}–${Math.min(total, (p + 1) * PAGE_ROWS)} / ${total} ${t('page_rows')} ` }), next);
  return p;
}

/** The residual table of model `modelId`: page `page` of `perPage` rows of a ReportView. */
export function renderResiduals(table, view, modelId, page, onToggle, perPage = PAGE_ROWS) {
  const { report } = view;
  const m = report.models.find((x) => x.id === modelId) ?? report.models[0];
  if (!m) { clear(table); return; }
  const flagged = new Map(m.flags.map((f) => [`${f.index}:${f.angle}`, f]));
  const head = [
    [{ text: '#' }, { text: t('roll'), colspan: 5 }, { text: t('pitch'), colspan: 5 }, { text: t('use') }],
    ['', `${t('reading')} α′`, t('corrected'), `${t('reference')} α`, t('difference'), t('loo_diff'), `${t('reading')} β′`, t('corrected'), `${t('reference')} β`, t('difference'), t('loo_diff'), ''],
  ];
  const start = page * perPage;
  const rows = view.poses(start, start + perPage).map((p, k) => {
    const i = start + k;
    const c = view.pair('corrected', m.id, i);
    const r = view.pair('residual', m.id, i);
    const l = view.pair('loo_residual', m.id, i);
    const diffCell = (v, angle) => {
      const flag = flagged.get(`${i}:${angle}`);
      const over = v !== null && Math.abs(v) > report.tolerance_deg;
      return { text: num(v) + (flag ? ' ⚑' : ''), title: flag ? flagReason(flag) : undefined, class: [flag ? 'flag' : '', over ? 'over' : ''].join(' ').trim() || undefined };
    };
    const box = {
      checkbox: {
        pose: p.id, label: `${t('use')} ${p.id}`, checked: !p.excluded, disabled: !p.reading || !p.reference,
        onChange: (checked) => onToggle(p.id, !checked),
      },
    };
    return {
      class: p.used ? undefined : 'unused',
      cells: [
        p.id,
        num(p.reading?.roll_deg), num(c?.roll_deg), num(p.reference?.roll_deg), diffCell(r?.roll_deg ?? null, 'roll'), num(l?.roll_deg),
        num(p.reading?.pitch_deg), num(c?.pitch_deg), num(p.reference?.pitch_deg), diffCell(r?.pitch_deg ?? null, 'pitch'), num(l?.pitch_deg),
        box,
      ],
    };
  });
  const status = m.ok ? t(m.pass ? 'pass' : 'fail').toUpperCase() : t('not_fitted');
  const foot = [
    ['RMS', '', '', '', num(m.rms_deg?.roll_deg), num(m.loo_rms_deg?.roll_deg), '', '', '', num(m.rms_deg?.pitch_deg), num(m.loo_rms_deg?.pitch_deg), ''],
    [t('col_max'), '', '', '', num(m.max_abs_deg?.roll_deg), num(m.loo_max_abs_deg?.roll_deg), '', '', '', num(m.max_abs_deg?.pitch_deg), num(m.loo_max_abs_deg?.pitch_deg), ''],
    [{ text: `${m.id} ${t('against_tol')} ${report.tolerance_deg}°: ${status}`, colspan: 12, class: m.pass ? 'pass' : 'fail' }],
    // A statistic that disagrees with the verdict is a caution with its meaning.
    ...(m.cautions ?? []).map((c) => [{ text: `⚠ ${msg(c)}`, colspan: 12, class: 'caution' }]),
  ];
  fillTable(table, head, rows, foot);
  table.dataset.model = m.id;
}

/** The pose table: page `page` of `perPage` rows of a ReportView. */
export function renderPoses(table, view, page, perPage = PAGE_ROWS) {
  const head = [['#', `${t('reference')} α (°)`, `${t('reference')} β (°)`, `${t('reference')} γ (°)`, 'σ α, β (°)', `${t('reading')} α′ (°)`, `${t('reading')} β′ (°)`,
    'θx, θy (°)', `${t('sample_stats')} n, s (°)`, `${t('four_vs_three')} (°)`, `${t('rigid')} (mm)`, t('status')]];
  const start = page * perPage;
  const rows = view.poses(start, start + perPage).map((p) => ({
    class: p.used ? undefined : 'unused',
    cells: [
      p.id,
      num(p.reference?.roll_deg), num(p.reference?.pitch_deg), num(p.reference?.azimuth_deg),
      p.reference_sigma_deg ? `${num(p.reference_sigma_deg.roll_deg)}, ${num(p.reference_sigma_deg.pitch_deg)}` : '–',
      num(p.reading?.roll_deg), num(p.reading?.pitch_deg),
      p.tilts ? `${num(p.tilts.tilt_x_deg)}, ${num(p.tilts.tilt_y_deg)}` : '–',
      p.reading_stats ? `${p.reading_stats.count}${p.reading_stats.rejected ? ` (−${p.reading_stats.rejected})` : ''}, ${num(p.reading_stats.std_deg[0])} / ${num(p.reading_stats.std_deg[1])}` : '–',
      num(p.four_vs_three_deg),
      p.rigid ? { text: `${num(p.rigid.max_deviation_mm, 2)} (${p.rigid.worst_pair})${p.rigid.ok ? '' : ` ⚑ ${p.rigid.suspect}?`}`, class: p.rigid.ok ? undefined : 'fail' } : '–',
      p.problems.length ? { text: p.problems.map(msg).join('; '), class: 'fail' } : t(p.excluded ? 'excluded' : 'used'),
    ],
  }));
  fillTable(table, head, rows);
}

/** How the input was read. */
export function renderPreview(summary, table, preview) {
  if (!preview) { summary.textContent = ''; clear(table); return; }
  const c = t('colon');
  const sep = t('list_sep');
  summary.textContent = [
    `${t('preview_format')}${c}${term(preview.points_format)}`,
    preview.points_separator ? `${t('preview_separator')}${c}${term(preview.points_separator)}` : null,
    preview.points_header ? `${t('preview_header')}${c}${preview.points_header.join(' | ')}` : null,
    `${t('preview_columns')}${c}${preview.points_columns.map(term).join(sep)}`,
    ...(preview.points_read_as ?? []).map(msg),
    `${t('preview_points')}${c}${preview.points_read}${sep}${t(`grouping_${preview.grouping}`)}`,
    `${t('preview_readings')}${c}${preview.reading_lines} → ${t('preview_reading_poses')}${c}${preview.reading_poses} (${preview.reading_columns.map(term).join(sep)}; ${t('unit')} ${term(preview.reading_unit)})`,
  ].filter(Boolean).join(' · ');
  const rows = preview.groups.slice(0, PAGE_ROWS).map((g) => ({ cells: [g.pose, ...g.lines.map((l) => (l ? lineText(l) : '–'))] }));
  fillTable(table, [[t('preview_poses'), 'a', 'b', 'c', 'd']], rows);
}

/** Apply mode: the corrected readings. */
export function renderApply(table, result) {
  const rows = result.corrected.slice(0, 1000).map((c) => ({
    cells: [c.id ?? '', c.reading ? `${num(c.reading.roll_deg)}, ${num(c.reading.pitch_deg)}` : '–',
      c.problem ? { text: msg(c.problem), class: 'fail' } : `${num(c.roll_deg)}, ${num(c.pitch_deg)}`],
  }));
  fillTable(table, [[t('apply_id'), t('apply_reading'), `${t('apply_corrected')} ${result.model ?? ''}`]], rows);
}
