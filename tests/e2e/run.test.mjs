// "Calibrate live" in Chromium against fake instruments (fake-instruments.mjs): a
// 12-pose calibration recorded through a fake GeoCOM total station with ATR (a warning,
// a "no prism found", a slow reply and a dropped connection on the way) and a fake GSI
// Online one (aimed by hand), each with the fake inclinometer, gives the coefficients of
// the generator's data set typed in (with pointing and inclinometer noise: within half
// their standard errors); a misfit pose is caught at once;
// without Web Serial the poses are typed.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { setup, teardown, openPage, computed, saved, watchLongTasks, longestTask, SITE, ARTIFACTS } from './helpers.mjs';
import { installFakes, typedPoses } from './fake-instruments.mjs';

let env;
let pkg;
let poses;
let generated;
before(async () => {
  env = await setup();
  pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
  pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
  generated = pkg.simulate({ poses: 12, tilt_range_deg: 5 }).data;
  poses = typedPoses(generated.points_text, generated.readings_text);
});
after(async () => { await teardown(env); });

const OPTIONS = { reflectors: 4, reading_kind: 'tilts' };
/** The model parameters the JS API fits to these texts. */
const fitted = (points, readings) => pkg.calibrateText({ points, readings, options: OPTIONS }).report;

/** Every model's parameters agree within `tol` (ψ within 10 × `tol`: it is read from how
 * the angles couple over ±5°, which amplifies their rounding). */
function sameCoefficients(a, b, tol) {
  let compared = 0;
  for (const [i, m] of a.models.entries()) {
    if (!m.parameters) continue;
    for (const [k, v] of Object.entries(m.parameters)) {
      if (typeof v !== 'number') continue;
      const t = k.includes('psi') ? tol * 10 : tol;
      assert.ok(Math.abs(v - b.models[i].parameters[k]) <= t, `${m.id}.${k}: ${v} vs ${b.models[i].parameters[k]}`);
      compared += 1;
    }
  }
  assert.ok(compared >= 12, `${compared} parameters compared`);
}

const idle = (page) => page.waitForFunction(() => document.getElementById('run').dataset.busy !== 'true');
const added = (page, n) => page.waitForFunction((k) => document.getElementById('run').dataset.added === String(k), n);

/** The page set for the generator's data: raw tilts, four reflectors, the plan of 12
 * poses, quick plateaus; the run opened. */
async function openRun(page) {
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.check('input[name=mode][value=plan]');
  await page.waitForFunction(() => document.body.dataset.plan === 'ready', null, { timeout: 60_000 });
  await page.fill('#plan-poses', '12');
  await page.waitForFunction(() => document.body.dataset.plan === 'ready', null, { timeout: 60_000 });
  await page.check('input[name=mode][value=fit]');
  await page.click('#log-settings summary');
  await page.fill('#opt-min-duration', '0.5');
  await page.click('#run-open');
  await page.waitForFunction(() => document.getElementById('run-poses')?.dataset.poses === '12');
}

/** Tilts the (fake) target to pose `n` and waits until the page shows it still. */
async function tilt(page, n) {
  await page.evaluate((k) => { window.fakeWorld.pose = k; }, n);
  await page.waitForFunction((want) => {
    const live = document.getElementById('run-live');
    const now = /θx (-?[\d.]+)°/.exec(live.textContent);
    return live.dataset.still === 'true' && now && Math.abs(Number(now[1]) - want) < 0.01;
  }, poses[n - 1].reading[0], { timeout: 20_000 });
}

/** Pose 1 aimed by hand: the target tilted to it, then prism by prism the page names the
 * prism, the (fake) telescope is aimed at it and Measure pressed; the pose is added. */
async function poseOneByHand(page) {
  await tilt(page, 1);
  for (const [k, letter] of ['a', 'b', 'c', 'd'].entries()) {
    assert.equal(await page.textContent('#run-measure'), `Measure prism ${letter} (Pose 1)`);
    await page.evaluate((i) => window.fakeAim(i), k);
    await page.click('#run-measure');
    await idle(page);
  }
  await added(page, 1);
}

