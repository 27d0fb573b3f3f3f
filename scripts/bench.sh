#!/usr/bin/env bash
# `npm run bench`: kiretsu native, kiretsu wasm (headless Chromium) and the JavaScript peer
# (web/bench/peer/, in the same Chromium) doing the same job stage by stage at 1k…256k
# cells; writes docs/bench/results.json, results.md and scaling.svg.
#   scripts/bench.sh [--sizes 1000,4000] [--repeat 9] [--large-repeat 5] [--out DIR]
# Takes 8–10 minutes on a busy 2-core machine. Fails (exit 1, the old
# results kept) when the contenders' counts disagree — see web/bench/report.mjs.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

sizes=1000,4000,16000,64000,256000
repeat=9
large_repeat=5
out=docs/bench
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sizes) sizes=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --large-repeat) large_repeat=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: scripts/bench.sh [--sizes 1000,4000] [--repeat 9] [--large-repeat 5] [--out DIR]" >&2; exit 2 ;;
  esac
done

bash scripts/setup.sh
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
work=target/bench
mkdir -p "$work"

# (a) The native stages, built once and copied, so a build elsewhere in the tree during
# the run (cargo test also builds examples) cannot swap the binary under the bench.
echo "bench: building the native stages (release)" >&2
cargo build --release --quiet --example stages
cp target/release/examples/stages "$work/stages"

# (b) The wasm package; then, per size and repetition, the native stages (the binary
# above in --serve mode) and the browser page (kiretsu wasm, then the JS peer) take turns.
npm run --silent build >&2
node web/bench/run.mjs --native "$work/stages" --sizes "$sizes" --repeat "$repeat" \
  --large-repeat "$large_repeat" --out-native "$work/native.json" --out-browser "$work/browser.json"

# (c) Cross-checks, tables, plot.
node web/bench/report.mjs --native "$work/native.json" --browser "$work/browser.json" \
  --out "$out" --load-start "$load_start"
