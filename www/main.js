// The page: wiring of inputs, modes, links, autosave, files and exports.
import { startCore, firstApi, wholeApi, loadWhole } from './engine.js';
import { compute, reportIs, renderReport, flushPlots, fullView, beforePrint, afterPrint } from './compute.js';
import { readState, applyState, readInstruments, readOptions, fillUnitSelects, currentMode, setRandomPartMeasured } from './state.js';
import { wireFiles, wireTextFile, sayEncoding } from './files.js';
import { wireDocs, fillDocs } from './docs.js';
import { save, saved, savedDamage, pushUndo, popUndo, canUndo, wireAutosave, seedUndoFromPreviousVisit } from './autosave.js';
import { renderRecent as showRecent, storageProblem as sayStorage } from './recent.js';
import { wireGutters, refreshGutters, boxOf, goToLine } from './editor.js';
import { wireOverflow } from './overflow.js';
import { lineText, renderPager, PAGE_ROWS } from './render.js';
import { el } from './dom.js';
import { frame as plotFrame, s as svgEl, showPlot } from './plots.js';
import { wireLive } from './live.js';
import { useLang, rememberedLang, t, msg, translate } from './i18n.js';
import { copyLink, checkedLink } from './links.js';
import { textOf, setText, TEXT_IDS, wireLargePaste, describeAside } from './texts.js';

const $ = (id) => document.getElementById(id);

/** A loaded coefficient set that says how its readings are read (version 3) sets the
 * readings' kind and unit to it (verify reads the readings box with them; a later change
 * that contradicts the set is refused by the core). Returns what to add to the status. */
function readAsSet(text) {
  let r = null;
  try { r = JSON.parse(text)?.readings ?? null; } catch { r = null; }
  if (!r || typeof r !== 'object') return '';
  const set = (id, v) => {
    const el = $(id);
    if (typeof v === 'string' && [...el.options].some((o) => o.value === v)) el.value = v;
  };
  set('opt-reading-kind', r.reading_kind);
  set('opt-reading-unit', r.reading_unit);
  return ` · ${t('coef_reads_as')}`;
}

/** Links and exports (extras.js), fetched when first used; null, and said so, when it
 * cannot be (offline before it was ever cached). */
async function extras() {
  try {
    return await import('./extras.js');
  } catch (e) {
    status(() => `${t('extras_failed')}: ${e.message}`, false);
    return null;
  }
}

const app = {
  excluded: new Set(),
  /** Merges, splits and drops of a sensor log's plateaus (options.log.edits). */
  logEdits: [],
  model: 'M2',
  modelChosen: false,
  lang: 'en',
  /** The last fit or verify: its summary report and its ReportView (view.js). */
  last: null,
  view: null,
  lastFit: null,
  /** The texts of the example last loaded (box id → text), while any box still holds
   * one: the user's own file, paste or live recording replaces them all (Undo keeps
   * them), so that an example's references or readings never mix with the user's data. */
  exampleTexts: null,
  residualPage: 0,
  posePage: 0,
  /** True once this tab holds work of the user's (an edit, a link, a file, a recent data
   * set): only then is it autosaved, so that opening the page does not fill Recent work
   * with copies of the example. */
  dirty: false,
  /** True once the page shows what it opened with (this tab's work, a link or the
   * example): edits are saved from then on. */
  ready: false,
  /** The Plan mode's form (PlanParams) and its three station distances; null until used. */
  plan: null,
  planDistances: null,
  schedule,
  edited,
  goTo,
  showPlan,
};

/** A part of the page that could not be fetched (offline before it was ever cached). */
const partFailed = (e) => status(() => `${t('part_failed')}: ${e.message}`, false);

/** What the parts fetched later (the Plan mode, Calibrate live) use of the page. */
const deps = { app, t, msg, el, translate, frame: plotFrame, s: svgEl, showPlot, loadWhole, textOf, replaceExample,
  readOptions: () => readOptions(app.excluded, app.logEdits), liveSamples: () => live.samples(), setRandomPartMeasured, renderPager, PAGE_ROWS };

/** The Plan mode (planner.js, fetched when first shown): its form built once, the plan
 * computed with the whole module `whole`. Null while the module is being fetched. */
let planner = null;
function showPlan(whole) {
  if (!planner) {
    import('./planner.js').then((m) => { planner = m; schedule(); }, partFailed);
    return null;
  }
  planner.mount($('plan-root'), $('plan-out'), app, deps, edited);
  if (!app.planWritten) { planner.write(app); app.planWritten = true; }
  return planner.render(app, whole);
}

