// Large inputs in Chromium: a text of more than a million characters (here 20,000 poses
// of reflectors, 3.4 MB) is kept out of its text box, so that the page stays usable,
// and is computed as it is; a large paste is handled the same way; Clear inputs gives
// the boxes back; such data are refused for a link with a message.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { setup, teardown, openPage, SITE, ARTIFACTS } from './helpers.mjs';

let env;
let data;
before(async () => {
  env = await setup();
  const pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
  pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
  data = pkg.simulate({ poses: 20000, seed: 4 }).data;
  fs.writeFileSync(path.join(ARTIFACTS, 'large-points.txt'), data.points_text);
  fs.writeFileSync(path.join(ARTIFACTS, 'large-readings.txt'), data.readings_text);
});
after(async () => { await teardown(env); });

test('a file of 20,000 poses is kept out of its text box and computed as it is', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-references', '');
  await page.setInputFiles('input[type=file][data-target="in-readings"]', path.join(ARTIFACTS, 'large-readings.txt'));
  await page.setInputFiles('input[type=file][data-target="in-points"]', path.join(ARTIFACTS, 'large-points.txt'));
  await page.waitForFunction(() => document.querySelector('#preview-summary').textContent.includes('points read: 80000'), null, { timeout: 60_000 });
  // The points box stands for the file; the readings (0.5 MB) are in theirs.
  assert.equal(await page.inputValue('#in-points'), '');
  assert.equal(await page.$eval('#in-points', (e) => e.readOnly), true);
  assert.match(await page.getAttribute('#in-points', 'placeholder'), /^large-points\.txt: 3\.4 million characters, 80001 lines — kept out of this box/);
  assert.equal((await page.inputValue('#in-readings')).length, data.readings_text.length);
  // The report covers all 20,000 poses (its tables show them 100 at a time).
  assert.match(await page.textContent('#print-summary'), /^20000 poses \(20000 used; 20000 from reflectors/);
  assert.equal(await page.locator('#residuals tbody tr').count(), 100);
  // Too large for a link: said so, nothing made.
  await page.click('#copy-link');
  await page.waitForFunction(() => document.querySelector('#link-status').textContent.startsWith('No link made'));
  assert.match(await page.textContent('#link-status'), /the points \(3\d+ characters\) were longer than the 2000000 a saved state or link holds/);
  // Clear inputs gives the box back.
  await page.click('#clear-all');
  assert.equal(await page.$eval('#in-points', (e) => e.readOnly), false);
  assert.equal(await page.getAttribute('#in-points', 'placeholder'), '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a large paste is kept out of the box too, and a small one goes in as usual', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-references', '');
  // (Set directly: Playwright's fill types half a megabyte as one edit command, slowly.)
  await page.$eval('#in-readings', (el, t) => { el.value = t; el.dispatchEvent(new Event('input', { bubbles: true })); }, data.readings_text);
  const paste = (selector, text) => page.$eval(selector, (el, t) => {
    const dt = new DataTransfer();
    dt.setData('text/plain', t);
    el.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
  }, text);
  await paste('#in-points', data.points_text);
  await page.waitForFunction(() => document.querySelector('#preview-summary').textContent.includes('points read: 80000'), null, { timeout: 60_000 });
  assert.equal(await page.inputValue('#in-points'), '');
  assert.match(await page.getAttribute('#in-points', 'placeholder'), /^pasted text: 3\.4 million characters/);
  // A smaller text replaces it in the box (an example here).
  await page.click('#load-example');
  await page.waitForFunction(() => document.querySelector('#in-readings').value.includes("The paper's Table 2"));
  assert.equal(await page.$eval('#in-points', (e) => e.readOnly), false);
  // The large fit's answer, if the worker gives it only now, does not come back over
  // the example's.
  await page.waitForFunction(() => document.body.dataset.worker === 'idle', null, { timeout: 60_000 });
  assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
  assert.deepEqual(errors, []);
  await context.close();
});
