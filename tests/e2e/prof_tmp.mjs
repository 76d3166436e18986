import { setup, teardown } from './helpers.mjs';
const env = await setup();
const context = await env.browser.newContext();
const page = await context.newPage();
await page.goto(env.url);
await page.waitForSelector('body[data-ready="true"]');
await page.evaluate(async () => {
  const m = await import('./pkg/inclinocal.js');
  const d = m.simulate({ poses: 1000, seed: 2 }).data;
  document.getElementById('opt-reading-kind').value = 'tilts';
  document.getElementById('in-references').value = '';
  document.getElementById('in-readings').value = d.readings_text;
  document.getElementById('in-points').value = d.points_text;
  document.getElementById('in-points').dispatchEvent(new Event('input'));
});
await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 100);
const cdp = await context.newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
if (process.argv[2]) await cdp.send('Profiler.start');
const renders = [];
for (let k = 0; k < 10; k += 1) {
  await page.fill('#opt-tolerance', String(0.02 + k * 0.001));
  await page.waitForFunction((tol) => document.querySelector('#residuals tfoot').textContent.includes(`${tol}°`), String(0.02 + k * 0.001));
  renders.push(await page.evaluate(() => ['compute', 'calibrateText', 'renderReport', 'plots'].map((n) => { const e = performance.getEntriesByName(n); return e[e.length - 1].duration.toFixed(1); }).join('/')));
}
console.log('renders', renders.join(' '));
if (process.argv[2]) {
const { profile } = await cdp.send('Profiler.stop');
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const self = new Map(); let k = 0;
for (const s of profile.samples) { const n = byId.get(s); const key = `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; self.set(key, (self.get(key) || 0) + (profile.timeDeltas[k++] || 0) / 1000); }
console.log([...self].sort((a, b) => b[1] - a[1]).slice(0, 30).map(([kk, v]) => `${v.toFixed(1)} ${kk}`).join('\n'));
}
await context.close();
await teardown(env);