/** A change made by the user: saved from now on, and recomputed. */
function edited() {
  app.dirty = true;
  // Saved whether or not the report is ready (the whole module may still be loading, or
  // recomputing waits for a pause): the edit survives a reload all the same. Not before
  // the page has decided what it shows (restored work, a link, the example).
  if (app.ready) save(readState(app));
  schedule();
}

/** The live connection (live.js): relabelled when the language changes. */
let live = null;

/** The user's own data go into box `id` (a file, a paste, a live recording): every box
 * still holding the example's text is cleared first, the page's state kept for Undo, and
 * said. Returns true when the example was put aside. */
function replaceExample(id, note = () => t('example_replaced')) {
  const ex = app.exampleTexts;
  if (!ex) return false;
  const still = TEXT_IDS.filter((k) => ex[k] && textOf(k) === ex[k]);
  app.exampleTexts = null;
  if (!still.length) return false;
  pushUndo(readState(app));
  for (const k of still) if (k !== id) setText(k, '');
  if (still.includes(id)) setText(id, '');
  exampleLabel(null);
  status(note);
  // The report follows the boxes (the example's is not left on screen).
  schedule();
  $('undo').disabled = !canUndo();
  return true;
}

/** Appends the samples recorded live for `pose` to the readings, one line each (the
 * example's readings are replaced, never appended to). */
function recordPose(pose, values) {
  replaceExample('in-readings');
  const box = $('in-readings');
  const lines = values.map((v) => `${pose}\t${v[0].toFixed(6)}\t${v[1].toFixed(6)}`).join('\n');
  box.value = `${box.value}${box.value && !box.value.endsWith('\n') ? '\n' : ''}${lines}\n`;
  box.dispatchEvent(new Event('input', { bubbles: true }));
}

/** Selects line `line` of input `input`'s text box (from a problem). */
function goTo(input, line) {
  const box = boxOf(input);
  if (!box || !goToLine(box, line)) status(() => `${lineText(line)}: ${t('line_not_in_box')}`, false);
}

/** The page's status line; a `transient` one (what Clear, Undo or an example did) is
 * cleared by the next edit of a text, so that it never stands beside data it is not about. */
/* `text` is a string, or a function giving it in the page's language: a line written so
 * is written again when the language changes. */
let lastStatus = null;
function status(text, ok = true, transient = false) {
  lastStatus = typeof text === 'function' ? { text, ok, transient } : null;
  $('link-status').textContent = typeof text === 'function' ? text() : text;
  $('link-status').className = ok ? 'note' : 'note fail';
  $('link-status').dataset.transient = String(transient);
}
/** The status line again in the page's language (after a change of language). */
function restatus() {
  if (lastStatus) status(lastStatus.text, lastStatus.ok, lastStatus.transient);
}

// The elements shown per mode (static sections of the page), looked up once.
let modeNodes = null;

function showMode() {
  const mode = currentMode();
  document.body.dataset.mode = mode;
  modeNodes ??= [...document.querySelectorAll('[class*="mode-"]')];
  for (const node of modeNodes) {
    const modes = [...node.classList].filter((c) => c.startsWith('mode-')).map((c) => c.slice(5));
    if (!modes.length) continue;
    // A section shown only when it has something (the sensor log's) is hidden outside its
    // modes, and left to its renderer within them.
    if (node.dataset.shownWhenFilled !== undefined) {
      if (!modes.includes(mode)) node.hidden = true;
    } else {
      node.hidden = !modes.includes(mode);
    }
  }
}

/** Main-thread time of the last two recomputations, ms, and the text size of the last. */
let lastRefreshMs = 0;
let previousRefreshMs = 0;
let lastRefreshChars = 0;

const textChars = () => TEXT_IDS.reduce((n, id) => n + textOf(id).length, 0);

function refresh() {
  if (!firstApi()) return;
  performance.mark('refresh-start');
  showMode();
  compute(app);
  if (app.dirty && app.ready) save(readState(app));
  refreshGutters();
  $('undo').disabled = !canUndo();
  previousRefreshMs = lastRefreshMs;
  lastRefreshMs = performance.measure('refresh', 'refresh-start').duration;
  lastRefreshChars = textChars();
}

/**
 * Every edit recomputes in the next frame, unless recomputing is slow: the last two
 * recomputations both took longer than SLOW_REFRESH_MS, the last one scaled to the new
 * text size would take longer than HUGE_REFRESH_MS (a large paste), or the texts exceed
 * HUGE_INPUT_CHARS (about 10,000 poses). Then it waits for a 0.4 s pause in typing, so
 * typing never stalls. One slow recomputation alone (the first after a paste runs cold)
 * does not switch typing to pauses.
 */
