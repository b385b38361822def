#!/usr/bin/env bash
# Reproduces the figures in BENCHMARKS.md: native criterion benches, the same benches
# compiled to wasm32 under Node.js, peak memory of `kiteloop run` vs duration, and the paper
# case against the straightforward C program of the same model (scripts/bench-c.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="$HOME/.cargo/bin:$PATH"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "=== native (cargo bench --bench sim)"
cargo bench --no-default-features --bench sim 2>&1 | grep -E "^[a-z_/0-9]+|time:" | grep -v "^Benchmarking"
echo "=== native, per call of each physics function (cargo bench --bench functions)"
cargo bench --no-default-features --bench functions 2>&1 | grep -E "^[a-z_/0-9]+|time:" | grep -v "^Benchmarking"
echo "=== wasm32 under Node.js $(node --version) (cargo bench --target wasm32-unknown-unknown --bench wasm)"
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner NO_COLOR=1 \
  cargo bench --target wasm32-unknown-unknown --no-default-features --bench wasm 2>&1 |
  sed 's/\x1b\[[0-9;]*m//g' | grep -E "time:|^wasm"
echo "=== peak memory of kiteloop run (no --csv) vs duration"
cargo build --release --no-default-features --bin kiteloop 2>/dev/null
for d in 100 1000 10000; do
  /usr/bin/time -f "duration $d s: peak RSS %M KB, %e s wall" \
    target/release/kiteloop run --set sim.duration_s=$d --set sim.discard_s=50 >/dev/null
done
echo "=== the paper case against the C reference (scripts/bench-c.sh)"
bash scripts/bench-c.sh
echo "=== paper study (8 runs × 1000 s, 2 threads)"
/usr/bin/time -f "kiteloop study paper: %e s wall" target/release/kiteloop study paper >/dev/null
