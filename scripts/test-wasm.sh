#!/usr/bin/env bash
# The WebAssembly tests (`npm run test:wasm`; scripts/test.sh calls it from `npm test`):
#   1. the npm package is built (scripts/build-wasm.sh, quick when nothing changed);
#   2. `wasm-pack test --headless --chrome crate`: crate/tests/wasm.rs over the whole
#      JS-facing API in headless Chromium (the other test files are native only);
#   3. tests/wasm/*.test.mjs with node's test runner: the API through the JS glue in Node,
#      the TypeScript declarations, hostile input (Node and Chromium), baked patterns
#      (Node) and buildPattern's worker (Chromium),
#      native-vs-Node-vs-Chromium determinism, and installing
#      the packed package into a fresh project (Node and Chromium), the links and pictures
#      of the README inside it, and the README's JavaScript quick start in Chromium;
#   4. tests/package/: the packed package (`kiretsu` and `kiretsu/core`) built by webpack,
#      Vite (build and dev), esbuild and Rollup, each page in Chromium; Node ES-module and
#      CommonJS scripts; tsc --strict with moduleResolution bundler and node16 (about 30 s).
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

echo "test-wasm: wasm-pack test --headless --chrome (crate/tests/wasm.rs in Chromium)"
# The native-only test files are cfg'd out on wasm32; wasm-pack finds /usr/bin/chromedriver
# itself and reads crate/webdriver.json for Chromium's flags.
CARGO_TARGET_DIR="$root/target/wasm" wasm-pack test --headless --chrome crate

echo "test-wasm: tests/wasm/*.test.mjs"
node --test --test-concurrency=1 tests/wasm/

echo "test-wasm: tests/package/ (the package in each bundler, Node and tsc)"
node --test --test-concurrency=1 tests/package/
