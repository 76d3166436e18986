// Bundles the page's ES modules (www/main.js, everything it imports and the wasm glue)
// into one minified module, www/app.js: one request instead of seventeen on a slow
// connection, and a third fewer bytes. What is imported dynamically (the Chinese texts,
// zh.js) goes into its own file, www/app-zh.js, fetched only when that language is
// chosen. node scripts/bundle.mjs [www]
// The modules stay as they are in www/ (they are the source); app*.js are generated.
// `bundle(root, options)` is also used by scripts/single.mjs.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import esbuild from '../tests/e2e/node_modules/esbuild/lib/main.js';

const here = path.dirname(fileURLToPath(import.meta.url));

/** esbuild's build of `root`/main.js, minified; `more` are further esbuild options. */
export function bundle(root, more) {
  return esbuild.build({
    entryPoints: [path.join(root, 'main.js')],
    bundle: true,
    minify: true,
    format: 'esm',
    target: 'es2022',
    legalComments: 'none',
    charset: 'utf8',
    logLevel: 'warning',
    metafile: true,
    ...more,
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const root = path.resolve(process.argv[2] ?? path.join(here, '../www'));
  const result = await bundle(root, { outdir: root, splitting: true, entryNames: 'app', chunkNames: 'app-[name]' });
  const outputs = Object.entries(result.metafile.outputs).map(([f, o]) => `${path.basename(f)} ${o.bytes} bytes, ${Object.keys(o.inputs).length} modules`);
  const expected = ['app.js', 'app-zh.js'];
  const names = Object.keys(result.metafile.outputs).map((f) => path.basename(f)).sort();
  if (names.join() !== expected.sort().join()) throw new Error(`bundle: expected ${expected.join(', ')}, got ${names.join(', ')}`);
  console.log(`wrote ${outputs.join('; ')}`);
}
