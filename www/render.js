// Renders a report (from the wasm core) into the page.
import { el, clear, num, fillTable } from './dom.js';

const ANGLE = {
  roll: 'α roll (滚转角, about target X)',
  pitch: 'β pitch (俯仰角, about target Y)',
};

export function describeProblem(p) {
  const where = [];
  if (p.input) where.push(p.input);
  if (p.line) where.push(`line ${p.line}`);
  if (p.pose) where.push(`pose ${p.pose}`);
  if (p.field) where.push(`field ${p.field}`);
  return (where.length ? where.join(', ') + ': ' : '') + p.message;
}

export function renderProblems(ul, problems) {
  clear(ul);
  if (!problems.length) {
    ul.append(el('li', { class: 'ok', text: 'No problems found.' }));
    return;
  }
  for (const p of problems) ul.append(el('li', { class: 'problem', text: describeProblem(p) }));
}

function pair(stat) {
  return stat ? [num(stat.roll), num(stat.pitch)] : ['–', '–'];
}

function verdict(ok) {
  return { text: ok ? 'pass' : 'fail', class: ok ? 'pass' : 'fail' };
}

export function renderAccuracy(p, report) {
  const a = report.accuracy;
  p.textContent = a.message;
  p.className = a.measurable ? 'note pass' : 'note fail';
}

export function renderComparison(table, recommendation, report) {
  const head = [[
    'Model', 'RMS α (°)', 'RMS β (°)', 'max |α| (°)', 'max |β| (°)',
    'LOO RMS α (°)', 'LOO RMS β (°)', 'LOO max |α|', 'LOO max |β|',
    `fit ≤ ${report.tolerance_deg}°`, 'LOO ≤ tol.', 'goodness of fit', 'flags',
  ]];
  const rows = report.models.map((m) => ({
    class: m.id === report.recommended ? 'recommended' : undefined,
    cells: [
      `${m.id} ${m.name}`,
      ...pair(m.rms_deg), ...pair(m.max_abs_deg), ...pair(m.loo_rms_deg), ...pair(m.loo_max_abs_deg),
      m.ok ? verdict(m.pass) : { text: 'not fitted', class: 'fail', title: m.notes.join('; ') },
      m.ok ? verdict(m.loo_pass) : '–',
      { text: num(m.gof, 2), title: 'RMS residual over the expected noise (reference σ and inclinometer σ): about 1 = nothing systematic left', class: m.gof > 2 ? 'over' : undefined },
      { text: String(m.flags.length), title: m.flags.map((f) => `pose ${f.pose} ${f.angle}: ${f.test} ${f.statistic.toFixed(1)}`).join('; ') || undefined },
    ],
  }));
  fillTable(table, head, rows);
  recommendation.textContent = report.recommended
    ? `Recommended: ${report.recommended}. ${report.recommendation}`
    : 'No model could be fitted.';
}

function value(label, v, se, unit, digits, id) {
  const text = se === null || se === undefined ? `${num(v, digits)}${unit}` : `${num(v, digits)}${unit} ± ${num(se, digits)}`;
  return el('div', { class: 'param' }, [el('span', { class: 'pname', text: label }), el('span', { class: 'pval', 'data-param': id, text })]);
}

function matrix(title, rows, digits = 6) {
  const t = el('table', { class: 'matrix' });
  fillTable(t, [], rows.map((r) => ({ cells: r.map((v) => num(v, digits)) })));
  return el('div', { class: 'matrix-block' }, [el('div', { class: 'pname', text: title }), t]);
}

function paramBody(m) {
  const p = m.parameters;
  switch (m.id) {
    case 'M0':
      return [value('b₁ (roll offset)', p.b1_deg, p.se_b1_deg, '°', 4, 'M0-b1'), value('b₂ (pitch offset)', p.b2_deg, p.se_b2_deg, '°', 4, 'M0-b2')];
    case 'M1':
      return [
        value('δα', p.delta_alpha_deg, p.se_delta_alpha_deg, '°', 4, 'M1-da'),
        value('δβ', p.delta_beta_deg, p.se_delta_beta_deg, '°', 4, 'M1-db'),
        matrix('δ, error compensation matrix 误差补偿矩阵 (eq. 11)', p.delta),
        matrix('Ry(δβ)·Rx(δα) exact (eq. 10)', p.delta_exact),
      ];
    case 'M2':
      return [
        value('k₁', p.k1, p.se_k1, '', 6, 'M2-k1'),
        value('b₁', p.b1_deg, p.se_b1_deg, '°', 6, 'M2-b1'),
        value('R² roll', p.r2_roll, null, '', 6, 'M2-r2-roll'),
        value('k₂', p.k2, p.se_k2, '', 6, 'M2-k2'),
        value('b₂', p.b2_deg, p.se_b2_deg, '°', 6, 'M2-b2'),
        value('R² pitch', p.r2_pitch, null, '', 6, 'M2-r2-pitch'),
      ];
    case 'M3':
      return [
        matrix('K', p.K),
        value('b roll', p.b_deg[0], p.se_b_deg[0], '°', 4, 'M3-b1'),
        value('b pitch', p.b_deg[1], p.se_b_deg[1], '°', 4, 'M3-b2'),
        value('ψ implied (heading, about the vertical)', p.psi_deg, null, '°', 4, 'M3-psi'),
      ];
    case 'M4':
      return [
        value('δα (about target X)', p.delta_alpha_deg, p.se_delta_alpha_deg, '°', 4, 'M4-da'),
        value('δβ (about target Y)', p.delta_beta_deg, p.se_delta_beta_deg, '°', 4, 'M4-db'),
        value('ψ (heading, about the vertical)', p.psi_deg, p.se_psi_deg, '°', 4, 'M4-psi'),
      ];
    default:
      return [];
  }
}

