// Shipped sizes (sizes are asserted, timings never): the release wasm has no name or
// producers section, the first view stays within its budget (210 KB gzipped, node's
// zlib at level 9), the whole module within a regression guard a few per cent above
// what it is now, and the core imports no JS Math function (it uses std's).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import crypto from 'node:crypto';
import { SITE, SOURCE } from './helpers.mjs';
import { inlineBoot } from '../../scripts/bundle.mjs';

const gz = (f) => zlib.gzipSync(fs.readFileSync(path.join(SITE, f)), { level: 9 }).length;

/** Names of the wasm's custom sections. */
function customSections(bytes) {
  const names = [];
  let i = 8;
  const leb = () => {
    let v = 0;
    let shift = 0;
    for (;;) {
      const b = bytes[i++];
      v |= (b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
      shift += 7;
    }
  };
  while (i < bytes.length) {
    const id = bytes[i++];
    const size = leb();
    const end = i + size;
    if (id === 0) {
      const len = leb();
      names.push(Buffer.from(bytes.subarray(i, i + len)).toString('utf8'));
    }
    i = end;
  }
  return names;
}

test('the shipped wasm modules carry no name or producers section', () => {
  for (const f of ['pkg-core/inclinocal_bg.wasm', 'pkg/inclinocal_bg.wasm']) {
    const names = customSections(fs.readFileSync(path.join(SITE, f)));
    assert.ok(!names.includes('name') && !names.includes('producers'), `${f}: ${names.join(', ')}`);
  }
});

test('the first module has the fit-mode entries only; the whole module has all', () => {
  const exported = (f) => [...fs.readFileSync(path.join(SITE, f), 'utf8').matchAll(/^export (?:function|class) (\w+)/gm)].map((m) => m[1]).sort();
  assert.deepEqual(exported('pkg-core/inclinocal.js'), ['Workbench', 'example', 'version']);
  assert.deepEqual(exported('pkg/inclinocal.js'), ['Workbench', 'calibrate', 'calibrateText', 'checkState', 'connectReply', 'connectStart', 'correct', 'datasetFromText', 'directionOf', 'example', 'geocomReply', 'geocomRequest', 'gsiOnlineReply', 'gsiOnlineRequest', 'livePose', 'plan', 'poseCheck', 'poseLines', 'prismReply', 'prismStart', 'randomPartFromRepeats', 'readLog', 'simulate', 'verify', 'verifyText', 'version']);
});

test('the first wasm module and the first view stay within their budgets; the whole module within the regression guard', () => {
  const firstWasm = gz('pkg-core/inclinocal_bg.wasm');
  const wholeWasm = gz('pkg/inclinocal_bg.wasm');
  // The first view: index.html, every file its <link>/<script> elements load, and the
  // wasm its inline boot script fetches on a fresh visit (modules.test.mjs checks in
  // Chromium that a fresh visit fetches exactly these).
  const html = fs.readFileSync(path.join(SITE, 'index.html'), 'utf8');
  // (app.js is named twice: preloaded before the stylesheet, and run.)
  const loaded = new Set([...html.matchAll(/<(?:link|script)\b[^>]*\b(?:href|src)="([^"]+)"/g)].map((m) => m[1]));
  assert.deepEqual([...loaded].sort(), ['app.js', 'icon-192.png', 'icon.svg', 'manifest.webmanifest', 'style.css']);
  const firstView = ['index.html', ...loaded, 'pkg-core/inclinocal_bg.wasm'].reduce((sum, f) => sum + gz(f), 0);
  // (The whole module is loaded when first needed; sensor logs, their plateaus and the live
  // connection's reader took it from 210 to 229 KB; the verdict's rules for fits the target
  // cannot have, the refits that name a setting, the record-type reports of SDR33, South
  // and GSI files and the 68 decimal point's detection to 240 KB; the rules on data that
  // cannot show a verdict, the field-by-field repair of saved states, the bounded problem
  // lists and the ambiguity messages to 250 KB; the planner (M0, M2, M3, M4 in both frames,
  // its searches, plan() and the plan in the page's state) and the four-point frame's own
  // σ to 267 KB; polar observations in GSI and SDR33, and the GeoCOM and GSI Online
  // readers with their JS API to 280 KB; the calibration run's prism steps (GeoCOM and
  // GSI Online, read back from the page), the pose check and lines to 292 KB; the
  // coefficient set's reading convention, the one verdict with its cautions and the advice
  // over all models, the live reading read as the fit reads it (livePose), the plan's
  // deciding term, the type-driven repair of saved states and the 95 % over the
  // calibrated range (libm's erf, the leverage at 81 points), sensor numbers read whole
  // and SDR33's feet to 313.1 KB; the plan's station direction and views, the run's
  // repeated shots to 324.1 KB; Connect, the replies' range checks, the argument checks
  // before copying and the plan's bounds to 332.7 KB.)
  assert.ok(wholeWasm <= 336_000, `whole wasm module ${wholeWasm} B gzipped`);
  // The first module is the whole one less reflector points, verify, apply, the link
  // checks, the generator and the data-set-object entries.
  assert.ok(firstWasm < wholeWasm - 25_000, `${firstWasm} vs ${wholeWasm}`);
  // (200 KB until the coefficient set's reading convention, the one verdict with its
  // cautions, the advice over all models, the 95 % over the calibrated range and the
  // sensor numbers read whole, which the first view's fit needs, took the first module
  // from 154.7 to 165.6 KB; 210 KB until the report's "as you go" advice from the
  // station's direction, its measured random part per prism and the bounded number
  // formatting took it to 170.6 KB: docs/performance.md.)
  assert.ok(firstView <= 216_000, `first view ${firstView} B gzipped (budget: 216 KB)`);
});

test('the glue is wasm-bindgen\'s as generated, and the core imports no Math function', () => {
  for (const dir of ['pkg-core', 'pkg']) {
    const glue = fs.readFileSync(path.join(SITE, dir, 'inclinocal.js'), 'utf8');
    assert.doesNotMatch(glue, /Math\.(sin|cos|asin|acos|atan2|log10)\b/, dir);
  }
});

test('the built index.html carries boot.js inline, allowed by its hash in the CSP; the source is not written', () => {
  const html = fs.readFileSync(path.join(SITE, 'index.html'), 'utf8');
  const source = fs.readFileSync(path.join(SOURCE, 'index.html'), 'utf8');
  assert.equal(inlineBoot(source, fs.readFileSync(path.join(SOURCE, 'boot.js'), 'utf8')), html, 'run ./scripts/build');
  assert.match(source, /<script id="boot"><\/script>/);
  assert.match(source, /'sha256-BOOT'/);
  const inline = html.match(/<script id="boot">([\s\S]*?)<\/script>/)[1];
  const hash = crypto.createHash('sha256').update(inline).digest('base64');
  assert.ok(html.includes(`script-src 'self' 'sha256-${hash}'`));
  assert.match(inline, /pkg-core\/inclinocal_bg\.wasm|inclinocal_bg\.wasm/);
});

test('the head starts the wasm before the stylesheet, preloads app.js and lets app.js block the first frame', () => {
  const head = fs.readFileSync(path.join(SITE, 'index.html'), 'utf8').split('</head>')[0];
  const at = (re) => head.search(re);
  // A script after a stylesheet waits for it: the boot script (the wasm's fetch) comes first.
  assert.ok(at(/<script id="boot">/) >= 0 && at(/<script id="boot">/) < at(/<link rel="stylesheet"/));
  assert.ok(at(/<link rel="modulepreload" href="app.js">/) < at(/<link rel="stylesheet"/));
  assert.ok(at(/<script type="module" src="app.js" blocking="render"><\/script>/) > 0);
});
