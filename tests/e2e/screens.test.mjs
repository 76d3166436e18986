// Every screen: a phone (390 px), a tablet in portrait (820 px, touch) and a laptop
// (1366 px). After a paste the summary is on screen, nothing is wider than the viewport
// (tables scroll inside their box, the pose column sticky), touch targets are 44 px, a
// problem's line selects that line; and the printed A4 report holds every field.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { execFileSync } from 'node:child_process';
import { setup, teardown, openPage, ARTIFACTS } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

const SCREENS = [
  { name: 'phone', width: 390, height: 844, touch: true },
  { name: 'tablet', width: 820, height: 1180, touch: true },
  { name: 'laptop', width: 1366, height: 768, touch: false },
];

// The paper's readings (the example's reference angles stay), line 7 mistyped.
const READINGS = '1 -1.4329 -0.8734\n2 -4.7138 0.3348\n3 -4.7157 0.2736\n4 -1.2227 0.4250\n5 -4.7155 0.3836\n6 -9.0909 0.1675\n7 2.5410 x\n8 7.0265 0.9471\n9 -1.2102 3.2760\n10 -1.2104 5.7893\n';

/** Elements sticking out of the viewport (those inside a box that scrolls sideways are
 * that box's business), as "tag#id.class right" strings. */
function overflowing(page) {
  return page.evaluate(() => [...document.querySelectorAll('body *')].filter((e) => {
    const r = e.getBoundingClientRect();
    if (!r.width || e.closest('.scroll')) return false;
    const style = getComputedStyle(e);
    if (style.visibility === 'hidden' || style.display === 'none') return false;
    return r.right > innerWidth + 0.5 || r.left < -0.5;
  }).map((e) => `${e.localName}#${e.id}.${e.className} ${Math.round(e.getBoundingClientRect().right)}`));
}

