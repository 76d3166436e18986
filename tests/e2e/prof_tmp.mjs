import { chromium } from 'playwright-core'; import { startServer } from '/work/main/scripts/serve.mjs'; import { CHROMIUM_ARGS } from '/work/main/tests/e2e/helpers.mjs';
const { server, url } = await startServer('/tmp/pv', 0); const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const context = await browser.newContext(); const page = await context.newPage();
await page.goto(url); await page.waitForSelector('body[data-ready="true"]');
await page.evaluate(async () => {
  const m = await import('./pkg/inclinocal.js'); await m.default();
  const d = m.simulate({ poses: 1000, seed: 2 }).data;
  document.getElementById('opt-reading-kind').value = 'tilts';
  document.getElementById('in-references').value = '';
  document.getElementById('in-readings').value = d.readings_text;
  document.getElementById('in-points').value = d.points_text;
  document.getElementById('in-points').dispatchEvent(new Event('input'));
});
await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 100);
const box = page.locator('#in-readings'); await box.focus();
await page.evaluate(() => { const b = document.getElementById('in-readings'); const i = b.value.split('\n').slice(0, 6).join('\n').length - 1; b.setSelectionRange(i, i); });
for (let k = 0; k < 6; k++) { await page.keyboard.press(k % 2 ? 'Backspace' : 'Digit7'); await page.waitForTimeout(700); }
const cdp = await context.newCDPSession(page);
await cdp.send('Profiler.enable'); await cdp.send('Profiler.setSamplingInterval', { interval: 100 }); await cdp.send('Profiler.start');
for (let k = 0; k < 30; k++) { await page.keyboard.press(k % 2 ? 'Backspace' : 'Digit7'); await page.waitForTimeout(120); }
const { profile } = await cdp.send('Profiler.stop');
const self = new Map(); const total = profile.samples.length;
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const counts = new Map(); for (const s of profile.samples) counts.set(s, (counts.get(s) ?? 0) + 1);
for (const [id, c] of counts) { const n = byId.get(id); const k = `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; self.set(k, (self.get(k) ?? 0) + c); }
const lines = new Map(); for (const n of profile.nodes) if (n.callFrame.functionName === 'patchCell') for (const t of n.positionTicks ?? []) lines.set(t.line, (lines.get(t.line) ?? 0) + t.ticks);
console.log('patchCell lines', JSON.stringify([...lines].sort((a, b) => b[1] - a[1]).slice(0, 12)));
const dt = (profile.endTime - profile.startTime) / 1000 / total;
console.log('ms per sample', dt.toFixed(3), 'edits 30');
for (const [k, c] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 30)) console.log((c * dt / 30).toFixed(2).padStart(7), 'ms/edit', k);
await browser.close(); server.close();
