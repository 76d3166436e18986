// The longest main-thread tasks of opening a link (scripts/bench): a short link (the
// paper's example) and a 3.8 KB link holding 950,000 lines of "x" (1.9 MB of state),
// each opened in a fresh context, five runs interleaved. Tasks come from Chrome's "longtask"
// entries, buffered from the page's start. Not a test.
import { setup, teardown } from './helpers.mjs';

const RUNS = 5;

async function makeLink(env, points) {
  const context = await env.browser.newContext();
  const page = await context.newPage();
  await page.goto(env.url);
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

async function open(env, link) {
  const context = await env.browser.newContext();
  const page = await context.newPage();
  await page.addInitScript(() => {
    window.tasks = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.tasks.push(Math.round(e.duration)); }).observe({ type: 'longtask', buffered: true });
  });
  await page.goto(link);
  if (link.includes('#')) await page.waitForFunction(() => /link|链接/i.test(document.querySelector('#link-status').textContent), null, { timeout: 60_000 });
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && document.body.dataset.worker !== 'busy', null, { timeout: 60_000 });
  // Past the autosave's delay: wait for the page's saved signal.
  await page.waitForFunction(() => document.body.dataset.saving !== 'pending', null, { timeout: 10_000 }).catch(() => {});
  const tasks = await page.evaluate(() => window.tasks);
  await context.close();
  return tasks;
}

export async function linkTasks(out = console.log) {
  const env = await setup();
  try {
    const cases = [
      ['no link (a plain first visit, for comparison)', env.url],
      ['short link (the paper example)', await makeLink(env, null)],
      ['3.8 KB link, 950,000 lines of "x"', await makeLink(env, 'x\n'.repeat(950_000))],
    ];
    // Interleaved, so that the machine's load weighs on each case alike.
    for (let i = 0; i < RUNS; i += 1) {
      for (const [name, link] of cases) {
        const tasks = await open(env, link);
        out({ layer: `link visit: ${name}`, link_chars: link.length, longest_task_ms: Math.max(0, ...tasks), tasks_over_50_ms: tasks.filter((t) => t > 50) });
      }
    }
  } finally {
    await teardown(env);
  }
}

if (import.meta.url === `file://${process.argv[1]}`) await linkTasks((r) => console.log(JSON.stringify(r)));
