// On-site features in Chromium: file import, verify, apply, share link, offline
// (service worker and the single HTML file), language, exports, autosave.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { setup, teardown, openPage, SITE, ARTIFACTS, CHROMIUM_ARGS, saved } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

const GSI = [
  '110001+0000001a 81..00+00100000 82..00+00200000 83..00-00010000',
  '110002+0000001b 81..00+00100400 82..00+00200000 83..00-00010000',
  '110003+0000001c 81..00+00100000 82..00+00200000 83..00-00009600',
  '110004+0000002a 81..00+00100000 82..00+00200000 83..00-00010000',
  '110005+0000002b 81..00+00100400 82..00+00200007 83..00-00010000',
  '110006+0000002c 81..00+00100000 82..00+00200000 83..00-00009600',
  '110007+0000003a 81..00+00100000 82..00+00200000 83..00-00010000',
  '110008+0000003b 81..00+00100400 82..00+00200000 83..00-00010000',
  '110009+0000003c 81..00+00100000 82..00+00200010 83..00-00009600',
].join('\n');

async function residualText(page) {
  return page.locator('#residuals').textContent();
}

test('a GSI file picked from disk is previewed, grouped and computed', async () => {
  const { page, errors, context } = await openPage(env.browser, env.url);
  const file = path.join(ARTIFACTS, 'fixture.gsi');
  fs.writeFileSync(file, GSI);
  await page.fill('#in-references', '');
  await page.fill('#in-readings', '1 0.1 0.2\n2 1.1 0.3\n3 0.2 1.6\n');
  await page.selectOption('#opt-reflectors', '3');
  await page.setInputFiles('input[type=file][data-target="in-points"]', file);
  await page.waitForFunction(() => document.querySelector('#preview-summary').textContent.includes('gsi8'));
  assert.match(await page.textContent('#preview-summary'), /points read: 9, grouped by point id/);
  assert.equal(await page.locator('#preview tbody tr').count(), 3);
  assert.equal(await page.locator('#residuals tbody tr').count(), 3);
  // Pose 1: a, b, c in the E–H plane facing north: roll 0, pitch 0.
  const ref = await page.locator('#poses tbody tr').first().locator('td').nth(1).textContent();
  assert.equal(ref, '0.0000');
  assert.deepEqual(errors, []);
  await context.close();
});

test('verify a coefficient set taken from the fit: same residuals, a verdict', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await page.selectOption('#model-choice', 'M2');
  const fitted = await page.locator('#residuals tbody tr').nth(4).locator('td').nth(4).textContent();
  await page.check('input[name=mode][value=verify]');
  await page.click('#coef-from-fit');
  await page.waitForFunction(() => document.querySelector('#verify-verdict').textContent.length > 0);
  assert.match(await page.textContent('#verify-verdict'), /fails the tolerance/);
  assert.equal(await page.locator('#residuals tbody tr').nth(4).locator('td').nth(4).textContent(), fitted);
  assert.equal(await page.locator('#comparison').isVisible(), false);
  await context.close();
});

test('apply a pasted coefficient set to pasted readings', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await page.check('input[name=mode][value=apply]');
  const set = { format: 'inclinocal-coefficients', version: 1, model: 'M2', parameters: { k1: 1.01, b1: 0.2, k2: 0.98, b2: -0.3 } };
  await page.fill('#in-coefficients', JSON.stringify(set));
  await page.fill('#in-apply', 'r1 1.5 -2.0\nr2 bad 1\n');
  await page.waitForSelector('#apply-result tbody tr');
  const cells = page.locator('#apply-result tbody tr').first().locator('td');
  // Independent: 1.01·1.5 + 0.2 = 1.715; 0.98·(−2.0) − 0.3 = −2.26.
  assert.equal(await cells.nth(2).textContent(), '1.7150, -2.2600');
  assert.match(await page.textContent('#problems'), /readings, line 2, pose r2, field roll α′: 'bad' is not a number/);
  await context.close();
});

