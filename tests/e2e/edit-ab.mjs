// The 1,000-pose edit frames (edit-frames.mjs) of two or more built sites, interleaved,
// for comparing builds on this machine, whose speed drifts (not a test):
// node edit-ab.mjs DIR DIR… (each DIR a built site, as ./scripts/build writes it).
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from './helpers.mjs';
import { serveApart } from './cold-load.mjs';
import { editFrames } from './edit-frames.mjs';

const roots = process.argv.slice(2);
const ROUNDS = Number(process.env.ROUNDS ?? 3);
const servers = await Promise.all(roots.map((r) => serveApart(r)));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const got = roots.map(() => new Map());
for (let k = 0; k < ROUNDS; k += 1) {
  for (let i = 0; i < roots.length; i += 1) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await page.goto(servers[i].url);
    await page.waitForSelector('body[data-ready="true"]');
    try {
      await editFrames(page, (o) => {
        const list = got[i].get(o.layer) ?? [];
        list.push(o.median_ms);
        got[i].set(o.layer, list);
      });
    } catch (e) {
      // Said, and the round goes on with the next build.
      const body = await page.evaluate(() => ({ ...document.body.dataset })).catch(() => ({}));
      console.error(`${roots[i]} round ${k}: ${e.message.split('\n')[0]} ${JSON.stringify(body)}`);
    }
    await context.close();
  }
}
for (const layer of got[0].keys()) {
  const cells = got.map((m) => (m.get(layer) ?? []).map((v) => v.toFixed(1)).join(', '));
  console.log(`| ${layer} | ${cells.join(' | ')} |`);
}
await browser.close();
servers.forEach((s) => s.stop());
