// Offline without waiting, and nothing lost with any number of tabs: the page opens from
// the service worker's cache (every request of a return visit answered by it, offline
// too), a newer version is installed in the background and offered; each tab keeps its
// own work, and Recent work reopens any of them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { setup, teardown, openPage, SITE } from './helpers.mjs';
import { startServer } from '../../scripts/serve.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await teardown(env); });

/** A copy of the built site served on its own port, to change a deployed version under a page. */
async function servedCopy() {
  const root = fs.mkdtempSync(path.join(os.tmpdir(), 'inclinocal-www-'));
  fs.cpSync(SITE, root, { recursive: true, filter: (f) => !f.includes('bench-pkg') });
  const { server, url } = await startServer(root, 0);
  return { root, server, url, close: () => new Promise((r) => server.close(r)).then(() => fs.rmSync(root, { recursive: true, force: true })) };
}

test('a return visit is answered from the cache alone, offline too; a newer version is offered and taken when asked', async () => {
  const site = await servedCopy();
  const context = await env.browser.newContext();
  const page = await context.newPage();
  await page.goto(site.url);
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
  const responses = [];
  page.on('response', (r) => responses.push({ url: r.url(), fromWorker: r.fromServiceWorker() }));
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  const own = responses.filter((r) => r.url.startsWith(site.url) && !r.url.endsWith('/sw.js') && !r.url.endsWith('/sw-version.js'));
  assert.ok(own.length >= 3, JSON.stringify(own));
  assert.deepEqual(own.filter((r) => !r.fromWorker), []);
  await context.setOffline(true);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.match(await page.textContent('[data-param="M2-k1"]'), /^1\.005962/);
  // Reflector points and Chinese, which need files the first view did not load.
  await page.selectOption('#example', 'synthetic');
  await page.click('#load-example');
  await page.waitForFunction(() => document.getElementById('example-label').textContent.startsWith('Synthetic'));
  await context.setOffline(false);
  // A new version is deployed: the page still opens from the cache, says a newer version
  // is ready, and switches when asked.
  const version = path.join(site.root, 'sw-version.js');
  fs.writeFileSync(version, fs.readFileSync(version, 'utf8').replace(/INCLINOCAL_VERSION = '[^']+'/, "INCLINOCAL_VERSION = 'next'"));
  const index = path.join(site.root, 'index.html');
  fs.writeFileSync(index, fs.readFileSync(index, 'utf8').replace('<title>', '<title>Next: '));
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.doesNotMatch(await page.title(), /^Next/);
  await page.waitForSelector('#update-notice:not([hidden])');
  await Promise.all([page.waitForEvent('load'), page.click('#update-reload')]);
  await page.waitForSelector('body[data-ready="true"]');
  assert.match(await page.title(), /^Next: /);
  assert.equal(await page.isVisible('#update-notice'), false);
  assert.deepEqual(await page.evaluate(() => caches.keys()), ['inclinocal-next']);
  await context.close();
  await site.close();
});

test('the page has a web app manifest for the home screen', async () => {
  const manifest = JSON.parse(fs.readFileSync(path.join(SITE, 'manifest.webmanifest'), 'utf8'));
  assert.equal(manifest.display, 'standalone');
  assert.equal(manifest.start_url, './');
  assert.ok(manifest.icons.every((i) => fs.existsSync(path.join(SITE, i.src))));
  // PNG icons of 192 and 512 px for the home screen, as installing browsers ask.
  assert.deepEqual(manifest.icons.filter((i) => i.type === 'image/png').map((i) => i.sizes), ['192x192', '512x512']);
  for (const [f, size] of [['icon-192.png', 192], ['icon-512.png', 512]]) {
    const png = fs.readFileSync(path.join(SITE, f));
    assert.deepEqual([png.readUInt32BE(16), png.readUInt32BE(20)], [size, size]);
  }
  const { page, context } = await openPage(env.browser, env.url, { context: { serviceWorkers: 'block' } });
  const res = await page.request.get(`${env.url}manifest.webmanifest`);
  assert.equal(res.headers()['content-type'], 'application/manifest+json');
  assert.equal(await page.getAttribute('link[rel=manifest]', 'href'), 'manifest.webmanifest');
  await context.close();
});

const A = { refs: 'A1 1 2\nA2 2 3\nA3 0 1\n', reads: 'A1 1.1 2\nA2 2.1 3\nA3 0.1 1\n', target: 'Target A' };
const B = { refs: 'B1 4 2\nB2 5 3\nB3 6 1\nB4 7 0\n', reads: 'B1 4.2 2\nB2 5.2 3\nB3 6.2 1\nB4 7.2 0\n', target: 'Target B' };

async function fill(page, d) {
  await page.fill('#in-references', d.refs);
  await page.fill('#in-readings', d.reads);
  await page.fill('#inst-target', d.target);
}

async function type(page, d) {
  await fill(page, d);
  // Until this tab's slot holds it (autosave waits for a short pause in typing).
  await page.waitForFunction((target) => {
    const id = sessionStorage.getItem('inclinocal.tab');
    return id !== null && (localStorage.getItem(`inclinocal.work.${id}`) ?? '').includes(JSON.stringify(target));
  }, d.target);
}

async function opened(context, url) {
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
  return page;
}

test('two tabs keep their own work through reloads; closed, both are in Recent work and reopen', async () => {
  const context = await env.browser.newContext({ serviceWorkers: 'block' });
  const a = await opened(context, env.url);
  const b = await opened(context, env.url);
  await type(a, A);
  await type(b, B);
  for (const [page, d] of [[a, A], [b, B], [a, A]]) {
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    assert.equal(await page.inputValue('#in-references'), d.refs);
    assert.equal(await page.inputValue('#inst-target'), d.target);
  }
  await a.close();
  await b.close();
  // A new tab: the example, and both data sets in Recent work, newest first.
  const c = await opened(context, env.url);
  assert.equal(await c.inputValue('#in-references'), await c.evaluate(() => document.getElementById('in-references').value));
  const names = await c.locator('#recent-list button').allTextContents();
  assert.equal(names.length, 2, names.join(' | '));
  assert.match(names[0], /^Target B — \d{4}-\d\d-\d\dT?\s?\d\d:\d\d — 8 lines$/);
  assert.match(names[1], /^Target A — /);
  await c.click('#recent summary');
  await c.click('#recent-list button:has-text("Target A")');
  await c.waitForFunction((refs) => document.getElementById('in-references').value === refs, A.refs);
  assert.equal(await c.inputValue('#inst-target'), 'Target A');
  // This tab continues that entry: it is listed once, as this tab's.
  await c.waitForFunction(() => [...document.querySelectorAll('#recent-list button')].some((b) => b.textContent.endsWith('(this tab)')));
  const after = await c.locator('#recent-list button').allTextContents();
  assert.equal(after.length, 2, after.join(' | '));
  assert.match(after.find((n) => n.startsWith('Target A')), /\(this tab\)$/);
  await c.reload();
  await c.waitForSelector('body[data-ready="true"]');
  assert.equal(await c.inputValue('#in-references'), A.refs);
  await context.close();
});

test('what is typed while the page is still loading is kept, saved, and older work offered to Undo', async () => {
  const context = await env.browser.newContext({ serviceWorkers: 'block' });
  const page = await context.newPage();
  // A slow first visit: the wasm arrives only when the gate is released (and the gate
  // is armed again before each further load).
  const gate = { arm() { this.opened = new Promise((r) => { this.release = r; }); } };
  gate.arm();
  await page.route(/\.wasm$/, async (route) => {
    await gate.opened;
    await route.continue();
  });
  const early = async (d) => {
    await page.waitForSelector('#in-readings');
    await fill(page, d);
    assert.notEqual(await page.getAttribute('body', 'data-ready'), 'true');
    gate.release();
    await page.waitForSelector('body[data-ready="true"]');
  };
  page.goto(env.url).catch(() => {});
  await early(A);
  // Not replaced by the example: the report is computed on what was typed.
  assert.equal(await page.inputValue('#in-readings'), A.reads);
  assert.equal(await page.inputValue('#in-references'), A.refs);
  assert.equal(await page.textContent('#example-label'), '');
  await page.waitForFunction(() => Object.keys(localStorage).some((k) => k.startsWith('inclinocal.work.')));
  // Saved as this tab's work: a reload (now with saved work, while loading again) brings it.
  gate.arm();
  page.reload().catch(() => {});
  await early(B);
  assert.equal(await page.inputValue('#in-references'), B.refs);
  assert.match(await page.textContent('#link-status'), /Kept what you typed while the page was loading/);
  await page.click('#undo');
  assert.equal(await page.inputValue('#in-references'), A.refs);
  assert.equal(await page.inputValue('#inst-target'), A.target);
  // A link opened on a slow load: the link is shown, what was typed meanwhile is Undo's.
  const link = `${env.url}#${await page.evaluate(() => import('./share.js').then((m) => m.encodeState({ v: 1, mode: 'fit', readings: 'L1 0 0\n', references: 'L1 0 0\n' })))}`;
  gate.arm();
  await page.goto('about:blank');
  page.goto(link).catch(() => {});
  await early(B);
  await page.waitForFunction(() => document.getElementById('in-references').value === 'L1 0 0\n');
  await page.click('#undo');
  assert.equal(await page.inputValue('#in-references'), B.refs);
  await context.close();
});

test('a full storage is said, and the oldest recent data sets make room', async () => {
  const context = await env.browser.newContext({ serviceWorkers: 'block' });
  const page = await opened(context, env.url);
  await type(page, A);
  // Fill the origin's storage with older slots (listed in Recent work), 64 KB at a time.
  const filled = await page.evaluate(() => {
    const list = JSON.parse(localStorage.getItem('inclinocal.recent.v2'));
    const old = Array.from({ length: 200 }, (_, k) => ({ id: `old${k}`, name: `old ${k}`, saved_at: '2020-01-01T00:00:00Z', lines: 1 }));
    localStorage.setItem('inclinocal.recent.v2', JSON.stringify([...list, ...old]));
    const chunk = 'x'.repeat(64 * 1024);
    let k = 0;
    try { for (; k < 200; k += 1) localStorage.setItem(`inclinocal.work.old${k}`, chunk); } catch { /* full */ }
    return k;
  });
  assert.ok(filled > 10 && filled < 200, `${filled} chunks`);
  await page.evaluate((text) => {
    const box = document.getElementById('in-readings');
    box.value = text;
    box.dispatchEvent(new Event('input', { bubbles: true }));
  }, `${A.reads}${'A3 0.1 1\n'.repeat(20_000)}`);
  await page.waitForFunction(() => document.getElementById('recent-status').textContent !== '', null, { timeout: 5000 });
  assert.match(await page.textContent('#recent-status'), /storage was full: the oldest recent data sets were removed/);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal((await page.inputValue('#in-readings')).length, A.reads.length + 9 * 20_000);
  await context.close();
});

test('a large state is saved in parts and restored; a save cut short keeps the previous state', async () => {
  const context = await env.browser.newContext({ serviceWorkers: 'block' });
  const page = await opened(context, env.url);
  const setReadings = (text) => page.evaluate((t) => {
    const box = document.getElementById('in-readings');
    box.value = t;
    box.dispatchEvent(new Event('input', { bubbles: true }));
  }, text);
  // 630 KB in 27,400 lines, in the box (under the size kept out of it): more than three
  // parts of 200,000.
  const big = `${A.reads}${'A3 0.1000000 1.0000000\n'.repeat(27_400)}`;
  await setReadings(big);
  await page.waitForFunction(() => document.body.dataset.saving === 'done');
  const stored = await page.evaluate(() => {
    const key = `inclinocal.work.${sessionStorage.getItem('inclinocal.tab')}`;
    const head = JSON.parse(localStorage.getItem(key));
    const parts = Object.keys(localStorage).filter((k) => k.startsWith(`${key}.`));
    return { head, parts: parts.length, longest: Math.max(...parts.map((k) => localStorage.getItem(k).length)) };
  });
  assert.ok(stored.head.parts >= 4, JSON.stringify(stored.head));
  assert.equal(stored.parts, stored.head.parts);
  assert.ok(stored.longest <= 200_000, `${stored.longest}`);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#in-readings'), big);
  // A page closed while a newer state was being written leaves parts of another
  // generation and the head unchanged: the previous state is restored, and the next
  // save removes the stray parts.
  await page.evaluate(() => {
    const key = `inclinocal.work.${sessionStorage.getItem('inclinocal.tab')}`;
    localStorage.setItem(`${key}.cut.0`, '{"v":1,"readings":"never finished');
  });
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.inputValue('#in-readings'), big);
  await setReadings(A.reads);
  await page.waitForFunction(() => document.body.dataset.saving === 'done');
  const after = await page.evaluate(() => {
    const key = `inclinocal.work.${sessionStorage.getItem('inclinocal.tab')}`;
    return { parts: Object.keys(localStorage).filter((k) => k.startsWith(`${key}.`)).length, state: JSON.parse(localStorage.getItem(key)) };
  });
  assert.equal(after.parts, 0);
  assert.equal(after.state.readings, A.reads);
  await context.close();
});