test('a link made in one page gives the identical report in a fresh browser context', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await page.click('input[data-pose="3"]');
  await page.selectOption('#model-choice', 'M3');
  await page.fill('#opt-tolerance', '0.05');
  await page.waitForFunction(() => document.querySelector('#residuals').dataset.model === 'M3'
    && document.querySelector('#residuals tfoot').textContent.includes('0.05°')
    && !document.querySelector('input[data-pose="3"]').checked);
  const before = await residualText(page);
  const params = await page.textContent('#parameters');
  await page.click('#copy-link');
  await page.waitForFunction(() => location.hash.startsWith('#v1.'));
  const url = await page.evaluate(() => location.href);
  const length = await page.getAttribute('#link-status', 'data-length');
  fs.writeFileSync(path.join(ARTIFACTS, 'link-length.txt'), `${length}\n`);
  await context.close();
  const fresh = await openPage(env.browser, url);
  await fresh.page.waitForFunction(() => document.querySelector('#residuals').dataset.model === 'M3');
  assert.equal(await residualText(fresh.page), before);
  assert.equal(await fresh.page.textContent('#parameters'), params);
  assert.equal(await fresh.page.isChecked('input[data-pose="3"]'), false);
  assert.deepEqual(fresh.errors, []);
  await fresh.context.close();
});