async function connectBoth(page, protocol) {
  await page.evaluate(() => { window.fakeQueue.push('inclinometer'); });
  await page.click('#live summary');
  await page.click('#live-connect');
  await page.waitForFunction(() => document.getElementById('live-now').textContent.includes('θx'));
  await page.selectOption('#run-protocol', protocol);
  await page.evaluate(() => { window.fakeQueue.push('station'); });
  await page.click('#run-connect');
  await page.waitForFunction(() => document.getElementById('run-status').dataset.connected);
}

const world = (protocol) => ({
  protocol, poses, pose: 1,
  // 25 m behind the target along its azimuth, the Hz zero 37.5° east of north.
  axis: [500000 - 12.5, 3000000 - 21.650635, 21.5], orientationRad: 37.5 * Math.PI / 180,
});

test('GeoCOM with ATR: 12 poses through the fake station and inclinometer give the generator\'s coefficients, through a warning, no prism, a slow reply and a dropped connection', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 1366, height: 1000 } },
    beforeGoto: (p) => p.addInitScript(installFakes, world('geocom')),
  });
  await openRun(page);
  await page.check('#run-atr');
  await page.fill('#run-timeout', '1');
  await page.dispatchEvent('#run-timeout', 'change');
  await connectBoth(page, 'geocom');
  await page.waitForFunction(() => document.getElementById('run-status').dataset.connected === 'ok');
  // Connect switched ATR on (the fake's is off until 18005) and read the name and serial
  // number, written with the settings into the job's Total station field (printed).
  assert.equal(await page.textContent('#run-status'), 'Total station connected: TS16, serial number 1234567 · ATR on');
  assert.equal(await page.inputValue('#inst-total-station'), '[Leica TS16 S/N 1234567, GeoCOM 9600 8N1, ATR]');
  assert.ok((await page.evaluate(() => window.fakeWorld.requests)).includes('%R1Q,18005,2:1'));
  // Pose 1: aimed by hand, prism by prism.
  await poseOneByHand(page);
  assert.match(await page.inputValue('#in-points'), /^1a\t[-\d.]+\t[-\d.]+\t[-\d.]+\n1b/m);
  for (let n = 2; n <= 12; n += 1) {
    await tilt(page, n);
    if (n === 2) await page.evaluate(() => { window.fakeWorld.faults.push('warning'); });
    if (n === 3) await page.evaluate(() => { window.fakeWorld.faults.push('noprism'); });
    if (n === 4) await page.evaluate(() => { window.fakeWorld.faults.push('slow'); });
    // Four requests a prism (turn, ATR, measure, read): lost after prisms a and b.
    if (n === 5) await page.evaluate(() => { window.fakeWorld.dropAfter = 9; });
    assert.equal(await page.textContent('#run-measure'), `Measure pose ${n}`);
    await page.click('#run-measure');
    await idle(page);
    if (n === 2) assert.match(await page.textContent('#run-log'), /GRC_TMC_ACCURACY_GUARANTEE \(1284\)/, 'the warning is said, its values kept');
    // The slow reply is retried with a new transaction id; its late answer is not taken
    // for the retry's (the coefficients below would show it).
    if (n === 4) assert.match(await page.textContent('#run-log'), /did not answer in time/);
    if (n === 3) {
      // No prism found: the prism is left, said with the next step beside Measure, and
      // measured at the next press.
      assert.match(await page.textContent('#run-log'), /GRC_AUT_NO_TARGET \(8710\): no prism found \(ATR\)/);
      assert.match(await page.textContent('#run-next'), /aim at the prism by hand and untick "Motorised with ATR"/);
      assert.match(await page.textContent('#run-current'), /still to measure: a, b, c, d|still to measure: [a-d]/);
      await page.click('#run-measure');
      await idle(page);
    }
    if (n === 5) {
      // The connection dropped mid-pose: nothing measured is lost; connect and go on.
      await page.waitForFunction(() => document.getElementById('run-status').textContent.startsWith('Connection to the total station lost'));
      assert.match(await page.textContent('#run-current'), /Pose 5.*still to measure: c, d/);
      // Measure waits for the link, with Reconnect beside it.
      assert.equal(await page.isDisabled('#run-measure'), true);
      assert.equal(await page.isVisible('#run-reconnect'), true);
      await page.evaluate(() => { window.fakeQueue.push('station'); });
      await page.click('#run-reconnect');
      await page.waitForFunction(() => document.getElementById('run-status').dataset.connected === 'ok');
      await page.click('#run-measure');
      await idle(page);
    }
    await added(page, n);
  }
  const requests = await page.evaluate(() => window.fakeWorld.requests);
  assert.ok(requests.some((r) => r.startsWith('%R1Q,9027,')), 'later poses turn to the stored directions');
  await computed(page);
  await saved(page);
  const points = await page.inputValue('#in-points');
  const readings = await page.inputValue('#in-readings');
  assert.equal(points.trim().split('\n').length, 48);
  sameCoefficients(fitted(generated.points_text, generated.readings_text), fitted(points, readings), 2e-4);
  // The page's own report of the run: 12 poses, and the plan's poses all measured.
  assert.match(await page.textContent('#run-needed'), /all the plan's poses are measured/);
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  // (The README's picture of the run: docs/run.png is this file.)
  await page.evaluate(() => document.getElementById('run-poses').scrollIntoView({ block: 'center' }));
  await page.screenshot({ path: path.join(ARTIFACTS, 'run.png') });
  // A reload keeps the run's data (autosaved pose by pose).
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal((await page.inputValue('#in-points')).trim().split('\n').length, 48);
  // …and the run goes on where it stopped: the settings kept, the next pose 13.
  await page.click('#run-open');
  await page.waitForFunction(() => document.getElementById('run-poses')?.dataset.poses === '12');
  assert.equal(await page.getAttribute('#run-measure', 'data-pose'), '13');
  assert.equal(await page.isChecked('#run-atr'), true);
  assert.equal(await page.inputValue('#run-timeout'), '1');
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('GeoCOM coordinates (a station set up on the grid): the run writes the grid points themselves', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: (p) => p.addInitScript(installFakes, world('geocom')),
  });
  await openRun(page);
  await page.check('#run-atr');
  await page.check('#run-coordinates');
  await connectBoth(page, 'geocom');
  await poseOneByHand(page);
  for (const n of [2, 3]) {
    await tilt(page, n);
    await page.click('#run-measure');
    await added(page, n);
  }
  const requests = await page.evaluate(() => window.fakeWorld.requests);
  assert.ok(requests.some((r) => r.startsWith('%R1Q,2082,')));
  // Later poses still turn by the instrument's own directions (Hz, V of pose 1).
  assert.ok(requests.some((r) => r.startsWith('%R1Q,9027,')));
  const rows = (await page.inputValue('#in-points')).trim().split('\n').map((l) => l.split('\t'));
  assert.equal(rows.length, 12);
  for (const [i, row] of rows.entries()) {
    const want = poses[Math.floor(i / 4)].prisms[i % 4];
    assert.equal(row[0], `${Math.floor(i / 4) + 1}${'abcd'[i % 4]}`);
    for (const c of [0, 1, 2]) assert.ok(Math.abs(Number(row[c + 1]) - want[c]) < 2e-6, `${row} vs ${want}`);
  }
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('Stop ends the run after the prism in flight; Measure goes on with the rest; the panel in Chinese', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: (p) => p.addInitScript(installFakes, { ...world('geocom'), slowMs: 700 }),
  });
  await openRun(page);
  await page.check('#run-atr');
  await page.fill('#run-timeout', '3');
  await page.dispatchEvent('#run-timeout', 'change');
  await connectBoth(page, 'geocom');
  await poseOneByHand(page);
  await tilt(page, 2);
  // The first request of pose 2 answers after 0.7 s (within the 3 s allowed): Stop is
  // pressed meanwhile, so prism a is finished and nothing more is sent.
  await page.evaluate(() => { window.fakeWorld.faults.push('slow'); });
  await page.click('#run-measure');
  await page.click('#run-stop');
  await idle(page);
  assert.match(await page.textContent('#run-status'), /^Stopped: what was measured is kept/);
  assert.match(await page.textContent('#run-current'), /Pose 2.*still to measure: b, c, d/);
  assert.equal((await page.inputValue('#in-points')).trim().split('\n').length, 4);
  await page.click('#run-measure');
  await added(page, 2);
  assert.equal((await page.inputValue('#in-points')).trim().split('\n').length, 8);
  // In Chinese: the panel's labels and the button.
  await page.selectOption('#lang', 'zh-CN');
  await page.waitForFunction(() => document.documentElement.lang === 'zh-CN');
  await page.click('#run-open');
  await page.waitForFunction(() => document.getElementById('run-measure').textContent.startsWith('测量姿态 3'));
  assert.equal(await page.textContent('#run h2'), '现场标定');
  assert.match(await page.textContent('#run-needed'), /^尚需姿态：/);
  assert.deepEqual(pageErrors, []);
  await context.close();
});

