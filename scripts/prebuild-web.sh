#!/usr/bin/env bash
# Builds the web app's two wasm binaries with exactly the cargo arguments Trunk 0.21 passes
# (trunk's src/pipelines/rust/mod.rs: `cargo build --target=wasm32-unknown-unknown
# --manifest-path … --profile P | --release --bin B`), so that a later `trunk build --release`
# or `trunk serve --release` finds them fresh and only runs wasm-bindgen and the hooks.
#
# Why: on a fresh machine the first page needs the tool installs (trunk, wasm-bindgen-cli) and
# this build; scripts/serve.sh and the CI's tools stage run this in the background while the
# tools compile, which fills the 2 cores during the installs' and the link's serial phases.
#
#   scripts/prebuild-web.sh            # both binaries, in the order Trunk needs them
#
# Keep the profiles in step with index.html (data-cargo-profile-release on the page's link).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
case ":$PATH:" in
  *":$HOME/.cargo/bin:"*) ;;
  *) export PATH="$HOME/.cargo/bin:$PATH" ;;
esac

PAGE_PROFILE="$(sed -n 's/.*data-bin="kiteloop-web" data-cargo-profile-release="\([^"]*\)".*/\1/p' index.html)"
if [ -z "$PAGE_PROFILE" ]; then
  echo "prebuild-web: index.html has no data-cargo-profile-release on kiteloop-web's link" >&2
  exit 1
fi
t0="$(date +%s)"
cargo build --target=wasm32-unknown-unknown --manifest-path Cargo.toml --release --bin kiteloop-worker
cargo build --target=wasm32-unknown-unknown --manifest-path Cargo.toml --profile "$PAGE_PROFILE" --bin kiteloop-web
echo "prebuild-web: both wasm binaries built in $(( $(date +%s) - t0 )) s"
