// Writes one self-contained HTML file (CSS, every ES module and the wasm inlined) that
// works from file:// with no network: node scripts/single.mjs [www] [out.html]
// Modules are wrapped in functions of a tiny registry, in dependency order; the CSP of
// the file allows exactly this one inline script (by its SHA-256) and wasm compilation.
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';

const root = path.resolve(process.argv[2] ?? 'www');
const out = path.resolve(process.argv[3] ?? path.join(root, 'inclinocal-offline.html'));

const IMPORT = /^import\s+(?:(\w+)\s*,?\s*)?(?:\{([^}]*)\})?\s*from\s*'([^']+)';\s*$/gm;

function load(rel, seen, order) {
  const key = path.posix.normalize(rel);
  if (seen.has(key)) return;
  seen.add(key);
  const src = fs.readFileSync(path.join(root, key), 'utf8');
  for (const m of src.matchAll(IMPORT)) load(path.posix.join(path.posix.dirname(key), m[3]), seen, order);
  order.push([key, src]);
}

function wrap(key, src) {
  const exported = [];
  let body = src.replace(IMPORT, (_, def, named, from) => {
    const target = path.posix.join(path.posix.dirname(key), from);
    const parts = [];
    if (def) parts.push(`default: ${def}`);
    if (named) for (const n of named.split(',').map((s) => s.trim()).filter(Boolean)) {
      const [a, b] = n.split(/\s+as\s+/);
      parts.push(b ? `${a}: ${b}` : a);
    }
    return `const { ${parts.join(', ')} } = __m[${JSON.stringify(target)}];`;
  });
  body = body.replace(/^export\s+\{([^}]*)\};?\s*$/gm, (_, names) => {
    for (const n of names.split(',').map((s) => s.trim()).filter(Boolean)) {
      const [a, b] = n.split(/\s+as\s+/);
      exported.push(b ? `${b}: ${a}` : a);
    }
    return '';
  });
  body = body.replace(/^export\s+((?:async\s+)?function\*?|const|let|class)\s+([A-Za-z_$][\w$]*)/gm, (_, kw, name) => {
    exported.push(name);
    return `${kw} ${name}`;
  });
  if (/^\s*export\s/m.test(body)) throw new Error(`${key}: an export form single.mjs does not handle`);
  return `__m[${JSON.stringify(key)}] = await (async () => {\n${body}\nreturn { ${exported.join(', ')} };\n})();\n`;
}

const order = [];
load('main.js', new Set(), order);
const wasm = fs.readFileSync(path.join(root, 'pkg/inclinocal_bg.wasm')).toString('base64');
const script = [
  'const __m = {};',
  'globalThis.INCLINOCAL_SINGLE = true;',
  `globalThis.INCLINOCAL_WASM = Uint8Array.from(atob(${JSON.stringify(wasm)}), (c) => c.charCodeAt(0));`,
  ...order.map(([k, s]) => wrap(k, s)),
].join('\n');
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
  .replace('<script src="boot.js" async></script>\n', '')
  .replace('<script type="module" src="main.js"></script>', () => `<script type="module">${script}</script>`);
fs.writeFileSync(out, html);
console.log(`wrote ${path.relative(process.cwd(), out)} (${html.length} bytes, ${order.length} modules)`);