const SLOW_REFRESH_MS = 50;
const HUGE_REFRESH_MS = 200;
const HUGE_INPUT_CHARS = 2_000_000;
let pending = false;
let pauseTimer = null;
function schedule() {
  reportIs('pending');
  const size = textChars();
  const predictedMs = lastRefreshMs * Math.max(1, size / Math.max(lastRefreshChars, 1));
  const slow = (lastRefreshMs > SLOW_REFRESH_MS && previousRefreshMs > SLOW_REFRESH_MS) || predictedMs > HUGE_REFRESH_MS;
  if (slow || size > HUGE_INPUT_CHARS) {
    clearTimeout(pauseTimer);
    pauseTimer = setTimeout(refresh, 400);
    return;
  }
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => {
    pending = false;
    refresh();
  });
}

/** Replaces the inputs after keeping the current state for Undo. */
function replaceState(next, note) {
  pushUndo(readState(app));
  app.dirty = true;
  applyState(app, next);
  app.residualPage = 0;
  app.posePage = 0;
  refresh();
  if (note) status(note, true, true);
}

/** An embedded example by name: the paper's from the first module, the generator's from
 * the whole one (fetched if need be); null if unknown or the whole module cannot load. */
async function exampleNamed(name) {
  const ex = firstApi().example(name);
  if (ex) return ex;
  try {
    return (await loadWhole()).example(name);
  } catch (e) {
    status(() => `${t('loading_whole_failed')}: ${e.message}`, false);
    return null;
  }
}

async function loadExample(name, initial = false) {
  const ex = await exampleNamed(name);
  if (!ex) return;
  const next = { ...readState(app), points: ex.points, readings: ex.readings, references: ex.references, mode: 'fit',
    options: { ...ex.options, excluded: [] } };
  if (initial) {
    applyState(app, next);
    app.dirty = false;
    refresh();
  } else {
    replaceState(next, () => t('example_loaded'));
  }
  exampleLabel(`label_${ex.name}`);
  app.exampleTexts = { 'in-points': ex.points, 'in-readings': ex.readings, 'in-references': ex.references };
}

/** Opens a link's state; keeps any local work for Undo. Returns true when applied. */
async function openLink(fragment) {
  const checked = await checkedLink(fragment, extras, (text) => status(text, false));
  if (!checked) return false;
  const { state, problems: linkRepairs } = checked;
  // Undo brings back what the page holds (text typed while it was loading too), else
  // this tab's saved work.
  const previous = typedWhileLoading() ? readState(app) : savedChecked();
  const kept = Boolean(previous && JSON.stringify(previous) !== JSON.stringify(state));
  if (kept) pushUndo(previous);
  applyState(app, state);
  app.dirty = true;
  // Later edits are autosaved; a reload must restore them, not the link again.
  history.replaceState(null, '', location.pathname + location.search);
  if (state.lang) await chooseLang(state.lang);
  // The page answers between setting the texts and computing (two tasks, not one).
  await new Promise((r) => { setTimeout(r, 0); });
  refresh();
  // Undo is offered only when there is something to bring back.
  repaired = linkRepairs;
  sayRestored(kept ? 'link_loaded' : 'link_loaded_only');
  return true;
}

/** Names the data shown as an example's (text `key` of i18n, then `suffix`), or clears
 * the name (null): it is re-said in a newly chosen language. */
function exampleLabel(key, suffix = '') {
  const label = $('example-label');
  label.dataset.key = key ?? '';
  label.dataset.suffix = suffix;
  label.textContent = key ? `${t(key)}${suffix}` : '';
}

/** Sets the page language (the selector follows what could be set). */
async function chooseLang(value) {
  app.lang = await useLang(value);
  $('lang').value = app.lang;
  describeAside();
  const label = $('example-label');
  if (label.dataset.key) exampleLabel(label.dataset.key, label.dataset.suffix);
  renderRecent();
  live?.relabel();
}

/** Whether the user typed or pasted into a text box before the page was ready (a slow
 * first visit): that text is shown, not replaced by the example or older work. */
function typedWhileLoading() {
  return app.dirty && TEXT_IDS.some((id) => textOf(id).trim() !== '');
}

/** What the last check of saved work set right (field by field), said after a restore. */
let repaired = [];

