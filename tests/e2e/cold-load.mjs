// The benchmark's cold loads (tests/e2e/bench.mjs): each from an idle Chromium, in a
// fresh browser context, from a server in a process of its own, with nothing asked of
// the page while it loads. Not a test.
import fs from 'node:fs';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { SITE, marksOf } from './helpers.mjs';

const sleep = (ms) => new Promise((r) => { setTimeout(r, ms); });

/** A static server for `root` in a process of its own; resolves to { url, stop }. */
export function serveApart(root) {
  const child = spawn(process.execPath, [path.resolve(SITE, '../scripts/serve.mjs'), root, '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    child.on('error', reject);
    child.stdout.on('data', (chunk) => {
      const m = String(chunk).match(/at (http\S+)/);
      if (m) resolve({ url: m[1], stop: () => child.kill() });
    });
  });
}

/** CPU time (clock ticks) of every Chromium process so far, from /proc; null without it. */
function chromiumTicks() {
  let pids;
  try {
    pids = fs.readdirSync('/proc').filter((p) => /^\d+$/.test(p));
  } catch {
    return null;
  }
  let ticks = 0;
  for (const pid of pids) {
    try {
      if (!fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes('chrom')) continue;
      const stat = fs.readFileSync(`/proc/${pid}/stat`, 'utf8');
      const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      ticks += Number(fields[11]) + Number(fields[12]); // utime, stime
    } catch {
      // the process has gone
    }
  }
  return ticks;
}

/**
 * Waits until Chromium is idle: no Chromium process used CPU for two 50 ms windows in a
 * row (at most 3 s; a fixed 1 s where /proc cannot be read). A new browser context's
 * renderer spends ~0.6 s of CPU starting up, on both of this machine's cores; a load
 * begun meanwhile measured that start-up, not the page.
 */
async function settle() {
  let last = chromiumTicks();
  if (last === null) {
    await sleep(1000);
    return;
  }
  const until = Date.now() + 3000;
  let quiet = 0;
  while (quiet < 2 && Date.now() < until) {
    await sleep(50);
    const now = chromiumTicks();
    quiet = now - last <= 1 ? quiet + 1 : 0;
    last = now;
  }
}

/**
 * One cold load of `url` in a fresh browser context (no cache, storage or service
 * worker): the start times of the performance entries `names`, from navigation start.
 * It starts once Chromium is idle, and nothing is asked of the page while it loads (a
 * waitForFunction injects Playwright's script into the page, ~20 ms of its main thread):
 * the entries are read 1 s after the navigation, or as soon as they are there after that.
 */
export async function coldLoad(browser, url, names) {
  const context = await browser.newContext();
  const page = await context.newPage();
  await settle();
  await page.goto(url, { waitUntil: 'commit' });
  await sleep(1000);
  const times = await marksOf(page, names);
  await context.close();
  return times;
}
