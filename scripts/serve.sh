#!/usr/bin/env bash
# Builds and serves the web app with live reload: http://127.0.0.1:8080 (PORT=... to change).
# Installs what is missing first (wasm32 target, trunk, wasm-bindgen-cli), building the wasm
# meanwhile (install-tools.sh --prebuild-web), so Trunk then only packages it.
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
bash scripts/install-tools.sh --prebuild-web

echo "kiteloop at http://127.0.0.1:$PORT"
echo "(Trunk packages the wasm built above; the page reloads after each rebuild)"
TRUNK_OFFLINE=true exec trunk serve --release --address 127.0.0.1 --port "$PORT"
