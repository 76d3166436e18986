// The Plan mode in Chromium: the poses each station distance needs, the plot of the
// predicted 95 % against the number of poses at three distances with the tolerance line,
// the printable tilt table, the same numbers as the JS API's plan(), the form kept by a
// link and by autosave, filled from the data entered, and in Chinese.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { setup, teardown, openPage, saved, computed, watchLongTasks, longestTask, SITE, ARTIFACTS } from './helpers.mjs';

let env;
let pkg;
before(async () => {
  env = await setup();
  pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
  pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
});
after(async () => { await teardown(env); });

/** Waits until the plan shown is for the form as it is (the page's `data-plan`). */
const planned = (page) => page.waitForFunction(() => document.body.dataset.plan === 'ready', null, { timeout: 60_000 });

async function toPlan(page) {
  await page.check('input[name=mode][value=plan]');
  await planned(page);
}

/** The data's station distance (the Fit settings, hidden in this mode) set as an edit
 * would; the plan's field follows it and the plan is made again. */
async function setDataDistance(page, metres) {
  await page.evaluate((m) => {
    const d = document.getElementById('opt-distance');
    d.value = m;
    d.dispatchEvent(new Event('input', { bubbles: true }));
  }, metres);
  await page.waitForFunction((m) => document.getElementById('plan-distance').value === m, metres);
  await planned(page);
}

async function setField(page, id, value) {
  await page.fill(`#${id}`, String(value));
  await planned(page);
}

