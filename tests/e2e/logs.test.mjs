// Readings straight from the inclinometer in Chromium: a recorded log of a 12-pose
// calibration in each format gives the coefficients of the same samples typed by pose;
// plateaus are merged from the page; the live connection against a fake serial port
// that streams recorded frames (garbage bytes, a checksum error, a dropped connection).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { setup, teardown, openPage, ARTIFACTS, computed, saved } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

const FIXTURES = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../fixtures/logs');
const fx = (f) => fs.readFileSync(path.join(FIXTURES, f), 'utf8');

/** The M2 and M4 coefficients on the page. */
const coefficients = (page) => page.evaluate(() => [...document.querySelectorAll('[data-param]')].map((e) => `${e.dataset.param}=${e.textContent}`).join(' '));

async function enter(page, points, readings, decimals = '2') {
  await page.fill('#in-references', '');
  await page.selectOption('#opt-reading-kind', 'tilts');
  if (!(await page.evaluate(() => document.getElementById('log-settings').open))) await page.click('#log-settings summary');
  await page.selectOption('#opt-frame68', decimals);
  await page.fill('#in-points', points);
  await page.fill('#in-readings', readings);
  await page.waitForFunction(() => !document.getElementById('problems').textContent.includes('Loading'));
  await computed(page);
}

test('each log format gives the coefficients of its samples typed per pose, and its plateaus are shown pose by pose', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { viewport: { width: 1366, height: 900 } } });
  for (const [log, decimals] of [['xy-frames.log', '2'], ['frame68-sscom.log', '2'], ['frame68-txrx.log', '3'], ['numbers.csv', '2']]) {
    await enter(page, fx('points.txt'), fx(log), decimals);
    await page.waitForFunction(() => !document.getElementById('log-section').hidden);
    assert.match(await page.textContent('#log-summary'), /12 stationary plateaus .* 12 poses surveyed · paired in order/);
    assert.equal(await page.locator('#log-plateaus tbody tr').count(), 12);
    assert.equal(await page.locator('#log-plateaus tbody tr').nth(4).locator('td').nth(1).textContent(), '5');
    assert.equal(await page.locator('#log-plot svg rect[data-plateau]').count(), 12);
    const fromLog = await coefficients(page);
    await page.fill('#in-readings', fx(log.replace(/\.\w+$/, '.by-pose.txt')));
    await page.waitForFunction(() => document.getElementById('log-section').hidden);
    assert.equal(await coefficients(page), fromLog, log);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a knocked pose makes 13 plateaus for 12 poses: said once, nothing fitted, until merged on the page; the edit is saved', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { viewport: { width: 1366, height: 900 } } });
  await enter(page, fx('points.txt'), fx('bumpy.csv'));
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('13 stationary plateaus'));
  assert.match(await page.textContent('#problems'), /the log has 13 stationary plateau\(s\) and 12 pose\(s\) were surveyed/);
  assert.doesNotMatch(await page.textContent('#problems'), /no inclinometer reading/);
  assert.match(await page.textContent('#summary-body'), /not fitted/);
  await page.locator('#log-section').scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(ARTIFACTS, 'log-13-plateaus.png') });
  // (The report of what is shown is current: the plateau table is not redrawn under the click.)
  await computed(page);
  await page.click('button[aria-label="merge with next 7"]');
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('12 stationary plateaus'));
  assert.match(await page.textContent('#log-edits'), /1 plateau edit/);
  assert.equal(await page.locator('#log-plateaus tbody tr').nth(6).locator('td').nth(5).textContent(), '77 (−3)');
  assert.match(await page.textContent('#summary-body'), /k₁ = /);
  await page.locator('#log-section').scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(ARTIFACTS, 'log-merged.png') });
  // A click in plateau 3's shade splits it at that time: 13 again, 3 and 4 its halves.
  await computed(page);
  const shade = page.locator('#log-plot rect[data-plateau="3"]');
  const box = await shade.boundingBox();
  await shade.click({ position: { x: box.width / 2, y: box.height / 2 } });
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('13 stationary plateaus'));
  const halves = await page.locator('#log-plateaus tbody tr').nth(2).locator('td').nth(5).textContent();
  assert.ok(Number(halves) >= 35 && Number(halves) <= 45, halves);
  await computed(page);
  await page.click('button[aria-label="merge with next 3"]');
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('12 stationary plateaus'));
  assert.match(await page.textContent('#log-edits'), /3 plateau edit/);
  await saved(page);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('12 stationary plateaus'));
  await page.click('#log-edits-clear');
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('13 stationary plateaus'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a log with reference angles on the first module: the whole module is fetched and reads it', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  // The paper's example: ten poses of reference angles, and the first module only.
  assert.equal(await page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/pkg/inclinocal_bg.wasm'))), false);
  await page.fill('#in-readings', fx('xy-frames.log'));
  await page.waitForFunction(() => document.getElementById('log-summary').textContent.includes('stationary plateaus'));
  assert.match(await page.textContent('#log-summary'), /12 stationary plateaus .* 10 poses surveyed · not paired/);
  assert.match(await page.textContent('#problems'), /12 stationary plateau\(s\) and 10 pose\(s\)/);
  assert.deepEqual(errors, []);
  await context.close();
});

/**
 * A fake Web Serial port (navigator.serial) that streams `chunks` (arrays of byte values,
 * one every 40 ms, repeated `repeat` times), then drops the connection; what the page
 * writes is kept in `window.fakeSerialWrites`.
 */
