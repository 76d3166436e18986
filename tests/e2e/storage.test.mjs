// Storage that never loses typed or measured work, in Chromium with a storage stand-in
// that fails past a set size (`sessionStorage['test.quota']` characters in all): a save
// at the quota keeps the last good one; a damaged part restores the rest and names what
// was lost; a head naming the wrong generation is said, not shown as the example in
// silence; an open tab's slot is never evicted by other tabs; the run's progress says at
// once when it cannot be saved, and a damaged run state is read field by field.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, teardown, openPage } from './helpers.mjs';
import { installFakes } from './fake-instruments.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

/** localStorage refuses a write that would take it past `test.quota` characters. */
const quota = () => {
  const real = Storage.prototype.setItem;
  Storage.prototype.setItem = function setItem(k, v) {
    const limit = Number(sessionStorage.getItem('test.quota') || Infinity);
    if (this === localStorage) {
      let used = 0;
      for (let i = 0; i < localStorage.length; i += 1) {
        const key = localStorage.key(i);
        if (key !== k) used += key.length + (localStorage.getItem(key)?.length ?? 0);
      }
      if (used + k.length + String(v).length > limit) throw new DOMException('full', 'QuotaExceededError');
    }
    return real.call(this, k, v);
  };
};

/** Puts `text` into the box `id` as a paste would (one input event). */
const put = (page, id, text) => page.evaluate(([i, t]) => {
  const box = document.getElementById(i);
  box.value = t;
  box.dispatchEvent(new Event('input', { bubbles: true }));
}, [id, text]);
const settled = (page) => page.waitForFunction(() => document.body.dataset.saving === 'done');
const status = (page) => page.textContent('#link-status');

test('a save that does not fit keeps the last good one; a damaged part restores the rest and names what was lost', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, { beforeGoto: (p) => p.addInitScript(quota) });
  await page.click('#clear-all');
  const points = Array.from({ length: 7000 }, (_, k) => `${k}a 500000.${String(k % 1000).padStart(3, '0')} 3000000.000 21.000`).join('\n');
  await put(page, 'in-points', points);
  await page.fill('#inst-operator', 'Wang Lei');
  await settled(page);
  // The storage now holds little more than what is there: a larger edit does not fit.
  await page.evaluate(() => {
    let used = 0;
    for (let i = 0; i < localStorage.length; i += 1) used += localStorage.key(i).length + localStorage.getItem(localStorage.key(i)).length;
    sessionStorage.setItem('test.quota', String(used + 50_000));
  });
  await put(page, 'in-readings', Array.from({ length: 20_000 }, (_, k) => `${k} 0.1234 -0.5678`).join('\n'));
  await page.waitForFunction(() => document.getElementById('recent-status').textContent.startsWith('The browser storage is full: your latest change is not saved (the last complete save is kept)'));
  // A reload (the storage still full) restores the last complete save: the points, not the example.
  await page.goto(env.url);
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#in-points'), points);
  assert.equal(await page.inputValue('#in-readings'), '');
  assert.equal(await page.inputValue('#inst-operator'), 'Wang Lei');
  await page.evaluate(() => sessionStorage.setItem('test.quota', 'Infinity'));

  // A middle part of the points 10 characters short: the settings come back, the points
  // are named as lost (never restored altered).
  await page.fill('#in-readings', '1 0.1 0.2\n2 0.3 0.4\n3 0.5 0.6\n');
  await settled(page);
  const cut = await page.evaluate(() => {
    const key = `inclinocal.work.${sessionStorage.getItem('inclinocal.tab')}`;
    const head = JSON.parse(localStorage.getItem(key));
    const piece = head.pieces.find((p) => p.name === 'points');
    const part = `${key}.${head.gen}.${piece.from + 1}`;
    sessionStorage.setItem('test.damage', JSON.stringify([part, localStorage.getItem(part).slice(10)]));
    return piece.to - piece.from;
  });
  assert.ok(cut >= 2, `the points are ${cut} parts`);
  // Written before the page's scripts run (the page saves its own state as it unloads).
  await page.addInitScript(() => {
    const d = sessionStorage.getItem('test.damage');
    if (d) { const [k, v] = JSON.parse(d); localStorage.setItem(k, v); sessionStorage.removeItem('test.damage'); }
  });
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => document.getElementById('link-status').textContent.startsWith('Restored your last work, but part of the save was damaged'));
  assert.equal(await status(page), 'Restored your last work, but part of the save was damaged and is lost: the reflector points.');
  assert.equal(await page.inputValue('#in-points'), '');
  assert.equal(await page.inputValue('#in-readings'), '1 0.1 0.2\n2 0.3 0.4\n3 0.5 0.6\n');
  assert.equal(await page.inputValue('#inst-operator'), 'Wang Lei');

  // A head naming a generation that is not there: said, then the example.
  await put(page, 'in-points', points);
  await settled(page);
  await page.evaluate(() => {
    const key = `inclinocal.work.${sessionStorage.getItem('inclinocal.tab')}`;
    const head = JSON.parse(localStorage.getItem(key));
    sessionStorage.setItem('test.damage', JSON.stringify([key, JSON.stringify({ ...head, gen: 'nope' })]));
  });
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => document.getElementById('link-status').textContent.includes('damaged'));
  assert.equal(await status(page), 'Your last save in this tab was damaged and could not be restored: the example is shown.');
  assert.deepEqual(pageErrors, []);
  await context.close();
});

