#!/usr/bin/env bash
# Issue 7's long checks, kept out of `npm test` (they take minutes, not seconds):
#
#   scripts/fuzz.sh run [TARGET...] [--time SECONDS]   fuzz (default: every target, 600 s each)
#   scripts/fuzz.sh check                               replay the corpora once, no fuzzing
#   scripts/fuzz.sh scale                               the 1M-cell object (release example)
#
# Targets (crate/fuzz/fuzz_targets/): `scenario_json` (bytes → scenario → run → state; the
# corpus is seeded with the project's scenarios, outlines with holes among them),
# `actions` (random outline + random calls, NaN and ∞ included), `trace_alpha` (bytes →
# image → traced rings → fracture object) and `pattern_bytes` (bytes, or a valid baked
# pattern changed, → Pattern::from_bytes → strike and steps). One process on one core
# (-jobs=1 -workers=1): the machine is shared. Debug assertions and overflow checks are on
# (-a). Corpora, crash artifacts and logs stay in crate/fuzz/{corpus,artifacts,target/logs}
# (gitignored);
# every crash found becomes a named test in crate/tests/regressions.rs.
# Watch `cov:` in the log: when it stops growing for several minutes, the run has
# reached its plateau.
set -euo pipefail
cd "$(dirname "$0")/../crate"
export PATH="$HOME/.cargo/bin:$PATH"

command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal

TARGETS=(scenario_json actions trace_alpha pattern_bytes)
cmd="${1:-run}"
[ $# -gt 0 ] && shift

flags_for() {
  case "$1" in
    scenario_json) echo "-dict=fuzz/scenario_json.dict -max_len=2048" ;;
    actions) echo "-max_len=4096 -len_control=20" ;;
    trace_alpha) echo "-max_len=20000" ;;
    pattern_bytes) echo "-max_len=8192" ;;
  esac
}

case "$cmd" in
  run)
    secs=600
    chosen=()
    while [ $# -gt 0 ]; do
      case "$1" in
        --time) secs="$2"; shift 2 ;;
        *) chosen+=("$1"); shift ;;
      esac
    done
    [ ${#chosen[@]} -eq 0 ] && chosen=("${TARGETS[@]}")
    for t in "${chosen[@]}"; do
      mkdir -p "fuzz/corpus/$t" fuzz/target/logs
      # Seed the scenario corpus with the project's own scenarios.
      if [ "$t" = scenario_json ]; then
        for f in ../tests/scenarios/*.json ../tests/determinism/*.json; do
          [ -f "$f" ] && cp -n "$f" "fuzz/corpus/$t/seed_$(basename "$f")"
        done
      fi
      # The pattern corpus starts from the valid pattern unchanged (mode byte 1, no edits).
      if [ "$t" = pattern_bytes ]; then
        printf '\001' > "fuzz/corpus/$t/seed_valid"
      fi
      echo "fuzz: $t for ${secs}s (log: crate/fuzz/target/logs/$t.log)" >&2
      # The timeout is generous: with -a, spade's own debug checks run too, and its
      # bulk-load hull check is quadratic — a corpus input with a few thousand sites took
      # over 10 s under ASan on the loaded machine (a slow check, not a hang of ours).
      # shellcheck disable=SC2046
      cargo +nightly fuzz run -a "$t" "fuzz/corpus/$t" -- \
        -jobs=1 -workers=1 -max_total_time="$secs" -timeout=60 -rss_limit_mb=2048 \
        -print_final_stats=1 $(flags_for "$t") 2>&1 | tee "fuzz/target/logs/$t.log" | grep -E '^#[0-9]+.*(pulse|DONE)|ERROR|panicked' || true
      # With -jobs the fuzzer's own output goes to fuzz-0.log in the working directory.
      [ -f fuzz-0.log ] && cat fuzz-0.log >> "fuzz/target/logs/$t.log" && rm -f fuzz-0.log
      if grep -qE 'ERROR: libFuzzer|panicked at|SUMMARY:' "fuzz/target/logs/$t.log"; then
        echo "fuzz: $t found a crash, see crate/fuzz/artifacts/$t/" >&2
        exit 1
      fi
    done
    ;;
  check)
    for t in "${TARGETS[@]}"; do
      mkdir -p "fuzz/corpus/$t"
      cargo +nightly fuzz run -a "$t" "fuzz/corpus/$t" -- -runs=0 -timeout=60
    done
    ;;
  scale)
    cargo run --release --example scale
    ;;
  *)
    echo "usage: scripts/fuzz.sh run [TARGET...] [--time SECONDS] | check | scale" >&2
    exit 2
    ;;
esac
