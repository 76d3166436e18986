// The longest main-thread tasks of opening a link (scripts/bench): a plain first visit
// for comparison, a short link (the paper's example) and a 3.8 KB link holding 950,000
// lines of "x" (1.9 MB of state), each opened in a fresh context, five runs interleaved.
// Tasks come from Chrome's "longtask" entries, buffered from the page's start, until the
// page has computed and autosaved. Not a test.
//   node link-tasks.mjs [DIR …]   built sites to compare side by side (default: dist/)
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, SITE } from './helpers.mjs';
import { startServer } from '../../scripts/serve.mjs';

const RUNS = 5;

async function makeLink(browser, url, points) {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
  if (points !== null) {
    await page.$eval('#in-points', (el, t) => { el.value = t; el.dispatchEvent(new Event('input', { bubbles: true })); }, points);
  }
  await page.click('#copy-link');
  await page.waitForFunction(() => document.querySelector('#link-status').dataset.link || document.querySelector('#link-status').textContent.startsWith('No link'), null, { timeout: 60_000 });
  const link = await page.$eval('#link-status', (e) => e.dataset.link);
  await context.close();
  if (!link) throw new Error('no link made');
  return link;
}

async function open(browser, link) {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.addInitScript(() => {
    window.tasks = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.tasks.push(Math.round(e.duration)); }).observe({ type: 'longtask', buffered: true });
  });
  await page.goto(link);
  if (link.includes('#')) await page.waitForFunction(() => /link|链接/i.test(document.querySelector('#link-status').textContent), null, { timeout: 60_000 });
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && document.body.dataset.worker !== 'busy', null, { timeout: 60_000 });
  // Until the tab's work is in the storage and nothing is left to write (builds without
  // the page's data-saving signal: the first condition alone).
  await page.waitForFunction(() => Object.keys(localStorage).some((k) => k.startsWith('inclinocal.work.')) && document.body.dataset.saving !== 'pending', null, { timeout: 20_000 }).catch(() => {});
  const tasks = await page.evaluate(() => window.tasks);
  await context.close();
  return tasks;
}

export async function linkTasks(out = console.log, roots = [SITE]) {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const servers = [];
  try {
    const sites = [];
    for (const root of roots) {
      const s = await startServer(root, 0);
      servers.push(s.server);
      sites.push({
        root,
        cases: [
          ['no link (a plain first visit, for comparison)', s.url],
          ['short link (the paper example)', await makeLink(browser, s.url, null)],
          ['3.8 KB link, 950,000 lines of "x"', await makeLink(browser, s.url, 'x\n'.repeat(950_000))],
        ],
      });
    }
    // Interleaved, so that the machine's load weighs on each case and build alike.
    for (let i = 0; i < RUNS; i += 1) {
      for (const { root, cases } of sites) {
        for (const [name, link] of cases) {
          const tasks = await open(browser, link);
          out({ layer: `link visit: ${name}`, site: roots.length > 1 ? root : undefined, link_chars: link.length, longest_task_ms: Math.max(0, ...tasks), tasks_over_50_ms: tasks.filter((t) => t > 50) });
        }
      }
    }
  } finally {
    await browser.close();
    for (const s of servers) await new Promise((r) => { s.close(r); });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const roots = process.argv.slice(2);
  await linkTasks((r) => console.log(JSON.stringify(r)), roots.length ? roots : [SITE]);
}
