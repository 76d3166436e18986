// Fake instruments on a fake Web Serial (navigator.serial), installed into the page by
// addInitScript: `requestPort()` hands out the ports named in `window.fakeQueue` in turn
// ('inclinometer' or 'station'; a new station port each time, as after re-plugging).
//
// The world (`window.fakeWorld`): the target's current pose (`pose`, 1-based) among the
// generator's poses (`poses[i].prisms`: a, b, c, d in grid E, N, H; `poses[i].reading`:
// the inclinometer's x, y), the station's axis and Hz zero, and the prism aimed at by
// hand (`aimed`). The inclinometer sends `X=…` / `Y=…` frames every 50 ms for the
// current pose (plus `inclNoise` degrees, alternating in sign). The station answers,
// with normal pointing noise of `angleNoiseRad` on Hz and V when set (and of
// `distanceNoiseM` on the slope distance),
// GeoCOM (0 link check, 9027 turn, 9037 ATR, 2008 measure, 2108 Hz/V/slope distance,
// 2082 the grid coordinates of a station set up on the grid, the transaction id echoed)
// or GSI Online (`GET/M/WI21/WI22/WI31`, GSI-16 words: gon
// to 1e-5, metres to 0.01 mm), its polar values written here from the geometry (Hz
// clockwise from the zero, V from the zenith). `faults` (consumed in order) make the next
// matching request meet: 'warning' (2108 with 1284, values kept), 'noprism' (9037 with
// 8710; GSI Online @E139), 'slow' (the reply comes after `slowMs`); `dropAfter` = k
// loses the port instead of answering the (k + 1)-th request from now. What the page
// writes is kept in `fakeWorld.requests`. ATR is off until Connect switches it on (18005;
// `hasAtr: false` answers GRC_NOT_IMPL), and 9027 with ATR or 9037 then answers 8714;
// 5004 / 5003 and GSI Online's WI13 / WI12 give the name and serial number. Floods:
// `fakeFlood(kind, n)`.
export function installFakes(world) {
  window.fakeWorld = { requests: [], faults: [], aimed: null, telescope: [0, 0], inclNoise: 0, slowMs: 1600, ...world };
  window.fakeQueue = [];
  window.fakeOpened = [];
  const w = window.fakeWorld;
  const TAU = 2 * Math.PI;
  const polar = (p) => {
    const d = [p[0] - w.axis[0], p[1] - w.axis[1], p[2] - w.axis[2]];
    const slope = Math.hypot(...d);
    const hz = (((Math.atan2(d[0], d[1]) - w.orientationRad) % TAU) + TAU) % TAU;
    return [hz, Math.acos(d[2] / slope), slope];
  };
  const prisms = () => w.poses[w.pose - 1].prisms;
  // The station's pointing noise: normal, `angleNoiseRad` on Hz and V of each measurement
  // (a seeded generator: the same run every time).
  let seed = 20261222;
  const uniform = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return (seed + 0.5) / 2147483648; };
  const normal = () => Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
  const measured = (p) => {
    const [hz, v, d] = polar(p);
    const n = w.angleNoiseRad ?? 0;
    // The EDM's random part per shot, `distanceNoiseM` metres when set; every slope
    // distance answered is kept in `distances`.
    const dist = w.distanceNoiseM ? d + w.distanceNoiseM * normal() : d;
    (w.distances ??= []).push(dist);
    return [hz + n * normal(), v + n * normal(), dist];
  };
  /** Makes a flood's bytes: 'stale' (`n` GeoCOM replies of another transaction id, before
   * the station's next reply), 'line' (one line of `n` characters instead of it),
   * 'inclinometer' (`n` X/Y frames in the sensor's next chunk). */
  window.fakeFlood = (kind, n) => {
    if (kind === 'stale') w.floodBytes = encoder.encode('%R1P,0,9999:0,1,1,1\r\n'.repeat(n));
    if (kind === 'line') { w.floodBytes = encoder.encode('x'.repeat(n)); w.floodOnly = true; }
    if (kind === 'inclinometer') w.inclFloodBytes = encoder.encode('X=+0.100000\r\nY=-0.200000\r\n'.repeat(n));
  };
  /** The user aims the telescope at prism `k` by hand. */
  window.fakeAim = (k) => {
    w.aimed = k;
    const [hz, v] = polar(prisms()[k]);
    w.telescope = [hz, v];
  };
  const fault = (name) => {
    if (w.faults[0] !== name) return false;
    w.faults.shift();
    return true;
  };
  const answerGeocom = (line) => {
    const m = /^%R1Q,(\d+)(?:,(\d+))?:(.*)$/.exec(line);
    if (!m) return null;
    const [rpc, id, params] = [Number(m[1]), m[2] ?? '0', m[3].split(',').map(Number)];
    const reply = (rc, values = '') => `%R1P,0,${id}:${rc}${values}`;
    if (rpc === 0 || rpc === 2008) return reply(0);
    // ATR: off until 18005 switches it on; an instrument without it answers GRC_NOT_IMPL.
    if (rpc === 18005) {
      if (w.hasAtr === false) return reply(5);
      w.atrOn = params[0] === 1;
      return reply(0);
    }
    if (rpc === 5004) return reply(0, ',"TS16"');
    if (rpc === 5003) return reply(0, ',1234567');
    if (rpc === 9027) {
      if (params[3] === 1 && !w.atrOn) return reply(8714);
      w.telescope = [params[0], params[1]]; w.aimed = null; return reply(0);
    }
    if (rpc === 9037) {
      if (!w.atrOn) return reply(8714);
      if (fault('noprism')) return reply(8710);
      let best = null;
      prisms().forEach((p, k) => {
        const [hz, v] = polar(p);
        const dhz = Math.abs(((hz - w.telescope[0] + 3 * Math.PI) % TAU) - Math.PI);
        const dv = Math.abs(v - w.telescope[1]);
        if (dhz <= params[0] && dv <= params[1] && (!best || Math.hypot(dhz, dv) < best.off)) best = { k, off: Math.hypot(dhz, dv) };
      });
      if (!best) return reply(8710);
      w.aimed = best.k;
      return reply(0);
    }
    if (rpc === 2108) {
      if (w.aimed === null) return reply(1292);
      const [hz, v, d] = measured(prisms()[w.aimed]);
      return reply(fault('warning') ? 1284 : 0, `,${hz.toFixed(12)},${v.toFixed(12)},${d.toFixed(6)}`);
    }
    if (rpc === 2082) {
      // A station set up on the grid: the prism's own grid coordinates.
      if (w.aimed === null) return reply(1292);
      const [e, n, h] = prisms()[w.aimed];
      return reply(0, `,${e.toFixed(6)},${n.toFixed(6)},${h.toFixed(6)},0,0,0,0,0`);
    }
    return reply(3081);
  };
  const answerGsi = (line) => {
    if (line === 'GET/I/WI13') return '13....+00TCR305';
    if (line === 'GET/I/WI12') return '12....+00640054';
    if (line !== 'GET/M/WI21/WI22/WI31') return '@W127';
    if (fault('noprism')) return '@E139';
    if (w.aimed === null) return '@E139';
    const [hz, v, d] = measured(prisms()[w.aimed]);
    const word = (head, value) => `${head}+${String(Math.round(value)).padStart(16, '0')}`;
    const gon = (r) => (r * 200 / Math.PI) * 1e5;
    return `*${word('21.322', gon(hz))} ${word('22.322', gon(v))} ${word('31..08', d * 1e5)}`;
  };
  const encoder = new TextEncoder();
  const station = () => {
    let controller;
    let text = '';
    const port = {
      async open(options) { window.fakeOpened.push(['station', options]); },
      async close() {},
      readable: new ReadableStream({ start(c) { controller = c; } }),
      writable: new WritableStream({
        write(chunk) {
          text += new TextDecoder().decode(chunk);
          const lines = text.split(/\r\n|\r|\n/);
          text = lines.pop();
          for (const line of lines) {
            w.requests.push(line);
            if (w.dropAfter != null && (w.dropAfter -= 1) < 0) {
              w.dropAfter = null;
              controller.error(new DOMException('The device has been lost.', 'NetworkError'));
              return;
            }
            const reply = w.protocol === 'gsi_online' ? answerGsi(line) : answerGeocom(line);
            if (reply === null) continue;
            // A flood before the reply: `floodLines` stale replies (another transaction
            // id) in one chunk, or one line of `floodChars` characters.
            // (The bytes are made by `fakeFlood` beforehand, so that making them is not
            // counted as the page's work.)
            if (w.floodBytes) {
              controller.enqueue(w.floodBytes);
              w.floodBytes = null;
              if (w.floodOnly) { w.floodOnly = false; continue; }
            }
            const send = () => { try { controller.enqueue(encoder.encode(`${reply}\r\n`)); } catch { /* closed */ } };
            if (fault('slow')) setTimeout(send, w.slowMs); else setTimeout(send, 5);
          }
        },
      }),
    };
    return port;
  };
  const inclinometer = () => {
    let timer = 0;
    let sign = 1;
    const port = {
      async open(options) { window.fakeOpened.push(['inclinometer', options]); },
      async close() { clearInterval(timer); },
      readable: new ReadableStream({
        start(c) {
          // The sensor's own pace (not a wait of the test).
          timer = setInterval(() => {
            const [x, y] = w.poses[w.pose - 1].reading;
            sign = -sign;
            const f = (v) => `${v >= 0 ? '+' : ''}${(v + sign * w.inclNoise).toFixed(6)}`;
            // A flood: the bytes `fakeFlood` made, in one chunk.
            const flood = w.inclFloodBytes;
            w.inclFloodBytes = null;
            try { c.enqueue(flood ?? encoder.encode(`X=${f(x)}\r\nY=${f(y)}\r\n`)); } catch { clearInterval(timer); }
          }, 50);
        },
      }),
      writable: new WritableStream({ write() {} }),
    };
    return port;
  };
  Object.defineProperty(navigator, 'serial', {
    value: {
      requestPort: async () => (window.fakeQueue.shift() === 'inclinometer' ? inclinometer() : station()),
      getPorts: async () => [],
    },
  });
}

/** The generator's texts as typed: each pose's prisms and reading, at the texts' precision. */
export function typedPoses(pointsText, readingsText) {
  const rows = (t) => t.split('\n').filter((l) => l.trim() && !l.startsWith('#')).map((l) => l.trim().split(/\s+/).slice(1).map(Number));
  const points = rows(pointsText);
  return rows(readingsText).map((r, k) => ({ prisms: points.slice(4 * k, 4 * k + 4), reading: [r[0], r[1]] }));
}
