#!/usr/bin/env node
// Trunk post_build hook (Trunk.toml [[hooks]]): finishes the staged dist/ before Trunk moves it
// into place. Runs in $TRUNK_STAGING_DIR; no dependencies but Node.js.
//
//  0. Release builds: the wasm files lose their `name` custom section (function names for
//     debuggers and stack traces, a large part of the page's wasm; wasm-bindgen keeps it).
//     A panic still says where it happened: its file and line are data, not names.
//  1. With KITELOOP_WASM_OPT=1 (release builds; the Pages workflow sets it): wasm-opt -Oz on the
//     page's wasm, then the Subresource-Integrity hash of its <link rel="preload"> in index.html
//     is recomputed. Off by default: on the page's output (web-page profile, before SIMD) binaryen 132 (npm, a
//     wasm build running in Node.js) ran over 12 minutes on this 2-core machine.
//     wasm-opt is binaryen's npm package in .tools/ (scripts/install-tools.sh --wasm-opt;
//     installed here when missing) or $WASM_OPT. The worker's wasm is left as rustc made it:
//     it runs the simulation, which is measured at opt-level 3 (BENCHMARKS.md).
//  2. Content-Security-Policy: the meta tag in index.html carries the placeholder
//     __INLINE_SCRIPT_HASHES__; it becomes the sha256 of every inline <script> Trunk wrote
//     (its module script that loads the wasm), so script-src needs no 'unsafe-inline'; and
//     __STYLE_ATTRIBUTE_HASHES__ becomes the sha256 of each `style` attribute eframe sets
//     (with 'unsafe-hashes'), so style-src needs none either.
//  3. Service worker: the staged sw.js gets the list of files to precache (every file of the
//     build but sw.js itself and the README screenshot) and a version made from all their
//     contents. The worker's files are not file-hashed by Trunk, so a name-based version would
//     miss a change there; hashing the contents does not.
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '..');
const STAGE = process.env.TRUNK_STAGING_DIR;
if (!STAGE || !fs.existsSync(path.join(STAGE, 'index.html'))) {
  console.error('trunk-post-build: TRUNK_STAGING_DIR with an index.html is required (run by trunk)');
  process.exit(1);
}
const RELEASE = process.env.TRUNK_PROFILE === 'release';
const log = (msg) => console.log(`trunk-post-build: ${msg}`);
const indexFile = path.join(STAGE, 'index.html');
let html = fs.readFileSync(indexFile, 'utf8');
const b64 = (algo, buf) => crypto.createHash(algo).update(buf).digest('base64');

// --- 1. wasm-opt on the page's wasm
// The page's wasm is the one index.html preloads; the worker's is not referenced there.
const preload = /<link\b[^>]*href="(?:\.\/)?([^"]+_bg\.wasm)"[^>]*>/.exec(html);
if (!preload) {
  console.error('trunk-post-build: no preloaded *_bg.wasm in index.html');
  process.exit(1);
}
const pageWasm = preload[1];

