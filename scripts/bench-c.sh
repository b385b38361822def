#!/usr/bin/env bash
# The core against the straightforward C program of the same model (benches/c/kite.c, gcc
# -O2), issue 31's first row: the paper case (centred down-loop, 1000 s, 10⁶ RK4 steps), whole
# process, paired runs (each round runs every program once, in turn, one after the other),
# the median of 9 (BENCH_RUNS). Prints each program's median wall time and its ratio to the C
# program's, and the same for the CPU time (user + sys, which a loaded machine inflates less).
#
#   scripts/bench-c.sh                        # target/release/kiteloop against the C program
#   scripts/bench-c.sh old=/tmp/kl-main new=target/release/kiteloop   # several builds, paired
#
# Needs target/release/kiteloop (built here: cargo build --release --no-default-features) and
# gcc. Called by scripts/bench.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="$HOME/.cargo/bin:$PATH"
RUNS="${BENCH_RUNS:-9}"
OUT="${CARGO_TARGET_DIR:-target}/bench-c"
mkdir -p "$OUT"
gcc -O2 -o "$OUT/kite" benches/c/kite.c -lm
if [ "$#" -eq 0 ]; then
  cargo build --release --no-default-features --bin kiteloop 2>/dev/null
  set -- "kiteloop=${CARGO_TARGET_DIR:-target}/release/kiteloop"
fi
names=(C)
cmds=("$OUT/kite down 0 1000 200")
for arg in "$@"; do
  names+=("${arg%%=*}")
  cmds+=("${arg#*=} run")
done
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "paper case (centred down-loop, 1000 s at 1 ms), whole process, $RUNS paired rounds"
# The C program and the core must agree before their times mean anything.
"$OUT/kite" down 0 1000 200 | grep '^  mean'
TIMEFORMAT='%3R %3U %3S'
declare -A wall cpu
for _ in $(seq "$RUNS"); do
  for i in "${!cmds[@]}"; do
    # shellcheck disable=SC2086 # the command's words
    read -r w u s < <({ time ${cmds[$i]} >/dev/null 2>&1; } 2>&1)
    wall[$i]+="$w "
    cpu[$i]+="$(echo "$u + $s" | bc -l) "
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
c_wall=$(echo "${wall[0]}" | median)
c_cpu=$(echo "${cpu[0]}" | median)
for i in "${!cmds[@]}"; do
  mw=$(echo "${wall[$i]}" | median)
  mc=$(echo "${cpu[$i]}" | median)
  printf '%-16s wall %6.3f s, ratio to C %.3f (%s)  cpu %6.3f s, ratio to C %.3f\n' \
    "${names[$i]}" "$mw" "$(echo "$mw / $c_wall" | bc -l)" "$(echo "${wall[$i]}" | xargs)" \
    "$mc" "$(echo "$mc / $c_cpu" | bc -l)"
done
echo "after: load $(cut -d' ' -f1-3 /proc/loadavg)"
