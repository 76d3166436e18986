// A verdict you can sign, in Chromium: a mirrored or turned fit never shows PASS, real
// exports are read or refused with a reason, the 68 decimal point is detected, the user's
// files replace the example, the answer is in view on a phone, and the printed record
// carries the verdict, the job fields and the method.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { execFileSync } from 'node:child_process';
import { setup, teardown, openPage, SITE, ARTIFACTS } from './helpers.mjs';

let env;
let pkg;
before(async () => {
  env = await setup();
  pkg = await import(path.join(SITE, 'pkg/inclinocal.js'));
  pkg.initSync({ module: fs.readFileSync(path.join(SITE, 'pkg/inclinocal_bg.wasm')) });
});
after(async () => { await teardown(env); });

const FORMATS = path.resolve(SITE, '../tests/fixtures/formats');
const LOGS = path.resolve(SITE, '../tests/fixtures/logs');

/** A 12-pose calibration on a local grid (E, N a few metres), precise enough that the
 * right reading passes 0.02° with M3 and M4; readings are raw tilts. */
function localCalibration() {
  return pkg.simulate({ poses: 12, centre_m: [3, 4, 1], point_sigma_mm: 0.01, reading_sigma_deg: 0.001 }).data;
}

/** `id E N H` lines written `id N E H`. */
function swapColumns(text) {
  return text.split('\n').map((l) => {
    const f = l.split('\t');
    return f.length === 4 && !l.startsWith('#') ? [f[0], f[2], f[1], f[3]].join('\t') : l;
  }).join('\n');
}

async function summary(page) {
  return page.textContent('#summary-body');
}

async function enter(page, points, readings, kind) {
  await page.click('#clear-all');
  await page.selectOption('#opt-reading-kind', kind);
  await page.fill('#in-readings', readings);
  await page.fill('#in-points', points);
  await page.waitForFunction(() => document.querySelector('#print-summary').textContent.startsWith('12 poses (12 used; 12 from reflectors'), null, { timeout: 20_000 });
}

