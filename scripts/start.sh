#!/usr/bin/env bash
# `npm start`: installs what is missing, builds the wasm package, then serves the
# playground (web/) with Vite and prints its localhost URL.
#   scripts/start.sh [vite options]     e.g. --port 8080, --host 0.0.0.0
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh

if node -e 'process.exit(require("./package.json").scripts?.build ? 0 : 1)'; then
  npm run build
elif [[ -f pkg/kiretsu.js ]]; then
  echo "start: package.json has no build script; using the pkg/ that is there" >&2
else
  echo "start: pkg/ is missing and package.json has no build script to make it" >&2
  exit 1
fi

exec node_modules/.bin/vite web "$@"
