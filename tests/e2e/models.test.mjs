// Model comparison, flags, exclusion, plots and the simulator in the page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { setup, teardown, openPage, ARTIFACTS, SITE } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

test('comparison table lists M0–M4 with a recommended model and the accuracy budget', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  const rows = page.locator('#comparison tbody tr');
  assert.equal(await rows.count(), 5);
  for (let i = 0; i < 5; i += 1) assert.match(await rows.nth(i).locator('td').first().textContent(), new RegExp(`^M${i} `));
  assert.equal(await page.locator('#comparison tbody tr.recommended').count(), 1);
  assert.match(await page.textContent('#recommendation'), /^Recommended: M\d\. .*leave-one-out RMS/);
  assert.match(await page.textContent('#accuracy'), /Reference σ unknown/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the paper table flags pitch pose 1 under eq. 13 and excluding it changes k₂', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  const flagged = page.locator('#residuals tbody tr').first().locator('td.flag');
  assert.equal(await flagged.count(), 1);
  assert.match(await flagged.textContent(), /-0\.2032 ⚑/);
  await page.click('input[data-pose="1"]');
  await page.waitForFunction(() => document.querySelector('[data-param="M2-k2"]').textContent.startsWith('0.804770'));
  assert.match(await page.locator('#residuals tbody tr').first().getAttribute('class'), /unused/);
  await context.close();
});

/** Scrolls the plots into view (they are drawn only near the viewport) and waits for them. */
async function showPlots(page) {
  await page.locator('#plots-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.body.dataset.plots === 'drawn');
}

test('the plots are drawn when they come near the viewport, or for printing, not while they are far below it', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  // At load the page is at its top: the plots section is screens below it.
  assert.equal(await page.evaluate(() => document.body.dataset.plots), 'pending');
  assert.equal(await page.locator('.plots svg').count(), 0);
  // An edit recomputes the numbers; the plots stay undrawn.
  await page.fill('#opt-tolerance', '0.03');
  await page.waitForFunction(() => document.getElementById('print-summary').textContent.includes('tolerance 0.03°'));
  assert.equal(await page.locator('.plots svg').count(), 0);
  // Printing draws them wherever they are.
  assert.equal(await page.evaluate(() => { window.dispatchEvent(new Event('beforeprint')); return document.body.dataset.plots; }), 'drawn');
  assert.equal(await page.locator('.plots svg').count(), 4);
  const band = () => page.locator('#plot-res-roll svg').evaluate((svg) => svg.outerHTML);
  const printed = await band();
  // Edited again, far from the viewport: pending again (the old plots left as they
  // were), and drawn once scrolled to, with the new tolerance band.
  await page.fill('#opt-tolerance', '0.05');
  await page.waitForFunction(() => document.getElementById('print-summary').textContent.includes('tolerance 0.05°'));
  assert.equal(await page.evaluate(() => document.body.dataset.plots), 'pending');
  assert.equal(await band(), printed);
  await showPlots(page);
  assert.notEqual(await band(), printed);
  // Near the viewport, a small report's plots are redrawn with its numbers, at once.
  const drawnWithNumbers = await page.evaluate(() => {
    const box = document.getElementById('opt-tolerance');
    box.value = '0.04';
    box.dispatchEvent(new Event('input'));
    return new Promise((resolve) => requestAnimationFrame(() => setTimeout(() => resolve(document.body.dataset.plots), 0)));
  });
  assert.equal(drawnWithNumbers, 'drawn');
  assert.deepEqual(errors, []);
  await context.close();
});

test('both kinds of plot are drawn as SVG and can be downloaded', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await showPlots(page);
  assert.equal(await page.locator('.plots svg').count(), 4);
  assert.equal(await page.locator('#plot-fit-roll svg circle').count(), 10);
  assert.ok(await page.locator('#plot-res-pitch svg rect').count() >= 50);
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.locator('#plot-fit-pitch button').click(),
  ]);
  assert.equal(download.suggestedFilename(), 'fit-pitch.svg');
  const file = path.join(ARTIFACTS, 'fit-pitch.svg');
  await download.saveAs(file);
  await context.close();
});

