// Cutting a serial port's text into lines with bounds, for the total station's link and
// the inclinometer's live session: a line longer than `maxLine` characters or more than
// `maxWaiting` lines unread is a flood (not an instrument's output), and the caller
// closes the port with that reason; `pause()` yields to the page between slices of work.

/** The longest line an instrument writes here, characters (a GSI-16 block of 12 words is
 * under 300; a GeoCOM reply under 200; an inclinometer frame under 100). */
export const MAX_LINE = 4096;

/**
 * A line cutter: `push(text)` adds decoded text and returns the complete lines (CR LF, CR
 * or LF), or throws `FloodError` when the unfinished line passes `maxLine`.
 */
export function lineCutter(maxLine = MAX_LINE) {
  let rest = '';
  return {
    push(text) {
      const parts = (rest + text).split(/\r\n|\r|\n/);
      rest = parts.pop() ?? '';
      if (rest.length > maxLine || parts.some((p) => p.length > maxLine)) {
        rest = '';
        throw new FloodError('line');
      }
      return parts;
    },
    /** The unfinished line (kept for a frame written across chunks). */
    get rest() { return rest; },
    set rest(v) { rest = v; },
  };
}

/** A chunk is decoded and cut in slices of this many bytes, with a pause between them,
 * so one huge chunk never makes one long task. */
export const SLICE = 65536;

/** A port that floods: `kind` "line" (a line over MAX_LINE characters) or "lines" (too
 * many lines unread). */
export class FloodError extends Error {
  constructor(kind) {
    super(kind);
    this.kind = kind;
  }
}

/** Yields to the page (input, timers, painting) before the next slice of work. */
export function pause() {
  const s = /** @type {any} */ (globalThis).scheduler;
  if (s?.yield) return s.yield();
  return new Promise((resolve) => { setTimeout(resolve, 0); });
}
