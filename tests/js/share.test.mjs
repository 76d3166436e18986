// share.js under node: the link format (#v1.<base64url(deflate-raw(JSON))>) checked
// against node's own zlib, and every refusal by its code.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import crypto from 'node:crypto';
import { encodeState, decodeState, LINK_PREFIX, MAX_LINK_CHARS, MAX_STATE_BYTES } from '../../www/share.js';

const code = async (promise) => {
  try {
    await promise;
  } catch (e) {
    return e.problem?.code ?? `no code: ${e.message}`;
  }
  return 'accepted';
};
const fragmentOf = (bytes) => LINK_PREFIX + Buffer.from(bytes).toString('base64url');

test('a state goes into a link and comes back the same; the format is deflate-raw in base64url', async () => {
  const state = { v: 1, mode: 'fit', readings: '1 0.1 0.2\n2 −1 3\n', references: '1 0 0\n', options: { tolerance_deg: 0.02 }, lang: 'zh' };
  const fragment = await encodeState(state);
  assert.ok(fragment.startsWith('v1.'));
  assert.match(fragment.slice(3), /^[A-Za-z0-9_-]+$/);
  // Decoded by an independent inflater.
  const inflated = zlib.inflateRawSync(Buffer.from(fragment.slice(3), 'base64url')).toString('utf8');
  assert.deepEqual(JSON.parse(inflated), state);
  assert.deepEqual(await decodeState(fragment), state);
  // And a link deflated by zlib opens.
  assert.deepEqual(await decodeState(fragmentOf(zlib.deflateRawSync(JSON.stringify(state)))), state);
});

test('links that cannot be opened are refused with their reason', async () => {
  assert.equal(await code(decodeState('x'.repeat(MAX_LINK_CHARS + 1))), 'link_too_long');
  assert.equal(await code(decodeState('hello')), 'link_not_calibration');
  assert.equal(await code(decodeState('v2.abc')), 'link_version');
  assert.equal(await code(decodeState('v1.@@@')), 'link_damaged');
  assert.equal(await code(decodeState(fragmentOf([1, 2, 3, 4, 5, 250, 251]))), 'link_damaged');
  assert.equal(await code(decodeState(fragmentOf(zlib.deflateRawSync('not json')))), 'link_damaged');
  assert.equal(await code(decodeState(fragmentOf(zlib.deflateRawSync(Buffer.from([0xff, 0xfe, 0x22]))))), 'link_damaged');
  // A small link that inflates past the state limit (a "zip bomb") stops at the limit.
  const bomb = zlib.deflateRawSync(Buffer.alloc(MAX_STATE_BYTES + 1, 0x20));
  assert.ok(fragmentOf(bomb).length < 20_000);
  assert.equal(await code(decodeState(fragmentOf(bomb))), 'link_too_much_data');
  try {
    await decodeState('v7.abc');
  } catch (e) {
    assert.deepEqual(e.problem.params, { version: '7' });
  }
});

test('a state too large for a link is not made into one', async () => {
  // 1.2 million incompressible characters: more than MAX_LINK_CHARS once in base64url.
  const noise = crypto.randomBytes(1_200_000).toString('latin1');
  assert.equal(await code(encodeState({ v: 1, readings: noise })), 'link_too_large');
  assert.equal(await code(encodeState({ v: 1, readings: 'x\n'.repeat(950_000) })), 'accepted');
});
