// "Calibrate live" (fetched at its first use, as app-run.js): the plan's poses as a
// checklist, the total station on a serial port (Web Serial: GeoCOM or GSI Online) and
// the inclinometer's live samples (the live panel's connection), recorded pose by pose.
// "Measure pose N" measures the prisms a, b, c, d (the first pose, and any pose of an
// instrument without motor: the user aims at each and presses; a motorised one turns to
// the first pose's directions and centres each prism with ATR), averages the
// inclinometer over the same interval, checks the pose against the earlier ones at once
// (rigid target) and adds it to the texts, where the report, links, autosave and print
// treat it as typed data. What each reply means is decided by the core (prismStart,
// prismReply: src/instrument/run.rs); this module moves the bytes. Without Web Serial the
// prisms (and the reading) are typed or pasted per pose. The page's state and helpers
// come in `deps`: this bundle has no copy of them.
import { planParams } from './planner.js';
import { openStation } from './station-link.js';
import { pause } from './lines.js';
import { checkRun } from './run-state.js';

/** The English of this module's texts (zh.js has the Chinese). */
const EN = {
  run_example_aside: 'The example was put aside for the run (Undo brings it back).', run_reconnect: 'Reconnect', run_count_default: 'the plan of this tolerance needs', run_pose: 'Pose', run_set: 'set', run_now: 'inclinometer now', run_still: 'still', run_moving: 'moving',
  run_no_live: 'inclinometer not connected (Connect the inclinometer above, or type the reading)',
  run_measured: 'measured', run_todo: 'to do', run_partial: 'measured so far', run_missing: 'still to measure',
  run_aim: 'Aim at prism', run_then: 'then press', run_measure: 'Measure pose', run_measure_prism: 'Measure prism',
  run_turning: 'Turning to and measuring the prisms of pose', run_connected: 'Total station connected',
  run_link_ok: 'link checked (GeoCOM COM_NullProc)', run_no_link: 'no answer to the link check: check the baud rate, parity and terminator',
  run_lost: 'Connection to the total station lost: what was measured is kept; press Reconnect, then Measure',
  run_disconnected: 'Total station disconnected', run_failed_open: 'Could not open the port',
  run_fits: 'fits the target: largest deviation', run_misfit: 'does not fit the target:', run_suspect: 'reflector probably mis-sighted:',
  run_added: 'added to the data', run_stopped: 'Stopped: what was measured is kept',
  run_need_reading: 'Give the reading (two numbers) or connect the inclinometer',
  run_need_prisms: 'Give three or four prisms, one per line: E N H (the last three numbers of each line)',
  run_still_needed: 'Poses still needed', run_all_done: 'all the plan\'s poses are measured',
  run_no_samples: 'no inclinometer sample arrived while the prisms were measured',
  run_motorised_first: 'pose 1 is aimed by hand: its directions are stored for the next poses',
  run_random_measured: 'Random part per prism measured from pose 1\'s repeated shots', run_random_used: 'the plan and the verdict use it from now on (Random part per prism, in the survey settings)',
  run_repeat_shot: 'shot', run_repeats_no_distance: 'the repeated shots give no slope distance (coordinates from the station setup): the random part per prism was not measured',
  run_no_serial: 'This browser has no Web Serial: type or paste each pose\'s prisms below.',
  run_not_saved: 'This pose is not saved: the browser storage is full. Download the exchange, or free space (close other tabs of this page), then measure on: a reload now would lose it',
  run_state_repaired: 'The run\'s saved progress had unreadable fields, left out',
  run_download_exchange: 'Download the exchange', run_instrument: 'instrument', run_serial_no: 'serial number', run_atr_on: 'ATR on',
  run_dropped: 'lines dropped (late replies, or sent unasked)',
  run_flood_line: 'Connection closed: the port sent a line of more than 4096 characters, which no total station writes. Check that this port is the total station and its protocol, then Reconnect',
  run_flood_lines: 'Connection closed: the port sent over 1000 lines that nothing asked for (a flood). Check that this port is the total station and its protocol, then Reconnect',
};
const LETTERS = ['a', 'b', 'c', 'd'];
const STORE = 'inclinocal.run';
const $ = (id) => document.getElementById(id);

let deps = null;
let tr = (key) => EN[key] ?? key;
/** The whole module (prismStart, …), the plan's tilts, the serial link, the run's state. */
let api = null;
let tilts = [];
/** The total station's link was lost (not closed by Disconnect) and is not back. */
let linkDown = false;
let link = null;
/** Every link of this visit, for "Download the exchange". */
const links = [];
let busy = false;
let stopAsked = false;
/** Saved between visits: the settings, the first pose's directions, a pose measured in
 * part (its prisms so far and its samples). */
let run = { settings: null, directions: null, partial: null, transaction: 0 };