for (const s of SCREENS) {
  test(`${s.name} (${s.width} px): the example's first view shows k₁, b₁, k₂, b₂ and the verdict`, async () => {
    const { page, context, errors } = await openPage(env.browser, env.url, {
      context: { viewport: { width: s.width, height: s.height }, hasTouch: s.touch, isMobile: s.touch },
    });
    await page.waitForFunction(() => document.querySelector('#summary-body .verdict'));
    // Each in the first view: inside the viewport, shown, at the page's top (not scrolled).
    const seen = await page.evaluate(() => {
      const inView = (e) => {
        const r = e.getBoundingClientRect();
        return r.width > 0 && r.height > 0 && r.top >= 0 && r.bottom <= innerHeight && r.left >= 0 && r.right <= innerWidth && getComputedStyle(e).visibility !== 'hidden';
      };
      return {
        scrolled: scrollY,
        terms: [...document.querySelectorAll('#summary-body .coef')].filter(inView).map((e) => e.textContent.split(' = ')[0]),
        verdict: [...document.querySelectorAll('#summary-body .verdict')].some(inView),
      };
    });
    assert.equal(seen.scrolled, 0);
    assert.deepEqual(seen.terms, ['k₁', 'b₁', 'k₂', 'b₂']);
    assert.equal(seen.verdict, true);
    // Side by side, the comparison and the residual table need no sideways scroll.
    if (s.width >= 1200) {
      const wide = await page.evaluate(() => ['comparison', 'residuals'].map((id) => {
        const box = document.getElementById(id).closest('.scroll');
        return { id, scroll: box.scrollWidth, client: box.clientWidth };
      }).filter((b) => b.scroll > b.client + 1));
      assert.deepEqual(wide, []);
    }
    assert.deepEqual(errors, []);
    await context.close();
  });

  test(`${s.name} (${s.width} px): after a paste the summary is in view, nothing overflows, targets fit a finger`, async () => {
    const { page, context, errors } = await openPage(env.browser, env.url, {
      context: { viewport: { width: s.width, height: s.height }, hasTouch: s.touch, isMobile: s.touch },
    });
    // As a user would: scroll to the readings box, paste, look.
    await page.locator('#in-readings').scrollIntoViewIfNeeded();
    await page.fill('#in-readings', READINGS);
    // The mistyped number, and pose 7 left without a reading.
    await page.waitForFunction(() => document.getElementById('summary-body').textContent.includes('2 problems'));
    const summary = await page.locator('#summary').boundingBox();
    assert.ok(summary.y >= -0.5 && summary.y + summary.height <= s.height, `summary at ${JSON.stringify(summary)}`);
    assert.match(await page.textContent('#summary-body'), /M2.*k₁ = \d\.\d{6} ± \d\.\d{6}.*b₁ = -?\d\.\d{4}° ± \d\.\d{4}/);
    assert.equal(await page.evaluate(() => document.documentElement.scrollWidth), s.width);
    // A disabled button looks disabled (Undo, with nothing to undo yet).
    assert.deepEqual(await page.evaluate(() => {
      const b = document.getElementById('undo');
      return { disabled: b.disabled, opacity: getComputedStyle(b).opacity, cursor: getComputedStyle(b).cursor };
    }), { disabled: true, opacity: '0.45', cursor: 'not-allowed' });
    assert.deepEqual(await overflowing(page), []);
    // The summary's problem count leads to the problem; its line selects line 7 in its box.
    await page.click('#summary-body button:has-text("2 problems")');
    const link = page.locator('#problems button.line-link');
    assert.equal(await link.count(), 1);
    assert.equal(await link.textContent(), 'line 7');
    await link.click();
    const selected = await page.evaluate(() => {
      const box = document.getElementById('in-readings');
      return { focused: document.activeElement === box, text: box.value.slice(box.selectionStart, box.selectionEnd) };
    });
    assert.deepEqual(selected, { focused: true, text: '7 2.5410 x' });
    assert.equal((await page.locator('#in-readings').boundingBox()).y < s.height, true);
    // Line numbers beside the box, from its first row in view (scrolled to line 7).
    const gutter = await page.evaluate(() => {
      const box = document.getElementById('in-readings');
      return { first: Math.floor(box.scrollTop / 18) + 1, numbers: box.previousElementSibling.textContent.split('\n').map(Number) };
    });
    assert.equal(gutter.numbers[0], gutter.first);
    assert.ok(gutter.numbers.includes(7) && gutter.numbers.every((n, k) => n === gutter.first + k), JSON.stringify(gutter));
    // The example's reflectors: wide tables scroll inside their box, pose column sticky.
    await page.selectOption('#example', 'synthetic');
    await page.click('#load-example');
    await page.waitForFunction(() => document.getElementById('example-label').textContent.startsWith('Synthetic'));
    await page.locator('#residuals').scrollIntoViewIfNeeded();
    assert.deepEqual(await overflowing(page), []);
    // (The cue is kept by a resize observer: it follows the layout.)
    await page.waitForFunction(() => {
      const box = document.getElementById('residuals').closest('.scroll');
      return box.hasAttribute('data-more') === (box.scrollWidth > box.clientWidth);
    });
    const table = await page.evaluate(() => {
      const box = document.getElementById('residuals').closest('.scroll');
      return { scrolls: box.scrollWidth > box.clientWidth, cue: box.hasAttribute('data-more'), sticky: getComputedStyle(document.querySelector('#residuals tbody td')).position };
    });
    assert.equal(table.sticky, 'sticky');
    assert.equal(table.cue, table.scrolls);
    // A flag's reason comes on a tap as well as on hover.
    const flag = page.locator('#residuals td.flag').first();
    if (await flag.count()) {
      await flag.scrollIntoViewIfNeeded();
      if (s.touch) await flag.tap(); else await flag.click();
      assert.match(await page.textContent('#flag-reason'), /pose \S+ (roll|pitch): /);
    }
    if (s.touch) {
      // A control inside a label is hit anywhere on the label.
      const small = await page.evaluate(() => [...document.querySelectorAll('button, select, input, a.button')].filter((e) => {
        const r = (['radio', 'file'].includes(e.type) ? e.closest('label') ?? e : e).getBoundingClientRect();
        return e.getBoundingClientRect().width && getComputedStyle(e).visibility !== 'hidden' && r.height < 44 - 0.5;
      }).map((e) => `${e.localName}#${e.id}.${e.className}[${e.type}] ${e.getBoundingClientRect().height}`));
      assert.deepEqual(small, []);
    }
    // The plots scale to the width.
    await page.locator('#plots-section').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => document.body.dataset.plots === 'drawn');
    assert.deepEqual(await overflowing(page), []);
    await page.locator('#summary').scrollIntoViewIfNeeded();
    await page.evaluate(() => scrollTo(0, 0));
    await page.screenshot({ path: path.join(ARTIFACTS, `screen-${s.width}.png`) });
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('the printed A4 report holds the job fields, the model and why, every residual column, and nothing wider than the page', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.selectOption('#example', 'synthetic');
  await page.click('#load-example');
  await page.waitForFunction(() => document.getElementById('example-label').textContent.startsWith('Synthetic'));
  const fields = { 'inst-inclinometer': 'RION HCA726S #1187', 'inst-total-station': 'Leica TS16 1″', 'inst-target': 'ZY-3 guidance target', 'inst-operator': 'Wang Lei', 'inst-notes': 'Shaft 4, 2026-12-16, 8 °C' };
  for (const [id, v] of Object.entries(fields)) await page.fill(`#${id}`, v);
  await page.waitForFunction(() => document.getElementById('print-job').textContent.includes('Shaft 4'));
  // A4 less 14 mm margins: 182 mm = 688 CSS px.
  await page.setViewportSize({ width: 688, height: 1000 });
  await page.emulateMedia({ media: 'print' });
  await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
  const printed = await page.evaluate(() => {
    const visible = (sel) => [...document.querySelectorAll(sel)].some((e) => e.getClientRects().length > 0);
    const wide = [...document.querySelectorAll('body *')].filter((e) => e.getClientRects().length && e.getBoundingClientRect().right > 688.5)
      .map((e) => `${e.localName}#${e.id}.${e.className} ${Math.round(e.getBoundingClientRect().right)}`);
    const head = [...document.querySelectorAll('#residuals thead tr:nth-child(2) th')].map((th) => th.textContent);
    return {
      wide,
      job: document.getElementById('print-job').innerText,
      model: document.getElementById('print-model').textContent,
      data: document.getElementById('print-summary').textContent,
      head,
      controls: visible('button') || visible('select') || visible('textarea') || visible('#summary') || visible('.lang'),
      signatures: document.querySelectorAll('.signatures .sig').length,
      date: document.getElementById('print-date').textContent,
      comparison: document.querySelector('#comparison thead').textContent,
      plots: document.querySelectorAll('.plots svg').length,
      card: [...document.querySelectorAll('#parameters .card')].filter((c) => c.getClientRects().length).map((c) => c.dataset.model),
    };
  });
  assert.deepEqual(printed.wide, []);
  for (const v of Object.values(fields)) assert.ok(printed.job.includes(v), `${v} in ${printed.job}`);
  assert.match(printed.job, /Operator\s+Wang Lei/);
  assert.match(printed.model, /^M2 Per-axis linear \(eq\. 13, the paper's model\) \(shown by default\): k₁ = /);
  assert.match(printed.model, /corrects a reading to ±/);
  assert.match(printed.data, /^\d+ poses \(\d+ used; \d+ from reflectors/);
  // Reading, corrected, reference, difference, leave-one-out difference; roll and pitch.
  assert.equal(printed.head.filter(Boolean).length, 10, printed.head.join('|'));
  assert.equal(printed.head.filter((h) => h === 'difference').length, 2, printed.head.join('|'));
  assert.equal(printed.controls, false);
  assert.equal(printed.signatures, 3);
  assert.match(printed.date, /^\d{4}-\d\d-\d\d \d\d:\d\d$/);
  // One verdict per model (the 95 % against the tolerance), cautions beside it.
  assert.match(printed.comparison, /verdict \(95 % ≤ 0\.02°\)caution/);
  assert.equal(printed.plots, 4);
  assert.deepEqual(printed.card, ['M2']);
  const pdf = path.join(ARTIFACTS, 'report.pdf');
  await page.pdf({ path: pdf, format: 'A4', printBackground: true });
  // Rendered page by page (poppler), for looking at.
  execFileSync('pdftoppm', ['-png', '-r', '60', pdf, path.join(ARTIFACTS, 'report-page')]);
  assert.ok(fs.readdirSync(ARTIFACTS).some((f) => f.startsWith('report-page')));
  assert.deepEqual(errors, []);
  await context.close();
});
