// The page's frames after real edits with 1,000 poses of reflectors (a tolerance typed, a
// digit typed into the readings; at the top of the page and with the whole report in
// view), for ./scripts/bench and edit-ab.mjs. Not a test. `page` is a page of the site
// with its report shown; `out` receives one JSON object per figure.
export async function editFrames(page, out) {
  await page.evaluate(async () => {
    const m = await import('./pkg/inclinocal.js');
    await m.default();
    const d = m.simulate({ poses: 1000, seed: 2 }).data;
    document.getElementById('opt-reading-kind').value = 'tilts';
    document.getElementById('in-references').value = '';
    document.getElementById('in-readings').value = d.readings_text;
    document.getElementById('in-points').value = d.points_text;
    document.getElementById('in-points').dispatchEvent(new Event('input'));
  });
  await page.waitForFunction(() => document.querySelectorAll('#residuals tbody tr').length === 100);
  // Each edit, as a user makes it: a setting typed into the tolerance box, or a digit
  // typed (real key presses) into the 1,000-pose readings text. Per edit:
  //   work:    the recomputation ('refresh': mode, compute, tables, autosave);
  //   frame:   from its start until the style and layout it caused are done (a
  //            frame callback queued after the app's forces them), i.e. its frame;
  //   plots:   the plots, drawn in the next frame for over 200 poses ('plots');
  //   latency: from the input event to the end of that frame's work.
  await page.evaluate(() => {
    window.benchEdits = [];
    window.addEventListener('input', () => {
      const t0 = performance.now();
      performance.clearMeasures('refresh');
      performance.clearMeasures('plots');
      requestAnimationFrame(() => {
        document.body.offsetHeight;
        const laid = performance.now();
        const e = performance.getEntriesByName('refresh')[0];
        if (!e) {
          // Not recomputed in this frame: the page waits for a pause in typing
          // (after slow recomputations). Counted, with the latency to the end of
          // the recomputation when it comes.
          const poll = () => {
            const late = performance.getEntriesByName('refresh')[0];
            if (late) window.benchEdits.push({ deferred: true, latency: late.startTime + late.duration - t0 });
            else setTimeout(poll, 2);
          };
          poll();
          return;
        }
        requestAnimationFrame(() => {
          document.body.offsetHeight;
          const p = performance.getEntriesByName('plots')[0];
          window.benchEdits.push({ work: e.duration, frame: laid - e.startTime, plots: p ? performance.now() - p.startTime : NaN, latency: laid - t0 });
        });
      });
    });
  });
  // Twice: at the top of the page, where the inputs are edited and the plots are far
  // below (not drawn until they come near, see www/compute.js), and in a viewport tall
  // enough to hold the whole report, plots and all.
  for (const where of ['', ', whole report in view']) {
    if (where) {
      await page.setViewportSize({ width: 1280, height: 4400 });
      await page.waitForFunction(() => document.body.dataset.plots === 'drawn');
    }
    const results = {};
    for (const kind of ['setting', 'text']) {
      await page.evaluate(() => { window.benchEdits.length = 0; });
      if (kind === 'setting') await page.focus('#opt-tolerance');
      else {
        await page.focus('#in-readings');
        await page.evaluate(() => {
          const box = document.getElementById('in-readings');
          const at = box.value.split('\n').slice(0, 6).join('\n').length;
          box.setSelectionRange(at, at);
        });
      }
      for (let k = 0; k < 12; k += 1) {
        const before = await page.evaluate(() => window.benchEdits.length);
        if (kind === 'setting') await page.fill('#opt-tolerance', String(0.02 + k * 0.001));
        else await page.keyboard.press(k % 2 ? 'Backspace' : 'Digit7');
        await page.waitForFunction((n) => window.benchEdits.length > n, before);
        // The first two edits are a warm-up, each followed by a pause in typing (as a
        // user pauses after pasting) until the page has saved it and is idle, so that a
        // cold start does not decide the rest.
        if (k < 2) await page.waitForFunction(() => document.body.dataset.saving === 'done');
      }
      results[kind] = (await page.evaluate(() => window.benchEdits)).slice(2);
    }
    for (const kind of ['setting', 'text']) {
      const inFrame = results[kind].filter((r) => !r.deferred);
      for (const [suffix, key] of [['', 'work'], [', its frame', 'frame'], [', plots in the next frame', 'plots'], [', input to frame done', 'latency']]) {
        const v = inFrame.map((r) => r[key]).filter(Number.isFinite).sort((x, y) => x - y);
        if (v.length) out({ layer: `page-render (${kind} edit${suffix}${where})`, poses: 1000, median_ms: v[v.length >> 1], min_ms: v[0], runs: v.length });
      }
      const deferred = results[kind].filter((r) => r.deferred).map((r) => r.latency).sort((x, y) => x - y);
      if (deferred.length) out({ layer: `page-render (${kind} edit${where}, NOT in the next frame: waited for a pause)`, poses: 1000, median_ms: deferred[deferred.length >> 1], min_ms: deferred[0], runs: deferred.length });
    }
  }
}