// --- 0. no name sections
const uleb = (buf, at) => { // -> [value, next offset]
  let v = 0, shift = 0, b;
  do { b = buf[at++]; v += (b & 0x7f) * 2 ** shift; shift += 7; } while (b & 0x80);
  return [v, at];
};
/** The module without its custom sections named `name`. */
function withoutNames(buf) {
  if (buf.readUInt32BE(0) !== 0x0061736d) throw new Error('not a wasm module');
  const keep = [buf.subarray(0, 8)];
  let at = 8;
  while (at < buf.length) {
    const start = at;
    const id = buf[at++];
    const [size, body] = uleb(buf, at);
    at = body + size;
    if (id === 0) {
      const [len, name] = uleb(buf, body);
      if (buf.toString('utf8', name, name + len) === 'name') continue;
    }
    keep.push(buf.subarray(start, at));
  }
  return Buffer.concat(keep);
}
if (RELEASE) {
  for (const f of fs.readdirSync(STAGE).filter((f) => f.endsWith('.wasm'))) {
    const file = path.join(STAGE, f);
    const before = fs.readFileSync(file);
    const after = withoutNames(before);
    fs.writeFileSync(file, after);
    log(`${f}: name section removed, ${before.length} -> ${after.length} bytes`);
  }
}
if (RELEASE && process.env.KITELOOP_WASM_OPT === '1') {
  let wasmOpt = process.env.WASM_OPT || path.join(ROOT, '.tools/binaryen/node_modules/.bin/wasm-opt');
  if (!process.env.WASM_OPT && !fs.existsSync(wasmOpt)) {
    log('installing wasm-opt (scripts/install-tools.sh --wasm-opt)');
    execFileSync('bash', [path.join(ROOT, 'scripts/install-tools.sh'), '--wasm-opt'], { stdio: 'inherit' });
  }
  const file = path.join(STAGE, pageWasm);
  const before = fs.statSync(file).size;
  const t0 = Date.now();
  // Rust's wasm output uses these post-MVP features (SIMD: the page's profile web-simd); name
  // them so wasm-opt keeps them.
  execFileSync(wasmOpt, [
    '-Oz', '--enable-bulk-memory', '--enable-nontrapping-float-to-int', '--enable-sign-ext',
    '--enable-mutable-globals', '--enable-reference-types', '--enable-multivalue', '--enable-simd',
    file, '-o', `${file}.opt`,
  ], { stdio: 'inherit' });
  fs.renameSync(`${file}.opt`, file);
  log(`wasm-opt -Oz ${pageWasm}: ${before} -> ${fs.statSync(file).size} bytes in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
} else {
  log(`wasm-opt skipped (${RELEASE ? 'KITELOOP_WASM_OPT is not 1' : 'debug build'})`);
}
// The page's wasm changed above: its Subresource-Integrity hash follows.
{
  const digest = b64('sha384', fs.readFileSync(path.join(STAGE, pageWasm)));
  html = html.replace(preload[0], preload[0].replace(/integrity="[^"]*"/, `integrity="sha384-${digest}"`));
}

// --- 2. CSP hashes of the inline scripts
const hashes = [];
for (const m of html.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script>/g)) {
  if (/\bsrc=/.test(m[1])) continue;
  hashes.push(`'sha256-${b64('sha256', Buffer.from(m[2], 'utf8'))}'`);
}
if (!html.includes('__INLINE_SCRIPT_HASHES__')) {
  console.error('trunk-post-build: index.html has no __INLINE_SCRIPT_HASHES__ placeholder in its CSP');
  process.exit(1);
}
html = html.replaceAll('__INLINE_SCRIPT_HASHES__', hashes.join(' '));

// eframe (0.38's web runner) sets these `style` attributes at start-up, on the container it
// inserts before the canvas for embedded DOM views (the app shows none) and on that
// container's input element. An attribute style is inline, so style-src allows exactly these
// two by their hashes ('unsafe-hashes'), not by 'unsafe-inline'. The page's wasm must hold
// each text verbatim: a new eframe that words them differently fails the build here, not
// the page at start-up.
const EFRAME_STYLE_ATTRIBUTES = [
  'position: absolute; left: 0px; top: 0px; width: 0; height: 0; z-index: 0; pointer-events: none;',
  'display: none;',
];
{
  const wasm = fs.readFileSync(path.join(STAGE, pageWasm));
  const missing = EFRAME_STYLE_ATTRIBUTES.filter((css) => !wasm.includes(Buffer.from(css, 'utf8')));
  if (missing.length) {
    console.error(`trunk-post-build: the page's wasm no longer sets the style attribute(s) ${JSON.stringify(missing)}; update EFRAME_STYLE_ATTRIBUTES`);
    process.exit(1);
  }
  if (!html.includes('__STYLE_ATTRIBUTE_HASHES__')) {
    console.error('trunk-post-build: index.html has no __STYLE_ATTRIBUTE_HASHES__ placeholder in its CSP');
    process.exit(1);
  }
  const styleHashes = EFRAME_STYLE_ATTRIBUTES.map((css) => `'sha256-${b64('sha256', Buffer.from(css, 'utf8'))}'`);
  html = html.replaceAll('__STYLE_ATTRIBUTE_HASHES__', ["'unsafe-hashes'", ...styleHashes].join(' '));
}
fs.writeFileSync(indexFile, html);
log(`CSP: ${hashes.length} inline script hash(es), ${EFRAME_STYLE_ATTRIBUTES.length} style attribute hash(es)`);

// --- 3. service worker precache list and version
const SKIP = new Set(['sw.js', 'assets/screenshot.png']);
function walk(dir, rel = '') {
  const out = [];
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const r = rel ? `${rel}/${e.name}` : e.name;
    if (e.isDirectory()) out.push(...walk(path.join(dir, e.name), r));
    else if (!SKIP.has(r)) out.push(r);
  }
  return out;
}
const files = walk(STAGE).sort();
const h = crypto.createHash('sha256');
for (const f of files) h.update(`${f}\0`).update(fs.readFileSync(path.join(STAGE, f))).update('\0');
const version = h.digest('hex').slice(0, 16);
const swFile = path.join(STAGE, 'sw.js');
let sw = fs.readFileSync(swFile, 'utf8');
const urls = ['./', ...files.filter((f) => f !== 'index.html').map((f) => `./${f}`)];
if (!sw.includes('__PRECACHE_VERSION__') || !sw.includes('/* __PRECACHE_FILES__ */')) {
  console.error('trunk-post-build: sw.js lacks its placeholders');
  process.exit(1);
}
sw = sw.replace("'__PRECACHE_VERSION__'", JSON.stringify(version))
  .replace('/* __PRECACHE_FILES__ */', urls.map((u) => JSON.stringify(u)).join(', '));
fs.writeFileSync(swFile, sw);
log(`sw.js: version ${version}, ${urls.length} files to precache`);