/** A 12-pose run over GSI Online, aimed by hand prism by prism (a "no prism" on the way);
 * returns the typed data's fit and the run's. */
async function gsiRun(noise) {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: (p) => p.addInitScript(installFakes, { ...world('gsi_online'), ...noise }),
  });
  await openRun(page);
  await connectBoth(page, 'gsi_online');
  assert.deepEqual((await page.evaluate(() => window.fakeOpened)).map((o) => o[0]), ['inclinometer', 'station']);
  for (let n = 1; n <= 12; n += 1) {
    await tilt(page, n);
    if (n === 2) await page.evaluate(() => { window.fakeWorld.faults.push('noprism'); });
    for (const [k, letter] of ['a', 'b', 'c', 'd'].entries()) {
      await page.evaluate((i) => window.fakeAim(i), k);
      assert.equal(await page.textContent('#run-measure'), `Measure prism ${letter} (Pose ${n})`);
      await page.click('#run-measure');
      await idle(page);
      if (n === 2 && k === 0) {
        assert.match(await page.textContent('#run-log'), /@E139/);
        await page.click('#run-measure');
        await idle(page);
      }
    }
    await added(page, n);
  }
  // Connect asked for the type and the serial number; every other request measures.
  const requests = await page.evaluate(() => window.fakeWorld.requests);
  assert.deepEqual(requests.slice(0, 2), ['GET/I/WI13', 'GET/I/WI12']);
  assert.ok(requests.slice(2).every((r) => r === 'GET/M/WI21/WI22/WI31'));
  await computed(page);
  const typed = fitted(generated.points_text, generated.readings_text);
  const run = fitted(await page.inputValue('#in-points'), await page.inputValue('#in-readings'));
  assert.deepEqual(pageErrors, []);
  await context.close();
  return { typed, run };
}

