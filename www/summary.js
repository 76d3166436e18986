// The result summary, always in view (a sticky bar above the inputs and results): the
// model shown, its coefficients with ±, the verdict against the tolerance, and the
// number of problems and flagged poses, each a button to its place in the page.
import { el, clear, num } from './dom.js';
import { t, msg } from './i18n.js';

/** [symbol, value, standard error, unit, digits] of the coefficients that define model `m`. */
export function coefficientTerms(m) {
  const p = m.parameters;
  if (!m.ok || !p) return [];
  switch (m.id) {
    case 'M0':
      return [['b₁', p.b1_deg, p.se_b1_deg, '°', 4], ['b₂', p.b2_deg, p.se_b2_deg, '°', 4]];
    case 'M1':
      return [['δα', p.delta_alpha_deg, p.se_delta_alpha_deg, '°', 4], ['δβ', p.delta_beta_deg, p.se_delta_beta_deg, '°', 4]];
    case 'M2':
      return [['k₁', p.k1, p.se_k1, '', 6], ['b₁', p.b1_deg, p.se_b1_deg, '°', 4], ['k₂', p.k2, p.se_k2, '', 6], ['b₂', p.b2_deg, p.se_b2_deg, '°', 4]];
    case 'M3':
      return [['ψ', p.psi_deg, null, '°', 4], ['b α', p.b_deg?.[0], p.se_b_deg?.[0], '°', 4], ['b β', p.b_deg?.[1], p.se_b_deg?.[1], '°', 4]];
    case 'M4':
      return [['δα', p.delta_alpha_deg, p.se_delta_alpha_deg, '°', 4], ['δβ', p.delta_beta_deg, p.se_delta_beta_deg, '°', 4], ['ψ', p.psi_deg, p.se_psi_deg, '°', 4]];
    default:
      return [];
  }
}

/** "k₁ = 1.000123 ± 0.000045" */
export function termText([name, v, se, unit, digits]) {
  return `${name} = ${num(v, digits)}${unit}${se === null || se === undefined ? '' : ` ± ${num(se, digits)}`}`;
}

function jump(text, cls, target) {
  return el('button', { type: 'button', class: `secondary ${cls}`, text, onclick: () => target()?.scrollIntoView({ block: 'start' }) });
}

const $ = (id) => document.getElementById(id);

/** "1 problem", "3 problems" (`kind`_1 and `kind`_n texts). */
function count(kind, n) {
  return t(n === 1 ? `${kind}_1` : `${kind}_n`).replace('{n}', n);
}

/** The number of distinct poses flagged by model `m`. */
export function flaggedPoses(m) {
  return new Set((m?.flags ?? []).map((f) => f.index)).size;
}

/**
 * Fills the summary for a fit or verify report (`modelId` the model shown) or, in apply
 * mode, for the corrections (`report` then has `corrected`). In fit mode the suggested
 * model, when it is not the one shown, is a button that shows it (`onShow(id)`): the
 * verdict, the flagged poses, the problems and the suggestion are in view at every width.
 */
export function renderSummary(div, mode, report, modelId, onShow = () => {}) {
  clear(div);
  if (!report) return;
  const problems = report.problems?.length ?? 0;
  const items = [];
  if (mode === 'apply') {
    const done = report.corrected.filter((c) => !c.problem).length;
    items.push(el('span', { class: 'model', text: `${t('apply_corrected')} ${report.model ?? ''}: ${done} / ${report.corrected.length}` }));
  } else {
    const m = report.models.find((x) => x.id === modelId) ?? report.models[0];
    if (!m) {
      items.push(el('span', { class: 'model fail', text: t('none_fitted') }));
    } else {
      items.push(el('strong', { class: 'model', 'data-model': m.id }, [m.id, el('span', { class: 'model-name', text: ` ${t(`model_${m.id}`)}` })]));
      // The fitted values in every view, the phone's too (its ± folded away there).
      for (const [name, v, se, unit, digits] of coefficientTerms(m)) {
        items.push(el('span', { class: 'coef' }, [`${name} = ${num(v, digits)}${unit}`, ...(se === null || se === undefined ? [] : [el('span', { class: 'se', text: ` ± ${num(se, digits)}` })])]));
      }
      if (m.ok && m.insufficient) {
        items.push(jump(`${t('no_verdict').toUpperCase()}: ${msg(m.insufficient)}`, 'verdict fail implausible', () => $('problems-section')));
      } else if (m.ok && m.implausible) {
        items.push(jump(`${t('not_valid').toUpperCase()}: ${msg(m.implausible)}`, 'verdict fail implausible', () => $('problems-section')));
      } else if (m.ok && m.predicted_95_deg) {
        // The one verdict (the core's `pass`: the 95 % against the tolerance).
        const within = m.pass;
        items.push(el('span', {
          class: `verdict ${within ? 'pass' : 'fail'}`,
          title: msg(m.verdict),
          text: `${t(within ? 'pass' : 'fail').toUpperCase()}: 95 % ±${num(m.predicted_95_deg.roll_deg, 4)}° / ±${num(m.predicted_95_deg.pitch_deg, 4)}° (${t('tolerance_short')} ${report.tolerance_deg}°)`,
        }));
      } else {
        items.push(el('span', { class: 'verdict fail', text: t('not_fitted') }));
      }
      if (m.ok && m.cautions?.length) {
        items.push(jump(`⚠ ${t('caution')}${t('colon')}${t('caution_loo_short')}`, 'caution', () => $('comparison')));
        items[items.length - 1].title = m.cautions.map(msg).join('; ');
      }
      const flagged = flaggedPoses(m);
      if (flagged) items.push(jump(`⚑ ${count('flagged', flagged)}`, 'fail', () => $('residuals')));
    }
  }
  items.push(problems
    ? jump(count('problems', problems), 'fail', () => $('problems-section'))
    : el('span', { class: 'pass', text: t('no_problems') }));
  if (mode === 'fit' && report.recommended && report.recommended !== modelId) {
    items.push(el('button', {
      type: 'button',
      class: 'secondary suggestion',
      title: msg(report.recommendation),
      text: `${t('suggestion')}${t('colon')}${t('show_model')} ${report.recommended}`,
      onclick: () => onShow(report.recommended),
    }));
  }
  div.append(...items);
}