test('a damaged or foreign link is refused with a message and the page still works', async () => {
  for (const frag of ['v1.@@@', 'v9.abc', 'v1.' + 'A'.repeat(40)]) {
    const { page, errors, context } = await openPage(env.browser, `${env.url}#${frag}`);
    assert.match(await page.textContent('#link-status'), /Link refused/);
    assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('the single HTML file computes the example from file:// with the network off', async () => {
  const file = pathToFileURL(path.join(SITE, 'inclinocal-offline.html')).href;
  const { page, context, errors } = await openPage(env.browser, file, { beforeGoto: (_, c) => c.setOffline(true) });
  assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
  assert.equal(await page.isVisible('#offline-copy'), false);
  // Verify works from the file too: it carries the whole module and uses it for all.
  await page.check('input[name=mode][value=verify]');
  await page.click('#coef-from-fit');
  await page.waitForFunction(() => document.querySelector('#verify-verdict').textContent.length > 0);
  assert.match(await page.textContent('#verify-verdict'), /the tolerance/);
  // The Chinese texts are inside the file (the site fetches them from app-zh.js).
  await page.selectOption('#lang', 'zh-CN');
  await page.waitForFunction(() => document.documentElement.lang === 'zh-CN');
  assert.equal(await page.textContent('h1'), '倾斜仪安装误差标定');
  await page.selectOption('#lang', 'en');
  // A link made here would be file://: the page says so, and uses the served page's
  // address once it is given.
  assert.equal(await page.isVisible('#link-base'), true);
  await page.click('#copy-link');
  await page.waitForFunction(() => document.getElementById('link-status').textContent.includes('file://'));
  assert.match(await page.textContent('#link-status'), /cannot make a link others can open/);
  await page.fill('#link-base', 'https://survey.example.cn/inclinocal/');
  await page.dispatchEvent('#link-base', 'change');
  await page.click('#copy-link');
  await page.waitForFunction(() => document.getElementById('link-status').dataset.length);
  const link = await page.evaluate(() => document.getElementById('link-status').dataset.link);
  assert.match(link, /^https:\/\/survey\.example\.cn\/inclinocal\/#.{40,}/);
  // A file is a secure page: the live connection is offered (the browser asks for the
  // port when it is pressed).
  assert.equal(await page.evaluate(() => isSecureContext && 'serial' in navigator), true);
  assert.equal(await page.isEnabled('#live-connect'), true);
  assert.match(await page.textContent('#live-support'), /Choose the port/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('over plain http from another address the page works but says the live connection and offline use need https', async () => {
  // The site's address as a tablet on the site network would see it (not localhost).
  const port = new URL(env.url).port;
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: [...CHROMIUM_ARGS, '--host-resolver-rules=MAP inclinocal.lan 127.0.0.1'] });
  try {
    const { page, context, errors } = await openPage(browser, `http://inclinocal.lan:${port}/`);
    assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
    assert.deepEqual(await page.evaluate(() => [isSecureContext, 'serial' in navigator, 'serviceWorker' in navigator]), [false, false, false]);
    assert.equal(await page.isEnabled('#live-connect'), false);
    assert.match(await page.textContent('#live-support'), /needs the page over https .* no Web Serial and no offline use/);
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    await browser.close();
  }
});

test('language switch covers labels and messages and is remembered', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  // The Chinese texts are a file of their own, fetched only when asked for.
  const fetched = () => page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname));
  assert.ok((await fetched()).some((p) => p.endsWith('/app.js')));
  assert.ok(!(await fetched()).some((p) => p.endsWith('/app-zh.js')));
  await page.selectOption('#lang', 'zh-CN');
  await page.waitForFunction(() => document.documentElement.lang === 'zh-CN');
  assert.ok((await fetched()).some((p) => p.endsWith('/app-zh.js')));
  assert.equal(await page.textContent('h1'), '倾斜仪安装误差标定');
  await page.fill('#in-readings', '1 x 0\n');
  await page.waitForFunction(() => document.querySelector('#problems').textContent.includes('不是数字'));
  assert.match(await page.textContent('#problems'), /^读数，第 1 行，姿态 1，字段 滚转 α′：“x”不是数字/);
  // The verdicts come translated by their codes, with their values filled in.
  await page.fill('#in-readings', '');
  await page.click('#load-example');
  await page.waitForFunction(() => document.querySelector('#recommendation').textContent.includes('对留出姿态的预测最好'));
  assert.match(await page.textContent('#recommendation'), /M2 对留出姿态的预测最好：留一 RMS 0\.1153°/);
  assert.match(await page.textContent('#accuracy'), /参考值 σ 未知（直接给定角度）；仅按倾斜仪 σ 0\.005°，3σ = 0\.0150°，容差 0\.02°/);
  await page.locator('#plots-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.body.dataset.plots === 'drawn');
  assert.match(await page.textContent('#plot-fit-roll svg'), /α 滚转角: 读数与参考值/);
  assert.equal(await page.textContent('#plot-fit-roll button'), '下载 SVG');
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.textContent('h1'), '倾斜仪安装误差标定');
  assert.equal(await page.locator('html').getAttribute('lang'), 'zh-CN');
  await page.screenshot({ path: path.join(ARTIFACTS, 'page-zh.png') });
  await context.close();
});

test('remembered Chinese that cannot be fetched: the page opens in English, keeps the choice, and is Chinese once it can be fetched', async () => {
  const { page, context, pageErrors: errors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  await page.evaluate(() => localStorage.setItem('inclinocal.lang', 'zh-CN'));
  await context.route('**/app-zh.js', (route) => route.abort());
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#lang'), 'en');
  assert.equal(await page.textContent('h1'), 'Inclinometer installation-error calibration');
  assert.equal(await page.evaluate(() => localStorage.getItem('inclinocal.lang')), 'zh-CN');
  await context.unroute('**/app-zh.js');
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.textContent('h1'), '倾斜仪安装误差标定');
  assert.equal(await page.inputValue('#lang'), 'zh-CN');
  assert.deepEqual(errors, []);
  await context.close();
});

test('exports: residual CSV and coefficient JSON', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await page.fill('#inst-inclinometer', 'SST-460 #17');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const csvText = fs.readFileSync(await csv.path(), 'utf8');
  assert.match(csvText.split('\n')[1], /^pose,used,reading_roll_deg/);
  assert.equal(csvText.trim().split('\n').length, 12);
  // Numbers without binary noise (…00000000004, …99999999998).
  assert.doesNotMatch(csvText, /\d(0{8,}|9{8,})\d/);
  assert.match(csvText, /^1,true,-1\.4329,/m);
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const set = JSON.parse(fs.readFileSync(await json.path(), 'utf8'));
  assert.equal(set.format, 'inclinocal-coefficients');
  assert.equal(set.model, 'M2');
  assert.ok(Math.abs(set.parameters.k1 - 1.005962) < 1e-6);
  assert.equal(set.instruments.inclinometer, 'SST-460 #17');
  assert.equal(set.fit.poses, 10);
  await context.close();
});

test('autosave restores typed data after a reload; undo brings back cleared work', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await page.fill('#in-references', 'A 1 2\nB 2 3\nC 0 1\n');
  await page.fill('#in-readings', 'A 1.1 2\nB 2.1 3\nC 0.1 1\n');
  await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 3);
  const report = await page.textContent('#residuals');
  await saved(page);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#in-references'), 'A 1 2\nB 2 3\nC 0 1\n');
  assert.equal(await page.textContent('#residuals'), report);
  await page.click('#clear-all');
  assert.equal(await page.inputValue('#in-references'), '');
  await page.click('#undo');
  assert.equal(await page.inputValue('#in-references'), 'A 1 2\nB 2 3\nC 0 1\n');
  await context.close();
});