test('GSI Online, aimed by hand: 12 poses give the generator\'s coefficients', async () => {
  const { typed, run } = await gsiRun({});
  // GSI-16 words: 1e-5 gon (4 µm at 25 m) and 0.01 mm, as in the native test.
  sameCoefficients(typed, run, 1e-3);
});

test('GSI Online with pointing and inclinometer noise: the coefficients within half their standard errors', async () => {
  // 2e-6 rad (0.4″) of pointing noise: 0.05 mm at 25 m, about 0.01° of roll per pose;
  // the inclinometer ±0.002° from sample to sample.
  const { typed, run } = await gsiRun({ inclNoise: 0.002, angleNoiseRad: 2e-6 });
  // With the noise, the run's coefficients are another calibration of the same target:
  // within half their standard errors of the typed data's (the noise adds about 0.01° per
  // pose to references whose scatter about M2 is 0.1°), and the same verdict.
  const m2 = (r) => r.models.find((m) => m.id === 'M2').parameters;
  for (const k of ['k1', 'b1_deg', 'k2', 'b2_deg']) {
    const [a, b] = [m2(typed)[k], m2(run)[k]];
    assert.ok(Math.abs(a - b) <= 0.5 * m2(typed)[`se_${k}`], `${k}: ${a} vs ${b} (se ${m2(typed)[`se_${k}`]})`);
  }
  assert.deepEqual(run.models.map((m) => m.pass), typed.models.map((m) => m.pass));
});

