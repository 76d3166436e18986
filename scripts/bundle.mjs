// Bundles the page's ES modules into minified files: one request instead of seventeen on
// a slow connection, and a third fewer bytes. node scripts/bundle.mjs DIR, where DIR is
// the site being built (dist/, a copy of www/ with the wasm glue; scripts/lib.sh):
//   app.js        main.js and everything it imports statically (the first view,
//                 with the glue of the first wasm module, pkg-core)
//   app-zh.js     zh.js: the Chinese texts, fetched when that language is chosen
//   app-whole.js  pkg/inclinocal.js: the glue of the whole module, fetched when the
//                 page first needs that module (see www/engine.js)
//   app-extras.js extras.js: links and exports, fetched when first used
// The dynamic imports of zh.js and pkg/inclinocal.js in the sources are pointed at the
// bundled files. boot.js is also inlined into DIR/index.html (its own script element,
// allowed by its hash in the page's CSP), so that the wasm fetch starts while the page is
// parsed. www/ is the source and is never written. `bundle(root, entry, options)` is also
// used by scripts/single.mjs.
import path from 'node:path';
import fs from 'node:fs';
import crypto from 'node:crypto';
import { fileURLToPath } from 'node:url';
import esbuild from '../tests/e2e/node_modules/esbuild/lib/main.js';

const here = path.dirname(fileURLToPath(import.meta.url));

/** What a dynamic import of a lazily loaded source becomes in the bundle. */
export const LAZY = { './zh.js': './app-zh.js', './pkg/inclinocal.js': './app-whole.js', './extras.js': './app-extras.js', './planner.js': './app-planner.js', './serial.js': './app-serial.js', './simulator.js': './app-simulator.js', './updates.js': './app-updates.js', './run.js': './app-run.js', './log.js': './app-log.js' };

/** esbuild's minified bundle of `root`/`entry`; `more` are further esbuild options. */
export function bundle(root, entry, more) {
  return esbuild.build({
    entryPoints: [path.join(root, entry)],
    bundle: true,
    minify: !process.env.NO_MINIFY,
    format: 'esm',
    target: 'es2022',
    legalComments: 'none',
    charset: 'utf8',
    logLevel: 'warning',
    metafile: true,
    ...more,
  });
}

/** Leaves the lazily loaded sources out of a bundle, imported from their own files. */
const lazyApart = {
  name: 'lazy-apart',
  setup(build) {
    build.onResolve({ filter: /^\.\/(zh|pkg\/inclinocal|extras|planner|serial|simulator|updates|run|log)\.js$/ }, (args) => (args.kind === 'dynamic-import'
      ? { path: LAZY[args.path], external: true }
      : undefined));
  },
};

/** index.html with boot.js's text `source`, minified, as its inline boot script and that
 * script's hash in its CSP. */
export function inlineBoot(html, source) {
  const boot = esbuild.transformSync(source, { minify: true, target: 'es2022' }).code.trim();
  const script = /<script id="boot">[\s\S]*?<\/script>/;
  const csp = /'sha256-[A-Za-z0-9+/=]+'/;
  if (!script.test(html) || !csp.test(html)) throw new Error('index.html: no <script id="boot"> or no script hash in its CSP');
  if (/<\/script/i.test(boot)) throw new Error('boot.js contains "</script": it cannot be inlined');
  const hash = crypto.createHash('sha256').update(boot).digest('base64');
  return html.replace(script, () => `<script id="boot">${boot}</script>`).replace(csp, `'sha256-${hash}'`);
}

/** What the service worker caches (paths relative to www/): the page, its bundles, both
 * wasm modules, the Chinese texts, the manifest and the worker for very large inputs,
 * so that all of it works offline. */
export const OFFLINE_FILES = ['./', './index.html', './style.css', './app.js', './icon.svg', './manifest.webmanifest', './icon-192.png', './icon-512.png',
  './pkg-core/inclinocal_bg.wasm', './app-zh.js', './app-whole.js', './pkg/inclinocal_bg.wasm', './app-extras.js', './app-planner.js', './app-serial.js', './app-simulator.js', './app-updates.js', './app-run.js', './app-log.js', './worker.js', './view.js', './plan-compute.js'];

/** Writes DIR/sw-version.js (imported by sw.js): the files to cache and a version that is
 * a hash of their contents, so that any change to them makes the browser install a new
 * worker (and the page offer the newer version). */
function writeWorkerVersion(root) {
  const hash = crypto.createHash('sha256');
  for (const f of OFFLINE_FILES.filter((f) => f !== './')) hash.update(f).update(fs.readFileSync(path.join(root, f)));
  const version = hash.digest('hex').slice(0, 16);
  fs.writeFileSync(path.join(root, 'sw-version.js'), `// Written by scripts/bundle.mjs.\nself.INCLINOCAL_VERSION = '${version}';\nself.INCLINOCAL_FILES = ${JSON.stringify(OFFLINE_FILES)};\n`);
  return `sw-version.js ${version}`;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const root = path.resolve(process.argv[2] ?? path.join(here, '../dist'));
  if (root === path.resolve(here, '../www')) throw new Error('www/ is the source: bundle a copy of it (scripts/build writes dist/)');
  const jobs = [['main.js', 'app.js', [lazyApart]], ['zh.js', 'app-zh.js', []], ['pkg/inclinocal.js', 'app-whole.js', []], ['extras.js', 'app-extras.js', []], ['planner.js', 'app-planner.js', []], ['serial.js', 'app-serial.js', []], ['simulator.js', 'app-simulator.js', []], ['updates.js', 'app-updates.js', []], ['run.js', 'app-run.js', []], ['log.js', 'app-log.js', []]];
  const lines = [];
  for (const [entry, out, plugins] of jobs) {
    const result = await bundle(root, entry, { outfile: path.join(root, out), plugins });
    const o = Object.values(result.metafile.outputs)[0];
    lines.push(`${out} ${o.bytes} bytes, ${Object.keys(o.inputs).length} modules`);
    const lazy = o.imports.filter((i) => i.kind === 'dynamic-import').map((i) => i.path);
    if (o.imports.some((i) => i.kind !== 'dynamic-import')) throw new Error(`${out} imports statically: ${JSON.stringify(o.imports)}`);
    if (out === 'app.js' && lazy.sort().join() !== Object.values(LAZY).sort().join()) throw new Error(`app.js: lazy imports ${lazy.join(', ')}`);
  }
  const indexPath = path.join(root, 'index.html');
  const html = fs.readFileSync(indexPath, 'utf8');
  fs.writeFileSync(indexPath, inlineBoot(html, fs.readFileSync(path.join(root, 'boot.js'), 'utf8')));
  lines.push('index.html with boot.js inline and its CSP hash');
  lines.push(writeWorkerVersion(root));
  console.log(`wrote ${lines.join('; ')}`);
}
