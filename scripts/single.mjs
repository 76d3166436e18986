// Writes one self-contained HTML file (CSS, every ES module and the wasm inlined) that
// works from file:// with no network: node scripts/single.mjs [dist] [out.html]
// The bundled modules (app.js) follow the wasm bytes in one inline module script;
// the CSP of the file allows exactly this script (by its SHA-256) and wasm compilation.
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { bundle } from './bundle.mjs';

const root = path.resolve(process.argv[2] ?? 'dist');
const out = path.resolve(process.argv[3] ?? path.join(root, 'inclinocal-offline.html'));

// The page's modules bundled as for app.js, but in one piece: the Chinese texts and the
// whole wasm module's glue, and links and exports, which the site loads from app-zh.js,
// app-whole.js and app-extras.js when
// asked for, are inlined (a file:// page cannot fetch them). The file carries only the
// whole module's wasm, used for everything (see www/engine.js).
const built = await bundle(root, 'main.js', { write: false, outfile: path.join(root, 'app-single.js') });
const app = built.outputFiles[0].text;
const wasm = fs.readFileSync(path.join(root, 'pkg/inclinocal_bg.wasm')).toString('base64');
const script = [
  'globalThis.INCLINOCAL_SINGLE = true;',
  `globalThis.INCLINOCAL_WASM = Uint8Array.from(atob(${JSON.stringify(wasm)}), (c) => c.charCodeAt(0));`,
  app,
].join('\n');
if (/<\/script/i.test(script)) throw new Error('the bundle contains "</script": it cannot be inlined');
const hash = crypto.createHash('sha256').update(script).digest('base64');
let html = fs.readFileSync(path.join(root, 'index.html'), 'utf8');
const css = fs.readFileSync(path.join(root, 'style.css'), 'utf8');
const styleHash = crypto.createHash('sha256').update(css).digest('base64');
const icon = `data:image/svg+xml;base64,${fs.readFileSync(path.join(root, 'icon.svg')).toString('base64')}`;
html = html
  .replace(/<meta http-equiv="Content-Security-Policy"[^>]*>/, `<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'sha256-${hash}' 'wasm-unsafe-eval'; style-src 'sha256-${styleHash}'; img-src data: blob:; connect-src 'none'; object-src 'none'; base-uri 'none'; form-action 'none'">`)
  .replace('<link rel="icon" href="icon.svg" type="image/svg+xml">', `<link rel="icon" href="${icon}" type="image/svg+xml">`)
  .replace('<link rel="stylesheet" href="style.css">', () => `<style>${css}</style>`)
  .replace(/<link rel="(?:modulepreload|preload)"[^>]*>\n/g, '')
  // (A file copy is not installed to a home screen: no manifest, no touch icon.)
  .replace(/<link rel="(?:manifest|apple-touch-icon)"[^>]*>\n/g, '')
  .replace(/<script id="boot">[\s\S]*?<\/script>\n/, '')
  .replace(/<script type="module" src="app.js"[^>]*><\/script>/, () => `<script type="module">${script}</script>`);
if (!html.includes(`<script type="module">${script}</script>`)) throw new Error('index.html: no <script type="module" src="app.js"> to inline the bundle into');
fs.writeFileSync(out, html);
console.log(`wrote ${path.relative(process.cwd(), out)} (${html.length} bytes)`);
