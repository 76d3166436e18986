// The page end to end: opens on the example, recomputes on paste, names bad lines.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { setup, teardown, openPage, paste, residualCell, computed, ARTIFACTS } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

test('opens on the paper example with k and b shown, no errors, no foreign requests', async () => {
  const { page, errors, foreign, context } = await openPage(env.browser, env.url);
  const k1 = await page.textContent('[data-param="M2-k1"]');
  const b1 = await page.textContent('[data-param="M2-b1"]');
  const k2 = await page.textContent('[data-param="M2-k2"]');
  const b2 = await page.textContent('[data-param="M2-b2"]');
  assert.match(k1, /^1\.005962/);
  assert.match(b1, /^0\.689335°/);
  assert.match(k2, /^0\.820130/);
  assert.match(b2, /^-1\.187798°/);
  assert.equal(await page.locator('#residuals tbody tr').count(), 10);
  await page.screenshot({ path: path.join(ARTIFACTS, 'page.png'), fullPage: true });
  assert.deepEqual(errors, []);
  assert.deepEqual(foreign, []);
  await context.close();
});

test('pasting a small data set updates the residual table', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  // Exact offsets: reference = reading + (0.5°, −0.25°), so M0 leaves zero difference.
  await paste(page, '#in-references', 'A 1.0 2.0\nB -3.0 0.5\nC 4.0 -1.0\n');
  await paste(page, '#in-readings', 'A 0.5 2.25\nB -3.5 0.75\nC 3.5 -0.75\n');
  await page.selectOption('#model-choice', 'M0');
  await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 3);
  assert.equal(await residualCell(page, 0, 0), 'A');
  assert.equal(await residualCell(page, 1, 1), '-3.5000');
  assert.equal(await residualCell(page, 1, 2), '-3.0000');
  assert.equal(await residualCell(page, 1, 4), '0.0000');
  assert.equal(await page.textContent('[data-param="M0-b1"]'), '0.5000° ± 0.0000');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a malformed line shows a message naming it while the rest computes', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  const readings = await page.inputValue('#in-readings');
  const lines = readings.split('\n');
  const idx = lines.findIndex((l) => l.startsWith('4\t'));
  lines[idx] = '4\t-1.2227\tabc';
  await paste(page, '#in-readings', lines.join('\n'));
  const problem = page.locator('#problems li.problem', { hasText: `line ${idx + 1}` });
  await problem.waitFor();
  const text = await problem.textContent();
  assert.match(text, /readings, line \d+, pose 4, field pitch β′: 'abc' is not a number/);
  // The other nine poses still give a fit.
  assert.match(await page.textContent('[data-param="M2-k1"]'), /^\d\.\d{6}/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('excluding a pose with one click recomputes, and re-including restores', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  const before = await page.textContent('[data-param="M2-k2"]');
  await page.click('input[data-pose="1"]');
  await page.waitForFunction((b) => document.querySelector('[data-param="M2-k2"]').textContent !== b, before);
  assert.match(await page.textContent('[data-param="M2-k2"]'), /^0\.804770/);
  await page.click('input[data-pose="1"]');
  await page.waitForFunction((b) => document.querySelector('[data-param="M2-k2"]').textContent === b, before);
  await context.close();
});

test('the synthetic reflector example computes with azimuth shown', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  await page.selectOption('#example', 'synthetic');
  await page.click('#load-example');
  await page.waitForFunction(() => document.querySelector('#example-label').textContent.includes('Synthetic'));
  await computed(page);
  assert.equal(await page.locator('#problems li.problem').count(), 0);
  const azimuth = await page.locator('#poses tbody tr').first().locator('td').nth(3).textContent();
  assert.ok(Math.abs(Number(azimuth) - 30) <= 5, azimuth);
  // The paper's M2 is shown; the better model is a suggestion beside it, one click away.
  assert.match(await page.textContent('#recommendation'), /^Shown: M2\. Suggestion: M[34] predicts left-out poses best/);
  assert.equal(await page.textContent('#export-json'), 'Download M2 coefficients (JSON)');
  const better = (await page.textContent('#recommendation button')).replace('Show ', '');
  await page.click('#recommendation button');
  await page.waitForFunction((m) => document.querySelector('#model-choice').value === m, better);
  assert.match(await page.textContent('#recommendation'), new RegExp(`^Recommended: ${better}\\.`));
  assert.equal(await page.textContent('#export-json'), `Download ${better} coefficients (JSON)`);
  // The glossary and the printed method, filled in a second after the report, leave the
  // button's model alone (they once put its static text back).
  await page.waitForFunction(() => document.getElementById('glossary-list').children.length > 0);
  assert.equal(await page.textContent('#export-json'), `Download ${better} coefficients (JSON)`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('markup in a pose id is shown as text, never run', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  const evil = '<img src=x onerror=alert(1)><script>window.pwned=1</script>';
  await paste(page, '#in-references', `${evil}\t1\t2\nB\t2\t3\nC\t0\t1\n`);
  await paste(page, '#in-readings', `${evil}\t1.1\t2\nB\t2.1\t3\nC\t0.1\t1\n`);
  await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 3);
  assert.equal(await residualCell(page, 0, 0), evil);
  assert.equal(await page.evaluate(() => window.pwned), undefined);
  assert.equal(await page.locator('#residuals img, #residuals script').count(), 0);
  assert.deepEqual(errors, []);
  await context.close();
});