test('opening a link keeps earlier local work recoverable, even after a reload', async () => {
  const { page, context } = await openPage(env.browser, env.url);
  await page.fill('#in-references', 'L1 1 1\nL2 2 2\n');
  await saved(page);
  const url = `${env.url}#${await page.evaluate(() => import('./share.js').then((m) => m.encodeState({ v: 1, mode: 'fit', readings: '1 0 0\n', references: '1 0 0\n' })))}`;
  // Same document, new fragment: opened on `hashchange` (after the whole module, which
  // checks links, has been fetched).
  await page.goto(url);
  await page.waitForFunction(() => document.querySelector('#link-status').textContent.startsWith('Loaded from the link'));
  assert.equal(await page.inputValue('#in-references'), '1 0 0\n');
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.click('#undo');
  assert.equal(await page.inputValue('#in-references'), 'L1 1 1\nL2 2 2\n');
  await context.close();
});

test('with hundreds of poses the tables page through the core\'s rows, and the CSV holds every pose', async () => {
  const pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
  pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
  const data = pkg.simulate({ poses: 450, seed: 6 }).data;
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-references', '');
  const put = (sel, text) => page.$eval(sel, (el, t) => { el.value = t; el.dispatchEvent(new Event('input', { bubbles: true })); }, text);
  await put('#in-readings', data.readings_text);
  await put('#in-points', data.points_text);
  await page.waitForFunction(() => document.querySelector('#print-summary').textContent.startsWith('450 poses'), null, { timeout: 30_000 });
  // A second edit: now only the shown rows are asked of the core.
  await page.fill('#opt-tolerance', '0.03');
  await page.waitForFunction(() => document.querySelector('#print-summary').textContent.includes('tolerance 0.03'));
  const firstIds = (sel) => page.$$eval(`${sel} tbody tr`, (rows) => rows.map((r) => r.cells[0].textContent));
  assert.deepEqual((await firstIds('#residuals')).slice(0, 2), ['1', '2']);
  await page.click('#residual-pager button:last-of-type');
  await page.waitForFunction(() => document.querySelector('#residuals tbody tr')?.cells[0].textContent === '101');
  const ids = await firstIds('#residuals');
  assert.equal(ids.length, 100);
  assert.deepEqual([ids[0], ids[99]], ['101', '200']);
  await page.click('#poses-pager button:last-of-type');
  await page.click('#poses-pager button:last-of-type');
  await page.waitForFunction(() => document.querySelector('#poses tbody tr')?.cells[0].textContent === '201');
  assert.equal((await firstIds('#residuals'))[0], '101');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const lines = fs.readFileSync(await csv.path(), 'utf8').trim().split('\n');
  assert.equal(lines.length, 452);
  assert.match(lines[2], /^1,true,/);
  assert.match(lines[451], /^450,true,/);
  assert.deepEqual(errors, []);
  // Printing puts every pose in both tables, and the pages back afterwards.
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  assert.equal(await page.locator('#residuals tbody tr').count(), 450);
  assert.equal(await page.locator('#poses tbody tr').count(), 450);
  assert.equal(await page.textContent('#print-rows'), '');
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  assert.equal(await page.locator('#residuals tbody tr').count(), 100);
  await context.close();
});

