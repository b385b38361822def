#!/usr/bin/env bash
# Issue 31's levers side by side in one run: the CLI built at each lever's commit (cumulative,
# in order), then scripts/bench-c.sh times them all against the C reference in paired rounds
# (median of 9 of the whole process, the paper case). BENCHMARKS.md, "The core against C".
#
#   scripts/bench-levers.sh            # builds what is not cached in target/levers/, then times
#
# Each commit is checked out into a temporary git worktree and built with `cargo build
# --release --no-default-features` (target dir target/levers/build, shared by the builds);
# the binary is cached as target/levers/<commit>.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="$HOME/.cargo/bin:$PATH"
ROOT="$PWD"
CACHE="${CARGO_TARGET_DIR:-$ROOT/target}/levers"
mkdir -p "$CACHE"
# label=commit, in the order the levers went in.
LEVERS=(
  before=1c16c67
  no-int-division=a44f5da
  towing-buffers=7ff7546
  inline-eval=cd6fe5d
  inline-fastmath=6d70c7f
  stage-trig=ccc9b54
  stage-ln=e4a74e5
  libm-pow=4f3512a
)
args=()
for lever in "${LEVERS[@]}"; do
  name="${lever%%=*}" commit="${lever#*=}"
  bin="$CACHE/$commit"
  if [ ! -x "$bin" ]; then
    tree="$(mktemp -d)"
    git worktree add --detach -q "$tree/src" "$commit"
    (cd "$tree/src" && CARGO_TARGET_DIR="$CACHE/build" cargo build --release \
      --no-default-features --bin kiteloop 2>&1 | tail -1)
    cp "$CACHE/build/release/kiteloop" "$bin"
    git worktree remove --force "$tree/src"
    rm -rf "$tree"
  fi
  args+=("$name=$bin")
done
bash scripts/bench-c.sh "${args[@]}"