/** The run's saved progress, checked field by field (what was dropped is said once the
 * panel is built). */
let droppedAtLoad = [];
const load = () => {
  let raw = null;
  try { raw = JSON.parse(localStorage.getItem(STORE) ?? 'null'); } catch { droppedAtLoad = ['run']; return null; }
  const { run: checked, dropped } = checkRun(raw);
  droppedAtLoad = dropped;
  return checked;
};
/** Saves the run's progress; a failure is said at once (the measured prisms are still
 * on the page, but a reload would lose them). */
const keep = () => {
  try {
    localStorage.setItem(STORE, JSON.stringify(run));
    if ($('run')?.dataset.unsaved) { delete $('run').dataset.unsaved; $('run-saved').textContent = ''; }
    return true;
  } catch {
    if ($('run')) {
      $('run').dataset.unsaved = 'true';
      $('run-saved').textContent = tr('run_not_saved');
    }
    return false;
  }
};

/** The pose ids already in the reflector text (`3a …` lines), as numbers; none while
 * the box holds an example (a run never goes on from an example's data: its first pose
 * puts the example aside). */
function posesInData() {
  const ids = new Set();
  if (deps.app.exampleTexts && 'in-points' in deps.app.exampleTexts) return ids;
  for (const m of deps.textOf('in-points').matchAll(/^\s*(\d+)[a-d]\b/gm)) ids.add(Number(m[1]));
  return ids;
}
function nextPose() {
  const done = posesInData();
  let n = 1;
  while (done.has(n)) n += 1;
  return n;
}

/** Opens the panel (built once) and shows the plan's poses. */
export async function openRun(d) {
  deps = d;
  tr = (key) => { const v = deps.t(key); return v === key ? (EN[key] ?? key) : v; };
  run = { ...run, ...(load() ?? {}) };
  if (!$('run')) build();
  if (droppedAtLoad.length) note(`${tr('run_state_repaired')}: ${droppedAtLoad.join(', ')}`, false);
  droppedAtLoad = [];
  // A run starts clean: the example's texts are put aside (said, and Undo brings them back).
  if (deps.app.exampleTexts) deps.replaceExample('in-points', () => tr('run_example_aside'));
  $('run').hidden = false;
  $('run').scrollIntoView?.({ block: 'start' });
  try {
    api = await deps.loadWhole();
  } catch (e) {
    say(`${deps.t('loading_whole_failed')}: ${e.message}`, false);
    return;
  }
  planRun();
  render();
}

/** The run's poses: the Plan mode's plan; without one, the tolerance's plan with the
 * number of poses asked for here (its default the number that plan needs). */
function planRun() {
  const params = planParams(deps.app, deps.readOptions());
  const own = !deps.app.plan;
  $('run-count-box').hidden = !own;
  if (own) {
    const needed = api.plan(params).poses;
    $('run-count-default').textContent = `${tr('run_count_default')} ${needed}`;
    const asked = Number.parseInt($('run-count').value, 10);
    if (!(asked >= 3)) $('run-count').value = String(run.poses ?? needed);
    params.poses = Math.min(10000, Math.max(3, Number.parseInt($('run-count').value, 10) || needed));
  }
  tilts = api.plan(params).tilts_deg ?? [];
}

