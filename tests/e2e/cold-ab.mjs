// Interleaved cold loads of two or more builds of the page, for comparing them on this
// machine, whose speed drifts between runs (not a test): node cold-ab.mjs DIR DIR…
// Each DIR is a built site (a copy of dist/, e.g. an older commit's, made by
// ./scripts/build); nine loads each, in turn, as the benchmark's cold loads.
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from './helpers.mjs';
import { serveApart, coldLoad } from './cold-load.mjs';
const roots = process.argv.slice(2);
const servers = await Promise.all(roots.map((r) => serveApart(r)));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const res = roots.map(() => []);
for (let k = 0; k < 9; k++) for (let i = 0; i < roots.length; i++) res[i].push((await coldLoad(browser, servers[i].url, ['report-painted']))[0]);
for (let i = 0; i < roots.length; i++) { const s = res[i].sort((a, b) => a - b); console.log(roots[i], 'median', s[s.length >> 1].toFixed(1), 'min', s[0].toFixed(1)); }
await browser.close(); servers.forEach((s) => s.stop());
