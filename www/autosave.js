// Nothing lost, with any number of tabs. Each tab has its own slot (its id is kept in
// sessionStorage, which a reload or a restored crash keeps and other tabs do not see);
// the slot's work is in localStorage, so that it outlives the tab: "Recent work" lists
// the last RECENT_MAX slots by their job fields and date, across tabs and restarts.
// Destructive actions (clear, load example, open a link or a recent data set) can be
// undone; the state they replaced is kept per tab too.
//
// boot.js reads TAB and WORK too, to choose the wasm module to start with.

const TAB = 'inclinocal.tab';
const WORK = 'inclinocal.work.';
const INDEX = 'inclinocal.recent.v2';
const PREVIOUS = 'inclinocal.previous.v2';
/** The single origin-wide slot of earlier versions: moved into Recent work once. */
const LEGACY = 'inclinocal.autosave.v1';
const DELAY_MS = 400;
const MAX_UNDO = 20;
export const RECENT_MAX = 8;
/** Texts longer than this (in all) are not saved: the browser's storage holds about 5
 * million characters per site, and writing tens of megabytes (a long sensor log) froze
 * the page for most of a second. */
export const MAX_SAVED_CHARS = 4_000_000;

let timer = null;
let pending = null;
const undoStack = [];
let onProblem = () => {};
let onChange = () => {};
let channel = null;
/** Ids other open tabs said they have (answers to `ask`). */
const heard = new Set();
/** The slots of the tabs open now (each holds a Web Lock named after its slot while it
 * is open, released when it closes or crashes): never evicted to make room. */
let openIds = new Set();
const LOCK = 'inclinocal.open.';
/** The last state given to `save`, written again when another tab removed this slot. */
let lastState = null;

function holdSlot(id) {
  navigator.locks?.request(`${LOCK}${id}`, () => new Promise(() => {})).catch(() => {});
}

function refreshOpen() {
  navigator.locks?.query?.().then((q) => {
    openIds = new Set((q.held ?? []).map((l) => l.name).filter((n) => n?.startsWith(LOCK)).map((n) => n.slice(LOCK.length)));
  }).catch(() => {});
}

const newId = () => `${Date.now().toString(36)}${Math.random().toString(36).slice(2, 8)}`;

function session(key, value) {
  try {
    if (value === undefined) return sessionStorage.getItem(key);
    sessionStorage.setItem(key, value);
  } catch { /* private mode */ }
  return null;
}

/** A saved state is written in parts of at most this many characters, one part per
 * task when it is large, then a head naming them: one `setItem` of 2 MB held the page for
 * 90 ms. The head is written last and the previous generation removed only after it, so
 * a page closed midway, or a storage that fills up, keeps the previous whole state. */
export const PART_CHARS = 200_000;

/** The texts saved as pieces of their own: a damaged part loses only its piece. */
const TEXT_PIECES = ['points', 'readings', 'references', 'apply_text'];

/** FNV-1a (32 bits) of a string's code units: a part cut short or altered reads as
 * damaged, never as other work. */
function checksum(text) {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i += 1) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/** The pieces of the last state read that could not be restored ('settings', a text's
 * name, or 'all'), for the page to name. */
let damage = [];

/** The state under `key` and the pieces lost (`{ state, lost }`), null when there is
 * none. Reads the head-and-parts form (each part checked against its length and
 * checksum), the earlier parts form and a plain JSON text. */
function readSaved(key) {
  const raw = localStorage.getItem(key);
  if (!raw) return null;
  let head = null;
  try { head = JSON.parse(raw); } catch { return { state: null, lost: ['all'] }; }
  if (!head || typeof head !== 'object' || !('parts' in head)) return { state: head, lost: [] };
  if (!Array.isArray(head.pieces)) {
    // The earlier form: one JSON text cut in parts.
    const parts = [];
    for (let i = 0; i < head.parts; i += 1) {
      const p = localStorage.getItem(`${key}.${head.gen}.${i}`);
      if (p === null) return { state: null, lost: ['all'] };
      parts.push(p);
    }
    try { return { state: JSON.parse(parts.join('')), lost: [] }; } catch { return { state: null, lost: ['all'] }; }
  }
  const lost = [];
  let state = null;
  const texts = {};
  for (const piece of head.pieces) {
    let text = '';
    let whole = Number.isInteger(piece.from) && Number.isInteger(piece.to);
    for (let i = piece.from; whole && i < piece.to; i += 1) {
      const p = localStorage.getItem(`${key}.${head.gen}.${i}`);
      if (p === null || p.length !== head.lens?.[i] || checksum(p) !== head.sums?.[i]) whole = false;
      else text += p;
    }
    if (piece.name === 'settings') {
      try { state = whole ? JSON.parse(text) : null; } catch { state = null; }
      if (!state || typeof state !== 'object') { state = null; lost.push('settings'); }
    } else if (whole) {
      texts[piece.name] = text;
    } else {
      lost.push(piece.name);
    }
  }
  if (!state && !Object.keys(texts).length) return { state: null, lost: ['all'] };
  // The fields in the order they were saved (the "unchanged" check compares the JSON).
  const all = { ...(state ?? { v: 1 }), ...texts };
  const order = Array.isArray(head.keys) ? head.keys.filter((k) => k in all) : [];
  const out = {};
  for (const k of [...order, ...Object.keys(all)]) if (!(k in out)) out[k] = all[k];
  return { state: out, lost };
}