function build() {
  const { el } = deps;
  const label = (key, text, input) => el('label', {}, [el('span', { 'data-i18n': key, text }), input]);
  const select = (id, options, value) => {
    const s = el('select', { id }, options.map(([v, key, text]) => el('option', { value: v, 'data-i18n': key, text })));
    s.value = value;
    return s;
  };
  const s = run.settings ?? {};
  const serial = typeof navigator !== 'undefined' && 'serial' in navigator;
  const section = el('section', { id: 'run', class: 'run', 'aria-live': 'polite' }, [
    el('h2', { 'data-i18n': 'run_title', text: 'Calibrate live' }),
    el('p', { class: 'note', 'data-i18n': 'run_about', text: 'The plan\'s poses, one after the other: tilt the target to the pose, wait for "still", press Measure. Each pose is checked against the earlier ones and added to the data as it is measured (saved at once); the run can stop and go on later.' }),
    el('div', { class: 'options' }, [
      label('run_protocol', 'Total station', select('run-protocol', [['geocom', 'run_geocom', 'Leica GeoCOM (TPS1200, TS/TM/MS)'], ['gsi_online', 'run_gsi', 'Leica GSI Online (older instruments)'], ['typed', 'run_typed', 'none: type or paste the prisms']], s.protocol ?? (serial ? 'geocom' : 'typed'))),
      label('live_baud', 'Baud rate', select('run-baud', [1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200].map((b) => [b, null, String(b)]), s.baud ?? 9600)),
      label('live_parity', 'Parity', select('run-parity', [['none', 'parity_none', 'none (8N1)'], ['even', 'parity_even', 'even (8E1)'], ['odd', 'parity_odd', 'odd (8O1)']], s.parity ?? 'none')),
      label('run_terminator', 'Line end', select('run-terminator', [['\r\n', null, 'CR LF'], ['\r', null, 'CR'], ['\n', null, 'LF']], s.terminator ?? '\r\n')),
      label('run_timeout', 'Reply within (s)', el('input', { id: 'run-timeout', type: 'number', min: 0.5, step: 0.5, value: s.timeout_s ?? 8 })),
      label('run_attempts', 'Attempts per request', el('input', { id: 'run-attempts', type: 'number', min: 1, max: 10, step: 1, value: s.attempts ?? 3 })),
      el('label', { class: 'check' }, [el('input', { id: 'run-atr', type: 'checkbox', checked: s.atr ?? false }), el('span', { 'data-i18n': 'run_atr', text: 'Motorised with ATR: later poses turn to the first pose\'s directions' })]),
      el('label', { class: 'check' }, [el('input', { id: 'run-repeat', type: 'checkbox', checked: s.repeat ?? true }), el('span', { 'data-i18n': 'run_repeat', text: 'Shoot pose 1\'s prisms again to measure the random part per prism' })]),
      label('run_repeats', 'Extra shots per prism', el('input', { id: 'run-repeats', type: 'number', min: 1, max: 10, step: 1, value: s.repeats ?? 3 })),
      el('label', { class: 'check' }, [el('input', { id: 'run-coordinates', type: 'checkbox', checked: s.coordinates ?? false }), el('span', { 'data-i18n': 'run_coordinates', text: 'Coordinates from the instrument\'s station setup (GeoCOM 2082; otherwise Hz, V, distance in the instrument\'s frame)' })]),
      el('button', { id: 'run-connect', type: 'button', disabled: !serial, onclick: connect, 'data-i18n': 'run_connect', text: 'Connect total station' }),
      el('button', { id: 'run-disconnect', type: 'button', class: 'secondary', disabled: true, onclick: () => drop(tr('run_disconnected'), true), 'data-i18n': 'live_disconnect', text: 'Disconnect' }),
      el('button', { id: 'run-exchange', type: 'button', class: 'secondary', disabled: true, onclick: downloadExchange, 'data-i18n': 'run_download_exchange', text: 'Download the exchange' }),
    ]),
    // Without a plan from the Plan mode: how many poses this run measures.
    el('div', { id: 'run-count-box', class: 'options', hidden: true }, [
      label('run_count', 'Poses to measure', el('input', { id: 'run-count', type: 'number', min: 3, max: 10000, step: 1 })),
      el('span', { id: 'run-count-default', class: 'note' }),
    ]),
    el('div', { class: 'scroll' }, el('table', { id: 'run-poses' })),
    el('p', { id: 'run-current', class: 'run-current' }),
    el('p', { id: 'run-live', class: 'live-now' }),
    el('p', { id: 'run-far', class: 'caution', 'aria-live': 'polite' }),
    el('div', { class: 'toolbar' }, [
      el('button', { id: 'run-measure', type: 'button', onclick: measure }),
      el('button', { id: 'run-reconnect', type: 'button', hidden: true, onclick: connect, 'data-i18n': 'run_reconnect', text: 'Reconnect' }),
      el('button', { id: 'run-stop', type: 'button', class: 'secondary', disabled: true, onclick: () => { stopAsked = true; }, 'data-i18n': 'run_stop', text: 'Stop' }),
      el('button', { id: 'run-remeasure', type: 'button', class: 'secondary', hidden: true, onclick: remeasure, 'data-i18n': 'run_remeasure', text: 'Measure the pose again' }),
      el('button', { id: 'run-add-anyway', type: 'button', class: 'secondary', hidden: true, onclick: () => add(true), 'data-i18n': 'run_add_anyway', text: 'Add it anyway' }),
    ]),
    // Status and errors beside the Measure button, with the next step.
    el('p', { id: 'run-status', class: 'note', 'aria-live': 'polite' }, serial ? [] : [tr('run_no_serial')]),
    el('p', { id: 'run-next', class: 'note' }),
    el('p', { id: 'run-saved', class: 'fail', 'aria-live': 'assertive' }),
    el('div', { id: 'run-typed-box', class: 'options' }, [
      label('run_prisms', 'Prisms a, b, c, d of this pose (E N H per line)', el('textarea', { id: 'run-typed', rows: 4, cols: 40, spellcheck: 'false' })),
      label('run_reading', 'Reading of this pose (x y), when the inclinometer is not connected', el('input', { id: 'run-reading', type: 'text', size: 20 })),
    ]),
    el('p', { id: 'run-check', class: 'note' }),
    el('p', { id: 'run-random', class: 'note' }),
    el('p', { id: 'run-needed', class: 'note' }),
    el('ol', { id: 'run-log', class: 'run-log' }),
  ]);
  const inputs = $('inputs');
  inputs.insertBefore(section, inputs.querySelector('.texts'));
  $('run-count').addEventListener('change', () => {
    run.poses = Number.parseInt($('run-count').value, 10) || null;
    keep();
    planRun();
    render();
  });
  for (const id of ['run-protocol', 'run-baud', 'run-parity', 'run-terminator', 'run-timeout', 'run-attempts', 'run-atr', 'run-coordinates', 'run-repeat', 'run-repeats']) {
    $(id).addEventListener('change', () => { saveSettings(); render(); });
  }
  deps.translate(section);
  // The report is recomputed after each pose (and a change of language): the checklist
  // and the poses still needed follow it.
  new MutationObserver(() => { if (document.body.dataset.report === 'current' && !$('run').hidden) render(); })
    .observe(document.body, { attributes: true, attributeFilter: ['data-report'] });
  setInterval(showLive, 250);
}

