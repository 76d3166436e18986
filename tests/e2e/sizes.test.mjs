// Shipped sizes (issue 6 allows asserting sizes, never timings): the release wasm has no
// name or producers section, the first wasm module and the first view stay within their
// budgets (60 KB and 100 KB gzipped, node's zlib at level 9), the whole module within a
// regression guard a few per cent above what it is now, and the glue hands the core
// the JS engine's Math functions themselves (scripts/direct-math.mjs).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import crypto from 'node:crypto';
import { WWW } from './helpers.mjs';
import { inlineBoot } from '../../scripts/bundle.mjs';

const gz = (f) => zlib.gzipSync(fs.readFileSync(path.join(WWW, f)), { level: 9 }).length;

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
    const names = customSections(fs.readFileSync(path.join(WWW, f)));
    assert.ok(!names.includes('name') && !names.includes('producers'), `${f}: ${names.join(', ')}`);
  }
});

test('the first module has the fit-mode entries only; the whole module has all', () => {
  const exported = (f) => [...fs.readFileSync(path.join(WWW, f), 'utf8').matchAll(/^export function (\w+)/gm)].map((m) => m[1]).sort();
  assert.deepEqual(exported('pkg-core/inclinocal.js'), ['calibrateText', 'example', 'version']);
  assert.deepEqual(exported('pkg/inclinocal.js'), ['calibrate', 'calibrateText', 'checkState', 'correct', 'datasetFromText', 'example', 'simulate', 'verify', 'verifyText', 'version']);
});

test('the first wasm module and the first view stay within their budgets; the whole module within the regression guard', () => {
  const firstWasm = gz('pkg-core/inclinocal_bg.wasm');
  const wholeWasm = gz('pkg/inclinocal_bg.wasm');
  // The first view: index.html, every file its <link>/<script> elements load, and the
  // wasm its inline boot script fetches on a fresh visit (modules.test.mjs checks in
  // Chromium that a fresh visit fetches exactly these).
  const html = fs.readFileSync(path.join(WWW, 'index.html'), 'utf8');
  // (app.js is named twice: preloaded before the stylesheet, and run.)
  const loaded = new Set([...html.matchAll(/<(?:link|script)\b[^>]*\b(?:href|src)="([^"]+)"/g)].map((m) => m[1]));
  assert.deepEqual([...loaded].sort(), ['app.js', 'icon.svg', 'style.css']);
  const firstView = ['index.html', ...loaded, 'pkg-core/inclinocal_bg.wasm'].reduce((sum, f) => sum + gz(f), 0);
  assert.ok(firstWasm <= 60_000, `first wasm module ${firstWasm} B gzipped (budget: 60 KB)`);
  assert.ok(wholeWasm <= 96_500, `whole wasm module ${wholeWasm} B gzipped`);
  // The first module is the whole one less reflector points, verify, apply, the link
  // checks, the generator and the data-set-object entries.
  assert.ok(firstWasm < wholeWasm - 25_000, `${firstWasm} vs ${wholeWasm}`);
  assert.ok(firstView <= 100_000, `first view ${firstView} B gzipped (budget: 100 KB)`);
});

test('the glue passes Math functions to the wasm directly, with no wrapper left', () => {
  // The core's elementary functions (src/math.rs) and nothing else come from Math.
  const want = { 'pkg-core': ['asin', 'atan2', 'cos', 'log10', 'sin'], pkg: ['acos', 'asin', 'atan2', 'cos', 'log10', 'sin'] };
  for (const [dir, fns] of Object.entries(want)) {
    const glue = fs.readFileSync(path.join(WWW, dir, 'inclinocal.js'), 'utf8');
    const direct = [...glue.matchAll(/^\s*__wbg_\w+: Math\.(\w+),$/gm)].map((m) => m[1]).sort();
    assert.deepEqual(direct, fns, dir);
    assert.doesNotMatch(glue, /Math\.\w+\(/, `${dir}: a wrapper calling Math is left`);
  }
});

test('index.html carries boot.js inline, allowed by its hash in the CSP', () => {
  const html = fs.readFileSync(path.join(WWW, 'index.html'), 'utf8');
  assert.equal(inlineBoot(html, fs.readFileSync(path.join(WWW, 'boot.js'), 'utf8')), html, 'run node scripts/bundle.mjs');
  const inline = html.match(/<script id="boot">([\s\S]*?)<\/script>/)[1];
  const hash = crypto.createHash('sha256').update(inline).digest('base64');
  assert.ok(html.includes(`script-src 'self' 'sha256-${hash}'`));
  assert.match(inline, /pkg-core\/inclinocal_bg\.wasm|inclinocal_bg\.wasm/);
});

test('the head starts the wasm before the stylesheet, preloads app.js and lets app.js block the first frame', () => {
  const head = fs.readFileSync(path.join(WWW, 'index.html'), 'utf8').split('</head>')[0];
  const at = (re) => head.search(re);
  // A script after a stylesheet waits for it: the boot script (the wasm's fetch) comes first.
  assert.ok(at(/<script id="boot">/) >= 0 && at(/<script id="boot">/) < at(/<link rel="stylesheet"/));
  assert.ok(at(/<link rel="modulepreload" href="app.js">/) < at(/<link rel="stylesheet"/));
  assert.ok(at(/<script type="module" src="app.js" blocking="render"><\/script>/) > 0);
});