/** This tab's saved work, checked and repaired field by field (what was set right is in
 * `repaired`), or null. */
function savedChecked() {
  const local = saved();
  const checked = local ? wholeApi()?.checkState(local) : null;
  repaired = checked?.ok ? checked.problems : [];
  return checked?.ok ? checked.state : null;
}

/** "Restored …" with what had to be set right, in the status line; a save partly
 * damaged names the pieces lost. */
function sayRestored(key) {
  const lost = savedDamage().filter((p) => p !== 'all');
  if (lost.length) { status(() => `${t('restored_damaged')} ${lost.map((p) => t(`piece_${p}`)).join(t('list_sep'))}.`, false); return; }
  if (!repaired.length) { status(() => t(key)); return; }
  status(() => `${t(key)} ${t('restored_repaired')} ${repaired.map(msg).join(' · ')}`, false);
}

/** Keeps what was typed while loading; this tab's saved work, if any, is offered to Undo. */
function keepTyped() {
  const previous = savedChecked();
  if (previous) pushUndo(previous);
  refresh();
  if (previous) status(() => t('typed_kept'));
}

/** Autosaved work, checked (the page started with the whole module when there was some). */
function restoreAutosave() {
  const state = savedChecked();
  if (!state) return false;
  applyState(app, state);
  app.dirty = true;
  return true;
}

const renderRecent = () => showRecent(openChecked, (text) => status(text, false));
const storageProblem = (code) => sayStorage(code, (text) => status(text, false));

/** Opens a recent data set's checked state in this tab (what was there is kept for Undo);
 * `problems`: what its check set right, said. */
function openChecked(state, problems = []) {
  replaceState(state, () => t('recent_opened'));
  exampleLabel(null);
  repaired = problems;
  if (problems.length) sayRestored('recent_opened');
}


function wire() {
  const inputs = document.querySelectorAll('#inputs textarea, #inputs select, #inputs input, #job-section input, #in-coefficients, #in-apply, #apply-kind, #apply-unit');
  for (const node of inputs) {
    node.addEventListener('input', edited);
    node.addEventListener('change', edited);
  }
  for (const r of document.querySelectorAll('input[name=mode]')) r.addEventListener('change', edited);
  // The example's label names the example only until its data are edited.
  for (const id of TEXT_IDS) {
    $(id).addEventListener('input', () => {
      exampleLabel(null);
      if ($('link-status').dataset.transient === 'true') status('');
    });
  }
  // A flag's reason on a tap as well as on hover.
  $('residuals').addEventListener('click', (e) => {
    const cell = e.target.closest?.('td.flag');
    if (cell) $('flag-reason').textContent = `⚑ ${cell.title}`;
  });
  $('model-choice').addEventListener('change', () => {
    app.model = $('model-choice').value;
    app.modelChosen = true;
    app.dirty = true;
    if (app.view) renderReport(app, app.view);
    save(readState(app));
  });
  $('load-example').addEventListener('click', () => loadExample($('example').value));
  $('log-edits-clear').addEventListener('click', () => { app.logEdits = []; edited(); });
  $('sim-run').addEventListener('click', async () => {
    let sim;
    try {
      sim = await import('./simulator.js');
    } catch (e) {
      partFailed(e);
      return;
    }
    await sim.runSimulation({
      current: () => readState(app),
      replace: (next) => replaceState(next),
      label: exampleLabel,
      report: () => app.last,
      loadWhole,
      text: t,
      message: msg,
    });
  });
  $('copy-link').addEventListener('click', () => copyLink(readState(app), extras, status, loadWhole));
  $('undo').addEventListener('click', () => {
    const prev = popUndo();
    if (!prev) return;
    applyState(app, prev);
    refresh();
    status(() => t('undo_done'), true, true);
  });
  $('clear-all').addEventListener('click', () => replaceState({ ...readState(app), points: '', readings: '', references: '', options: { ...readState(app).options, excluded: [], log: { ...readState(app).options.log, edits: [] } } }, () => t('cleared')));
  $('lang').addEventListener('change', async () => {
    await chooseLang($('lang').value);
    restatus();
    refresh();
  });
  $('coef-from-fit').addEventListener('click', async () => {
    const m = app.lastFit?.models.find((x) => x.id === app.model && x.ok) ?? app.lastFit?.models.find((x) => x.id === app.lastFit.recommended);
    if (!m) return;
    const x = await extras();
    if (!x) return;
    $('in-coefficients').value = x.coefficientJson(app.lastFit, m.id, readInstruments());
    $('coef-status').textContent = `${t('coef_loaded')}: ${m.id}${readAsSet($('in-coefficients').value)}`;
    edited();
  });
  wireTextFile($('coef-file'), (text, name) => {
    $('in-coefficients').value = text;
    $('coef-status').textContent = `${t('coef_loaded')}: ${name}${readAsSet(text)}`;
    edited();
  });
  $('export-json').addEventListener('click', async () => {
    const x = await extras();
    const json = x?.coefficientJson(app.last, app.model, readInstruments());
    if (json) x.download(`coefficients-${app.model}.json`, 'application/json', json);
  });
  $('export-csv').addEventListener('click', async () => {
    const x = await extras();
    if (x && app.last) x.download(`residuals-${app.model}.csv`, 'text/csv', x.residualCsv(fullView(app), app.model));
  });
  $('print').addEventListener('click', async () => {
    await fillDocs();
    window.print();
  });
  wireDocs(extras);
  addEventListener('hashchange', () => { if (location.hash.length > 1) openLink(location.hash.slice(1)); });
  wireFiles((m) => status(m, false), replaceExample, sayEncoding);
  // A paste into a box that holds the example replaces the example as a file would.
  for (const id of TEXT_IDS) {
    $(id).addEventListener('paste', () => {
      if (app.exampleTexts && textOf(id) === app.exampleTexts[id]) replaceExample(id);
    });
  }
  wireLargePaste();
  wireGutters();
  wireAutosave(storageProblem, renderRecent);
  live = wireLive(loadWhole, recordPose, () => import('./serial.js'), t);
  // Calibrate live (run.js), fetched at its first use.
  $('run-open').addEventListener('click', () => import('./run.js').then((m) => m.openRun(deps), partFailed));
  $('link-base').addEventListener('change', () => {
    try { localStorage.setItem('inclinocal.linkbase', $('link-base').value.trim()); } catch { /* private mode */ }
  });
  // Plots waiting for their frame are drawn before any printing (button or browser menu).
  addEventListener('beforeprint', () => {
    // Local time, as the signer reads a clock (sv-SE writes 2026-12-16 09:30).
    $('print-date').textContent = new Date().toLocaleString('sv-SE').slice(0, 16);
    beforePrint(app);
    flushPlots();
  });
  addEventListener('afterprint', () => afterPrint(app));
}