test('a 1,000-pose report shows its numbers in one frame and its plots in the next; printing draws them at once', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  await page.fill('#sim-poses', '1000');
  await page.click('#sim-run');
  await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 100);
  await showPlots(page);
  // The large plots: one path of marks, bars binned per half-pixel column (one path per
  // model), coordinates as integers in quarter pixels.
  assert.equal(await page.locator('#plot-fit-roll svg circle').count(), 0);
  assert.equal(await page.locator('#plot-fit-roll svg g[transform="scale(0.25)"] path').count(), 1);
  assert.equal(await page.locator('#plot-res-roll svg g[transform="scale(0.25)"] path').count(), 5);
  const d = await page.locator('#plot-res-roll svg g[transform="scale(0.25)"] path').first().getAttribute('d');
  assert.match(d, /^(M\d+ -?\d+V-?\d+)+$/);
  const before = await page.locator('#plot-res-roll svg').evaluate((svg) => svg.outerHTML);
  const state = await page.evaluate(() => new Promise((resolve) => {
    // Right after the recomputation (a mutation observer runs before the next frame,
    // whether the edit was recomputed in a frame or after a pause in typing): the
    // numbers are new and the plots still waiting; printing draws them at once.
    const summary = document.getElementById('print-summary');
    const seen = new MutationObserver(() => {
      if (!summary.textContent.includes('tolerance 0.5°')) return;
      seen.disconnect();
      const afterRefresh = { plots: document.body.dataset.plots, tolerance: true };
      window.dispatchEvent(new Event('beforeprint'));
      resolve({ afterRefresh, afterPrint: document.body.dataset.plots });
    });
    seen.observe(summary, { childList: true, characterData: true, subtree: true });
    const box = document.getElementById('opt-tolerance');
    box.value = '0.5';
    box.dispatchEvent(new Event('input'));
  }));
  assert.deepEqual(state, { afterRefresh: { plots: 'pending', tolerance: true }, afterPrint: 'drawn' });
  // The new tolerance band is drawn (the bars themselves are reused: same residuals).
  assert.notEqual(await page.locator('#plot-res-roll svg').evaluate((svg) => svg.outerHTML), before);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the simulator generates data, calibrates it and shows true vs recovered', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  await page.fill('#sim-poses', '20');
  await page.fill('#sim-point-sigma', '0');
  await page.fill('#sim-reading-sigma', '0');
  await page.click('#sim-run');
  await page.waitForSelector('#sim-truth tbody tr');
  const psi = page.locator('#sim-truth tbody tr').nth(2).locator('td');
  assert.equal(await psi.nth(1).textContent(), '2.0000');
  // Points are written with 0.01 mm resolution: the rotation comes back to 1e-3°.
  assert.ok(Math.abs(Number(await psi.nth(3).textContent())) < 1e-3);
  assert.match(await page.textContent('#example-label'), /Simulated data, not measured \(seed 1, 20 poses\)/);
  const first = await page.inputValue('#in-points');
  // Same seed, same data.
  await page.click('#sim-run');
  assert.equal(await page.inputValue('#in-points'), first);
  assert.deepEqual(errors, []);
  await page.screenshot({ path: path.join(ARTIFACTS, 'simulator.png'), fullPage: true });
  await context.close();
});

test('one verdict: a passing fit with precise data is not shown beside a red warning, and the σ settings are named', async () => {
  const pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
  pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
  const d = pkg.simulate({ poses: 20, seed: 9, psi_deg: 0, point_sigma_mm: 0.02, reading_sigma_deg: 0.001 }).data;
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-references', '');
  await page.fill('#in-readings', d.readings_text);
  await page.fill('#in-points', d.points_text);
  await page.waitForFunction(() => document.querySelector('#print-summary').textContent.startsWith('20 poses (20 used'), null, { timeout: 20_000 });
  const text = await page.textContent('#accuracy');
  assert.match(text, /^M2 corrects a reading to ±[\d.]+° roll and ±[\d.]+° pitch \(95 %\): within the tolerance 0\.02°/);
  // One statement: the residuals' noise against the settings' prediction, reconciled;
  // no "not measurable" beside the pass.
  assert.match(text, /The residuals scatter σ ≈ 0\.0\d+° roll, 0\.0\d+° pitch; the survey and inclinometer settings predict σ ≈ 0\.0[5-7]\d+°, 0\.\d+° per pose \(goodness of fit [\d.]+, down to 1\/[\d.]+ on one angle\)/);
  assert.match(text, /the verdict trusts the residuals.*the σ settings are too pessimistic/);
  // As you go: the tolerance is shown, no more poses are needed.
  assert.match(text, /0\.02° is shown with these 20 poses: no more are needed/);
  assert.doesNotMatch(text, /Not measurable/);
  // Nothing in red beside the pass.
  assert.equal(await page.locator('#accuracy .fail').count(), 0);
  assert.equal(await page.locator('#accuracy .pass').count(), 1);
  assert.deepEqual(errors, []);
  await context.close();
});
