// Bundles the page's ES modules (www/main.js, everything it imports and the wasm glue)
// into one minified module, www/app.js: one request instead of seventeen on a slow
// connection, and a third fewer bytes. node scripts/bundle.mjs [www]
// The modules stay as they are in www/ (they are the source); app.js is generated.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import esbuild from '../tests/e2e/node_modules/esbuild/lib/main.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(process.argv[2] ?? path.join(here, '../www'));
const result = await esbuild.build({
  entryPoints: [path.join(root, 'main.js')],
  outfile: path.join(root, 'app.js'),
  bundle: true,
  minify: true,
  format: 'esm',
  target: 'es2022',
  legalComments: 'none',
  logLevel: 'warning',
  metafile: true,
});
const out = Object.values(result.metafile.outputs)[0];
console.log(`wrote ${path.relative(process.cwd(), path.join(root, 'app.js'))} (${out.bytes} bytes, ${Object.keys(out.inputs).length} modules)`);