test('eight other tabs saving never evict an open tab\'s work', async () => {
  const context = await env.browser.newContext();
  const open = async () => {
    const page = await context.newPage();
    await page.goto(env.url);
    await page.waitForSelector('body[data-ready="true"]');
    return page;
  };
  const a = await open();
  await a.fill('#inst-site', 'Tab A shaft 1');
  await a.fill('#in-references', 'A 1 2\nB 2 3\nC 0 1\n');
  await settled(a);
  const slotA = await a.evaluate(() => sessionStorage.getItem('inclinocal.tab'));
  for (let k = 1; k <= 8; k += 1) {
    const b = await open();
    await b.fill('#inst-site', `Tab ${k}`);
    await settled(b);
    await b.close();
  }
  assert.ok(await a.evaluate((id) => localStorage.getItem(`inclinocal.work.${id}`) !== null, slotA), 'tab A\'s slot is kept');
  const listed = await a.evaluate(() => JSON.parse(localStorage.getItem('inclinocal.recent.v2')).map((e) => e.name));
  assert.ok(listed.includes('Tab A shaft 1'), listed.join(' | '));
  await a.reload();
  await a.waitForSelector('body[data-ready="true"]');
  assert.equal(await a.inputValue('#in-references'), 'A 1 2\nB 2 3\nC 0 1\n');
  await context.close();
});

const world = {
  protocol: 'geocom', pose: 1, axis: [0, 0, 0], orientationRad: 0,
  poses: [{ prisms: [[10, 20, 1], [10.4, 20, 1], [10.4, 20, 1.3], [10, 20, 1.3]], reading: [0, 0] }],
};

test('the run says at once when a measured prism cannot be saved; a damaged run state is read field by field', async () => {
  const { page, context, pageErrors } = await openPage(env.browser, env.url, {
    beforeGoto: async (p) => {
      await p.addInitScript(quota);
      await p.addInitScript(installFakes, world);
      await p.addInitScript(() => {
        if (sessionStorage.getItem('test.run-damaged')) return;
        sessionStorage.setItem('test.run-damaged', '1');
        localStorage.setItem('inclinocal.run', JSON.stringify({ directions: 'xyzw', partial: { pose: 1, prisms: { a: 'abc', b: [10.4, 20, 1] }, samples: 'x' } }));
      });
    },
  });
  await page.click('#run-open');
  await page.waitForSelector('#run-log li');
  assert.equal(await page.textContent('#run-log li'), 'The run\'s saved progress had unreadable fields, left out: directions, partial.prisms.a, partial.samples');
  await page.fill('#run-count', '12');
  await page.dispatchEvent('#run-count', 'change');
  await page.selectOption('#run-protocol', 'geocom');
  await page.evaluate(() => { window.fakeQueue.push('station'); });
  await page.click('#run-connect');
  await page.waitForFunction(() => document.getElementById('run-status').dataset.connected === 'ok');
  // Prism b of pose 1 was kept: a is the next to measure, and Measure works.
  assert.equal(await page.textContent('#run-measure'), 'Measure prism a (Pose 1)');
  await page.evaluate(() => sessionStorage.setItem('test.quota', '10'));
  await page.evaluate(() => window.fakeAim(0));
  await page.click('#run-measure');
  await page.waitForFunction(() => document.getElementById('run').dataset.busy !== 'true');
  assert.equal(await page.getAttribute('#run', 'data-unsaved'), 'true');
  assert.match(await page.textContent('#run-saved'), /^This pose is not saved: the browser storage is full/);
  // Space again: the next save clears the warning.
  await page.evaluate(() => sessionStorage.setItem('test.quota', 'Infinity'));
  await page.evaluate(() => window.fakeAim(2));
  await page.click('#run-measure');
  await page.waitForFunction(() => document.getElementById('run').dataset.busy !== 'true');
  assert.equal(await page.getAttribute('#run', 'data-unsaved'), null);
  assert.equal(await page.textContent('#run-saved'), '');
  const kept = await page.evaluate(() => Object.keys(JSON.parse(localStorage.getItem('inclinocal.run')).partial.prisms).sort());
  assert.deepEqual(kept, ['a', 'b', 'c']);
  assert.deepEqual(pageErrors, []);
  await context.close();
});
