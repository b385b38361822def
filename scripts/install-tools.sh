#!/usr/bin/env bash
# Installs, idempotently, the tools the web build and the tests need. Each step first checks
# what is there (command -v / --version) and skips when it is already right.
#
#   scripts/install-tools.sh              # wasm32 target, trunk, wasm-bindgen-cli
#   scripts/install-tools.sh --browser    # ... plus Chromium (apt) and the e2e npm packages
#   scripts/install-tools.sh --wasm-opt   # ... plus binaryen's wasm-opt (npm) in .tools/
#   scripts/install-tools.sh --prebuild-web  # ... and, meanwhile, build the web app's wasm
#                                         # (scripts/prebuild-web.sh, log in target/)
#
# Versions: trunk 0.21.14 (0.22 needs a newer rustc); wasm-bindgen-cli must equal the
# wasm-bindgen version in Cargo.lock. See shared/TOOLCHAIN.md.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

TRUNK_VERSION="0.21.14"
BINARYEN_VERSION="132.0.0"
# The CLI must match the library exactly; read it from Cargo.lock when possible.
WASM_BINDGEN_VERSION="$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock 2>/dev/null || true)"
WASM_BINDGEN_VERSION="${WASM_BINDGEN_VERSION:-0.2.130}"

WANT_BROWSER=0
WANT_WASM_OPT=0
WANT_PREBUILD=0
for arg in "$@"; do
  case "$arg" in
    --browser) WANT_BROWSER=1 ;;
    --wasm-opt) WANT_WASM_OPT=1 ;;
    --prebuild-web) WANT_PREBUILD=1 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "install-tools: unknown argument $arg" >&2; exit 2 ;;
  esac
done

case ":$PATH:" in
  *":$HOME/.cargo/bin:"*) ;;
  *) export PATH="$HOME/.cargo/bin:$PATH" ;;
esac

SUDO=""
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1; then SUDO="sudo"; fi

now_ns() { date +%s%N; }
elapsed() { # elapsed START_NS -> "12.3s"
  local ms=$(( ($(now_ns) - $1) / 1000000 ))
  printf '%d.%ds' $(( ms / 1000 )) $(( (ms % 1000) / 100 ))
}
step() { # step NAME: prints a header and remembers the start time
  STEP_NAME="$1"; STEP_T0="$(now_ns)"
  echo "--- install-tools: $STEP_NAME"
}
step_done() { # step_done MESSAGE
  echo "--- install-tools: $STEP_NAME: $1 ($(elapsed "$STEP_T0"))"
}

APT_UPDATED=0
apt_install() {
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "install-tools: apt-get not available; install $* by hand" >&2
    return 1
  fi
  if [ "$APT_UPDATED" -eq 0 ]; then
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
    APT_UPDATED=1
  fi
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$@"
}

# cargo install for tools that run for seconds, not for the simulation: unoptimised, without
# debug info. Trunk waits on cargo and wasm-bindgen; wasm-bindgen takes 1.6 s instead of 0.5 s
# on the page's wasm, same output. Installs: trunk 167 s instead of 371 s, wasm-bindgen-cli
# 46 s instead of 121 s (BENCHMARKS.md, "Installing the tools").
debug_install() {
  CARGO_PROFILE_DEV_DEBUG=0 CARGO_PROFILE_DEV_INCREMENTAL=false cargo install --debug "$@"
}

# --- Rust itself is part of the machine image; only check it.
if ! command -v cargo >/dev/null 2>&1; then
  echo "install-tools: cargo not found (install Rust via rustup first)" >&2
  exit 1
fi

# --- wasm32 target
step "rustup target wasm32-unknown-unknown"
if rustup target list --installed 2>/dev/null | grep -qx 'wasm32-unknown-unknown'; then
  step_done "present"
else
  rustup target add wasm32-unknown-unknown
  step_done "installed"
fi

# --- the web app's wasm, in the background while the tools below compile (the 2 cores are
# otherwise half idle in each build's serial phases: the final link, trunk's own crate)
PREBUILD_PID=""
PREBUILD_LOG="$ROOT/target/prebuild-web.log"
if [ "$WANT_PREBUILD" -eq 1 ]; then
  mkdir -p "$ROOT/target"
  PREBUILD_T0="$(now_ns)"
  bash scripts/prebuild-web.sh >"$PREBUILD_LOG" 2>&1 &
  PREBUILD_PID=$!
  # If an install below fails, do not leave the build running behind this script.
  trap '[ -n "$PREBUILD_PID" ] && pkill -P "$PREBUILD_PID" 2>/dev/null; [ -n "$PREBUILD_PID" ] && kill "$PREBUILD_PID" 2>/dev/null; true' EXIT
  echo "--- install-tools: building the web app's wasm meanwhile (pid $PREBUILD_PID, log $PREBUILD_LOG)"
fi

# --- trunk
step "trunk $TRUNK_VERSION"
if command -v trunk >/dev/null 2>&1 && [ "$(trunk --version 2>/dev/null | awk '{print $2}')" = "$TRUNK_VERSION" ]; then
  step_done "present"
else
  # No default features: they are the TLS stack (rustls) and the update check, which an
  # offline `trunk build`/`trunk serve` on 127.0.0.1 never uses.
  debug_install --locked --no-default-features "trunk@$TRUNK_VERSION"
  got="$(trunk --version 2>/dev/null || true)"
  if [ "$got" != "trunk $TRUNK_VERSION" ]; then
    echo "install-tools: after installing, \`trunk --version\` says '$got' ($(command -v trunk)); is another trunk earlier on PATH?" >&2
    exit 1
  fi
  step_done "installed ($got)"
