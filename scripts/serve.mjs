// Minimal static file server for the built site (dist/) (sends application/wasm; gzip when the browser
// accepts it, as any real server would). No dependencies.
// Usage: node scripts/serve.mjs [root] [port]   (port 0 picks a free one)
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.txt': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
};

/** The Content-Security-Policy of an HTML page as its own meta tag states it, plus
 * `frame-ancestors 'none'` (which a meta tag cannot set): no other origin may frame the
 * page. Sent as a header with every HTML file. */
export function cspHeader(html) {
  const m = /<meta http-equiv="Content-Security-Policy" content="([^"]*)"/.exec(html);
  return m ? `${m[1]}; frame-ancestors 'none'` : "frame-ancestors 'none'";
}

/** Gzipped bodies by file, kept while the file is unchanged (compressed once, not per
 * request: the benchmark's cold loads measure the page, not this server). */
const gzipped = new Map();

function gzipOf(file, data) {
  const stamp = fs.statSync(file).mtimeMs;
  const hit = gzipped.get(file);
  if (hit?.stamp === stamp && hit.size === data.length) return hit.body;
  const body = zlib.gzipSync(data, { level: 6 });
  gzipped.set(file, { stamp, size: data.length, body });
  return body;
}

export function startServer(root, port = 0, host = '127.0.0.1') {
  const base = path.resolve(root);
  const server = http.createServer((req, res) => {
    let rel;
    try {
      rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(base, '.' + rel);
    if (file !== base && !file.startsWith(base + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    fs.readFile(file, (err, data) => {
      if (err) {
        res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
        return;
      }
      const headers = {
        'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream',
        'cache-control': 'no-cache',
        vary: 'accept-encoding',
        'x-content-type-options': 'nosniff',
      };
      if (path.extname(file) === '.html') headers['content-security-policy'] = cspHeader(data.toString('utf8'));
      let body = data;
      if (/\bgzip\b/.test(req.headers['accept-encoding'] ?? '') && data.length > 1024) {
        body = gzipOf(file, data);
        headers['content-encoding'] = 'gzip';
      }
      res.writeHead(200, headers);
      res.end(body);
    });
  });
  return new Promise((resolve) => {
    server.listen(port, host, () => resolve({ server, url: `http://${host}:${server.address().port}/` }));
  });
}

if (process.argv[1] && fileURLToPath(import.meta.url) === path.resolve(process.argv[1])) {
  const root = process.argv[2] ?? 'www';
  const port = Number(process.argv[3] ?? 8080);
  const { url } = await startServer(root, port, process.env.HOST ?? '127.0.0.1');
  console.log(`Serving ${root} at ${url}  (Ctrl-C to stop)`);
}
