#!/usr/bin/env bash
# The figure-size grid (9 × 5 points × both directions, 30 s runs) in the CLI and in the
# page, one after the other in one run, for BENCHMARKS.md ("Sweeps and the Explore tab"):
# the CLI's whole process with 2 threads, then the page's own sweep clock (its default pool,
# one worker per core) in headless Chromium, started three ways (e2e/measure.mjs): by its link
# as the page opens (cold: the page still loading, its workers starting with the sweep); again
# on the same workers (warm); and on a loaded page from the Explore tab's preset (loaded).
# Each with when a worker was ready, its first result and its computing time (the runs' own
# clocks summed, per worker).
#
#   scripts/bench-sweep.sh                    # 3 CLI runs, then 3 page runs
#   KITELOOP_DIST=other/dist scripts/bench-sweep.sh
#
# Needs target/release/kiteloop (`cargo build --release --no-default-features --bin
# kiteloop`; KITELOOP_CLI for another) and a release build of the page in dist/ (`trunk build
# --release`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
CLI="${KITELOOP_CLI:-target/release/kiteloop}"
RUNS="${BENCH_RUNS:-3}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $(uptime | sed 's/.*load/load/')"
TIMEFORMAT='cli: %R s'
for _ in $(seq "$RUNS"); do
  time "$CLI" sweep --vary path.width_deg=20:60:9 --vary path.height_deg=5:25:5 \
    --set sim.duration_s=30 --set sim.discard_s=10 --threads 2 > /dev/null
done
for _ in $(seq "$RUNS"); do
  MEASURE=explore node e2e/measure.mjs | node -e '
    let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => {
      const r = JSON.parse(s.slice(s.indexOf("{")));
      for (const w of r.sweeps) {
        const busy = w.compute_s / Math.max(1, w.timing_workers);
        console.log(`page ${w.which.padEnd(6)}: ${w.sweep_wall_s.toFixed(2)} s (${w.rows} rows, ${w.state}; ` +
          `a worker ready ${(w.workers_ready_s ?? NaN).toFixed(2)} s, first result ${w.first_result_s.toFixed(2)} s, computing ${busy.toFixed(2)} s per worker)`);
      }
    });'
done
echo "after: $(uptime | sed 's/.*load/load/')"
