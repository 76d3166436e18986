// Nothing lost: the state is saved locally (debounced) and restored on reload, and
// destructive actions (clear, load example, open a link) can be undone.

// (boot.js reads this key too, to choose the wasm module to start with.)
const KEY = 'inclinocal.autosave.v1';
const PREVIOUS = 'inclinocal.previous.v1';
const DELAY_MS = 400;
const MAX_UNDO = 20;

let timer = null;
let pending = null;
const undoStack = [];

function write(key, state) {
  try { localStorage.setItem(key, JSON.stringify(state)); } catch { /* quota or private mode */ }
}

function read(key) {
  try {
    const raw = localStorage.getItem(key);
    return raw ? JSON.parse(raw) : null;
  } catch { return null; }
}

export function flush() {
  if (pending) write(KEY, pending);
  pending = null;
  clearTimeout(timer);
}

/** Saves after a short pause; flushed when the page is hidden or closed. */
export function save(state) {
  pending = state;
  clearTimeout(timer);
  timer = setTimeout(flush, DELAY_MS);
}

export function saved() {
  return read(KEY);
}

/** Keeps `state` so that Undo can bring it back (also across a reload). */
export function pushUndo(state) {
  undoStack.push(state);
  if (undoStack.length > MAX_UNDO) undoStack.shift();
  write(PREVIOUS, state);
}

export function popUndo() {
  return undoStack.pop() ?? null;
}

export function canUndo() {
  return undoStack.length > 0;
}

/** Offers the state kept by an earlier visit (e.g. the work open before a link was
 * followed) to Undo after a reload. */
export function seedUndoFromPreviousVisit() {
  const prev = read(PREVIOUS);
  if (prev && !undoStack.length) undoStack.push(prev);
}

export function wireFlush() {
  addEventListener('pagehide', flush);
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
}
