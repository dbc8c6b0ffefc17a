// A plain static file server for the tests of built pages (the demo's web/dist, the bundled apps of
// tests/web/consumer-bundle.test.js): files of one folder with their MIME types, nothing else - no
// fallback to index.html for unknown paths, no folder listings, no rewriting, no other folder - so
// that a page which needs more than its build output fails here as it would on a static host.
import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import { extname, join, resolve, sep } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.map': 'application/json',
  '.wasm': 'application/wasm', // WebAssembly.instantiateStreaming needs exactly this type
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.obj': 'text/plain; charset=utf-8',
  '.glb': 'model/gltf-binary', // the demo's bundled tileset
  '.terrain': 'application/vnd.quantized-mesh', // quantized-mesh tiles (tests/web/clients.test.js)
};

/** The file under `root` that `pathname` names (a folder: its index.html), or null. */
async function fileFor(root, pathname) {
  let relative;
  try {
    relative = decodeURIComponent(pathname);
  } catch {
    return null;
  }
  if (relative.includes('\0')) return null;
  let path = resolve(root, `.${relative}`);
  if (path !== root && !path.startsWith(root + sep)) return null;
  try {
    if ((await stat(path)).isDirectory()) path = join(path, 'index.html');
    path = await realpath(path); // a symbolic link out of the folder is outside it too
    if (!path.startsWith(root + sep) || !(await stat(path)).isFile()) return null;
  } catch {
    return null;
  }
  return path;
}

/**
 * Serves the folder `dir` on 127.0.0.1 at a free port, under the path `at` (e.g. '/some/folder/':
 * a page that asks for root-relative URLs fails there). Resolves with { url, requests, close() }:
 * url is the folder's URL, requests lists "STATUS /path" for every request answered.
 */
export async function serveFolder(dir, { at = '/' } = {}) {
  if (!at.startsWith('/') || !at.endsWith('/')) throw new Error(`serveFolder: "${at}" must start and end with /`);
  const root = await realpath(dir);
  const requests = [];
  const server = createServer(async (request, response) => {
    const { pathname } = new URL(request.url, 'http://localhost');
    const served = (request.method === 'GET' || request.method === 'HEAD') && pathname.startsWith(at);
    const path = served ? await fileFor(root, pathname.slice(at.length - 1)) : null;
    const type = path && TYPES[extname(path).toLowerCase()];
    if (!type) {
      // unknown types are refused rather than guessed
      requests.push(`404 ${pathname}`);
      response.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' }).end('not found\n');
      return;
    }
    requests.push(`200 ${pathname}`);
    const { size } = await stat(path);
    response.writeHead(200, { 'content-type': type, 'content-length': size, 'cache-control': 'no-store' });
    if (request.method === 'HEAD') response.end();
    else createReadStream(path).pipe(response);
  });
  await new Promise((done) => server.listen(0, '127.0.0.1', done));
  const url = `http://127.0.0.1:${server.address().port}${at}`;
  const close = () =>
    new Promise((done) => {
      server.closeAllConnections();
      server.close(done);
    });
  return { url, requests, close };
}