function saveSettings() {
  run.settings = {
    protocol: $('run-protocol').value, baud: Number($('run-baud').value), parity: $('run-parity').value,
    terminator: $('run-terminator').value, timeout_s: Number($('run-timeout').value) || 8,
    attempts: Math.min(10, Math.max(1, Math.round(Number($('run-attempts').value) || 3))), atr: $('run-atr').checked,
    coordinates: $('run-coordinates').checked, repeat: $('run-repeat').checked,
    repeats: Math.min(10, Math.max(1, Math.round(Number($('run-repeats').value) || 3))),
  };
  keep();
  return run.settings;
}

function say(text, ok = true, next = '') {
  $('run-status').textContent = text;
  $('run-status').className = ok ? 'note' : 'note fail';
  $('run-next').textContent = next;
}
/** A line of the run's log (what each reply made known), newest last. */
function note(text, ok = true) {
  const log = $('run-log');
  log.append(deps.el('li', { class: ok ? '' : 'fail', text }));
  while (log.children.length > 12) log.firstChild.remove();
}

/** The live reading as the fit reads it, by the core (`livePose`): the samples' mean
 * converted as a reading of the set kind is converted for the fit, Δ against the pose's
 * planned tilt in the same angles, "still" by the log's plateau rule with the log
 * settings, and a pose far from its plan said. `null` without samples. */
function liveNow() {
  const samples = deps.liveSamples();
  if (!samples.length || !api) return null;
  const flat = new Float64Array(samples.length * 3);
  samples.forEach((x, k) => { flat[3 * k] = x.t; flat[3 * k + 1] = x.v[0]; flat[3 * k + 2] = x.v[1]; });
  const o = deps.readOptions();
  return api.livePose(flat, {
    reading_kind: o.reading_kind,
    spread_deg: o.log?.spread_deg,
    min_duration_s: o.log?.min_duration_s,
    planned_deg: tilts,
    pose_index: nextPose() - 1,
  });
}

/** The live reading against the pose's tilt, and "still". */
function showLive() {
  if (!$('run') || $('run').hidden) return;
  const target = tilts[nextPose() - 1];
  const r = liveNow();
  if (!r) { $('run-live').textContent = tr('run_no_live'); $('run-far').textContent = ''; return; }
  const angles = r.angles_deg;
  const now = angles ? `${angles.roll_deg.toFixed(3)}° / ${angles.pitch_deg.toFixed(3)}°` : deps.msg(r.problem);
  const raw = deps.readOptions().reading_kind === 'tilts' ? ` (θx ${r.last[0].toFixed(3)}° θy ${r.last[1].toFixed(3)}°)` : '';
  const vs = target && r.delta_deg ? `  ·  ${tr('run_set')} ${target.roll_deg.toFixed(2)}° / ${target.pitch_deg.toFixed(2)}°  (Δ ${r.delta_deg.roll_deg.toFixed(2)}° / ${r.delta_deg.pitch_deg.toFixed(2)}°)` : '';
  $('run-live').textContent = `${tr('run_now')} ${now}${raw}${vs}  ·  ${tr(r.still ? 'run_still' : 'run_moving')}`;
  $('run-live').dataset.still = String(r.still);
  // Said before it is measured, beside the Measure button.
  $('run-far').textContent = r.far ? `⚠ ${deps.msg(r.far)}` : '';
  $('run-far').dataset.far = String(Boolean(r.far));
}