test('a pose that does not fit the target is shown at once and measured again; without Web Serial the poses are typed', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: (p) => p.addInitScript(() => { delete Navigator.prototype.serial; }),
  });
  await openRun(page);
  assert.match(await page.textContent('#run-status'), /no Web Serial/);
  assert.equal(await page.inputValue('#run-protocol'), 'typed');
  const lines = (n, shift = 0) => poses[n - 1].prisms.map((p, k) => `${p[0] + (k === 2 ? shift : 0)} ${p[1]} ${p[2]}`).join('\n');
  for (let n = 1; n <= 3; n += 1) {
    await page.fill('#run-typed', lines(n));
    await page.fill('#run-reading', poses[n - 1].reading.join(' '));
    await page.click('#run-measure');
    await added(page, n);
  }
  // Pose 4 with prism c 6 mm off: not added, said with the suspect.
  await page.fill('#run-typed', lines(4, 0.006));
  await page.fill('#run-reading', poses[3].reading.join(' '));
  await page.click('#run-measure');
  await page.waitForFunction(() => document.getElementById('run-check').dataset.check === 'misfit');
  assert.match(await page.textContent('#run-check'), /Pose 4 does not fit the target: .* mm \(> 2 mm\); reflector probably mis-sighted: c/);
  assert.equal((await page.inputValue('#in-points')).trim().split('\n').length, 12);
  await page.click('#run-remeasure');
  await page.fill('#run-typed', lines(4));
  await page.click('#run-measure');
  await added(page, 4);
  assert.match(await page.textContent('#run-check'), /Pose 4 fits the target/);
  await computed(page);
  const typed4 = poses.slice(0, 4);
  assert.equal((await page.inputValue('#in-points')).trim().split('\n').length, 16);
  assert.equal(typed4.length, 4);
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('the live run reads as the fit reads: raw tilts held at the plan show Δ 0, a pose far from its plan is said beside Measure; without a plan the run asks for its poses and starts clean', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 1366, height: 1000 } },
    beforeGoto: (p) => p.addInitScript(installFakes, world('geocom')),
  });
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.click('#log-settings summary');
  await page.fill('#opt-min-duration', '0.5');
  // No plan from the Plan mode: the run asks how many poses, its default the tolerance's plan.
  await page.click('#run-open');
  await page.waitForFunction(() => Number(document.getElementById('run-poses')?.dataset.poses) > 0);
  assert.equal(await page.isVisible('#run-count-box'), true);
  const needed = Number(/needs (\d+)/.exec(await page.textContent('#run-count-default'))[1]);
  assert.equal(Number(await page.getAttribute('#run-poses', 'data-poses')), needed);
  await page.fill('#run-count', '12');
  await page.dispatchEvent('#run-count', 'change');
  await page.waitForFunction(() => document.getElementById('run-poses').dataset.poses === '12');
  // Never on top of the example: its texts are put aside, pose 1 is next.
  assert.equal(await page.inputValue('#in-points'), '');
  assert.equal(await page.inputValue('#in-readings'), '');
  assert.match(await page.textContent('#link-status'), /The example was put aside for the run/);
  // …and the report follows the emptied boxes: nothing of the example's fit is left.
  await page.waitForFunction(() => !/k₁ = 1\.005962/.test(document.getElementById('summary-body').textContent));
  assert.equal(await page.getAttribute('#run-measure', 'data-pose'), '1');
  // The planned tilt of pose 1, and a sensor held exactly there, as raw tilts:
  // θy = α, sin θx = −cos α · sin β (docs/method.md).
  const cells = await page.$$eval('#run-poses tbody tr.current td', (tds) => tds.map((td) => Number(td.textContent)));
  const [roll, pitch] = [cells[1], cells[2]];
  const rad = Math.PI / 180;
  const held = [Math.asin(-Math.cos(roll * rad) * Math.sin(pitch * rad)) / rad, roll];
  await page.evaluate((r) => { window.fakeWorld.poses = [{ prisms: window.fakeWorld.poses[0].prisms, reading: r }]; window.fakeWorld.pose = 1; }, held);
  await page.evaluate(() => { window.fakeQueue.push('inclinometer'); });
  await page.click('#live summary');
  await page.click('#live-connect');
  await page.waitForFunction(() => document.getElementById('run-live').dataset.still === 'true', null, { timeout: 20_000 });
  const line = await page.textContent('#run-live');
  const delta = /Δ (-?[\d.]+)° \/ (-?[\d.]+)°/.exec(line);
  assert.ok(delta, line);
  assert.ok(Math.abs(Number(delta[1])) <= 0.01 && Math.abs(Number(delta[2])) <= 0.01, line);
  assert.equal(await page.textContent('#run-far'), '', `${line} ${JSON.stringify(cells)} ${JSON.stringify(held)}`);
  // Held 8.7° away in pitch: said before it is measured, beside the Measure button.
  const away = [Math.asin(-Math.cos(roll * rad) * Math.sin((pitch + 8.7) * rad)) / rad, roll];
  await page.evaluate((r) => { window.fakeWorld.poses[0].reading = r; }, away);
  await page.waitForFunction(() => document.getElementById('run-far').dataset.far === 'true', null, { timeout: 20_000 });
  assert.match(await page.textContent('#run-far'), /8\.70° from pose 1's planned tilt/);
  // Status, the far warning and the next step stand beside the Measure button.
  const order = await page.evaluate(() => {
    const m = document.getElementById('run-measure');
    const after = (id) => Boolean(m.compareDocumentPosition(document.getElementById(id)) & Node.DOCUMENT_POSITION_FOLLOWING);
    return { status: after('run-status'), next: after('run-next'), far: !after('run-far') };
  });
  assert.deepEqual(order, { status: true, next: true, far: true });
  const box = async (id) => (await page.locator(id).boundingBox());
  const [measure, status] = [await box('#run-measure'), await box('#run-status')];
  assert.ok(status.y - (measure.y + measure.height) < 80, `status ${status.y} vs Measure ${measure.y}`);
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('pose 1\'s prisms shot again measure the random part per prism: the verdict and the plan use it and say so', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 1366, height: 1000 } },
    // The EDM's random part 0.3 mm per shot.
    beforeGoto: (p) => p.addInitScript(installFakes, { ...world('geocom'), distanceNoiseM: 0.0003 }),
  });
  await openRun(page);
  // On by default: 3 extra shots per prism.
  assert.equal(await page.isChecked('#run-repeat'), true);
  assert.equal(await page.inputValue('#run-repeats'), '3');
  await connectBoth(page, 'geocom');
  await poseOneByHand(page);
  await page.waitForFunction(() => document.getElementById('run-random').dataset.randomMm);
  // The core's estimate from the 16 distances the station answered (4 prisms × 4 shots).
  const distances = await page.evaluate(() => window.fakeWorld.distances);
  assert.equal(distances.length, 16);
  const lists = [0, 1, 2, 3].map((k) => distances.slice(4 * k, 4 * k + 4));
  const { estimate: e } = pkg.randomPartFromRepeats(lists);
  assert.equal(e.degrees_of_freedom, 12);
  assert.ok(e.low_mm < 0.3 && 0.3 < e.high_mm, `${e.low_mm}–${e.high_mm} mm holds the fake's 0.3 mm`);
  const mm = e.distance_random_mm.toFixed(2);
  assert.equal(await page.inputValue('#opt-dist-random'), mm);
  assert.equal(await page.textContent('#run-random'), `Random part per prism measured from pose 1's repeated shots: ${mm} mm (95 %: ${e.low_mm.toFixed(2)}–${e.high_mm.toFixed(2)} mm, 16 shots): the plan and the verdict use it from now on (Random part per prism, in the survey settings)`);
  // The verdict says it rests on the run's measurement…
  await computed(page);
  await page.waitForFunction(() => document.querySelector('#accuracy .random-part'));
  assert.match(await page.textContent('#accuracy .random-part'), new RegExp(`^the random part per prism, ${mm} mm, is the run's own measurement \\(16 shots of pose 1's 4 prisms`));
  // …and the plan too; a different setting is said as not the run's.
  await page.check('input[name=mode][value=plan]');
  await page.waitForFunction(() => document.body.dataset.plan === 'ready' && document.querySelector('#plan-summary .random-part'));
  assert.match(await page.textContent('#plan-summary .random-part'), /is the run's own measurement/);
  await page.fill('#plan-random', '0.5');
  await page.waitForFunction(() => /the setting 0\.5 mm is used instead/.test(document.querySelector('#plan-summary .random-part')?.textContent ?? ''));
  // Kept with the settings: a reload says it again.
  await saved(page);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => document.body.dataset.plan === 'ready' && document.querySelector('#plan-summary .random-part'));
  assert.match(await page.textContent('#plan-summary .random-part'), new RegExp(`run measured a random part per prism of ${mm} mm`));
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('floods close the port with the reason and the page stays responsive; the exchange downloads; a late GSI Online reply never becomes the next prism', async (t) => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 1366, height: 1000 }, acceptDownloads: true },
    beforeGoto: async (p) => { await p.addInitScript(installFakes, world('geocom')); await watchLongTasks(p); },
  });
  await openRun(page);
  await page.fill('#run-timeout', '1');
  await page.dispatchEvent('#run-timeout', 'change');
  await connectBoth(page, 'geocom');
  await tilt(page, 1);
  // 100,000 stale replies (another transaction id) before the reply to the next request.
  // (The flood's bytes are made first; the long tasks counted from after that.)
  await page.evaluate(() => { window.fakeAim(0); window.fakeFlood('stale', 100_000); });
  await page.evaluate(() => { window.longestTask = 0; });
  await page.click('#run-measure');
  await page.waitForFunction(() => document.getElementById('run-status').textContent.startsWith('Connection closed: the port sent over 1000 lines'));
  assert.equal(await page.isVisible('#run-reconnect'), true);
  t.diagnostic(`100,000 stale GeoCOM lines: longest task ${await longestTask(page)}`);
  // One line of 10 million characters.
  await page.evaluate(() => { window.fakeQueue.push('station'); });
  await page.click('#run-reconnect');
  await page.waitForFunction(() => document.getElementById('run-status').dataset.connected === 'ok');
  await page.evaluate(() => { window.fakeFlood('line', 10_000_000); });
  await page.evaluate(() => { window.longestTask = 0; });
  await page.click('#run-measure');
  await page.waitForFunction(() => document.getElementById('run-status').textContent.startsWith('Connection closed: the port sent a line of more than 4096 characters'));
  t.diagnostic(`a 10 MB line: longest task ${await longestTask(page)}`);
  // The inclinometer: a million frames in one chunk; disconnected with the reason.
  await page.evaluate(() => { window.fakeFlood('inclinometer', 1_000_000); });
  await page.evaluate(() => { window.longestTask = 0; });
  await page.waitForFunction(() => document.getElementById('live-status').textContent.startsWith('Disconnected: the port sent more than 5000 lines in a second'), null, { timeout: 30_000 });
  t.diagnostic(`10⁶ inclinometer frames: longest task ${await longestTask(page)}`);
  // The exchange: every line sent and received with its time, both links.
  const [file] = await Promise.all([page.waitForEvent('download'), page.click('#run-exchange')]);
  const text = fs.readFileSync(await file.path(), 'utf8');
  assert.match(text, /^# link 1\n\d{4}-\d\d-\d\dT[\d:.]+Z → %R1Q,0,1:$/m);
  assert.match(text, /Z ← %R1P,0,1:0$/m);
  assert.match(text, /Z → %R1Q,5004,\d+:$/m);
  assert.match(text, /^# link 2$/m);
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('GSI Online: a reply that comes after the time limit is taken for its own prism, the retry\'s reply dropped and counted; Connect reads the type and serial number', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 1366, height: 1000 } },
    beforeGoto: (p) => p.addInitScript(installFakes, { ...world('gsi_online'), slowMs: 1400 }),
  });
  await openRun(page);
  await page.fill('#run-timeout', '1');
  await page.dispatchEvent('#run-timeout', 'change');
  await connectBoth(page, 'gsi_online');
  assert.equal(await page.textContent('#run-status'), 'Total station connected: TCR305, serial number 640054');
  await tilt(page, 1);
  for (const [k, letter] of ['a', 'b'].entries()) {
    if (k === 0) await page.evaluate(() => { window.fakeWorld.faults.push('slow'); });
    await page.evaluate((i) => window.fakeAim(i), k);
    await page.click('#run-measure');
    await idle(page);
    assert.match(await page.textContent('#run-current'), new RegExp(`still to measure: ${letter === 'a' ? 'b, c, d' : 'c, d'} ·`));
  }
  assert.match(await page.textContent('#run-log'), /1 lines dropped \(late replies, or sent unasked\)/);
  // Prism b is b, not a's late reply: the two points are the two prisms' own.
  const part = await page.evaluate(() => JSON.parse(localStorage.getItem('inclinocal.run')).partial.prisms);
  const gap = Math.hypot(...part.a.map((v, i) => v - part.b[i]));
  const want = Math.hypot(...poses[0].prisms[0].map((v, i) => v - poses[0].prisms[1][i]));
  assert.ok(Math.abs(gap - want) < 1e-4, `a–b ${gap} m, the target's ${want} m`);
  assert.deepEqual(pageErrors, []);
  await context.close();
});