test('the plan: poses needed per distance, the plot at three distances, the tilt table, as plan() says', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await toPlan(page);
  // Only the plan is shown in this mode.
  assert.equal(await page.isVisible('#inputs'), false);
  assert.equal(await page.isVisible('#plan-form'), true);
  // The issue's example: 0.3 mm per coordinate, inclinometer 0.003°, ±5°, 0.4 × 0.3 m.
  await setField(page, 'plan-point', 0.3);
  await setField(page, 'plan-incl', 0.003);
  await setField(page, 'plan-tolerance', 0.05);
  const api = pkg.plan({ tolerance_deg: 0.05, survey: { point_sigma_mm: 0.3 }, inclinometer_sigma_deg: 0.003 });
  assert.equal(api.poses_needed, 22);
  const text = await page.textContent('#plan-summary');
  assert.match(text, /Poses needed for 0\.05°: 20 m → 22; 50 m → 22; 100 m → 22/);
  assert.ok(text.includes(`±${api.predicted_95_deg.roll_deg.toFixed(4)}° roll`), text);
  // The tilt table: one row per planned pose, the API's tilts.
  const rows = page.locator('#plan-tilts tbody tr');
  assert.equal(await rows.count(), 22);
  // One set of instrument settings: the plan's fields are the data's, both ways.
  assert.equal(await page.inputValue('#opt-incl-sigma'), '0.003');
  assert.equal(await page.inputValue('#opt-point-sigma'), '0.3');
  assert.equal(await page.inputValue('#opt-tolerance'), '0.05');
  await setDataDistance(page, '30');
  assert.match(await page.textContent('#plan-summary'), /poses, station at 30 m/);
  await setDataDistance(page, '50');
  assert.equal(await rows.nth(0).locator('td').nth(1).textContent(), api.tilts_deg[0].roll_deg.toFixed(2));
  assert.equal(await rows.nth(20).locator('td').nth(2).textContent(), api.tilts_deg[20].pitch_deg.toFixed(2));
  // The plot: three curves (one per distance) and the tolerance line.
  assert.equal(await page.locator('#plan-plot svg polyline').count(), 3);
  assert.equal(await page.locator('#plan-plot svg line[stroke="#b3261e"]').count(), 1);
  // The survey model instead of an isotropic σ: the distance matters, nearer needs fewer.
  await setField(page, 'plan-point', '');
  await setField(page, 'plan-tolerance', 0.02);
  const near = pkg.plan({ tolerance_deg: 0.02, survey: { distance_m: 20 }, inclinometer_sigma_deg: 0.003 }).poses_needed;
  const mid = pkg.plan({ tolerance_deg: 0.02, survey: { distance_m: 50 }, inclinometer_sigma_deg: 0.003 }).poses_needed;
  const far = pkg.plan({ tolerance_deg: 0.02, survey: { distance_m: 100 }, inclinometer_sigma_deg: 0.003 }).poses_needed;
  // Roll comes from the random distance part (the same at every distance), pitch from the
  // angle σ times the distance: beyond some distance, pitch decides.
  assert.ok(near <= mid && mid < far, `${near} ${mid} ${far}`);
  assert.match(await page.textContent('#plan-summary'), new RegExp(`20 m → ${near}; 50 m → ${mid}; 100 m → ${far}`));
  await page.screenshot({ path: path.join(ARTIFACTS, 'plan.png'), fullPage: true });
  // Printed: the plan, its plot and the tilt table, without the form and the buttons.
  await page.emulateMedia({ media: 'print' });
  assert.equal(await page.isVisible('#plan-form'), false);
  assert.equal(await page.isVisible('#plan-print'), false);
  assert.equal(await page.isVisible('#plan-tilts'), true);
  assert.equal(await page.isVisible('#plan-plot svg'), true);
  // On its own: none of the example's fit is printed with it.
  for (const id of ['#print-head', '#print-verdict', '#print-method', '#comparison', '#residuals']) {
    assert.equal(await page.isVisible(id), false, `${id} printed with the plan`);
  }
  // The tilt table: the sign convention, the planned tilt, two empty columns for the
  // reading and one to tick, as wide as the page.
  assert.match(await page.textContent('#plan-tilts caption'), /\+roll α, the top of the screen leans toward the station/);
  assert.deepEqual(await page.$$eval('#plan-tilts tbody tr:first-child td', (tds) => tds.map((td) => td.textContent)).then((c) => [c.length, c[3], c[4], c[5]]), [6, '', '', '☐']);
  const widths = await page.evaluate(() => [document.getElementById('plan-tilts').getBoundingClientRect().width, document.getElementById('plan-out').getBoundingClientRect().width]);
  assert.ok(widths[0] >= 0.95 * widths[1], `table ${widths[0]} of ${widths[1]}`);
  await page.emulateMedia({ media: 'screen' });
  // The plot alone, for the README.
  await page.locator('#plan-plot svg').screenshot({ path: path.join(ARTIFACTS, 'plan-plot.png') });
  // A fixed number of poses and M4 in the four-point frame.
  await page.selectOption('#plan-model', 'M4');
  await planned(page);
  await page.selectOption('#plan-frame', 'four_point');
  await planned(page);
  await setField(page, 'plan-poses', 12);
  const m4 = pkg.plan({ model: 'M4', frame: 'four_point', poses: 12, tolerance_deg: 0.02, survey: { distance_m: 50 }, inclinometer_sigma_deg: 0.003 });
  assert.ok((await page.textContent('#plan-summary')).includes(`M4, 12 poses, station at 50 m: ±${m4.predicted_95_deg.roll_deg.toFixed(4)}°`));
  assert.equal(await rows.count(), 12);
  // Kept by a link and by autosave.
  await saved(page);
  await page.click('#copy-link');
  await page.waitForFunction(() => document.querySelector('#link-status').dataset.link);
  const link = await page.getAttribute('#link-status', 'data-link');
  const other = await openPage(env.browser, link);
  await planned(other.page);
  assert.equal(await other.page.inputValue('#plan-model'), 'M4');
  assert.equal(await other.page.inputValue('#plan-poses'), '12');
  assert.equal(await other.page.textContent('#plan-summary'), await page.textContent('#plan-summary'));
  await other.context.close();
  await page.reload();
  await planned(page);
  assert.equal(await page.inputValue('#plan-frame'), 'four_point');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the plan takes the settings and a pose\'s reflectors from the data, and speaks Chinese', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.selectOption('#example', 'synthetic');
  await page.click('#load-example');
  await page.waitForFunction(() => document.querySelector('#example-label').textContent.includes('Synthetic'));
  await computed(page);
  await page.fill('#opt-tolerance', '0.05');
  await computed(page);
  await toPlan(page);
  await page.click('#plan-fill');
  await page.waitForFunction(() => document.querySelector('#plan-layout').textContent.startsWith('Reflector layout: as measured in pose'));
  await planned(page);
  assert.equal(await page.inputValue('#plan-tolerance'), '0.05');
  assert.match(await page.textContent('#plan-summary'), /Poses needed for 0\.05°/);
  await page.click('#plan-rectangle');
  await page.waitForFunction(() => document.querySelector('#plan-layout').textContent.startsWith('Reflector layout: the rectangle'));
  await page.selectOption('#lang', 'zh-CN');
  await page.waitForFunction(() => document.querySelector('#plan-root h2').textContent === '计划一次标定');
  await planned(page);
  assert.match(await page.textContent('#plan-summary'), /证明容差所需姿态数/);
  await page.screenshot({ path: path.join(ARTIFACTS, 'plan-zh.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the plan says where a station would need fewer poses, and plans from the side', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await toPlan(page);
  await setField(page, 'plan-width', 0.5);
  await setField(page, 'plan-height', 0.35);
  await setField(page, 'plan-incl', 0.003);
  await setDataDistance(page, '30');
  const params = { tolerance_deg: 0.02, target: { width_m: 0.5, height_m: 0.35 }, survey: { distance_m: 30 }, inclinometer_sigma_deg: 0.003 };
  const headOn = pkg.plan(params);
  assert.ok(headOn.fewer_poses_view, 'a view needs fewer poses');
  const text = await page.textContent('#plan-summary');
  // The poses from each view, and the view named with its numbers.
  assert.ok(text.includes(`Poses needed from the side: ${headOn.views.map((v) => `${v.view_deg}° → ${v.poses_needed}`).join('; ')}`), text);
  assert.equal(await page.textContent('.fewer-poses-view'), headOn.fewer_poses_view.message);
  assert.match(headOn.fewer_poses_view.message, /^a station \d+° to the side of the target's axis would need \d+ poses \(\d+ from 0°\)/);
  // Planned from 45° to the side: the headline says where, the number is the API's.
  await setField(page, 'plan-view', 45);
  const side = pkg.plan({ ...params, view_deg: 45 });
  assert.ok(side.poses_needed < headOn.poses_needed, `${side.poses_needed} vs ${headOn.poses_needed}`);
  const now = await page.textContent('#plan-summary');
  assert.ok(now.includes(`M2, ${side.poses} poses, station at 30 m (45° to the side): ±${side.predicted_95_deg.roll_deg.toFixed(4)}°`), now);
  // The comparisons keep the view at their own distances.
  const near = pkg.plan({ ...params, view_deg: 45, survey: { distance_m: 20 } }).poses_needed;
  assert.match(now, new RegExp(`20 m → ${near}; 30 m → ${side.poses_needed};`));
  // A view no station can have is refused by name.
  await setField(page, 'plan-view', 85);
  assert.match(await page.textContent('#plan-summary'), /within ±80°/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a plan of 10,000 poses is paged on screen and printed whole; a tolerance of 0 is refused, not plotted', async (t) => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: watchLongTasks,
  });
  await toPlan(page);
  await setField(page, 'plan-poses', 10000);
  const rows = page.locator('#plan-tilts tbody tr');
  assert.equal(await rows.count(), 100);
  assert.match(await page.textContent('#plan-tilts-pager'), /1–100 \/ 10000/);
  assert.match(await page.textContent('#plan-tilts caption'), /\(10000\)/);
  await page.click('#plan-tilts-pager button:last-child');
  assert.equal(await rows.nth(0).locator('td').first().textContent(), '101');
  // An edit of the plan with 10,000 poses: the longest task it takes, for the notes.
  await page.evaluate(() => { window.longestTask = 0; });
  await setField(page, 'plan-tolerance', 0.03);
  t.diagnostic(`an edit of a 10,000-pose plan: longest task ${await longestTask(page)}`);
  // The plan's link opened in another tab: the longest task until the plan is shown.
  await saved(page);
  await page.click('#copy-link');
  await page.waitForFunction(() => document.querySelector('#link-status').dataset.link);
  const link = await page.getAttribute('#link-status', 'data-link');
  const other = await openPage(env.browser, link, {
    beforeGoto: watchLongTasks,
  });
  await other.page.waitForFunction(() => document.body.dataset.plan === 'ready' && document.querySelectorAll('#plan-tilts tbody tr').length === 100, null, { timeout: 60_000 });
  t.diagnostic(`a link of a 10,000-pose plan (${link.length} characters) opened: longest task ${await longestTask(other.page)} (the page's own start included)`);
  await other.context.close();
  // Printed: every row.
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  assert.equal(await rows.count(), 10000);
  await page.evaluate(() => dispatchEvent(new Event('afterprint')));
  assert.equal(await rows.count(), 100);
  // A tolerance of 0: the core refuses it, named; nothing is plotted from it.
  await setField(page, 'plan-poses', 12);
  await setField(page, 'plan-tolerance', 0);
  assert.match(await page.textContent('#plan-out'), /the tolerance must be more than 0° and at most 10° \(it is 0\)/);
  assert.doesNotMatch(await page.innerHTML('#plan-out'), /NaN/);
  assert.deepEqual(pageErrors, []);
  await context.close();
});