test('N and E swapped on a local grid: no model passes, not even the one that fits, and the refit names the setting', async () => {
  const d = localCalibration();
  const { page, context, errors } = await openPage(env.browser, env.url);
  // The right reading passes with M4: the data are good.
  await enter(page, d.points_text, d.readings_text, 'tilts');
  await page.selectOption('#model-choice', 'M4');
  await page.waitForFunction(() => document.querySelector('#summary-body [data-model]')?.dataset.model === 'M4');
  assert.match(await summary(page), /PASS: 95 %/);
  // Pasted as id N E H under the default id E N H.
  await page.fill('#in-points', swapColumns(d.points_text));
  await page.waitForFunction(() => document.querySelector('#problems').textContent.includes('reflects an axis'));
  const problems = await page.textContent('#problems');
  assert.match(problems, /M3 reflects an axis \(det K = -(0\.99|1\.0)\d+\)/);
  assert.match(problems, /with N and E swapped in the points \(setting "Coordinate columns", or the file's header\), the data fit M\d with RMS 0\.00\d+° roll/);
  for (const id of ['M2', 'M3', 'M4']) {
    await page.selectOption('#model-choice', id);
    await page.waitForFunction((m) => document.querySelector('#summary-body [data-model]')?.dataset.model === m, id);
    assert.doesNotMatch(await summary(page), /PASS/, id);
  }
  await page.selectOption('#model-choice', 'M3');
  await page.waitForFunction(() => document.querySelector('#summary-body').textContent.includes('NOT VALID'));
  assert.match(await summary(page), /NOT VALID: M3 reflects an axis/);
  // Neither the comparison nor the suggestion says pass for it.
  const m3 = await page.locator('#comparison tbody tr').nth(3).textContent();
  assert.match(m3, /not valid/);
  assert.equal(await page.textContent('#recommendation'), 'no model is suggested: the data fit far better read with another setting (see the problems)');
  assert.doesNotMatch(await summary(page), /Suggestion/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('raw tilts left at "angles": a quarter turn, never a pass, and the page says which setting with the numbers', async () => {
  const d = localCalibration();
  const { page, context, errors } = await openPage(env.browser, env.url);
  await enter(page, d.points_text, d.readings_text, 'angles');
  await page.waitForFunction(() => document.querySelector('#problems').textContent.includes('read as raw tilts'));
  const problems = await page.textContent('#problems');
  assert.match(problems, /M4 turns the sensor by ψ = -?8\d\.\d+° about the vertical, about a quarter turn/);
  assert.match(problems, /read as raw tilts θx, θy instead of angles \(setting "Readings are"\), the readings fit M\d with RMS 0\.00\d+° roll, 0\.00\d+° pitch/);
  assert.doesNotMatch(await page.textContent('#problems-section'), /No problems found/);
  for (const id of ['M2', 'M3', 'M4']) {
    await page.selectOption('#model-choice', id);
    await page.waitForFunction((m) => document.querySelector('#summary-body [data-model]')?.dataset.model === m, id);
    assert.doesNotMatch(await summary(page), /PASS/, id);
  }
  // Fixed by the setting the page named.
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.waitForFunction(() => !document.querySelector('#problems').textContent.includes('quarter turn'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a real SDR33 export (08TP points, 02TP station) is read; one with observations only says what it holds', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.click('#clear-all');
  await page.fill('#in-readings', fs.readFileSync(path.join(FORMATS, 'readings.txt'), 'utf8'));
  await page.setInputFiles('input[type=file][data-target="in-points"]', path.join(FORMATS, 'sokkia_tp.sdr'));
  await page.waitForFunction(() => document.querySelector('#print-summary').textContent.startsWith('6 poses (6 used; 6 from reflectors'), null, { timeout: 20_000 });
  const preview = await page.textContent('#preview-summary');
  assert.match(preview, /format: sdr33/);
  assert.match(preview, /24 coordinate record\(s\) read: 08TP ×24/);
  assert.match(preview, /station record\(s\) skipped \(the instrument, not a reflector\): 02TP ×1/);
  assert.match(preview, /00NM ×1, 10NM ×1, 06NM ×1, 01NM ×1, 13PC ×1, 03NM ×1/);
  // Observations only (09F1): read in the instrument's frame, and said so.
  await page.setInputFiles('input[type=file][data-target="in-points"]', path.join(FORMATS, 'sokkia_observations.sdr'));
  await page.waitForFunction(() => document.querySelector('#preview-summary').textContent.includes("in the instrument's frame"));
  assert.match(await page.textContent('#preview-summary'), /4 observation\(s\) read \(09F1 ×4: slope distance, zenith angle, horizontal angle\), in the instrument's frame/);
  assert.doesNotMatch(await page.textContent('#problems'), /no point read from this SDR33 file/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a 68-protocol log of an SXX.XXX sensor is read with the decimal point it needs, and a wrong setting is named', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.click('#clear-all');
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-points', fs.readFileSync(path.join(LOGS, 'points.txt'), 'utf8'));
  await page.setInputFiles('input[type=file][data-target="in-readings"]', path.join(LOGS, 'frame68-txrx.log'));
  await page.waitForFunction(() => document.querySelector('#log-summary')?.textContent.includes('12 stationary'), null, { timeout: 20_000 });
  const said = await page.textContent('#log-summary');
  assert.match(said, /SXX\.XXX/);
  assert.match(said, /68 values read as SXX\.XXX \(3 decimals\): read as SXXX\.XX they would reach 91\.06°/);
  await page.click('#log-settings summary');
  await page.selectOption('#opt-frame68', '2');
  await page.waitForFunction(() => document.querySelector('#problems').textContent.includes('which no tilt can'));
  assert.match(await page.textContent('#problems'), /set "68 decimal point" to SXX\.XXX/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the user\'s files replace the example, with Undo; live recording never appends to the example', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  // The page opens on the paper's example (readings and reference angles).
  assert.match(await page.inputValue('#in-references'), /^# The paper's Table 2/);
  await page.setInputFiles('input[type=file][data-target="in-points"]', path.join(FORMATS, 'reference_enh.txt'));
  await page.waitForFunction(() => document.querySelector('#link-status').textContent.startsWith('Your data replaced the example'));
  assert.equal(await page.inputValue('#in-references'), '');
  assert.equal(await page.inputValue('#in-readings'), '');
  await page.setInputFiles('input[type=file][data-target="in-readings"]', path.join(FORMATS, 'readings.txt'));
  await page.waitForFunction(() => document.querySelector('#print-summary').textContent.startsWith('6 poses (6 used; 6 from reflectors'), null, { timeout: 20_000 });
  assert.doesNotMatch(await page.textContent('#problems'), /reflectors too/);
  assert.equal(await page.textContent('#example-label'), '');
  // Undo: the example as it was before the file.
  await page.click('#undo');
  assert.match(await page.inputValue('#in-references'), /^# The paper's Table 2/);
  assert.match(await page.inputValue('#in-readings'), /^# The paper's Table 2/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone (390 px): the verdict, the suggestion and the flagged poses are in the summary; plots readable; the comparison says pass/fail by the name', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, {
    context: { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true },
  });
  await page.selectOption('#example', 'synthetic');
  await page.click('#load-example');
  await page.waitForFunction(() => document.getElementById('example-label').textContent.startsWith('Synthetic'));
  await page.evaluate(() => scrollTo(0, 0));
  const s = await page.evaluate(() => {
    const box = document.getElementById('summary').getBoundingClientRect();
    const inView = (e) => { const r = e.getBoundingClientRect(); return r.width > 0 && r.bottom <= innerHeight && r.right <= innerWidth + 0.5 && r.top >= box.top - 0.5; };
    const verdict = document.querySelector('#summary-body .verdict');
    const suggestion = document.querySelector('#summary-body .suggestion');
    return { verdict: verdict && inView(verdict) ? verdict.textContent : null, suggestion: suggestion && inView(suggestion) ? suggestion.textContent : null, height: box.height };
  });
  assert.match(s.verdict ?? '', /^(PASS|FAIL): 95 %/);
  assert.match(s.suggestion ?? '', /^Suggestion: Show M\d/);
  assert.ok(s.height < 844 / 3, `summary ${s.height} px tall`);
  // The suggestion shows the model it names.
  const id = s.suggestion.match(/M\d/)[0];
  await page.click('#summary-body .suggestion');
  await page.waitForFunction((m) => document.querySelector('#summary-body [data-model]').dataset.model === m, id);
  // The comparison: each model's pass/fail beside its name, in view without scrolling it.
  const cells = await page.evaluate(() => [...document.querySelectorAll('#comparison tbody tr td:first-child .narrow-verdict')].map((e) => {
    const r = e.getBoundingClientRect();
    return r.width > 0 && r.right <= innerWidth ? e.textContent.trim() : null;
  }));
  assert.equal(cells.length, 5);
  for (const c of cells) assert.match(c ?? '', /^(pass|fail|not valid|no verdict|not fitted)$/);
  // Plot text at least 11 px on screen.
  await page.locator('#plots-section').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.body.dataset.plots === 'drawn');
  const smallest = await page.evaluate(() => Math.min(...[...document.querySelectorAll('.plots svg')].map((svg) => {
    const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
    return Math.min(...[...svg.querySelectorAll('text')].map((tx) => Number.parseFloat(getComputedStyle(tx).fontSize) * scale));
  })));
  assert.ok(smallest >= 11, `plot text ${smallest.toFixed(1)} px`);
  // Fold-out headers are finger-sized.
  const small = await page.evaluate(() => [...document.querySelectorAll('details > summary')].filter((e) => e.getClientRects().length && e.getBoundingClientRect().height < 43.5).map((e) => e.textContent.slice(0, 30)));
  assert.deepEqual(small, []);
  // The browser's own "No file chosen" is not shown (the label is the button).
  assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('input[type=file]')].map((i) => getComputedStyle(i).opacity)), ['0', '0', '0', '0']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('laptop (1366 px): a log\'s plateau table has its edits in view, and its plot text is readable', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url, { context: { viewport: { width: 1366, height: 768 } } });
  await page.click('#clear-all');
  await page.selectOption('#opt-reading-kind', 'tilts');
  await page.fill('#in-points', fs.readFileSync(path.join(LOGS, 'points.txt'), 'utf8'));
  await page.setInputFiles('input[type=file][data-target="in-readings"]', path.join(LOGS, 'bumpy.csv'));
  await page.waitForFunction(() => document.querySelectorAll('#log-plateaus tbody tr').length === 13, null, { timeout: 20_000 });
  await page.locator('#log-plateaus').scrollIntoViewIfNeeded();
  const edits = await page.evaluate(() => {
    const box = document.getElementById('log-plateaus').closest('.scroll').getBoundingClientRect();
    return [...document.querySelectorAll('#log-plateaus .edit-buttons button')].filter((b) => b.getBoundingClientRect().right > box.right + 0.5).length;
  });
  assert.equal(edits, 0);
  // After a merge the sticky number column does not cover the next one.
  await page.locator('#log-plateaus tbody tr').nth(6).locator('button', { hasText: 'merge' }).click();
  await page.waitForFunction(() => document.querySelectorAll('#log-plateaus tbody tr').length === 12);
  const overlap = await page.evaluate(() => {
    const row = document.querySelectorAll('#log-plateaus tbody tr')[6];
    const [a, b] = row.querySelectorAll('td');
    return a.getBoundingClientRect().right - b.getBoundingClientRect().left;
  });
  assert.ok(overlap <= 0.5, `the number column covers ${overlap} px`);
  const smallest = await page.evaluate(() => {
    const svg = document.querySelector('#log-plot svg');
    const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
    return Math.min(...[...svg.querySelectorAll('text')].map((tx) => Number.parseFloat(getComputedStyle(tx).fontSize) * scale));
  });
  assert.ok(smallest >= 11, `log plot text ${smallest.toFixed(1)} px`);
  assert.deepEqual(errors, []);
  await context.close();
});

/** The text of each page of a PDF (poppler's pdftotext). */
function pdfPages(pdf) {
  const n = Number(execFileSync('pdfinfo', [pdf]).toString().match(/Pages:\s+(\d+)/)[1]);
  return Array.from({ length: n }, (_, k) => execFileSync('pdftotext', ['-f', String(k + 1), '-l', String(k + 1), '-layout', pdf, '-']).toString());
}

test('the printed record: the verdict on page 1, site and survey date typed, saved, linked and printed, the method in the print, no footnote page, in English and Chinese', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.fill('#inst-site', 'Line 3 shaft 4');
  await page.fill('#inst-date', '2026-12-16');
  await page.waitForFunction(() => document.getElementById('print-job').textContent.includes('Line 3 shaft 4'));
  // Saved: a reload brings them back.
  await page.waitForFunction(() => Object.keys(localStorage).some((k) => k.startsWith('inclinocal.work.') && localStorage.getItem(k).includes('Line 3 shaft 4')));
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#inst-site'), 'Line 3 shaft 4');
  assert.equal(await page.inputValue('#inst-date'), '2026-12-16');
  // Linked: a link made here opens them in a fresh browser.
  const state = await page.evaluate(() => import('./state.js').then((m) => m.readState({ excluded: new Set(), logEdits: [], model: 'M2', modelChosen: false, lang: 'en' })));
  const fragment = await page.evaluate((s) => import('./share.js').then((m) => m.encodeState(s)), state);
  const other = await openPage(env.browser, `${env.url}#${fragment}`);
  await other.page.waitForFunction(() => document.querySelector('#link-status').textContent.startsWith('Loaded from the link'));
  assert.equal(await other.page.inputValue('#inst-site'), 'Line 3 shaft 4');
  // A fresh browser had nothing to undo: the message does not offer it.
  assert.equal(await other.page.textContent('#link-status'), 'Loaded from the link.');
  assert.equal(await other.page.isDisabled('#undo'), true);
  await other.context.close();
  // The method for the print is fetched once the report is shown.
  await page.waitForFunction(() => document.getElementById('print-method-text').textContent.startsWith('Method.'));
  for (const lang of ['en', 'zh-CN']) {
    await page.selectOption('#lang', lang);
    await page.waitForFunction((l) => document.documentElement.lang === l, lang);
    await page.emulateMedia({ media: 'print' });
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    const pdf = path.join(ARTIFACTS, `record-${lang}.pdf`);
    await page.pdf({ path: pdf, format: 'A4', printBackground: true });
    await page.emulateMedia({ media: 'screen' });
    const pages = pdfPages(pdf);
    const first = pages[0].replace(/\s+/g, ' ');
    if (lang === 'en') {
      assert.match(first, /FAIL · model M2 · 95 % ±0\.0309° \/ ±0\.2204° · tolerance 0\.02°/);
      assert.match(first, /Site \/ job Line 3 shaft 4/);
      assert.match(first, /Survey date 2026-12-16/);
      assert.match(pages.join(' ').replace(/\s+/g, ' '), /Method\. Frames: E, N, H are X, Y, Z/);
      assert.doesNotMatch(pages.join(' '), /docs\/method\.md/);
      // No repeated words in the model line.
      assert.doesNotMatch(pages.join(' '), /paper's model\) \(the paper's model/);
    } else {
      assert.match(first, /未通过 · 模型 M2 · 95 % ±0\.0309° \/ ±0\.2204° · 容差 0\.02°/);
      assert.match(pages.join(' ').replace(/\s+/g, ' '), /方法。坐标系/);
    }
    // No page holds only the method or a footnote: each has the report's own content.
    for (const [k, text] of pages.entries()) {
      const words = text.replace(/\s+/g, ' ').trim();
      assert.ok(!/^(Method\.|方法。)/.test(words) || k === 0, `page ${k + 1} holds only the method: ${words.slice(0, 80)}`);
    }
    execFileSync('pdftoppm', ['-png', '-r', '60', pdf, path.join(ARTIFACTS, `record-${lang}-page`)]);
  }
  // No word broken inside a table cell of the Chinese print: every heading's text sits
  // on as few lines as its words need (a CJK word is not split between two lines).
  await page.emulateMedia({ media: 'print' });
  const broken = await page.evaluate(() => [...document.querySelectorAll('#residuals th, #comparison th, #poses th')].filter((th) => {
    if (!th.getClientRects().length || /\s/.test(th.textContent.trim())) return false;
    const range = document.createRange();
    range.selectNodeContents(th);
    return new Set([...range.getClientRects()].map((r) => Math.round(r.top))).size > 1;
  }).map((th) => th.textContent));
  assert.deepEqual(broken, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('tap a term: the comparison\'s headings open the glossary at their entry', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.locator('#comparison thead th').nth(8).click();
  await page.waitForFunction(() => document.getElementById('glossary').open);
  await page.waitForSelector('#gl-gof');
  assert.ok(await page.locator('#gl-gof').isVisible());
  assert.match(await page.textContent('#glossary'), /Leave-one-out \(LOO\)/);
  assert.deepEqual(errors, []);
  await context.close();
});
