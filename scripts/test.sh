#!/usr/bin/env bash
# `npm test`: every test the project has, cheapest first; stops at the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"

step() { printf '\n== %s\n' "$*"; }

step "rustfmt"
cargo fmt --all -- --check
step "clippy (native and wasm32), warnings denied"
cargo clippy --workspace --all-targets -- -D warnings
CARGO_TARGET_DIR=target/wasm cargo clippy -p kiretsu --lib --target wasm32-unknown-unknown -- -D warnings
step "clippy without the renderer (the core: --no-default-features), native and wasm32"
cargo clippy -p kiretsu --all-targets --no-default-features -- -D warnings
CARGO_TARGET_DIR=target/wasm cargo clippy -p kiretsu --lib --target wasm32-unknown-unknown --no-default-features -- -D warnings
step "the fuzz targets compile (crate/fuzz, a workspace of its own; scripts/fuzz.sh runs them)"
(cd crate/fuzz && cargo check --quiet --bins)
step "rustdoc, warnings denied"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
step "no fused multiply-add in the engine (cross-platform determinism)"
if grep -rn "mul_add" crate/src; then
  echo "mul_add breaks bit-identical results between native and wasm" >&2
  exit 1
fi
step "cargo test (unit, integration, property, CLI, golden images, doctests)"
cargo test --workspace
step "cargo test without the renderer (the core: --no-default-features)"
cargo test -p kiretsu --no-default-features
step "sampler statistics at full size (release): the darts sampler against Bridson's"
KIRETSU_STATS_HEAVY=1 cargo test --release -p kiretsu --test sampler_stats
step "JavaScript peer (web/bench/peer)"
node --test web/bench/peer/
step "WebAssembly: package build, browser tests, determinism, package consumption"
bash scripts/test-wasm.sh
step "Playground end to end in headless Chromium"
node --test --test-concurrency=1 tests/e2e/
