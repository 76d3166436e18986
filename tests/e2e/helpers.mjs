// Shared set-up of the browser tests: a server for the built site (dist/) and Debian's
// Chromium.
import { chromium } from 'playwright-core';
import path from 'node:path';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../scripts/serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
/** The built site (scripts/build writes it from www/, the sources); the benchmark drivers
 * can be pointed at another build with INCLINOCAL_SITE=DIR (the tests never are). */
export const SITE = path.resolve(process.env.INCLINOCAL_SITE ?? path.join(here, '../../dist'));
/** The page's sources. */
export const SOURCE = path.resolve(here, '../../www');
export const ARTIFACTS = path.resolve(here, 'artifacts');

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

export async function setup() {
  const { server, url } = await startServer(SITE, 0);
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  return { server, url, browser };
}

export async function teardown({ server, browser }) {
  await browser.close();
  await new Promise((r) => server.close(r));
}

/**
 * A fresh page that records console errors and page errors (`errors`), page errors
 * alone (`pageErrors`: for tests that fail requests on purpose, which the console
 * reports) and requests to other origins. `options.context` are the browser context's
 * options; `options.beforeGoto(page, context)` runs before the page is opened.
 */
export async function openPage(browser, url, options = {}) {
  const context = await browser.newContext(options.context ?? {});
  const page = await context.newPage();
  const errors = [];
  const pageErrors = [];
  const foreign = [];
  const origin = new URL(url).origin;
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => { errors.push(String(e)); pageErrors.push(String(e)); });
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) foreign.push(u);
  });
  await options.beforeGoto?.(page, context);
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
  return { context, page, errors, pageErrors, foreign };
}

/** Replaces a textarea's content as a paste would, firing an input event. */
export async function paste(page, selector, text) {
  await page.fill(selector, text);
}

/** Text of a residual-table body cell: row index (0-based), column index. */
export async function residualCell(page, row, col) {
  return page.locator('#residuals tbody tr').nth(row).locator('td').nth(col).textContent();
}

/** Waits until the autosave has written the last edit (the page's `data-saving`). */
export async function saved(page) {
  await page.waitForFunction(() => document.body.dataset.saving === 'done');
}

/** Waits until the report shown is for the inputs as they are (the page's `data-report`). */
export async function computed(page) {
  await page.waitForFunction(() => document.body.dataset.report === 'current', null, { timeout: 60_000 });
}

/** The start times of the page's performance marks `names`, once all are there (a
 * buffered PerformanceObserver: the page's own signal, whenever it came). */
export function marksOf(page, names, timeoutMs = 60_000) {
  // Marks the page sets and paint entries ('first-contentful-paint'); a name not seen
  // within `timeoutMs` rejects with the names missing, never a wait without end.
  return page.evaluate(([wanted, ms]) => new Promise((resolve, reject) => {
    const found = new Map();
    const observers = [];
    const done = () => { clearTimeout(timer); for (const o of observers) o.disconnect(); };
    const take = (list) => {
      for (const e of list.getEntries()) if (wanted.includes(e.name) && !found.has(e.name)) found.set(e.name, e.startTime);
      if (found.size === wanted.length) {
        done();
        resolve(wanted.map((n) => found.get(n)));
      }
    };
    const timer = setTimeout(() => {
      done();
      reject(new Error(`not seen within ${ms} ms: ${wanted.filter((n) => !found.has(n)).join(', ')}`));
    }, ms);
    for (const type of ['mark', 'paint']) {
      const o = new PerformanceObserver(take);
      observers.push(o);
      o.observe({ type, buffered: true });
    }
  }), [names, timeoutMs]);
}

/** Counts the page's long tasks from its start (an init script for `beforeGoto`):
 * `window.longestTask` holds the longest, ms; set it to 0 to count from a moment on. */
export const watchLongTasks = (page) => page.addInitScript(() => {
  window.longestTask = 0;
  new PerformanceObserver((l) => { for (const e of l.getEntries()) window.longestTask = Math.max(window.longestTask, e.duration); }).observe({ type: 'longtask', buffered: true });
});

/** The longest task since `watchLongTasks` (or the last reset), as the notes say it
 * (Chromium's long-task entries: none means every task was under 50 ms). */
export async function longestTask(page) {
  const ms = await page.evaluate(() => window.longestTask);
  return ms ? `${ms.toFixed(0)} ms` : 'under 50 ms (no long task)';
}
