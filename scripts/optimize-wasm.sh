#!/usr/bin/env bash
# Optional: shrinks every dist/*.wasm with binaryen's wasm-opt -Oz, in place. A release
# `trunk build` already does this for the page's wasm (scripts/trunk-post-build.mjs, the
# post_build hook); this also takes the worker's, at some cost in simulation speed.
#
#   TRUNK_OFFLINE=true trunk build --release && scripts/optimize-wasm.sh [dist]
#
# wasm-opt comes from the npm package binaryen (Debian's binaryen is too old for current
# rustc output), installed into .tools/ by scripts/install-tools.sh --wasm-opt.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DIST="${1:-$ROOT/dist}"
bash "$ROOT/scripts/install-tools.sh" --wasm-opt >/dev/null
WASM_OPT="$ROOT/.tools/binaryen/node_modules/.bin/wasm-opt"

shopt -s nullglob
files=("$DIST"/*.wasm)
if [ "${#files[@]}" -eq 0 ]; then
  echo "optimize-wasm: no .wasm in $DIST (build first)" >&2
  exit 1
fi
for f in "${files[@]}"; do
  before=$(stat -c %s "$f")
  t0=$(date +%s)
  # Rust's wasm output uses these post-MVP features; name them so wasm-opt keeps them.
  "$WASM_OPT" -Oz --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$f" -o "$f.opt"
  mv "$f.opt" "$f"
  after=$(stat -c %s "$f")
  echo "$(basename "$f"): $before -> $after bytes ($(gzip -c "$f" | wc -c) gzipped) in $(( $(date +%s) - t0 ))s"
done
# Trunk writes Subresource Integrity hashes into index.html: recompute the wasm files' hashes.
if [ -f "$DIST/index.html" ]; then
  node - "$DIST" <<'JS'
const fs = require('node:fs'), path = require('node:path'), crypto = require('node:crypto');
const dist = process.argv[2];
const file = path.join(dist, 'index.html');
let html = fs.readFileSync(file, 'utf8');
html = html.replace(/<link\b[^>]*>/g, (tag) => {
  const href = /href="([^"]+\.wasm)"/.exec(tag);
  if (!href || !/integrity="/.test(tag)) return tag;
  const digest = crypto.createHash('sha384').update(fs.readFileSync(path.join(dist, href[1]))).digest('base64');
  return tag.replace(/integrity="[^"]*"/, `integrity="sha384-${digest}"`);
});
fs.writeFileSync(file, html);
JS
fi