/** The checklist, the current pose and the Measure button as the data now stand. */
function render() {
  if (!$('run')) return;
  const { el } = deps;
  const done = posesInData();
  const n = nextPose();
  // A long plan shows the poses around the current one; the rest are counted.
  const from = Math.max(0, Math.min(n - 4, tilts.length - 10));
  const to = Math.min(tilts.length, from + 10);
  const rows = tilts.slice(from, to).map((x, k) => {
    const i = from + k;
    const id = i + 1;
    const state = done.has(id) ? tr('run_measured') : run.partial?.pose === id ? `${tr('run_partial')}: ${Object.keys(run.partial.prisms).join(', ')}` : tr('run_todo');
    return el('tr', { class: id === n ? 'current' : '' }, [el('td', { text: String(id) }), el('td', { text: x.roll_deg.toFixed(2) }), el('td', { text: x.pitch_deg.toFixed(2) }), el('td', { text: done.has(id) ? '☑' : '☐' }), el('td', { text: state })]);
  });
  const [roll, pitch] = [deps.t('angle_roll'), deps.t('angle_pitch')];
  const head = el('tr', {}, [tr('run_pose'), `${roll} (°)`, `${pitch} (°)`, '', ''].map((h) => el('th', { text: h })));
  const more = (a, b) => (b > a ? el('tr', { class: 'more' }, el('td', { colspan: 5, text: `${tr('run_pose')} ${a}–${b}: ${[...done].filter((d) => d >= a && d <= b).length} / ${b - a + 1} ${tr('run_measured')}` })) : null);
  $('run-poses').dataset.poses = String(tilts.length);
  $('run-poses').replaceChildren(el('thead', {}, head), el('tbody', {}, [more(1, from), ...rows, more(to + 1, tilts.length)].filter(Boolean)));
  const typed = $('run-protocol').value === 'typed' || !link;
  $('run-typed-box').hidden = !typed;
  const target = tilts[n - 1];
  const missing = missingPrisms(n);
  const motorised = motorisedNow(n);
  let current = `${tr('run_pose')} ${n}${target ? `: ${tr('run_set')} ${roll} ${target.roll_deg.toFixed(2)}°, ${pitch} ${target.pitch_deg.toFixed(2)}°` : ''}`;
  if (run.partial?.pose === n) current += ` · ${tr('run_missing')}: ${missing.join(', ')}`;
  if (!typed && !motorised) current += ` · ${tr('run_aim')} ${missing[0]}, ${tr('run_then')} ${tr('run_measure_prism')} ${missing[0]}`;
  $('run-current').textContent = current;
  const button = $('run-measure');
  button.textContent = typed || motorised ? `${tr('run_measure')} ${n}` : `${tr('run_measure_prism')} ${missing[0]} (${tr('run_pose')} ${n})`;
  // While a link is down Measure waits for it (typed prisms need "none" as the station).
  const down = linkDown && $('run-protocol').value !== 'typed';
  button.disabled = busy || down;
  $('run-reconnect').hidden = !down;
  button.dataset.pose = String(n);
  showNeeded();
}

function reflectorCount() {
  return Number($('opt-reflectors').value) === 3 ? 3 : 4;
}
function missingPrisms(n) {
  const have = run.partial?.pose === n ? run.partial.prisms : {};
  return LETTERS.slice(0, reflectorCount()).filter((l) => !have[l]);
}
/** Whether this pose is measured by turning to stored directions (GeoCOM with ATR, after
 * the first pose's directions were stored). */
function motorisedNow(n) {
  return link?.protocol === 'geocom' && $('run-atr').checked && Boolean(run.directions) && n > 1;
}

/** "Poses still needed" of the model in use, from the report as it is now. */
function showNeeded() {
  const report = deps.app.last;
  const model = report?.models?.find((m) => m.id === deps.app.model) ?? report?.models?.find((m) => m.id === report.recommended);
  const more = model?.more_poses;
  const left = tilts.length - [...posesInData()].filter((id) => id <= tilts.length).length;
  const plan = left > 0 ? `${left} / ${tilts.length}` : tr('run_all_done');
  const c = deps.t('colon');
  $('run-needed').textContent = `${tr('run_still_needed')}${c}${plan}${more ? ` · ${model.id}${c}${deps.msg(more.message)}` : ''}`;
}

// --- The serial link --------------------------------------------------------------

