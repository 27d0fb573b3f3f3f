#!/usr/bin/env bash
# The WebAssembly tests (`npm run test:wasm`; scripts/test.sh calls it from `npm test`):
#   1. the npm package is built (scripts/build-wasm.sh, quick when nothing changed);
#   2. crate/tests/wasm.rs over the whole JS-facing API in headless Chromium — what
#      `wasm-pack test --headless --chrome crate` runs, limited to that one test target
#      (wasm-pack would also build the native-only tests for wasm32);
#   3. tests/wasm/*.test.mjs with node's test runner: the API through the JS glue in Node,
#      the TypeScript declarations, native-vs-Node-vs-Chromium determinism, and installing
#      the packed package into a fresh project (Node and Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
export PATH="$root/node_modules/.bin:$HOME/.cargo/bin:$PATH"

for tool in chromium chromedriver; do
  if ! command -v "$tool" >/dev/null; then
    echo "test-wasm: $tool is missing (scripts/setup.sh installs it)" >&2
    exit 1
  fi
done

bash scripts/build-wasm.sh

echo "test-wasm: crate/tests/wasm.rs in headless Chromium"
(
  cd crate # wasm-bindgen-test-runner reads crate/webdriver.json from here
  CARGO_TARGET_DIR="$root/target/wasm" \
  CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
  CHROMEDRIVER="$(command -v chromedriver)" \
    cargo test --target wasm32-unknown-unknown --test wasm
)

echo "test-wasm: tests/wasm/*.test.mjs"
node --test --test-concurrency=1 tests/wasm/
