// The live session on a serial port (Web Serial), fetched at the first Connect (as
// app-serial.js): the port's bytes are cut into lines (ASCII frames) or frames (the 68
// protocol, whose read command is sent ten times a second), stamped with the clock and
// read by the core (readLog: the same parser as a pasted log); roll and pitch are shown
// live with their spread, and "Record pose N" hands the next few seconds' samples to
// `onRecord`. The page's language comes in `t` (this bundle has no copy of its state).

/** The English of this module's texts (zh.js has the Chinese; the page's `t` gives the
 * key back for a text it does not hold). */
const EN = {
  live_connected: 'Connected: reading the sensor…',
  live_disconnected: 'Disconnected',
  live_failed: 'Could not open the port',
  live_lost: 'Connection lost',
  live_nothing: 'No sample arrived while recording',
  live_pose_needed: 'Give the pose and a time over 0 s',
  live_recorded: 'Recorded pose',
  live_recording: 'Recording pose',
  live_rejected: 'frames rejected (checksum)',
  live_spread: 'spread over',
  live_flood_line: 'Disconnected: the port sent a line of more than 4096 characters, which no inclinometer writes. Check the port and the protocol, then Connect',
  live_flood_lines: 'Disconnected: the port sent more than 5000 lines in a second, far more than an inclinometer writes. Check the port and the protocol, then Connect',
};

import { lineCutter, FloodError, pause, SLICE } from './lines.js';

const $ = (id) => document.getElementById(id);
/** Lines a second beyond which the port floods (an inclinometer writes tens to hundreds). */
export const MAX_LINES_PER_S = 5000;
/** Lines read by the core in one go before the page gets a turn. */
const BATCH = 500;
const READ_XY = new Uint8Array([0x68, 0x04, 0x00, 0x04, 0x08]);
/** Seconds of samples kept for the live display. */
const KEEP_S = 30;
/** Seconds over which the live spread is shown. */
const SPREAD_S = 2;
const stamp = (d = new Date()) => `[${d.toTimeString().slice(0, 8)}.${String(d.getMilliseconds()).padStart(3, '0')}]`;
const hex = (bytes) => [...bytes].map((b) => b.toString(16).padStart(2, '0')).join(' ');

/**
 * Cuts the bytes received so far into 68-protocol frames: returns the hex lines of the
 * complete ones (with any bytes before a frame, which the core reports) and keeps the
 * rest in `buf.bytes`.
 */
export function frames68(buf, chunk) {
  let bytes = new Uint8Array(buf.bytes.length + chunk.length);
  bytes.set(buf.bytes);
  bytes.set(chunk, buf.bytes.length);
  const lines = [];
  for (;;) {
    const k = bytes.indexOf(0x68);
    if (k < 0) {
      if (bytes.length) lines.push(hex(bytes));
      bytes = new Uint8Array(0);
      break;
    }
    if (bytes.length < k + 2) break;
    const end = k + 1 + bytes[k + 1];
    if (bytes.length < end) break;
    lines.push(hex(bytes.subarray(0, end)));
    bytes = bytes.slice(end);
  }
  buf.bytes = bytes;
  return lines;
}

/** The session's controls, wired at the first Connect: `connect()` opens a port and reads
 * it until it is closed or lost; `samples()` the last seconds' samples (`{ t, v }`). */