async function connect() {
  const s = saveSettings();
  if (s.protocol === 'typed') return;
  let l;
  try {
    l = await openStation({ baudRate: s.baud, parity: s.parity }, (flood) => {
      if (link?.line === l) lost(flood ? tr(`run_flood_${flood}`) : tr('run_lost'), false);
    });
  } catch (e) {
    say(`${tr('run_failed_open')}: ${e.message}`, false);
    return;
  }
  link = { line: l, protocol: s.protocol };
  links.push(l);
  linkDown = false;
  $('run-connect').disabled = true;
  $('run-disconnect').disabled = false;
  $('run-exchange').disabled = false;
  say(tr('run_connected'));
  delete $('run-status').dataset.connected;
  // The link, ATR on (where ticked), the instrument's name and serial number: the core's
  // Connect steps (src/instrument/connect.rs).
  let step = api.connectStart({ protocol: s.protocol, atr: s.protocol === 'geocom' && s.atr, terminator: s.terminator }, run.transaction);
  busy = true;
  render();
  try {
    while (step.stage !== 'done') {
      const reply = step.send ? await l.exchange(step.send, s.timeout_s * 1000) : await l.next(s.timeout_s * 1000);
      step = api.connectReply(step, reply);
      for (const m of step.said) note(deps.msg(m), step.stage !== 'done' || step.link_ok);
    }
  } catch {
    busy = false;
    render();
    return; // lost while connecting: said by lost()
  }
  busy = false;
  run.transaction = step.transaction;
  const c = deps.t('colon');
  const who = [step.name, step.serial ? `${tr('run_serial_no')} ${step.serial}` : ''].filter(Boolean).join(', ');
  const line = `${tr('run_connected')}${c}${step.link_ok ? (who || tr('run_link_ok')) : tr('run_no_link')}${step.atr_on ? ` · ${tr('run_atr_on')}` : ''}`;
  say(line, step.link_ok && step.atr_on !== false, step.said.length ? step.said.map(deps.msg).join(' · ') : '');
  $('run-status').dataset.connected = step.link_ok ? 'ok' : 'no';
  if (step.link_ok) recordInstrument(step, s);
  render();
}

/** The instrument and the station settings used, into the job's "Total station" field
 * (saved, linked and printed with the report); a name typed there is kept in front. */
function recordInstrument(step, s) {
  const parity = { none: '8N1', even: '8E1', odd: '8O1' }[s.parity] ?? s.parity;
  const said = [
    [step.name ? `Leica ${step.name}` : 'Leica', step.serial ? `S/N ${step.serial}` : ''].filter(Boolean).join(' '),
    `${s.protocol === 'geocom' ? 'GeoCOM' : 'GSI Online'} ${s.baud} ${parity}`,
    step.atr_on ? 'ATR' : '',
    s.coordinates ? '2082' : '',
  ].filter(Boolean).join(', ');
  const field = $('inst-total-station');
  // What was typed, without the bracket an earlier Connect wrote.
  const typed = field.value.replace(/\s*(·\s*)?\[[^\]]*\]\s*$/, '').trim();
  const value = `${typed ? `${typed} · ` : ''}[${said}]`;
  if (field.value === value) return;
  field.value = value;
  field.dispatchEvent(new Event('input', { bubbles: true }));
}

/** Every line sent and received on this visit's links, with its time, as a file. */
function downloadExchange() {
  const text = links.map((l, k) => `# link ${k + 1}\n${l.exchangeText()}`).join('');
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
  a.download = `total-station-exchange-${new Date().toISOString().slice(0, 19).replaceAll(':', '')}.txt`;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 0);
}

/** The link is gone (lost, or closed by Disconnect): said; what was measured is kept. */
function lost(why, ok) {
  link = null;
  // An unexpected loss leaves Measure disabled until the link is back.
  linkDown = !ok;
  $('run-connect').disabled = false;
  $('run-disconnect').disabled = true;
  say(why, ok);
  render();
}

async function drop(why, ok) {
  const l = link?.line;
  if (!l) return;
  lost(why, ok);
  await l.close();
}

const exchange = (line, ms) => (link ? link.line.exchange(line, ms) : Promise.reject(new Error('lost')));
const nextLine = (ms) => (link ? link.line.next(ms) : Promise.reject(new Error('lost')));

// --- Measuring --------------------------------------------------------------------

/** One prism to the end: its point and Hz, V, slope distance, or null (the reason said). */
async function prism(letter, n) {
  const s = run.settings;
  const k = LETTERS.indexOf(letter);
  const motorised = motorisedNow(n);
  const geocom = link.protocol === 'geocom';
  let step = api.prismStart({ protocol: link.protocol, aim_rad: motorised ? run.directions[k] : null, atr: geocom && s.atr, coordinates: geocom && s.coordinates, max_attempts: s.attempts, terminator: s.terminator }, run.transaction);
  let line = step.send;
  // The reply's time limit runs from the request: lines that are not its reply (ignored)
  // do not extend it, and every 50 of them the page gets a turn.
  let deadline = 0;
  let ignored = 0;
  for (;;) {
    if (line) deadline = performance.now() + s.timeout_s * 1000;
    const left = deadline - performance.now();
    const reply = line ? await exchange(line, s.timeout_s * 1000) : left > 0 ? await nextLine(left) : null;
    step = api.prismReply(step, reply);
    for (const m of step.said) note(`${letter}: ${deps.msg(m)}`, step.stage !== 'failed');
    if (step.stage === 'done' || step.stage === 'failed') break;
    line = step.send;
    if (step.ignored && (ignored += 1) % 50 === 0) await pause();
  }
  run.transaction = step.transaction;
  // GSI Online: the replies of requests that timed out come late; read and drop them
  // before the next request, so none becomes the next prism.
  if (step.unanswered > 0) await link.line.drain(step.unanswered, s.timeout_s * 1000);
  const dropped = link.line.dropped();
  if (dropped > (link.dropped ?? 0)) {
    link.dropped = dropped;
    $('run-exchange').dataset.dropped = String(dropped);
    note(`${dropped} ${tr('run_dropped')}`, false);
  }
  if (step.stage === 'done') return { point: step.point, polar: step.polar };
  say(`${tr('run_pose')} ${n}${letter}: ${step.said.map(deps.msg).join(' · ')}`, false, step.next_step ? deps.msg(step.next_step) : '');
  return null;
}

