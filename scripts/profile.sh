#!/usr/bin/env bash
# A native profile of the paper case (centred down-loop, 1000 s): `perf record` of
# `kiteloop run` (release) and of the C reference (benches/c/kite.c, gcc -O2), then each one's
# top functions by self time (BENCHMARKS.md, "The core against C"). Needs perf (Debian's
# linux-perf) and gcc.
#
#   scripts/profile.sh                   # target/release/kiteloop
#   scripts/profile.sh path/to/kiteloop
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="$HOME/.cargo/bin:$PATH"
OUT="${CARGO_TARGET_DIR:-target}/profile"
mkdir -p "$OUT"
CLI="${1:-}"
if [ -z "$CLI" ]; then
  cargo build --release --no-default-features --bin kiteloop 2>/dev/null
  CLI="${CARGO_TARGET_DIR:-target}/release/kiteloop"
fi
gcc -O2 -o "$OUT/kite" benches/c/kite.c -lm
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
for what in "kiteloop:$CLI run" "C:$OUT/kite down"; do
  name="${what%%:*}"
  # shellcheck disable=SC2086 # the command's words
  perf record -F 10000 -g -o "$OUT/$name.data" ${what#*:} >/dev/null 2>"$OUT/$name.log"
  echo "=== $name: $(grep -o '([0-9]* samples)' "$OUT/$name.log"), self time"
  perf report -i "$OUT/$name.data" --no-children --stdio --sort symbol 2>/dev/null |
    grep -E '^ +[0-9.]+%' | head -8 | sed 's/ *- *- *$//'
done
