// The total station's serial line for Calibrate live (bundled into app-run.js): a Web
// Serial port read as text lines (CR LF, CR or LF), a request written and the next line
// awaited with a time limit. What the lines mean is the core's business (prismReply).

/**
 * Opens the port the user chooses with `options` (`{ baudRate, parity }`, 8 data bits,
 * 1 stop bit) and reads it until it is closed or lost; `onLost()` is called when the
 * instrument goes away (not after `close()`). Throws when no port could be opened.
 */
export async function openStation(options, onLost) {
  const port = await navigator.serial.requestPort();
  await port.open({ baudRate: options.baudRate, dataBits: 8, stopBits: 1, parity: options.parity });
  const l = { reader: port.readable.getReader(), writer: port.writable.getWriter(), lines: [], waiter: null, closed: false };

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
    let text = '';
    try {
      for (;;) {
        const { value, done } = await l.reader.read();
        if (done) break;
        text += decoder.decode(value, { stream: true });
        const parts = text.split(/\r\n|\r|\n/);
        text = parts.pop();
        for (const p of parts) if (p.trim()) { l.lines.push(p); l.waiter?.(); }
      }
    } catch { /* lost: said by onLost */ }
    if (!l.closed) { await close(); onLost(); }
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
    const timer = setTimeout(done, ms);
    l.waiter = done;
    if (l.lines.length) done();
  });

  /** Writes a request (lines that came before it unread are dropped) and waits for a line. */
  const exchange = async (line, ms) => {
    if (l.closed) throw new Error('lost');
    l.lines.length = 0;
    await l.writer.write(new TextEncoder().encode(line));
    return next(ms);
  };

  return { exchange, next, close };
}
