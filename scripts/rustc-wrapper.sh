#!/bin/sh
# Cargo's rustc wrapper (.cargo/config.toml, build.rustc-wrapper): cargo runs
# `rustc-wrapper.sh RUSTC ARGS...` for every compilation. It adds WebAssembly SIMD
# (-C target-feature=+simd128) to the page's wasm only: the wasm32 builds of the `web-simd`
# profile (index.html builds kiteloop-web with it). Everything else is compiled as cargo asked.
#
# Why only there: egui's text stack (vello_cpu over fearless_simd) otherwise compiles its
# scalar fallback of every vector operation, and SIMD makes the page's wasm a quarter smaller
# raw, an eighth gzipped; the simulation worker (release profile) ran the paper case about
# 5 % slower with SIMD under V8, so it keeps plain wasm (BENCHMARKS.md, "First load").
# Cargo profiles cannot carry rustflags on stable Rust, and target rustflags would reach both.
#
# Cargo does not see flags added here in its fingerprints, and crates built with and without
# them do not link together (fearless_simd's `Level` differs): the profile's own name keeps
# such artifacts apart. After changing the flags here, delete
# target/wasm32-unknown-unknown/web-simd (or rename the profile).
rustc="$1"
shift
case " $* " in
  *" --target wasm32-unknown-unknown "*)
    case " $* " in
      *"/wasm32-unknown-unknown/web-simd/"*) exec "$rustc" "$@" -C target-feature=+simd128 ;;
    esac ;;
esac
exec "$rustc" "$@"
