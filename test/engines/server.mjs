// A loopback static server for a built page (no dev server: nothing is transformed while an
// engine loads or a benchmark case is timed, so every browser sees byte-identical files). Serves
// the engine suite's page and the benchmark's (bench/serve.mjs).
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.map': 'application/json' };

/**
 * Serve `dir` on 127.0.0.1 at a free port; `url` is that of `page` in it.
 * @param {string} dir @param {string} [page]
 * @returns {Promise<{url: string, close: () => Promise<void>}>}
 */
export async function serve(dir, page = 'index.html') {
  const root = path.resolve(dir);
  const server = http.createServer((req, res) => {
    const rel = decodeURIComponent(new URL(req.url || '/', 'http://x').pathname);
    const p = path.join(root, path.normalize(rel === '/' ? '/index.html' : rel));
    if (!p.startsWith(root + path.sep) || !fs.existsSync(p) || fs.statSync(p).isDirectory()) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'content-type': TYPES[/** @type {keyof TYPES} */ (path.extname(p))] || 'application/octet-stream', 'cache-control': 'no-store' });
    fs.createReadStream(p).pipe(res);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', () => r(undefined)));
  const addr = /** @type {import('node:net').AddressInfo} */ (server.address());
  return {
    url: `http://127.0.0.1:${addr.port}/${page}`,
    close: () => new Promise((r) => { server.closeAllConnections(); server.close(() => r()); }),
  };
}