/** "Measure": the missing prisms of the current pose (one, when aimed by hand), with the
 * inclinometer's samples over the same interval; the pose checked and added when all are
 * there. */
async function measure() {
  const n = nextPose();
  if (!link) { typedPose(n); return; }
  if (run.partial?.pose !== n) run.partial = { pose: n, prisms: {}, samples: [], from: null };
  const p = run.partial;
  busy = true;
  $('run').dataset.busy = 'true';
  stopAsked = false;
  $('run-stop').disabled = false;
  render();
  p.from ??= deps.liveSamples().at(-1)?.t ?? null;
  try {
    const todo = motorisedNow(n) ? missingPrisms(n) : missingPrisms(n).slice(0, 1);
    if (motorisedNow(n)) say(`${tr('run_turning')} ${n}…`);
    for (const letter of todo) {
      if (stopAsked) { say(tr('run_stopped')); break; }
      const got = await prism(letter, n);
      if (!got) break;
      const { point } = got;
      p.prisms[letter] = point;
      // The direction to turn to for this prism in later poses: the instrument's own.
      if (got.polar) {
        (p.polar ??= {})[letter] = [got.polar[0], got.polar[1]];
        (p.repeatsFirst ??= {})[letter] = got.polar[2];
      }
      note(`${tr('run_pose')} ${n}${letter}: ${point.map((v) => v.toFixed(4)).join(' ')}`);
      keep();
      if (n === 1 && run.settings.repeat) await repeatShots(p, letter, n);
    }
  } catch {
    // The link went: drop() has said so; the prisms measured are kept.
  }
  collectSamples(p);
  busy = false;
  $('run').dataset.busy = 'false';
  $('run-stop').disabled = true;
  keep();
  if (!missingPrisms(n).length) finishPose(n);
  render();
}

/** Pose 1's prism `letter` shot again without turning away (the setting's number of
 * times): its slope distances, for the random part per prism. */
async function repeatShots(p, letter, n) {
  const first = p.repeatsFirst?.[letter];
  // Coordinates from the station setup give no slope distance to repeat.
  if (typeof first !== 'number') { (p.repeats ??= {})[letter] = []; return; }
  const shots = [first];
  for (let r = 0; r < run.settings.repeats; r += 1) {
    if (stopAsked) break;
    const again = await prism(letter, n);
    if (!again?.polar) break;
    shots.push(again.polar[2]);
    note(`${tr('run_pose')} ${n}${letter} ${tr('run_repeat_shot')} ${r + 2}: ${again.polar[2].toFixed(4)} m`);
  }
  (p.repeats ??= {})[letter] = shots;
  keep();
}

/** The random part per prism from pose 1's repeated shots (the core's estimate), into the
 * survey setting the fit, its verdict and the plan use; said here and by them. */
function useRepeats(p) {
  if (!p.repeats || !run.settings?.repeat) return;
  const lists = LETTERS.map((l) => p.repeats[l]).filter((v) => Array.isArray(v) && v.length);
  const out = $('run-random');
  if (!lists.length) { out.textContent = tr('run_repeats_no_distance'); out.className = 'note caution'; return; }
  const r = api.randomPartFromRepeats(lists);
  if (!r.estimate) { out.textContent = r.problems.map(deps.msg).join(' · '); out.className = 'note caution'; return; }
  const e = r.estimate;
  deps.setRandomPartMeasured(e);
  const field = $('opt-dist-random');
  field.value = e.distance_random_mm.toFixed(2);
  field.dispatchEvent(new Event('input', { bubbles: true }));
  out.textContent = `${tr('run_random_measured')}: ${e.distance_random_mm.toFixed(2)} mm (95 %: ${e.low_mm.toFixed(2)}–${e.high_mm.toFixed(2)} mm, ${e.shots} shots): ${tr('run_random_used')}`;
  out.className = 'note';
  out.dataset.randomMm = e.distance_random_mm.toFixed(2);
  note(out.textContent);
}

