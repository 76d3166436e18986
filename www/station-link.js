// The total station's serial line for Calibrate live (bundled into app-run.js): a Web
// Serial port read as text lines (CR LF, CR or LF), a request written and the next line
// awaited with a time limit. What the lines mean is the core's business (prismReply).
// Bounded: text is cut in slices with pauses, a line over MAX_LINE characters or more
// than MAX_WAITING unread lines closes the port with that reason (a flood, not an
// instrument). Every line sent and received is kept with its time for "Download the
// exchange" (the last MAX_LOG lines).

import { lineCutter, FloodError, pause, SLICE } from './lines.js';

/** Unread lines beyond which the port floods. */
export const MAX_WAITING = 1000;
/** Lines of the exchange kept for its download. */
export const MAX_LOG = 20000;

const stamp = (d = new Date()) => `${d.toISOString()}`;

/**
 * Opens the port the user chooses with `options` (`{ baudRate, parity }`, 8 data bits,
 * 1 stop bit) and reads it until it is closed or lost; `onLost(reason)` is called when
 * the instrument goes away or floods (not after `close()`; `reason` "line" or "lines"
 * for a flood, undefined for a loss). Throws when no port could be opened.
 */
export async function openStation(options, onLost) {
  const port = await navigator.serial.requestPort();
  await port.open({ baudRate: options.baudRate, dataBits: 8, stopBits: 1, parity: options.parity });
  const l = { reader: port.readable.getReader(), writer: port.writable.getWriter(), lines: [], waiter: null, closed: false, dropped: 0, log: [], logCut: 0 };
  const record = (dir, line) => {
    l.log.push(`${stamp()} ${dir} ${line}`);
    if (l.log.length > MAX_LOG) { l.log.splice(0, l.log.length - MAX_LOG); l.logCut += 1; }
  };

  const close = async () => {
    if (l.closed) return;
    l.closed = true;
    l.waiter?.();
    try { await l.reader.cancel(); } catch { /* already gone */ }
    try { l.writer.releaseLock(); } catch { /* idem */ }
    try { await port.close(); } catch { /* idem */ }
  };

  (async () => {
    const decoder = new TextDecoder();
    const cut = lineCutter();
    let reason;
    try {
      for (;;) {
        const { value, done } = await l.reader.read();
        if (done) break;
        for (let k = 0; k < value.length; k += SLICE) {
          if (k) await pause();
          for (const p of cut.push(decoder.decode(value.subarray(k, k + SLICE), { stream: true }))) {
            if (!p.trim()) continue;
            record('←', p.slice(0, 300));
            l.lines.push(p);
            if (l.lines.length > MAX_WAITING) throw new FloodError('lines');
          }
          l.waiter?.();
        }
      }
    } catch (e) {
      if (e instanceof FloodError) reason = e.kind;
    }
    if (!l.closed) { await close(); onLost(reason); }
  })();

  /** The next line received within `ms` (null when none came); throws once the line is
   * closed or lost. */
  const next = (ms) => new Promise((resolve, reject) => {
    if (l.closed) { reject(new Error('lost')); return; }
    const done = () => {
      clearTimeout(timer);
      l.waiter = null;
      if (l.closed) reject(new Error('lost')); else resolve(l.lines.shift() ?? null);
    };
    const timer = setTimeout(done, Math.max(0, ms));
    l.waiter = done;
    if (l.lines.length) done();
  });

  /** Writes a request (lines that came before it unread are dropped and counted) and
   * waits for a line. */
  const exchange = async (line, ms) => {
    if (l.closed) throw new Error('lost');
    l.dropped += l.lines.length;
    for (const p of l.lines) record('✗', p.slice(0, 300));
    l.lines.length = 0;
    record('→', line.replace(/[\r\n]+$/, ''));
    await l.writer.write(new TextEncoder().encode(line));
    return next(ms);
  };

  /** Reads and drops up to `n` late lines, each waited for up to `ms`; their count. */
  const drain = async (n, ms) => {
    let got = 0;
    for (let k = 0; k < n; k += 1) {
      const line = await next(ms);
      if (line === null) break;
      record('✗', line.slice(0, 300));
      got += 1;
    }
    l.dropped += got;
    return got;
  };

  /** The exchange as text: one line each, its time (UTC), → sent, ← received, ✗ dropped. */
  const exchangeText = () => `${l.logCut ? `# the first lines were cut: the last ${MAX_LOG} are kept\n` : ''}${l.log.join('\n')}\n`;

  return { exchange, next, drain, close, dropped: () => l.dropped, exchangeText };
}