/** The JSON texts this page wrote or read under each key (the "unchanged" check without
 * reading megabytes back). */
const known = new Map();

function read(key) {
  try {
    const got = readSaved(key);
    damage = got?.lost ?? [];
    if (got?.state && !damage.length) known.set(key, JSON.stringify(got.state));
    return got?.state ?? null;
  } catch { return null; }
}

/** What the last read of saved work could not restore: `[]`, piece names, or `['all']`. */
export function savedDamage() {
  return damage;
}

/** Removes the parts of `key` of every generation but `keep` (all when `keep` is null). */
function dropParts(key, keep = null) {
  try {
    const gens = new Set();
    for (let i = 0; i < localStorage.length; i += 1) {
      const k = localStorage.key(i);
      if (k?.startsWith(`${key}.`)) gens.add(k.slice(key.length + 1).split('.')[0]);
    }
    gens.delete(keep);
    for (const g of gens) removeGen(key, g);
  } catch { /* storage blocked */ }
}

function removeGen(key, gen) {
  try {
    for (let i = 0; localStorage.getItem(`${key}.${gen}.${i}`) !== null; i += 1) localStorage.removeItem(`${key}.${gen}.${i}`);
  } catch { /* storage blocked */ }
}

/** This tab's id (made on first use). */
function tabId() {
  let id = session(TAB);
  if (!id) {
    id = newId();
    session(TAB, id);
  }
  return id;
}

function index() {
  const list = read(INDEX);
  return Array.isArray(list) ? list.filter((e) => e && typeof e.id === 'string') : [];
}

/**
 * Writes the text `text` under `key`; when the storage is full, drops the oldest recent
 * entries (never this tab's) until it fits. Returns false, and says so (unless `quiet`),
 * when it cannot.
 */
function write(key, text, quiet = false) {
  for (;;) {
    try {
      localStorage.setItem(key, text);
      return true;
    } catch (e) {
      const list = index();
      const oldest = list.filter((x) => x.id !== session(TAB) && !openIds.has(x.id)).pop();
      const full = e?.name === 'QuotaExceededError' || e?.code === 22;
      if (!full || !oldest) {
        if (!quiet) onProblem(full ? 'storage_full' : 'storage_unavailable');
        return false;
      }
      forget(oldest.id);
      onProblem('storage_trimmed');
    }
  }
}

function forget(id) {
  dropParts(WORK + id);
  known.delete(WORK + id);
  try { localStorage.removeItem(WORK + id); } catch { /* nothing to do */ }
  try { localStorage.setItem(INDEX, JSON.stringify(index().filter((e) => e.id !== id))); } catch { /* idem */ }
}

/** The first line of `text` that is not blank or a comment, without reading it all. */
function firstDataLine(text) {
  for (let at = 0; at < text.length;) {
    const end = text.indexOf('\n', at);
    const line = text.slice(at, end < 0 ? text.length : end).trim();
    if (line && !line.startsWith('#') && !line.startsWith('//')) return line;
    if (end < 0) break;
    at = end + 1;
  }
  return '';
}

/** A name for a data set: its job fields, else the first data line of its readings. */
export function nameOf(state) {
  const i = state.instruments ?? {};
  const job = [i.site, i.target, i.inclinometer, i.operator].map((s) => (s ?? '').trim()).filter(Boolean).join(' · ');
  if (job) return job;
  return firstDataLine(state.readings || state.references || state.points || '').slice(0, 40);
}

/** Non-blank lines of `text`. */
function lineCount(text) {
  let n = 0;
  for (const l of (text ?? '').split('\n')) if (l.trim()) n += 1;
  return n;
}

