#!/usr/bin/env bash
# Builds and serves the web app with live reload: http://127.0.0.1:8080 (PORT=... to change).
# Installs what is missing first (wasm32 target, trunk, wasm-bindgen-cli).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
case ":$PATH:" in
  *":$HOME/.cargo/bin:"*) ;;
  *) export PATH="$HOME/.cargo/bin:$PATH" ;;
esac

PORT="${PORT:-8080}"
# trunk 0.21 reads NO_COLOR as its boolean --no-color flag and rejects NO_COLOR=1.
if [ -n "${NO_COLOR+x}" ]; then export NO_COLOR=true; fi
bash scripts/install-tools.sh

echo "kiteloop at http://127.0.0.1:$PORT"
echo "(the first release build of the wasm takes a few minutes; the page reloads when it is ready)"
TRUNK_OFFLINE=true exec trunk serve --release --address 127.0.0.1 --port "$PORT"