async function main() {
  // The page is set up while the wasm is still being fetched and compiled; edits made
  // meanwhile are computed once it is there (refresh waits for it).
  const started = startCore();
  if (globalThis.INCLINOCAL_SINGLE) $('offline-copy').hidden = true;
  if (location.protocol === 'file:') {
    $('link-base-box').hidden = false;
    try { $('link-base').value = localStorage.getItem('inclinocal.linkbase') ?? ''; } catch { /* private mode */ }
  }
  fillUnitSelects();
  wireOverflow();
  const lang = chooseLang(rememberedLang() ?? (navigator.language?.startsWith('zh') ? 'zh-CN' : 'en'));
  wire();
  seedUndoFromPreviousVisit();
  renderRecent();
  await started;
  await lang;
  const linkTried = location.hash.length > 1;
  const fromLink = linkTried && await openLink(location.hash.slice(1));
  const edits = app.dirty;
  if (!fromLink) {
    if (typedWhileLoading()) {
      keepTyped();
    } else if (restoreAutosave()) {
      refresh();
      if (!linkTried || repaired.length) sayRestored('restored');
    } else {
      await loadExample($('example').value, true);
      // Job fields typed while the page was loading are the user's: kept with the example.
      app.dirty = edits;
      if (savedDamage().includes('all')) status(() => t('save_damaged'), false);
    }
  }
  app.ready = true;
  if (app.dirty) save(readState(app));
  performance.mark('report-ready');
  // The frame showing the report is produced right after this frame callback (its style,
  // layout and paint): a task queued from the callback runs once that is done. Offline
  // support is set up then, not in the report's way.
  requestAnimationFrame(() => setTimeout(() => {
    performance.mark('report-painted');
    // (updates.js is fetched then too: nothing of it is needed for the first view.)
    import('./updates.js').then((u) => u.wireUpdates($('update-notice'), $('update-reload')), () => { /* offline support is optional */ });
    // The glossary and the printed method, fetched once the report is on screen (the
    // browser's own Print menu gives no time to fetch them then).
    setTimeout(fillDocs, 1000);
  }, 0));
  // The first recomputation ran cold (code not yet compiled): it says nothing about edits.
  previousRefreshMs = 0;
}

main();
