// The two wasm modules in Chromium: what a fresh visit fetches (the first module only),
// when the page switches to the whole one (reflector points, verify, links, autosaved
// work), that both give the same report where both can, and the early start of the wasm.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, teardown, openPage, saved } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

/** The files a fresh visit loads besides the page (sizes.test.mjs counts these). */
const FIRST_VIEW = ['/app.js', '/icon.svg', '/pkg-core/inclinocal_bg.wasm', '/style.css'];

const wasmFetched = (page) => page.evaluate(() => performance.getEntriesByType('resource')
  .map((e) => new URL(e.name).pathname).filter((p) => p.endsWith('.wasm')));

// Reflectors a, b, c of three poses (E, N, H in metres), as a total station exports them.
const POINTS = [
  '1a 100.000 200.000 10.000', '1b 100.400 200.000 10.000', '1c 100.000 200.000 10.400',
  '2a 100.000 200.000 10.000', '2b 100.400 200.007 10.000', '2c 100.000 200.000 10.400',
  '3a 100.000 200.000 10.000', '3b 100.400 200.000 10.000', '3c 100.000 200.010 10.400',
].join('\n');
const READINGS = '1 0.1 0.2\n2 1.1 0.3\n3 0.2 1.6\n';

test('the first view loads only the first wasm module; verify fetches the whole one, and retries after a failed load', async () => {
  // (The service worker fetches every file for offline use once the report is on
  // screen; blocked here so that the page's own requests are seen and can be failed.)
  const { page, context, pageErrors: errors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  const fetched = () => page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname));
  // Exactly the files the size test counts as the first view (the page itself is the
  // navigation, not a resource entry; the icon is fetched last, sometimes after the
  // report is ready).
  await page.waitForFunction(() => performance.getEntriesByType('resource').some((e) => e.name.endsWith('/icon.svg')));
  // (updates.js, which registers the offline worker, is fetched once the report is
  // painted, after the first view: it may or may not be in by now.)
  const first = (await fetched()).filter((f) => f !== '/app-updates.js');
  assert.deepEqual([...new Set(first)].sort(), FIRST_VIEW, first.join(' '));
  // The whole module cannot be fetched (as offline before it was ever cached): the page
  // says so instead of a report, and the fit mode keeps working.
  await context.route('**/app-whole.js', (route) => route.abort());
  await page.check('input[name=mode][value=verify]');
  await page.click('#coef-from-fit');
  await page.waitForFunction(() => document.querySelector('#problems').textContent.includes('could not be loaded'));
  assert.equal(await page.textContent('#verify-verdict'), '');
  await context.unroute('**/app-whole.js');
  // The next edit tries again, and the verify report comes.
  await page.fill('#opt-tolerance', '0.05');
  await page.waitForFunction(() => document.querySelector('#verify-verdict').textContent.length > 0);
  assert.match(await page.textContent('#verify-verdict'), /the tolerance/);
  const after = await fetched();
  assert.ok(after.some((p) => p.endsWith('/pkg/inclinocal_bg.wasm')) && after.some((p) => p.endsWith('/app-whole.js')), after.join(' '));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the first wasm module is fetched and compiled once (the inline boot script starts it, the page reuses it)', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  const fetches = await page.evaluate(() => performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.wasm')).map((e) => new URL(e.name).pathname));
  assert.deepEqual(fetches, ['/pkg-core/inclinocal_bg.wasm']);
  assert.equal(await page.evaluate(() => globalThis.INCLINOCAL_BOOT.dir), 'pkg-core');
  assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the page loads the wasm itself when the early start failed (wasm sent with a wrong type)', async () => {
  let served = 0;
  const wrongTypeOnce = (page) => page.route('**/pkg-core/inclinocal_bg.wasm', async (route) => {
    served += 1;
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-type': served === 1 ? 'text/plain' : 'application/wasm' } });
  });
  const { page, context, pageErrors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' }, beforeGoto: wrongTypeOnce });
  assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
  // The streaming compile refused the first response; the page fetched the module again.
  assert.equal(served, 2);
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('reflector points switch the page to the whole module, which reads them', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  await page.selectOption('#opt-reflectors', '3');
  await page.fill('#in-references', '');
  await page.fill('#in-readings', READINGS);
  await page.fill('#in-points', POINTS);
  await page.waitForFunction(() => document.querySelector('#preview-summary').textContent.includes('points read: 9'));
  assert.equal(await page.locator('#poses tbody tr').count(), 3);
  assert.ok((await wasmFetched(page)).includes('/pkg/inclinocal_bg.wasm'));
  assert.doesNotMatch(await page.textContent('#problems'), /whole module/);
  // Pose 1: a, b, c in the E–H plane facing north: reference roll 0, pitch 0.
  assert.equal(await page.locator('#poses tbody tr').first().locator('td').nth(1).textContent(), '0.0000');
  assert.deepEqual(errors, []);
  await context.close();
});