const textChars = (state) => ['points', 'readings', 'references', 'apply_text'].reduce((n, k) => n + (state[k]?.length ?? 0), 0);

/** Flushes done so far, in the body's `data-saved` once each is done (written, found
 * unchanged or refused); the body's `data-saving` is "pending" from an edit until its
 * flush and "done" after it: the signals tests wait for instead of the autosave's delay. */
let flushes = 0;

function signal(saving) {
  const body = globalThis.document?.body;
  if (!body) return;
  body.dataset.saving = saving;
  body.dataset.saved = String(flushes);
}

function flushed() {
  flushes += 1;
  signal(pending || inFlight ? 'pending' : 'done');
}

/** A state being written in parts: `{ key, text, entry, gen, next }`. */
let inFlight = null;
let partTimer = null;

/**
 * Writes the last edit. `now` (the page hidden or closed, a recent entry opened): all of
 * it in this task; else a large state is written part by part. A later edit supersedes a
 * state still being written.
 */
export function flush(now = true) {
  if (!pending) {
    if (now) finishParts(true);
    return;
  }
  const state = pending;
  pending = null;
  clearTimeout(timer);
  if (inFlight) removeGen(inFlight.key, inFlight.gen);
  inFlight = null;
  try {
    store(state, now);
  } finally {
    if (!inFlight) flushed();
  }
}

function store(state, now) {
  if (textChars(state) > MAX_SAVED_CHARS) {
    onProblem('storage_too_large');
    return;
  }
  const id = tabId();
  const key = WORK + id;
  const text = JSON.stringify(state);
  // Unchanged work (a reload restoring it) keeps its date in Recent work.
  if (known.get(key) === text) return;
  const entry = { id, name: nameOf(state), saved_at: new Date().toISOString(), lines: lineCount(state.readings) + lineCount(state.references), mode: state.mode };
  // A small state in one write (one setItem is whole or not at all), the parts of a
  // larger one's earlier generation removed after it.
  if (text.length <= PART_CHARS) {
    if (!write(key, text)) return;
    dropParts(key);
    known.set(key, text);
    listed(entry);
    return;
  }
  // A large one: the settings (everything but the big texts) and each text, in parts.
  const rest = { ...state };
  const named = [];
  for (const name of TEXT_PIECES) {
    if (typeof state[name] === 'string' && state[name]) named.push([name, state[name]]);
    delete rest[name];
  }
  const parts = [];
  const pieces = [];
  for (const [name, body] of [['settings', JSON.stringify(rest)], ...named]) {
    const from = parts.length;
    for (let at = 0; at < body.length || at === 0; at += PART_CHARS) parts.push(body.slice(at, at + PART_CHARS));
    pieces.push({ name, from, to: parts.length });
  }
  inFlight = { key, text, entry, gen: `${Date.now().toString(36)}${Math.random().toString(36).slice(2, 5)}`, keys: Object.keys(state), parts, pieces, lens: [], sums: [], next: 0 };
  finishParts(now);
}

/** Writes the next part of the state in flight (all of them when `now`), then its head;
 * the previous generation is removed only once the head names the new one. A part that
 * does not fit leaves the previous save as it was (said by `write`). */
function finishParts(now) {
  clearTimeout(partTimer);
  while (inFlight) {
    const f = inFlight;
    if (f.next < f.parts.length) {
      const part = f.parts[f.next];
      if (!write(`${f.key}.${f.gen}.${f.next}`, part)) {
        inFlight = null;
        removeGen(f.key, f.gen);
        flushed();
        return;
      }
      f.lens.push(part.length);
      f.sums.push(checksum(part));
      f.next += 1;
      if (!now) {
        partTimer = setTimeout(() => finishParts(false), 0);
        return;
      }
      continue;
    }
    inFlight = null;
    if (write(f.key, JSON.stringify({ parts: f.next, gen: f.gen, keys: f.keys, pieces: f.pieces, lens: f.lens, sums: f.sums }))) {
      dropParts(f.key, f.gen);
      known.set(f.key, f.text);
      listed(f.entry);
    } else {
      removeGen(f.key, f.gen);
    }
    flushed();
  }
}

/** Puts `entry` first in Recent work. */
function listed(entry) {
  const all = [entry, ...index().filter((e) => e.id !== entry.id)];
  // Beyond RECENT_MAX the oldest closed ones go; an open tab's slot stays listed.
  const list = all.slice(0, RECENT_MAX);
  for (const old of all.slice(RECENT_MAX)) {
    if (openIds.has(old.id)) list.push(old);
    else forget(old.id);
  }
  write(INDEX, JSON.stringify(list));
  onChange();
}

