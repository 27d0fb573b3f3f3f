#!/usr/bin/env bash
# Installs every tool kiretsu's build and tests need, idempotently: a second run on a
# machine that has them takes well under a second and changes nothing.
#   scripts/setup.sh            Rust tools, wasm tools, Chromium, npm packages
#   scripts/setup.sh --rust     only what the native Rust checks need
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_BINDGEN_VERSION=0.2.130   # must equal the wasm-bindgen crate pinned in crate/Cargo.toml
WASM_PACK_VERSION=0.15.1

log() { printf 'setup: %s\n' "$*" >&2; }
export PATH="$HOME/.cargo/bin:$PATH"

have_rust_component() { rustup component list --installed 2>/dev/null | grep -q "^$1"; }
for c in rustfmt clippy; do
  have_rust_component "$c" || { log "rustup component add $c"; rustup component add "$c"; }
done
[ "${1:-}" = "--rust" ] && exit 0

rustup target list --installed | grep -qx wasm32-unknown-unknown \
  || { log "rustup target add wasm32-unknown-unknown"; rustup target add wasm32-unknown-unknown; }

# wasm-pack only uses a wasm-bindgen CLI from PATH whose version equals Cargo.lock's
# crate exactly; otherwise it downloads one, which this network refuses.
if ! wasm-bindgen --version 2>/dev/null | grep -q " $WASM_BINDGEN_VERSION\$"; then
  log "cargo install wasm-bindgen-cli $WASM_BINDGEN_VERSION (5-8 minutes)"
  # Not --locked: the registry mirror lacks one of its locked dependencies.
  cargo install wasm-bindgen-cli --version "=$WASM_BINDGEN_VERSION" --force
fi
if ! command -v wasm-pack >/dev/null; then
  log "cargo install wasm-pack (5-8 minutes)"
  cargo install wasm-pack --version "=$WASM_PACK_VERSION" --locked
fi

# Chromium for the browser tests, and a Japanese font so the playground's title (亀裂)
# renders in its screenshots instead of as boxes.
apt_wanted=()
{ [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; } || apt_wanted+=(chromium chromium-driver)
dpkg -s fonts-ipafont-gothic >/dev/null 2>&1 || apt_wanted+=(fonts-ipafont-gothic)
if [ ${#apt_wanted[@]} -gt 0 ]; then
  log "apt-get install ${apt_wanted[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${apt_wanted[@]}" >/dev/null
fi

# npm packages (vite, playwright-core, binaryen, ...) from package-lock.json.
if [ -f package-lock.json ] && ! [ node_modules/.package-lock.json -nt package-lock.json ]; then
  log "npm ci"
  npm ci --no-audit --no-fund --loglevel=error
fi
