// Share links: the whole state in the URL fragment, never sent to a server.
// Format: #v1.<base64url(deflate-raw(JSON))>. Size-capped before and after decompression.

export const LINK_PREFIX = 'v1.';
/** Largest fragment accepted, characters (before decoding). */
export const MAX_LINK_CHARS = 1_500_000;
/** Largest decompressed state, bytes. */
export const MAX_STATE_BYTES = 8_000_000;

/** An Error whose `problem` is a message the page translates by its code (see
 * messages.zh.js), as the core's are. */
function linkError(code, message, params = {}) {
  return Object.assign(new Error(message), { problem: { code, params, message } });
}

function toBase64Url(bytes) {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text) {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw linkError('link_damaged', 'the link is damaged (not base64url)');
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((text.length + 3) % 4);
  let bin;
  try { bin = atob(b64); } catch { throw linkError('link_damaged', 'the link is damaged (bad base64)'); }
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i += 1) out[i] = bin.charCodeAt(i);
  return out;
}

async function pipe(bytes, stream, cap) {
  const reader = new Blob([bytes]).stream().pipeThrough(stream).getReader();
  const chunks = [];
  let total = 0;
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > cap) {
      await reader.cancel();
      throw linkError('link_too_much_data', 'the link holds more data than this page accepts');
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let off = 0;
  for (const c of chunks) { out.set(c, off); off += c.length; }
  return out;
}

/** State object → fragment text (without '#'). */
export async function encodeState(state) {
  const json = new TextEncoder().encode(JSON.stringify(state));
  const packed = await pipe(json, new CompressionStream('deflate-raw'), Infinity);
  const fragment = LINK_PREFIX + toBase64Url(packed);
  // What decodeState would refuse is not made.
  if (fragment.length > MAX_LINK_CHARS) throw linkError('link_too_large', `the data is too large for a link (${fragment.length} characters; at most ${MAX_LINK_CHARS})`, { count: String(fragment.length), max: String(MAX_LINK_CHARS) });
  return fragment;
}

/** Fragment text (without '#') → plain object; throws an Error with a user message. */
export async function decodeState(fragment) {
  if (fragment.length > MAX_LINK_CHARS) throw linkError('link_too_long', 'the link is too long');
  const dot = fragment.indexOf('.');
  if (dot < 0 || !/^v\d+$/.test(fragment.slice(0, dot))) throw linkError('link_not_calibration', 'this is not a calibration link');
  if (fragment.slice(0, dot + 1) !== LINK_PREFIX) throw linkError('link_version', `link version ${fragment.slice(1, dot)} is not supported by this page`, { version: fragment.slice(1, dot) });
  const bytes = fromBase64Url(fragment.slice(dot + 1));
  let raw;
  try {
    raw = await pipe(bytes, new DecompressionStream('deflate-raw'), MAX_STATE_BYTES);
  } catch (e) {
    if (e.problem?.code === 'link_too_much_data') throw e;
    throw linkError('link_damaged', 'the link is damaged (cannot be decompressed)');
  }
  try {
    return JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(raw));
  } catch {
    throw linkError('link_damaged', 'the link is damaged (not a valid state)');
  }
}