/** Saves this tab's work after a short pause; flushed when the page is hidden or closed. */
export function save(state) {
  pending = state;
  lastState = state;
  refreshOpen();
  clearTimeout(timer);
  timer = setTimeout(() => flush(false), DELAY_MS);
  signal('pending');
}

/** This tab's saved work (after a reload or a restored crash), or null in a new tab. */
export function saved() {
  const id = session(TAB);
  return id ? read(WORK + id) : null;
}

/** The recent data sets, newest first: `{ id, name, saved_at, lines, current }`. */
export function recent() {
  const here = session(TAB);
  return index().map((e) => ({ ...e, current: e.id === here }));
}

/** The state of recent entry `id`, or null. */
export function recentState(id) {
  return read(WORK + id);
}

/** Keeps `state` so that Undo can bring it back (also across a reload of this tab). */
export function pushUndo(state) {
  undoStack.push(state);
  if (undoStack.length > MAX_UNDO) undoStack.shift();
  try { sessionStorage.setItem(PREVIOUS, JSON.stringify(state)); } catch { /* too large or private mode */ }
}

export function popUndo() {
  return undoStack.pop() ?? null;
}

export function canUndo() {
  return undoStack.length > 0;
}

/** Offers the state this tab kept before its last destructive action to Undo after a
 * reload. */
export function seedUndoFromPreviousVisit() {
  try {
    const prev = JSON.parse(sessionStorage.getItem(PREVIOUS) ?? 'null');
    if (prev && !undoStack.length) undoStack.push(prev);
  } catch { /* nothing kept */ }
}

/**
 * Starts the per-tab slots: moves the old single slot into Recent work, and makes sure no
 * other open tab shares this tab's id (a duplicated tab copies sessionStorage): tabs
 * answer on a BroadcastChannel for their ids, and a tab whose id is taken gets a new one
 * (its work is then saved under that). `problem(code)` hears of a full storage;
 * `changed()` of a changed list.
 */
export function wireAutosave(problem, changed) {
  onProblem = problem;
  onChange = changed;
  const legacy = read(LEGACY);
  if (legacy && typeof legacy === 'object') {
    const id = newId();
    const entry = { id, name: nameOf(legacy), saved_at: new Date().toISOString(), lines: lineCount(legacy.readings) + lineCount(legacy.references) };
    if (write(WORK + id, JSON.stringify(legacy))) {
      write(INDEX, JSON.stringify([entry, ...index()].slice(0, RECENT_MAX)));
      try { localStorage.removeItem(LEGACY); } catch { /* kept */ }
    }
  }
  addEventListener('pagehide', () => flush());
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
  addEventListener('storage', (e) => {
    if (e.key === INDEX) changed();
    // Another tab removed this tab's slot (an older page, or a storage cleared): said,
    // and the work written again.
    if (e.key === WORK + session(TAB) && e.newValue === null && lastState) {
      known.delete(e.key);
      onProblem('storage_evicted');
      save(lastState);
    }
  });
  holdSlot(tabId());
  refreshOpen();
  if (typeof BroadcastChannel === 'undefined') return;
  channel = new BroadcastChannel('inclinocal.tabs');
  channel.onmessage = (e) => {
    const here = session(TAB);
    if (e.data?.ask && e.data.ask === here) channel.postMessage({ have: here });
    if (e.data?.have) heard.add(e.data.have);
    if (e.data?.have && e.data.have === here) {
      // Another tab has this id: this one continues under a new id.
      const state = saved();
      session(TAB, newId());
      holdSlot(session(TAB));
      if (state) save(state);
    }
  };
  const here = session(TAB);
  if (here) channel.postMessage({ ask: here });
}

/**
 * Opens recent entry `id` in this tab: resolves to its state, or null. This tab continues
 * that entry (takes its id, so that it is not listed twice) unless another open tab has
 * it; then this tab keeps its own slot and saves a copy there.
 */
export async function openRecent(id) {
  const state = recentState(id);
  if (!state) return null;
  flush();
  if (id !== session(TAB)) {
    heard.delete(id);
    channel?.postMessage({ ask: id });
    await new Promise((r) => setTimeout(r, channel ? 150 : 0));
    if (!heard.has(id)) { session(TAB, id); holdSlot(id); }
  }
  return state;
}
