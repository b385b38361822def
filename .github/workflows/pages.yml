# Builds the web app with the project's own install script and publishes dist/ to GitHub Pages:
# https://<owner>.github.io/<repo>/ (dist/ uses relative URLs, so the sub-path just works).
# Enable once in the repository: Settings → Pages → Source: "GitHub Actions".
# Linted by scripts/test.sh (stage workflow-lint: actionlint, then the JSON schema).
name: pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

# One deployment at a time; a newer push waits instead of cancelling a running deploy.
concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    # Fresh runner: trunk + wasm-bindgen-cli compile in ~4 min on 2 cores while the wasm
    # builds (--prebuild-web); wasm-opt -Oz of the page's wasm took over 12 min on a loaded
    # 2-core machine (see scripts/trunk-post-build.mjs). The cache below skips the tools later.
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-node@v4
        with:
          node-version: 20

      - name: Rust 1.95 (the project's rust-version)
        run: |
          rustup toolchain install 1.95 --profile minimal --target wasm32-unknown-unknown
          rustup default 1.95

      - name: Cache the tools and the cargo registry
        uses: actions/cache@v4
        with:
          path: |
            ~/.cargo/bin/trunk
            ~/.cargo/bin/wasm-bindgen
            ~/.cargo/bin/wasm-bindgen-test-runner
            ~/.cargo/registry/index
            ~/.cargo/registry/cache
            .tools
          key: pages-tools-${{ runner.os }}-${{ hashFiles('scripts/install-tools.sh', 'Cargo.lock') }}

      - name: Install tools (wasm32 target, trunk, wasm-bindgen-cli, wasm-opt), build the wasm meanwhile
        run: bash scripts/install-tools.sh --wasm-opt --prebuild-web

      - name: Build dist/ (release, wasm-opt -Oz, service worker, CSP hashes)
        env:
          TRUNK_OFFLINE: "true"
          KITELOOP_WASM_OPT: "1"
        run: |
          trunk build --release
          ls -l dist/

      - uses: actions/configure-pages@v5

      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-latest
    timeout-minutes: 10
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - name: Deploy to GitHub Pages
        id: deployment
        uses: actions/deploy-pages@v4