fi

# --- wasm-bindgen-cli (also provides wasm-bindgen-test-runner)
step "wasm-bindgen-cli $WASM_BINDGEN_VERSION"
if command -v wasm-bindgen >/dev/null 2>&1 \
  && [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" = "$WASM_BINDGEN_VERSION" ] \
  && command -v wasm-bindgen-test-runner >/dev/null 2>&1; then
  step_done "present"
else
  # No --locked: the crate's lock file names a version the registry lacks (TOOLCHAIN.md).
  # No default features: they are ureq's TLS stack (aws-lc-rs, a C build), used only to
  # download a browser driver, which the tests never ask it to.
  debug_install --no-default-features "wasm-bindgen-cli@$WASM_BINDGEN_VERSION"
  got="$(wasm-bindgen --version 2>/dev/null || true)"
  if [ "$got" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
    echo "install-tools: after installing, \`wasm-bindgen --version\` says '$got' ($(command -v wasm-bindgen)); is another one earlier on PATH?" >&2
    exit 1
  fi
  step_done "installed ($got)"
fi

# --- a C compiler (Debian package gcc): tests/c_reference.rs compiles benches/c/kite.c, the
# C reference of the model, and scripts/bench-c.sh times it against `kiteloop run`
step "gcc"
if command -v cc >/dev/null 2>&1 && command -v gcc >/dev/null 2>&1; then
  step_done "present ($(gcc --version 2>/dev/null | head -1))"
else
  apt_install gcc libc6-dev
  step_done "installed ($(gcc --version 2>/dev/null | head -1))"
fi

# --- GNU parallel (Debian package): tests/matrix_cli.rs runs the matrix's shards through it,
# as docs/SHARDS.md shows for many machines
step "parallel"
if command -v parallel >/dev/null 2>&1; then
  step_done "present ($(parallel --version 2>/dev/null | head -1))"
else
  apt_install parallel
  step_done "installed ($(parallel --version 2>/dev/null | head -1))"
fi

if [ "$WANT_BROWSER" -eq 1 ]; then
  # --- Chromium (Debian package; never a Playwright-downloaded browser)
  step "chromium"
  if [ -x /usr/bin/chromium ]; then
    step_done "present ($(/usr/bin/chromium --version 2>/dev/null | head -1))"
  else
    apt_install chromium
    step_done "installed ($(/usr/bin/chromium --version 2>/dev/null | head -1))"
  fi

  # --- Node.js for the e2e runner
  step "node"
  if command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1; then
    step_done "present ($(node --version))"
  else
    apt_install nodejs npm
    step_done "installed ($(node --version))"
  fi
  NODE_MAJOR="$(node -p 'process.versions.node.split(".")[0]')"
  if [ "$NODE_MAJOR" -lt 20 ]; then
    echo "install-tools: node $(node --version) is too old for playwright-core (needs >= 20)" >&2
    exit 1
  fi

  # --- e2e npm packages, exactly as in e2e/package-lock.json
  # Every package the lock file pins (playwright-core, actionlint) at its pinned version.
  step "npm ci (e2e/)"
  npm_state() { # npm_state wanted|present -> "name@version ..." of the lock file's packages
    node -e '
      const lock = require("./e2e/package-lock.json").packages;
      const names = Object.keys(lock).filter((k) => k.startsWith("node_modules/"));
      console.log(names.map((k) => {
        let v = lock[k].version;
        if (process.argv[1] === "present") {
          try { v = require("./e2e/" + k + "/package.json").version; } catch { v = "missing"; }
        }
        return k.slice("node_modules/".length) + "@" + v;
      }).join(" "));' "$1"
  }
  want_npm="$(npm_state wanted)"
  if [ "$want_npm" = "$(npm_state present)" ]; then
    step_done "present ($want_npm)"
  else
    (cd e2e && npm ci --no-audit --no-fund)
    step_done "installed ($want_npm)"
  fi
fi

if [ "$WANT_WASM_OPT" -eq 1 ]; then
  # --- wasm-opt from the binaryen npm package (Debian's binaryen 108 is too old)
  step "wasm-opt (binaryen $BINARYEN_VERSION, npm, in .tools/)"
  WASM_OPT="$ROOT/.tools/binaryen/node_modules/.bin/wasm-opt"
  if [ -x "$WASM_OPT" ] && "$WASM_OPT" --version 2>/dev/null | grep -q "version ${BINARYEN_VERSION%%.*}"; then
    step_done "present"
  else
    mkdir -p "$ROOT/.tools/binaryen"
    npm install --prefix "$ROOT/.tools/binaryen" --no-save --no-audit --no-fund "binaryen@$BINARYEN_VERSION"
    step_done "installed ($("$WASM_OPT" --version))"
  fi
fi

if [ -n "$PREBUILD_PID" ]; then
  # A failed build is not the tools' failure: Trunk builds again and reports the error.
  STEP_NAME="web app's wasm (scripts/prebuild-web.sh)"; STEP_T0="$PREBUILD_T0"
  if wait "$PREBUILD_PID"; then
    PREBUILD_PID=""
    step_done "built"
  else
    PREBUILD_PID=""
    step_done "FAILED, Trunk will build it again; last lines of $PREBUILD_LOG:"
    tail -n 20 "$PREBUILD_LOG" >&2
  fi
fi