function fakeSerial({ chunks, repeat }) {
  // The simulated sensor's pace (the live panel times samples as they arrive): not a
  // wait of the test, which waits on what the page shows.
  const SEND_INTERVAL_MS = 40;
  const port = {
    opened: null,
    async open(options) { port.opened = options; },
    async close() {},
    readable: new ReadableStream({
      async start(controller) {
        for (let r = 0; r < repeat; r += 1) {
          for (const c of chunks) {
            await new Promise((res) => { setTimeout(res, SEND_INTERVAL_MS); });
            controller.enqueue(new Uint8Array(c));
          }
        }
        controller.error(new DOMException('The device has been lost.', 'NetworkError'));
      },
    }),
    writable: new WritableStream({ write(chunk) { window.fakeSerialWrites.push([...chunk]); } }),
  };
  window.fakeSerialWrites = [];
  window.fakePort = port;
  Object.defineProperty(navigator, 'serial', { value: { requestPort: async () => port, getPorts: async () => [port] } });
}

const ascii = (s) => [...new TextEncoder().encode(s)];

test('live: ASCII frames from a fake port are shown with their spread and recorded into the readings; a dropped connection is said', async () => {
  // X/Y frames split across chunks, garbage bytes between them.
  const chunks = [ascii('X=+01.234\r\nY=-02.'), ascii('345\r\n'), [0x00, 0xff, 0x0d, 0x0a], ascii('X=+01.236\r\nY=-02.343\r\n')];
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 1366, height: 900 } },
    beforeGoto: (p) => p.addInitScript(fakeSerial, { chunks, repeat: 25 }),
  });
  // The page shows the paper's example: recording replaces it, never appends to it.
  assert.match(await page.inputValue('#in-readings'), /^# The paper's Table 2/);
  await page.click('#live summary');
  assert.match(await page.textContent('#live-support'), /Choose the port/);
  await page.selectOption('#live-parity', 'even');
  await page.click('#live-connect');
  await page.waitForFunction(() => document.getElementById('live-now').textContent.includes('θx / α′ 1.23'));
  assert.match(await page.textContent('#live-now'), /^θx \/ α′ 1\.23[46]°\s+·\s+θy \/ β′ -2\.34[35]°\s+·\s+spread over 2 s: 0\.002° \/ 0\.002°$/);
  assert.deepEqual(await page.evaluate(() => window.fakePort.opened), { baudRate: 9600, dataBits: 8, stopBits: 1, parity: 'even' });
  await page.fill('#live-pose', '4');
  await page.fill('#live-seconds', '0.5');
  assert.equal(await page.textContent('#live-record'), 'Record pose 4');
  await page.click('#live-record');
  await page.waitForFunction(() => document.getElementById('live-status').textContent.startsWith('Recorded pose 4'));
  const lines = (await page.inputValue('#in-readings')).trim().split('\n');
  assert.ok(lines.length >= 4, lines.join('|'));
  for (const l of lines) assert.match(l, /^4\t1\.23[46]000\t-2\.34[35]000$/);
  assert.equal(await page.inputValue('#in-references'), '', 'the example\'s reference angles went with it');
  assert.equal(await page.inputValue('#live-pose'), '5');
  // The stream ends in an error: the connection is said to be lost, and can be made again.
  await page.waitForFunction(() => document.getElementById('live-status').textContent.startsWith('Connection lost'), null, { timeout: 15000 });
  assert.equal(await page.isEnabled('#live-connect'), true);
  assert.equal(await page.isDisabled('#live-record'), true);
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('live: the 68 protocol sends its read command, reads frames split across chunks and rejects a bad checksum', async () => {
  const good = [0x68, 0x0D, 0x00, 0x84, 0x10, 0x00, 0x07, 0x10, 0x00, 0x25, 0x00, 0x31, 0x10, 0x1E];
  const bad = [...good.slice(0, 13), 0x1F];
  const chunks = [good.slice(0, 6), good.slice(6), [0xAA, ...bad], good];
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: (p) => p.addInitScript(fakeSerial, { chunks, repeat: 10 }),
  });
  await page.click('#live summary');
  await page.selectOption('#live-protocol', 'frame68');
  await page.click('#live-connect');
  await page.waitForFunction(() => document.getElementById('live-now').textContent.includes('rejected'));
  assert.match(await page.textContent('#live-now'), /^θx \/ α′ -0\.070°\s+·\s+θy \/ β′ -0\.250°\s+·\s+spread over 2 s: 0\.000° \/ 0\.000°\s+·\s+\d+ frames rejected \(checksum\)$/);
  // The read command, ten times a second.
  await page.waitForFunction(() => window.fakeSerialWrites.length >= 3);
  const writes = await page.evaluate(() => window.fakeSerialWrites);
  assert.deepEqual(writes[0], [0x68, 0x04, 0x00, 0x04, 0x08]);
  await page.click('#live-disconnect');
  assert.equal(await page.textContent('#live-status'), 'Disconnected');
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('live: without Web Serial the button says why and logs still work', async () => {
  const { page, context } = await openPage(env.browser, env.url, {
    beforeGoto: (p) => p.addInitScript(() => { delete Navigator.prototype.serial; }),
  });
  await page.click('#live summary');
  assert.equal(await page.isDisabled('#live-connect'), true);
  assert.match(await page.textContent('#live-support'), /no Web Serial .* Firefox and Safari do not/);
  await context.close();
});