test('both modules give the same report for angle tables; the first refuses reflector points with a problem', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  const out = await page.evaluate(async ({ points, readings }) => {
    const core = await import('./pkg-core/inclinocal.js');
    await core.default({ module_or_path: new URL('pkg-core/inclinocal_bg.wasm', document.baseURI) });
    const whole = await import('./pkg/inclinocal.js');
    await whole.default({ module_or_path: new URL('pkg/inclinocal_bg.wasm', document.baseURI) });
    // The first module has the page's Workbench only; the whole one the free functions too.
    const full = (mod, input) => { const b = new mod.Workbench(); b.update(input); return b.report(); };
    const ex = core.example('paper-table2');
    const inputs = [
      { readings: ex.readings, references: ex.references, options: ex.options },
      { readings: ex.readings, references: ex.references,
        options: { excluded: ['3'], tolerance_deg: 0.05, reference_sigma_deg: 0.002, inclinometer_sigma_deg: 0.01 } },
      // Raw tilts in gon, references in degrees, one malformed line.
      { readings: 'P1 0.1 0.2\nP2 1.2 -0.4\nP3 -0.8 1.9\nP4 2.2 2.1\nP5 x 1\n', references: 'P1 0.1 0.2\nP2 1.1 -0.3\nP3 -0.7 1.7\nP4 2 1.9\n',
        options: { reading_kind: 'tilts', reading_unit: 'gon' } },
    ];
    const same = inputs.map((i) => [full(whole, i), whole.calibrateText(i)].every((r) => JSON.stringify(full(core, i)) === JSON.stringify(r)));
    const withPoints = { points, readings, options: { reflectors: 3 } };
    const c = full(core, withPoints);
    const w = whole.calibrateText(withPoints);
    return {
      same,
      models: full(core, inputs[0]).report.models.length,
      coreProblems: c.problems.map((p) => p.message),
      corePoses: c.report.poses.length,
      wholeProblems: w.problems.map((p) => p.message),
      wholePoses: w.report.poses.length,
      coreHas: ['checkState', 'calibrateText', 'verifyText', 'simulate'].filter((f) => f in core).concat(['verify'].filter((f) => f in core.Workbench.prototype)),
    };
  }, { points: POINTS, readings: READINGS });
  assert.deepEqual(out.same, [true, true, true]);
  assert.equal(out.models, 5);
  assert.ok(out.coreProblems.some((m) => /reflector points are read by the whole module/.test(m)), out.coreProblems.join('; '));
  assert.equal(out.corePoses, 0);
  assert.deepEqual(out.wholeProblems, []);
  assert.equal(out.wholePoses, 3);
  assert.deepEqual(out.coreHas, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('arguments are read with JSON.stringify\'s rules, and what it refuses is a problem, never an exception', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  const out = await page.evaluate(async () => {
    const core = await import('./pkg-core/inclinocal.js');
    await core.default({ module_or_path: new URL('pkg-core/inclinocal_bg.wasm', document.baseURI) });
    const ex = core.example('paper-table2');
    const bench = new core.Workbench();
    const run = (options) => { bench.update({ readings: ex.readings, references: ex.references, options }); return JSON.stringify(bench.report()); };
    // Members JSON.stringify leaves out or changes: toJSON (a Date, an own method),
    // boxed primitives, NaN and Infinity (null: the default), undefined, functions and
    // symbols (left out), holes and undefined in arrays (null; in a member the core
    // ignores), non-ASCII and lone-surrogate strings.
    const odd = {
      tolerance_deg: new Number(0.05), inclinometer_sigma_deg: NaN, reference_sigma_deg: Infinity,
      survey: { toJSON: () => ({ angle_sigma_arcsec: 1 }) }, reading_unit: new String('deg'),
      excluded: ['3', new String('5')], frame: undefined, f: () => 1, s: Symbol('x'), [Symbol('k')]: 1,
      extra: [undefined, () => 1, , new Date(0), 'π𝛼\ud800', Infinity, { toJSON: () => undefined }],
    };
    const cyclic = { excluded: [] };
    cyclic.self = cyclic;
    const bad = [{ tolerance_deg: 1n }, cyclic, { get tolerance_deg() { throw new Error('getter'); } }, { toJSON() { throw null; } }];
    return {
      same: run(odd) === run(JSON.parse(JSON.stringify(odd))),
      problems: JSON.parse(run(odd)).problems,
      tolerance: JSON.parse(run(odd)).report.tolerance_deg,
      unused: JSON.parse(run(odd)).report.poses.filter((p) => !p.used).map((p) => p.id),
      refused: bad.map((o) => JSON.parse(run(o)).problems.map((p) => p.message).join('; ')),
      stillWorks: JSON.parse(run({})).report.models.length,
    };
  });
  assert.equal(out.same, true);
  assert.deepEqual(out.problems, []);
  assert.equal(out.tolerance, 0.05);
  assert.deepEqual(out.unused, ['3', '5']);
  assert.deepEqual(out.refused.map((m) => /^options cannot be read as JSON/.test(m)), [true, true, true, true], out.refused.join(' | '));
  assert.match(out.refused[0], /BigInt/);
  assert.match(out.refused[1], /circular structure/);
  assert.match(out.refused[2], /getter/);
  assert.equal(out.stillWorks, 5);
  assert.deepEqual(errors, []);
  await context.close();
});

test('links and exports come in their own bundle, fetched when first used; a failed fetch is said', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  const scripts = () => page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname).filter((p) => p.endsWith('.js')));
  assert.ok(!(await scripts()).includes('/app-extras.js'));
  await context.route('**/app-extras.js', (route) => route.abort());
  await page.click('#copy-link');
  await page.waitForFunction(() => document.querySelector('#link-status').textContent.startsWith('Links and exports could not be loaded'));
  assert.equal(await page.evaluate(() => location.hash), '');
  await context.unroute('**/app-extras.js');
  await page.click('#copy-link');
  await page.waitForFunction(() => location.hash.startsWith('#v1.'));
  assert.ok((await scripts()).includes('/app-extras.js'));
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('a returning visit (autosaved work) and a link start with the whole module alone', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  await page.fill('#in-references', 'A 1 2\nB 2 3\nC 0 1\n');
  await page.fill('#in-readings', 'A 1.1 2\nB 2.1 3\nC 0.1 1\n');
  await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 3);
  await saved(page);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#in-references'), 'A 1 2\nB 2 3\nC 0 1\n');
  assert.deepEqual(await wasmFetched(page), ['/pkg/inclinocal_bg.wasm']);
  await page.click('#copy-link');
  await page.waitForFunction(() => location.hash.startsWith('#v1.'));
  const url = await page.evaluate(() => location.href);
  const fresh = await openPage(env.browser, url, { context: { serviceWorkers: 'block' } });
  assert.equal(await fresh.page.inputValue('#in-references'), 'A 1 2\nB 2 3\nC 0 1\n');
  assert.deepEqual(await wasmFetched(fresh.page), ['/pkg/inclinocal_bg.wasm']);
  assert.deepEqual([...errors, ...fresh.errors], []);
  await fresh.context.close();
  await context.close();
});