export function liveSession({ t, loadApi, onRecord, poseLabel }) {
  const page = t;
  t = (key) => { const v = page(key); return v === key ? (EN[key] ?? key) : v; };
  const connect = $('live-connect');
  const disconnect = $('live-disconnect');
  const record = $('live-record');
  const status = (text, ok = true) => {
    $('live-status').textContent = text;
    $('live-status').className = ok ? 'note' : 'note fail';
  };
  let session = null;
  /** Samples received: { t (s of the day), v: [x, y] }, the last KEEP_S seconds. */
  let samples = [];
  let recording = null;
  let rejected = 0;

  const show = () => {
    const last = samples[samples.length - 1];
    if (!last) return;
    const lo = [Infinity, Infinity];
    const hi = [-Infinity, -Infinity];
    for (let k = samples.length - 1; k >= 0 && samples[k].t >= last.t - SPREAD_S; k -= 1) {
      for (const a of [0, 1]) { lo[a] = Math.min(lo[a], samples[k].v[a]); hi[a] = Math.max(hi[a], samples[k].v[a]); }
    }
    const spread = [hi[0] - lo[0], hi[1] - lo[1]];
    $('live-now').textContent = `θx / α′ ${last.v[0].toFixed(3)}°  ·  θy / β′ ${last.v[1].toFixed(3)}°  ·  ${t('live_spread')} ${SPREAD_S} s: ${spread[0].toFixed(3)}° / ${spread[1].toFixed(3)}°${rejected ? `  ·  ${rejected} ${t('live_rejected')}` : ''}`;
  };

  const take = (api, lines, decimals) => {
    if (!lines.length) return;
    const out = api.readLog(lines.join('\n'), decimals);
    rejected += out.problems.filter((p) => ['frame68_checksum', 'frame68_truncated', 'frame68_not_bcd'].includes(p.code)).length;
    const flat = out.samples;
    for (let k = 0; k + 2 < flat.length; k += 3) samples.push({ t: flat[k], v: [flat[k + 1], flat[k + 2]] });
    const used = out.frame68_decimals;
    const last = samples[samples.length - 1];
    if (last) samples = samples.filter((s) => s.t >= last.t - KEEP_S);
    if (recording && last) {
      for (const x of samples) if (x.t > recording.seen) recording.got.push(x);
      recording.seen = last.t;
      if (last.t >= recording.until) finish();
    }
    show();
    return used;
  };

  const finish = () => {
    const r = recording;
    recording = null;
    record.disabled = !session;
    const got = r.got.filter((s) => s.t <= r.until);
    if (!got.length) {
      status(t('live_nothing'), false);
      return;
    }
    onRecord(r.pose, got.map((s) => s.v));
    status(`${t('live_recorded')} ${r.pose}: ${got.length} ${t('log_samples')}`);
    // The next pose's number, when poses are numbered.
    if (/^\d+$/.test(r.pose)) $('live-pose').value = String(Number(r.pose) + 1);
    poseLabel();
  };

  const stop = async (why, ok) => {
    const s = session;
    session = null;
    if (!s) return;
    clearInterval(s.timer);
    try { await s.reader?.cancel(); } catch { /* already gone */ }
    try { s.writer?.releaseLock(); } catch { /* idem */ }
    try { await s.port.close(); } catch { /* idem */ }
    connect.disabled = false;
    disconnect.disabled = true;
    record.disabled = true;
    if (recording) { recording = null; }
    status(why, ok);
  };

  const open = async () => {
    let api;
    try {
      api = await loadApi();
    } catch (e) {
      status(`${t('loading_whole_failed')}: ${e.message}`, false);
      return;
    }
    const protocol = $('live-protocol').value;
    // 2 or 3 as set; 0 detects from the values, and a detection of 3 is kept for the session.
    let decimals = { auto: 0, 2: 2, 3: 3 }[$('opt-frame68').value] ?? 0;
    let port;
    try {
      port = await navigator.serial.requestPort();
      await port.open({ baudRate: Number($('live-baud').value), dataBits: 8, stopBits: 1, parity: $('live-parity').value });
    } catch (e) {
      status(`${t('live_failed')}: ${e.message}`, false);
      return;
    }
    session = { port, reader: port.readable.getReader(), writer: null, timer: 0 };
    samples = [];
    rejected = 0;
    connect.disabled = true;
    disconnect.disabled = false;
    record.disabled = false;
    status(t('live_connected'));
    if (protocol === 'frame68') {
      session.writer = port.writable.getWriter();
      const w = session.writer;
      session.timer = setInterval(() => { w.write(READ_XY).catch(() => {}); }, 100);
    }
    const decoder = new TextDecoder();
    const cut = lineCutter();
    const buf = { bytes: new Uint8Array(0) };
    const mine = session;
    // Lines of the current second, for the flood check.
    let second = 0;
    let inSecond = 0;
    const counted = (n) => {
      const s = Math.floor(performance.now() / 1000);
      if (s !== second) { second = s; inSecond = 0; }
      inSecond += n;
      if (inSecond > MAX_LINES_PER_S) throw new FloodError('lines');
    };
    // The core reads the lines in batches, the page getting a turn between them.
    const takeAll = async (lines) => {
      let used;
      for (let k = 0; k < lines.length; k += BATCH) {
        if (k) await pause();
        if (session !== mine) return used;
        used = take(api, lines.slice(k, k + BATCH), decimals) ?? used;
      }
      return used;
    };
    try {
      for (;;) {
        const { value, done } = await mine.reader.read();
        if (done) break;
        const now = stamp();
        if (protocol === 'frame68') {
          const lines = frames68(buf, value);
          counted(lines.length);
          const used = await takeAll(lines.map((l) => `${now}${l}`));
          if (decimals === 0 && used === 3) decimals = 3;
        } else {
          for (let k = 0; k < value.length; k += SLICE) {
            if (k) await pause();
            const lines = cut.push(decoder.decode(value.subarray(k, k + SLICE), { stream: true }));
            // A frame written as an X line then a Y line is read as one: an X line still
            // waiting for its Y waits for the next chunk.
            if (lines.length && /X\s*[=:]/i.test(lines[lines.length - 1]) && !/Y\s*[=:]/i.test(lines[lines.length - 1])) {
              cut.rest = `${lines.pop()}\n${cut.rest}`;
            }
            const full = lines.filter((l) => l.trim());
            counted(full.length);
            await takeAll(full.map((l) => `${now}${l}`));
            if (session !== mine) return;
          }
        }
      }
      if (session === mine) await stop(t('live_lost'), false);
    } catch (e) {
      if (session !== mine) return;
      if (e instanceof FloodError) await stop(t(`live_flood_${e.kind}`), false);
      else await stop(`${t('live_lost')}: ${e.message}`, false);
    }
  };
  disconnect.addEventListener('click', () => stop(t('live_disconnected'), true));
  record.addEventListener('click', () => {
    const pose = $('live-pose').value.trim();
    const seconds = Number($('live-seconds').value);
    if (!pose || !(seconds > 0)) {
      status(t('live_pose_needed'), false);
      return;
    }
    const last = samples[samples.length - 1];
    const from = last?.t ?? 0;
    recording = { pose, until: from + seconds, seen: from, got: [] };
    record.disabled = true;
    status(`${t('live_recording')} ${pose} (${seconds} s)…`);
  });
  return { connect: open, samples: () => samples };
}
