// Nothing lost, nothing misread, in Chromium: a file's guessed encoding is named with the
// other one a click away, invisible characters in ids are shown, decimal commas between
// commas are refused with a reason, and the server forbids framing by another origin.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { setup, teardown, openPage, ARTIFACTS } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

test('the server sends the page\'s CSP as a header, with frame-ancestors none', async () => {
  const res = await fetch(env.url);
  const csp = res.headers.get('content-security-policy') ?? '';
  assert.match(csp, /frame-ancestors 'none'/);
  assert.match(csp, /default-src 'self'; script-src 'self' 'sha256-/);
  assert.equal(res.headers.get('x-content-type-options'), 'nosniff');
});

test('a file that is not UTF-8: the guess is named, the other reading is a click away', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.click('#clear-all');
  // Windows-1252: "8 °C" and "Müller" in a note column.
  const cp1252 = Buffer.concat([
    Buffer.from('1 -0.7486 -2.1073 8 '), Buffer.from([0xB0]), Buffer.from('C\n2 -4.0511 -0.8981 M'), Buffer.from([0xFC]), Buffer.from('ller\n'),
  ]);
  const file = path.join(ARTIFACTS, 'cp1252.txt');
  fs.writeFileSync(file, cp1252);
  await page.setInputFiles('input[type=file][data-target="in-references"]', file);
  await page.waitForFunction(() => document.getElementById('link-status').textContent.startsWith('cp1252.txt is not UTF-8'));
  assert.match(await page.textContent('#link-status'), /read as Windows-1252\. Read as GBK instead/);
  assert.match(await page.inputValue('#in-references'), /8 °C\n2 .* Müller/);
  await page.click('#encoding-other');
  await page.waitForFunction(() => document.getElementById('link-status').textContent.includes('read as GBK'));
  assert.doesNotMatch(await page.inputValue('#in-references'), /°C/);
  // GBK: a Chinese header.
  const chinese = Buffer.from([0xB5, 0xE3, 0xBA, 0xC5, 0x20, 0x61, 0x20, 0x62, 0x0A]); // 点号 a b
  const file2 = path.join(ARTIFACTS, 'gbk.txt');
  fs.writeFileSync(file2, Buffer.concat([chinese, Buffer.from('1 -0.7486 -2.1073\n')]));
  await page.setInputFiles('input[type=file][data-target="in-references"]', file2);
  await page.waitForFunction(() => document.getElementById('link-status').textContent.startsWith('gbk.txt is not UTF-8: read as GBK.'));
  assert.match(await page.inputValue('#in-references'), /^点号 a b/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('"Cleared" does not stay beside the files opened after it, and a status line follows the language', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.click('#clear-all');
  assert.match(await page.textContent('#link-status'), /^Cleared/);
  const file = path.join(ARTIFACTS, 'references-utf8.txt');
  fs.writeFileSync(file, '1 -0.7486 -2.1073\n2 -4.0511 -0.8981\n');
  await page.setInputFiles('input[type=file][data-target="in-references"]', file);
  await page.waitForFunction(() => document.getElementById('in-references').value.startsWith('1 -0.7486'));
  await page.waitForFunction(() => !document.getElementById('link-status').textContent.startsWith('Cleared'));
  // A status line follows a change of language.
  await page.click('#clear-all');
  await page.selectOption('#lang', 'zh-CN');
  await page.waitForFunction(() => document.documentElement.lang === 'zh-CN');
  await page.waitForFunction(() => !/Cleared/.test(document.getElementById('link-status').textContent));
  assert.match(await page.textContent('#link-status'), /撤销/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a right-to-left override in a pose id is shown, and does not reverse the problem\'s text', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.fill('#in-readings', 'P\u202E1 x 0.3\n');
  await page.waitForFunction(() => document.getElementById('problems').textContent.includes('⟨U+202E⟩'));
  const text = await page.textContent('#problems');
  assert.ok(!text.includes('\u202E'), text);
  assert.match(text, /pose P⟨U\+202E⟩1/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('decimal commas between commas are refused with a reason, not read as other numbers', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.fill('#in-readings', '1,-1,4329,-0,8734\n');
  await page.waitForFunction(() => document.getElementById('problems').textContent.includes('decimal commas'));
  assert.match(await page.textContent('#problems'), /'1,-1,4329,-0,8734' has 5 fields separated by commas: are these decimal commas \(-1,4329, -0,8734\)\? Not read/);
  assert.deepEqual(errors, []);
  await context.close();
});

/** This tab's autosave slot: its key and its saved state. */
async function slot(page) {
  return page.evaluate(() => {
    const key = `inclinocal.work.${sessionStorage.getItem('inclinocal.tab')}`;
    return { key, state: JSON.parse(localStorage.getItem(key)) };
  });
}

test('a restore keeps every field that passes and names each one it had to set right', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.fill('#in-references', 'A 1 2\nB 2 3\nC 0 1\n');
  await page.fill('#inst-operator', 'Wang Lei');
  await page.waitForFunction(() => Object.keys(localStorage).some((k) => k.startsWith('inclinocal.work.') && localStorage.getItem(k).includes('Wang Lei')));
  const { key, state } = await slot(page);
  // Each bad state is written before the page's scripts run (the page saves its own
  // state as it unloads).
  await page.addInitScript(() => {
    const inject = sessionStorage.getItem('test.inject');
    if (inject) {
      const [k, v] = JSON.parse(inject);
      localStorage.setItem(k, v);
      sessionStorage.removeItem('test.inject');
    }
  });
  for (const [bad, said, check] of [
    [{ mode: 'verify', coefficients: {} }, /the coefficient box did not hold a usable coefficient set .*: kept as text/, async () => assert.equal(await page.inputValue('#in-coefficients'), '{}')],
    [{ instruments: { ...state.instruments, notes: 'n'.repeat(1001) } }, /the notes field was longer than 1000 characters and was cut/, async () => assert.equal((await page.inputValue('#inst-notes')).length, 1000)],
    [{ points: 'p'.repeat(2_100_000) }, /the points \(2100000 characters\) were longer than the 2000000 a saved state or link holds, and were not kept/, async () => {}],
    [{ mode: 'bogus' }, /the mode 'bogus' is unknown: Fit is shown/, async () => {}],
    [{ options: 'fast' }, /the saved options could not be read/, async () => {}],
  ]) {
    await page.evaluate(([k, s]) => sessionStorage.setItem('test.inject', JSON.stringify([k, JSON.stringify(s)])), [key, { ...state, ...bad }]);
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForFunction(() => document.getElementById('link-status').textContent.includes('Set right while restoring'));
    assert.match(await page.textContent('#link-status'), said);
    // Everything else came back.
    assert.equal(await page.inputValue('#in-references'), 'A 1 2\nB 2 3\nC 0 1\n', JSON.stringify(Object.keys(bad)));
    assert.equal(await page.inputValue('#inst-operator'), 'Wang Lei');
    await check();
    assert.equal(await page.textContent('#example-label'), '');
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('Copy link makes no link that would not open, and says what stops it', async () => {
  const { page, context, errors } = await openPage(env.browser, env.url);
  await page.check('input[name=mode][value=verify]');
  await page.fill('#in-coefficients', '{}');
  await page.click('#copy-link');
  await page.waitForFunction(() => document.getElementById('link-status').textContent.startsWith('No link made'));
  assert.match(await page.textContent('#link-status'), /No link made, it would not open as it is: the coefficient box did not hold a usable coefficient set/);
  assert.equal(await page.evaluate(() => location.hash), '');
  // With a real set the link is made.
  await page.click('#coef-from-fit');
  await page.click('#copy-link');
  await page.waitForFunction(() => /characters\)$/.test(document.getElementById('link-status').textContent));
  assert.ok((await page.evaluate(() => location.hash)).startsWith('#v1.'));
  assert.deepEqual(errors, []);
  await context.close();
});
