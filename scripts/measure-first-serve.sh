#!/usr/bin/env bash
# Measures a first `bash scripts/serve.sh` as a newcomer meets it (BENCHMARKS.md, "Installing
# the tools"): a fresh clone of HEAD with an empty target dir, on a machine without trunk and
# wasm-bindgen-cli; prints the seconds until the page and its wasm are served, and the install
# steps' own times. Not a test; it changes nothing but the tools it installs.
#
#   scripts/measure-first-serve.sh        # PORT=8093 by default
#
# It refuses to run while trunk or wasm-bindgen is on PATH: move them aside first, e.g.
#   mkdir -p /tmp/tools && mv ~/.cargo/bin/{trunk,wasm-bindgen,wasm-bindgen-test-runner,wasm2es6js} /tmp/tools/
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PORT="${PORT:-8093}"
export PATH="$HOME/.cargo/bin:$PATH"
for tool in trunk wasm-bindgen; do
  if command -v "$tool" >/dev/null 2>&1; then
    echo "measure-first-serve: $tool is installed ($(command -v "$tool")); move it aside to measure a first setup" >&2
    exit 2
  fi
done
DIR="$(mktemp -d)"
LOG="$DIR/serve.log"
git clone -q "$ROOT" "$DIR/kiteloop"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
t0="$(date +%s)"
(cd "$DIR/kiteloop" && PORT="$PORT" exec bash scripts/serve.sh) >"$LOG" 2>&1 &
pid=$!
stop() { pkill -P "$pid" 2>/dev/null || true; kill "$pid" 2>/dev/null || true; }
trap stop EXIT
while sleep 2; do
  if curl -sf "http://127.0.0.1:$PORT/" -o "$DIR/index.html" 2>/dev/null; then
    wasm="$(grep -o 'kiteloop-web-[0-9a-f]*_bg.wasm' "$DIR/index.html" | head -1 || true)"
    if [ -n "$wasm" ] && curl -sf "http://127.0.0.1:$PORT/$wasm" -o /dev/null; then
      echo "serve.sh: the page and $wasm served after $(( $(date +%s) - t0 )) s"
      break
    fi
  fi
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "measure-first-serve: serve.sh exited; its log: $LOG" >&2
    exit 1
  fi
done
grep -- '--- install-tools: .*(' "$LOG" || true
echo "(log and clone in $DIR)"