test('every point format the site exports imports from a file into the same report', async () => {
  const dir = path.join(SITE, '../tests/fixtures/formats');
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.fill('#in-references', '');
  await page.fill('#in-readings', fs.readFileSync(path.join(dir, 'readings.txt'), 'utf8'));
  const k1 = {};
  for (const [file, format] of [['reference_enh.txt', 'table'], ['cass.dat', 'cass'], ['trimble_en.csv', 'table'], ['trimble_ne.csv', 'table'],
    ['header_cn.csv', 'table'], ['south_nez.txt', 'south'], ['sokkia_ne.sdr', 'sdr33'], ['xy_header.csv', 'table']]) {
    await page.setInputFiles('input[type=file][data-target="in-points"]', path.join(dir, file));
    await page.waitForFunction((f) => document.querySelector('#preview-summary').textContent.includes(`format: ${f}`)
      && document.querySelector('#print-summary').textContent.startsWith('6 poses (6 used; 6 from reflectors'), format, { timeout: 20_000 });
    assert.match(await page.textContent('#preview-summary'), /right-handed frame with Z up/, file);
    k1[file] = await page.textContent('[data-param="M2-k1"]');
  }
  // Pasted instead of opened: the same.
  for (const [file, format] of [['cass.dat', 'cass'], ['south_nez.txt', 'south'], ['sokkia_ne.sdr', 'sdr33'], ['trimble_ne.csv', 'table']]) {
    await page.fill('#in-points', '');
    await page.fill('#in-points', fs.readFileSync(path.join(dir, file), 'utf8'));
    await page.waitForFunction((f) => document.querySelector('#preview-summary').textContent.includes(`format: ${f}`)
      && document.querySelector('#print-summary').textContent.startsWith('6 poses (6 used; 6 from reflectors'), format, { timeout: 20_000 });
    k1[`pasted ${file}`] = await page.textContent('[data-param="M2-k1"]');
  }
  assert.equal(new Set(Object.values(k1)).size, 1, JSON.stringify(k1));
  assert.doesNotMatch(await page.textContent('#problems'), /swapped|mirrored/);
  // The same points pasted N E H under the default "id E N H": said loudly, in the
  // problems and beside the models.
  const swapped = fs.readFileSync(path.join(dir, 'reference_enh.txt'), 'utf8').split('\n')
    .map((l) => { const f = l.split('\t'); return f.length === 4 ? [f[0], f[2], f[1], f[3]].join('\t') : l; }).join('\n');
  await page.fill('#in-points', swapped);
  await page.waitForFunction(() => document.querySelector('#problems').textContent.includes('are N and E swapped?'));
  // The reflected fits are not valid, and the refit with N and E swapped says so.
  assert.match(await page.textContent('#problems'), /M2 reflects an axis \(k₁ = -0\.99\d+, k₂ = 1\.0\d+\)/);
  assert.match(await page.textContent('#problems'), /with N and E swapped in the points \(setting "Coordinate columns", or the file's header\), the data fit M\d with RMS/);
  assert.match(await page.textContent('#parameters'), /M3 reflects an axis/);
  assert.doesNotMatch(await page.textContent('#summary-body'), /PASS/);
  // Confirmed as a sensor really mounted reversed: the mirror warning goes (the grid one stays).
  await page.click('.options-more summary');
  await page.check('#opt-sensor-reversed');
  await page.waitForFunction(() => !document.querySelector('#problems').textContent.includes('reflects an axis'));
  assert.match(await page.textContent('#problems'), /are N and E swapped\?/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('in Chinese, a walk through every mode, a problem, the plots and the print view finds no English left', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  await page.selectOption('#lang', 'zh-CN');
  await page.waitForFunction(() => document.documentElement.lang === 'zh-CN');
  // Every text shown (or printed), and every title, placeholder and accessible name.
  const texts = () => page.evaluate(() => {
    const out = new Set();
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!el || el.closest('textarea, option[value="en"]')) continue;
      if (!el.getClientRects().length && !el.closest('.print-only')) continue;
      if (n.data.trim()) out.add(n.data.trim());
    }
    for (const el of document.querySelectorAll('[title], [placeholder], [aria-label]')) {
      for (const a of ['title', 'placeholder', 'aria-label']) if (el.getAttribute(a)) out.add(el.getAttribute(a));
    }
    return [...out];
  });
  const seen = new Set();
  const look = async () => { for (const s of await texts()) seen.add(s); };
  // The paper's example has a flagged pose: its reason, tapped.
  await page.locator('#residuals td.flag').first().click();
  assert.match(await page.textContent('#flag-reason'), /^⚑ 姿态 \d+ (滚转|俯仰)：/);
  await look();
  await page.selectOption('#example', 'synthetic');
  await page.click('#load-example');
  await page.waitForFunction(() => document.getElementById('example-label').textContent.startsWith('内置生成器'));
  await page.click('#preview-box summary');
  await page.click('#recent summary');
  await page.locator('#plots-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.body.dataset.plots === 'drawn');
  await look();
  await page.fill('#in-readings', '1 x 0\n1a 2 3 4\n');
  await page.waitForFunction(() => document.getElementById('problems').textContent.includes('不是数字'));
  await look();
  // A sensor log with its plateaus, the log settings and the live connection.
  await page.fill('#in-readings', 'X=+01.000,Y=+02.000\n'.repeat(40) + 'X=+03.000,Y=+02.000\n'.repeat(40));
  await page.waitForFunction(() => !document.getElementById('log-section').hidden && document.getElementById('log-summary').textContent.includes('平台'));
  await page.click('#log-settings summary');
  await page.click('#live summary');
  await look();
  await page.emulateMedia({ media: 'print' });
  await look();
  await page.emulateMedia({ media: 'screen' });
  for (const mode of ['verify', 'apply']) {
    await page.check(`input[name=mode][value=${mode}]`);
    await page.waitForFunction((m) => document.body.dataset.mode === m, mode);
    await look();
  }
  // Names that are the same in Chinese: formats, makers, units, symbols, file types.
  const KEPT = /\b(RMS|LOO|SVD|asin|sin|cos|SVG|JSON|CSV|CASS|dat|GSI|SDR33|GeoMax|NWI|NEZ|ENZ|Leica|Sokkia|Wahba|ppm|mrad|gon|DDD|MMSS|docs\/method\.md|English|Ry|Rx|Rz|Web Serial|USB|ASCII|RION|HCM705B|Jewell|DMH|SXXX|SXX|XXX|XX|Chrome|Edge|Android|Firefox|Safari|8N1|8E1|8O1)\b/g;
  const URL_EXAMPLE = 'https://example.org/inclinocal/';
  const english = [...seen].filter((s) => /[A-Za-z]{3,}/.test(s.replace(URL_EXAMPLE, '').replace(KEPT, '')));
  assert.deepEqual(english, []);
  assert.ok(seen.size > 200, `${seen.size} texts looked at`);
  assert.deepEqual(errors, []);
  await context.close();
});