export function renderParameters(div, report) {
  clear(div);
  for (const m of report.models) {
    const body = m.ok ? paramBody(m) : [];
    const notes = m.notes.map((n) => el('p', { class: 'note', text: n }));
    div.append(el('article', { class: 'card', 'data-model': m.id }, [el('h3', { text: `${m.id}: ${m.name}` }), ...body, ...notes]));
  }
}

export function renderResiduals(table, report, modelId, onToggle) {
  const m = report.models.find((x) => x.id === modelId) ?? report.models[0];
  const flagged = new Set(m.flags.map((f) => `${f.index}:${f.angle}`));
  const head = [
    [{ text: '#' }, { text: ANGLE.roll, colspan: 5 }, { text: ANGLE.pitch, colspan: 5 }, { text: 'use' }],
    ['', 'reading α′', 'corrected', 'reference α', 'difference', 'LOO diff.', 'reading β′', 'corrected', 'reference β', 'difference', 'LOO diff.', ''],
  ];
  const rows = report.poses.map((p, i) => {
    const c = m.corrected[i];
    const r = m.residuals[i];
    const l = m.loo_residuals[i];
    const diffCell = (v, angle) => {
      const flag = flagged.has(`${i}:${angle}`);
      const over = v !== null && Math.abs(v) > report.tolerance_deg;
      return { text: num(v) + (flag ? ' ⚑' : ''), class: [flag ? 'flag' : '', over ? 'over' : ''].join(' ').trim() || undefined, title: flag ? 'flagged: large studentized residual' : undefined };
    };
    const box = el('input', { type: 'checkbox', 'data-pose': p.id, 'aria-label': `use pose ${p.id}` });
    box.checked = !p.excluded;
    box.disabled = !p.reading || !p.reference;
    box.addEventListener('change', () => onToggle(p.id, !box.checked));
    return {
      class: p.used ? undefined : 'unused',
      cells: [
        p.id,
        num(p.reading?.roll_deg), num(c?.roll_deg), num(p.reference?.roll_deg), diffCell(r?.roll_deg ?? null, 'roll'), num(l?.roll_deg),
        num(p.reading?.pitch_deg), num(c?.pitch_deg), num(p.reference?.pitch_deg), diffCell(r?.pitch_deg ?? null, 'pitch'), num(l?.pitch_deg),
        { node: box },
      ],
    };
  });
  const foot = [
    ['RMS', '', '', '', num(m.rms_deg?.roll), num(m.loo_rms_deg?.roll), '', '', '', num(m.rms_deg?.pitch), num(m.loo_rms_deg?.pitch), ''],
    ['max |·|', '', '', '', num(m.max_abs_deg?.roll), num(m.loo_max_abs_deg?.roll), '', '', '', num(m.max_abs_deg?.pitch), num(m.loo_max_abs_deg?.pitch), ''],
    [{ text: `${m.id} against tolerance ${report.tolerance_deg}°: ${m.ok ? (m.pass ? 'PASS' : 'FAIL') : 'not fitted'} (leave-one-out: ${m.ok ? (m.loo_pass ? 'pass' : 'fail') : '–'})`, colspan: 12, class: m.pass ? 'pass' : 'fail' }],
  ];
  fillTable(table, head, rows, foot);
  table.dataset.model = m.id;
}

export function renderPoses(table, report) {
  const head = [['#', 'reference α (°)', 'reference β (°)', 'reference γ azimuth (°)', 'σ α, β (°)', 'reading α′ (°)', 'reading β′ (°)', 'raw θx, θy (°)', 'four- vs three-point (°)', 'rigid check (mm)', 'status']];
  const rows = report.poses.map((p) => ({
    class: p.used ? undefined : 'unused',
    cells: [
      p.id,
      num(p.reference?.roll_deg), num(p.reference?.pitch_deg), num(p.reference?.azimuth_deg),
      p.reference_sigma_deg ? `${num(p.reference_sigma_deg.roll_deg)}, ${num(p.reference_sigma_deg.pitch_deg)}` : '–',
      num(p.reading?.roll_deg), num(p.reading?.pitch_deg),
      p.tilts ? `${num(p.tilts.tilt_x_deg)}, ${num(p.tilts.tilt_y_deg)}` : '–',
      num(p.four_vs_three_deg),
      p.rigid ? { text: `${num(p.rigid.max_deviation_mm, 2)} (${p.rigid.worst_pair})${p.rigid.ok ? '' : ` ⚑ ${p.rigid.suspect}?`}`, class: p.rigid.ok ? undefined : 'fail' } : '–',
      p.problems.length ? { text: p.problems.join('; '), class: 'fail' } : (p.excluded ? 'excluded' : 'used'),
    ],
  }));
  fillTable(table, head, rows);
}