/** The inclinometer samples since the pose's measurement began. */
function collectSamples(p) {
  if (p.from === null) return;
  const got = deps.liveSamples().filter((s) => s.t > p.from).map((s) => s.v);
  p.samples.push(...got);
  p.from = deps.liveSamples().at(-1)?.t ?? p.from;
}

/** A pose whose prisms are all measured: its reading, the check, then added. */
function finishPose(n) {
  const p = run.partial;
  if (!p.samples.length) {
    const typed = readingTyped();
    if (!typed) { $('run-check').textContent = `${tr('run_no_samples')} · ${tr('run_need_reading')}`; $('run-typed-box').hidden = false; return; }
    p.samples = [typed];
  }
  if (n === 1 && link?.protocol === 'geocom') {
    run.directions = LETTERS.slice(0, reflectorCount()).map((l) => p.polar?.[l] ?? api.directionOf(p.prisms[l]));
    if ($('run-atr').checked) note(tr('run_motorised_first'));
  }
  if (n === 1) useRepeats(p);
  check(n);
}

function readingTyped() {
  const v = ($('run-reading').value.match(/[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?/g) ?? []).map(Number);
  return v.length >= 2 ? [v[0], v[1]] : null;
}

/** The rigid-target check of the pose against the poses in the data, at once. */
function check(n) {
  const p = run.partial;
  const four = LETTERS.map((l) => p.prisms[l] ?? null);
  const ds = api.datasetFromText({ points: deps.textOf('in-points'), readings: deps.textOf('in-readings'), references: '', options: deps.readOptions() });
  const earlier = (ds.dataset?.poses ?? []).filter((q) => q.reflectors).map((q) => [q.reflectors.a, q.reflectors.b, q.reflectors.c, q.reflectors.d ?? null]);
  const tol = Number($('opt-rigid').value) || 2;
  const c = api.poseCheck(earlier, four, tol);
  const out = $('run-check');
  if (c && !c.ok) {
    out.textContent = `${tr('run_pose')} ${n} ${tr('run_misfit')} ${c.worst_pair} ${c.max_deviation_mm.toFixed(1)} mm (> ${tol} mm); ${tr('run_suspect')} ${c.suspect}`;
    out.className = 'note fail';
    out.dataset.check = 'misfit';
    $('run-remeasure').hidden = false;
    $('run-add-anyway').hidden = false;
    return;
  }
  out.textContent = c ? `${tr('run_pose')} ${n} ${tr('run_fits')} ${c.max_deviation_mm.toFixed(2)} mm (${c.worst_pair})` : '';
  out.className = 'note';
  out.dataset.check = 'fits';
  add(false);
}

/** Adds the measured pose to the texts (the example's are put aside first). */
function add(anyway) {
  const p = run.partial;
  if (!p) return;
  const n = p.pose;
  const prisms = LETTERS.filter((l) => p.prisms[l]).map((l) => [l, p.prisms[l]]);
  const lines = api.poseLines(String(n), prisms, p.samples);
  deps.replaceExample('in-points');
  for (const [id, text] of [['in-points', lines.points], ['in-readings', lines.readings]]) {
    const box = $(id);
    box.value = `${box.value}${box.value && !box.value.endsWith('\n') ? '\n' : ''}${text}`;
    box.dispatchEvent(new Event('input', { bubbles: true }));
  }
  run.partial = null;
  keep();
  $('run-remeasure').hidden = true;
  $('run-add-anyway').hidden = true;
  $('run-typed').value = '';
  $('run-reading').value = '';
  note(`${tr('run_pose')} ${n} ${tr('run_added')}${anyway ? ` (${tr('run_misfit')})` : ''}`);
  say(`${tr('run_pose')} ${n} ${tr('run_added')}`);
  $('run').dataset.added = String(n);
  render();
}

function remeasure() {
  run.partial = null;
  keep();
  $('run-check').textContent = '';
  $('run-remeasure').hidden = true;
  $('run-add-anyway').hidden = true;
  render();
}

/** A pose typed or pasted: the last three numbers of each line are E, N, H. */
function typedPose(n) {
  const rows = $('run-typed').value.split('\n').map((l) => (l.match(/[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?/g) ?? []).map(Number)).filter((v) => v.length >= 3);
  if (rows.length < 3 || rows.length > 4) { say(tr('run_need_prisms'), false); return; }
  const live = liveNow();
  const reading = live ? live.mean : readingTyped();
  if (!reading) { say(tr('run_need_reading'), false); return; }
  run.partial = { pose: n, prisms: Object.fromEntries(rows.map((v, i) => [LETTERS[i], v.slice(-3)])), samples: [reading], from: null };
  check(n);
}
