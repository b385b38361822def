#!/usr/bin/env node
// Minimal dependency-free static file server for the Trunk output (dist/).
//
//   node e2e/serve.mjs [--root DIR] [--port N] [--host 127.0.0.1]
//
// Port 0 (the default when imported) picks a free port. Only loopback hosts are
// accepted: the tests never talk to anything but this machine.
//
// Also usable as a module: `const srv = await startServer({ root, port: 0 });`
// then `srv.url` / `await srv.close()`. Options for measuring a deploy-like host:
// `gzip: true` compresses text and wasm responses for clients that accept it (as GitHub Pages
// does); `onResponse({ method, path, status, bytes })` is called with the bytes sent per request.
// Every response carries an ETag and `Cache-Control: no-cache`: always revalidated, so a
// rebuilt dist/ is seen at once, and a revalidation of an unchanged file is a bodiless 304.

import http from 'node:http';
import fs from 'node:fs';
import fsp from 'node:fs/promises';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const DEFAULT_ROOT = path.resolve(HERE, '..', 'dist');

export const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.csv': 'text/csv; charset=utf-8',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
  '.otf': 'font/otf',
  '.webmanifest': 'application/manifest+json',
};

// Types worth gzipping (images and fonts are compressed already).
const COMPRESSIBLE = /^(text\/|application\/(wasm|json|manifest\+json)|image\/svg)/;

const LOOPBACK = new Set(['127.0.0.1', 'localhost', '::1']);

function isLoopback(host) {
  return LOOPBACK.has(host) || /^127\.\d{1,3}\.\d{1,3}\.\d{1,3}$/.test(host);
}

/** Resolve a URL path to a file under root, or null if it escapes root. */
function resolveSafe(root, urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const full = path.resolve(root, '.' + path.posix.normalize('/' + decoded));
  if (full !== root && !full.startsWith(root + path.sep)) return null;
  return full;
}

export async function startServer({ root = DEFAULT_ROOT, port = 0, host = '127.0.0.1', log = false, gzip = false, onResponse = null } = {}) {
  if (!isLoopback(host)) throw new Error(`refusing to listen on non-loopback host ${host}`);
  root = path.resolve(root);
  const st = await fsp.stat(root).catch(() => null);
  if (!st || !st.isDirectory()) {
    throw new Error(`static root ${root} does not exist (run \`TRUNK_OFFLINE=true trunk build --release\` first)`);
  }

  const gzCache = new Map(); // file -> { etag, body }
  const server = http.createServer(async (req, res) => {
    const started = Date.now();
    const done = (status, bytes = 0) => {
      if (log) console.log(`${req.method} ${req.url} ${status} ${Date.now() - started}ms`);
      if (onResponse) onResponse({ method: req.method, path: req.url, status, bytes });
    };
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD' }).end();
      return done(405);
    }
    const urlPath = new URL(req.url, 'http://localhost').pathname;
    let file = resolveSafe(root, urlPath);
    if (!file) {
      res.writeHead(400, { 'Content-Type': 'text/plain' }).end('bad path');
      return done(400);
    }
    let fst = await fsp.stat(file).catch(() => null);
    if (fst && fst.isDirectory()) {
      file = path.join(file, 'index.html');
      fst = await fsp.stat(file).catch(() => null);
    }
    if (!fst || !fst.isFile()) {
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end(`not found: ${urlPath}`);
      return done(404);
    }
    const type = MIME[path.extname(file).toLowerCase()] || 'application/octet-stream';
    const zipped = gzip && COMPRESSIBLE.test(type) && /\bgzip\b/.test(req.headers['accept-encoding'] || '');
    const etag = `"${fst.size.toString(16)}-${Math.floor(fst.mtimeMs).toString(16)}${zipped ? '-gz' : ''}"`;
    const headers = {
      'Content-Type': type,
      // Always revalidated: tests rebuild dist/ between runs.
      'Cache-Control': 'no-cache',
      ETag: etag,
      'X-Content-Type-Options': 'nosniff',
    };
    if (gzip) headers.Vary = 'Accept-Encoding';
    if (req.headers['if-none-match'] === etag) {
      res.writeHead(304, headers).end();
      return done(304);
    }
    if (zipped) {
      let hit = gzCache.get(file);
      if (!hit || hit.etag !== etag) {
        hit = { etag, body: zlib.gzipSync(await fsp.readFile(file)) };
        gzCache.set(file, hit);
      }
      res.writeHead(200, { ...headers, 'Content-Encoding': 'gzip', 'Content-Length': hit.body.length });
      res.end(req.method === 'HEAD' ? undefined : hit.body);
      return done(200, req.method === 'HEAD' ? 0 : hit.body.length);
    }
    res.writeHead(200, { ...headers, 'Content-Length': fst.size });
    if (req.method === 'HEAD') {
      res.end();
      return done(200);
    }
    const stream = fs.createReadStream(file);
    stream.on('error', () => res.destroy());
    stream.pipe(res);
    res.on('finish', () => done(200, fst.size));
  });

  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, resolve);
  });
  const addr = server.address();
  const urlHost = addr.family === 'IPv6' || addr.family === 6 ? `[${addr.address}]` : addr.address;
  return {
    server,
    port: addr.port,
    url: `http://${urlHost}:${addr.port}/`,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections?.();
        server.close(() => resolve());
      }),
  };
}

function parseArgs(argv) {
  const out = { root: DEFAULT_ROOT, port: Number(process.env.PORT ?? 8080), host: '127.0.0.1', log: true };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const next = () => {
      if (i + 1 >= argv.length) throw new Error(`${a} needs a value`);
      return argv[++i];
    };
    if (a === '--root') out.root = next();
    else if (a === '--port') out.port = Number(next());
    else if (a === '--host') out.host = next();
    else if (a === '--quiet') out.log = false;
    else if (a === '-h' || a === '--help') {
      console.log('usage: node e2e/serve.mjs [--root DIR] [--port N (0 = any free)] [--host 127.0.0.1] [--quiet]');
      process.exit(0);
    } else throw new Error(`unknown argument ${a}`);
  }
  if (!Number.isInteger(out.port) || out.port < 0 || out.port > 65535) throw new Error(`bad port ${out.port}`);
  return out;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  try {
    const opts = parseArgs(process.argv.slice(2));
    const srv = await startServer(opts);
    console.log(`serving ${path.resolve(opts.root)} at ${srv.url}`);
    const stop = () => srv.close().then(() => process.exit(0));
    process.on('SIGINT', stop);
    process.on('SIGTERM', stop);
  } catch (e) {
    console.error(`serve.mjs: ${e.message}`);
    process.exit(1);
  }
}
