#!/usr/bin/env bash
# `npm run build`: the npm package `kiretsu` in pkg/ — wasm-pack (release, --target web)
# with wasm-opt from the npm `binaryen` package, twice: the whole crate in pkg/ (`kiretsu`)
# and the crate without the renderer in pkg/core/ (`kiretsu/core`); each with its entry
# points for Node and for bundlers that do not copy the .wasm (scripts/package/entries.mjs);
# then a package.json fit to publish, the README and the files it shows and links to. The
# wasm builds are skipped when pkg/ is newer than every input; the package's files are
# written every time.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

# npm's binaryen first: Debian's wasm-opt (108) silently breaks release builds.
export PATH="$root/node_modules/.bin:$HOME/.cargo/bin:$PATH"
export CARGO_TARGET_DIR="$root/target/wasm"   # don't hold the native build's cargo lock

if [[ ! -x node_modules/.bin/wasm-opt || ! -x node_modules/.bin/esbuild ]]; then
  npm install --no-audit --no-fund >&2
fi
opt_version=$(wasm-opt --version)
case "$opt_version" in
  "wasm-opt version 1"[1-9][0-9]*) ;;
  *) echo "build-wasm: wasm-opt is $(command -v wasm-opt) ($opt_version), want npm binaryen ≥ 110" >&2; exit 1 ;;
esac

stamp=pkg/.build-stamp
build=yes
if [[ "${1:-}" != "--force" && -f $stamp && -f pkg/kiretsu_bg.wasm && -f pkg/core/kiretsu_bg.wasm ]]; then
  inputs=(crate/src crate/Cargo.toml Cargo.toml Cargo.lock .cargo scripts/build-wasm.sh scripts/wasm-guard.js scripts/package)
  # (kiretsu/rapier, in scripts/package/rapier/, is built below every time.)
  newer=$(find "${inputs[@]}" -path scripts/package/rapier -prune -o -newer "$stamp" -print -quit)
  if [[ -z $newer ]]; then build=no; fi
fi

# One build of the crate into DIR (cargo's extra arguments after it): wasm-pack, the glue
# made to guard freed objects, the entry points (scripts/package/entries.mjs) for the
# package subpath ENTRY.
build_into() {
  local dir=$1 entry=$2
  shift 2
  rm -rf "$dir/snippets"   # snippet folders are named by hash: drop stale ones
  wasm-pack build crate --release --target web --out-dir "../$dir" --out-name kiretsu --no-pack "$@"

  node - "$dir" <<'JS'
const fs = require('fs');
const dir = process.argv[2];
fs.rmSync(`${dir}/.gitignore`, { force: true });
// The raw wasm exports in InitOutput pass externrefs, typed `any` by wasm-bindgen; nobody
// calls them directly, and `unknown` keeps the package free of `any`.
for (const f of [`${dir}/kiretsu.d.ts`, `${dir}/kiretsu_bg.wasm.d.ts`]) {
  fs.writeFileSync(f, fs.readFileSync(f, 'utf8').replace(/(:\s*|=>\s*)any\b/g, '$1unknown'));
}
// Calls after free() throw an Error naming the class and member (scripts/wasm-guard.js),
// for every exported class. It relies on wasm-bindgen keeping the pointer in __wbg_ptr.
const glue = fs.readFileSync(`${dir}/kiretsu.js`, 'utf8');
const classes = [...glue.matchAll(/^export class (\w+) \{/gm)].map((m) => m[1]);
if (classes.length === 0 || !glue.includes('this.__wbg_ptr = 0;')) {
  throw new Error('build-wasm: the wasm-bindgen glue no longer looks as scripts/wasm-guard.js expects');
}
fs.writeFileSync(`${dir}/kiretsu.js`,
  glue + fs.readFileSync('scripts/wasm-guard.js', 'utf8') + classes.map((c) => `kiretsuGuard(${c});\n`).join(''));
JS
  node scripts/package/entries.mjs "$dir" "$entry"
  local raw gz
  raw=$(stat -c %s "$dir/kiretsu_bg.wasm")
  gz=$(gzip -9 -c "$dir/kiretsu_bg.wasm" | wc -c)
  echo "build-wasm: $dir/kiretsu_bg.wasm ($entry) $raw bytes, $gz gzipped ($opt_version)"
}

if [[ $build == yes ]]; then
  # The stamp takes the time the build starts, so a source edited during the build is
  # seen as newer next time.
  mkdir -p pkg/core
  started=$(mktemp pkg/.build-started.XXXXXX)
  trap 'rm -f "$started"' EXIT
  # `kiretsu`: everything, the renderer included. `kiretsu/core`: without the renderer
  # (no tiny-skia), for games that draw with their own.
  build_into pkg kiretsu
  build_into pkg/core kiretsu/core --no-default-features
  mv "$started" "$stamp"
else
  echo "build-wasm: pkg/kiretsu_bg.wasm and pkg/core/kiretsu_bg.wasm are up to date"
fi

# Every time (it is quick, and the README or its pictures may have changed): kiretsu/rapier,
# package.json, and the README with what it shows and links to.
node scripts/package/rapier/build.mjs
node --input-type=module - <<'JS'
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
const { shippedFiles } = await import(pathToFileURL(path.resolve('scripts/markdown-links.mjs')).href);

// Each build's files: `kiretsu` in the package's root, `kiretsu/core` in core/.
const build = ['kiretsu_bg.wasm', 'kiretsu.js', 'kiretsu.d.ts', 'kiretsu_bg.wasm.d.ts', 'snippets/',
  // scripts/package/entries.mjs
  'kiretsu-glue.js', 'kiretsu-load.js', 'kiretsu-node.js', 'kiretsu-node.cjs', 'kiretsu-node.d.ts', 'kiretsu-node.d.cts',
  'kiretsu-inline.js', 'kiretsu-inline.d.ts', 'kiretsu-wasm-base64.js',
  'kiretsu-glue.d.ts', 'kiretsu-build-pattern.js', 'kiretsu-worker.js'];
const own = [...build, ...build.map((f) => `core/${f}`),
  // scripts/package/rapier/build.mjs
  'kiretsu-rapier.js', 'kiretsu-rapier.d.ts', 'rapier/'];
const absent = own.filter((f) => !fs.existsSync(path.join('pkg', f)));
if (absent.length > 0) {
  console.error(`build-wasm: pkg/ lacks ${absent.join(', ')}: run \`npm run build -- --force\``);
  process.exit(1);
}
// The README is the package's page. The project has no public URL to point its pictures
// and links at, so the files they name ship inside the package at the same relative
// paths (and what linked pages name in turn); a link to anything else fails the build.
let shipped;
try {
  shipped = shippedFiles(process.cwd(), 'README.md', own);
} catch (e) {
  console.error(`build-wasm: ${e.message}`);
  process.exit(1);
}
const before = fs.existsSync('pkg/package.json') ? JSON.parse(fs.readFileSync('pkg/package.json', 'utf8')).files ?? [] : [];
for (const f of before.filter((f) => !own.includes(f))) fs.rmSync(path.join('pkg', f), { force: true });
for (const f of shipped) {
  fs.mkdirSync(path.dirname(path.join('pkg', f)), { recursive: true });
  fs.copyFileSync(f, path.join('pkg', f));
}

/** The export conditions of the build whose files are in `dir`, at the same subpath. */
function buildExports(dir) {
  return {
    [dir]: {
      node: {
        import: { types: `${dir}/kiretsu-node.d.ts`, default: `${dir}/kiretsu-node.js` },
        require: { types: `${dir}/kiretsu-node.d.cts`, default: `${dir}/kiretsu-node.cjs` },
      },
      types: `${dir}/kiretsu.d.ts`,
      default: `${dir}/kiretsu.js`,
    },
    [`${dir}/inline`]: { types: `${dir}/kiretsu-inline.d.ts`, default: `${dir}/kiretsu-inline.js` },
    [`${dir}/kiretsu_bg.wasm`]: `${dir}/kiretsu_bg.wasm`,
  };
}
const crate = fs.readFileSync('crate/Cargo.toml', 'utf8');
const version = /^version\s*=\s*"([^"]+)"/m.exec(crate)[1];
const pkg = {
  name: 'kiretsu',
  version,
  description: 'Progressive 2D fracture for web games: Voronoi patterns whose cracks grow frame by frame (Rust + WebAssembly)',
  license: 'MIT OR Apache-2.0',
  type: 'module',
  main: './kiretsu.js',
  module: './kiretsu.js',
  types: './kiretsu.d.ts',
  // Node (and Deno, Bun) read the .wasm from disk; browsers and bundlers fetch it from
  // next to kiretsu.js (webpack, Vite and Parcel copy it), or take it inlined (`inline`).
  // `kiretsu/core` is the same without the renderer.
  exports: {
    ...buildExports('.'),
    ...buildExports('./core'),
    // Rapier rigid bodies for the fracture object's bodies; the game passes its Rapier in.
    './rapier': { types: './kiretsu-rapier.d.ts', default: './kiretsu-rapier.js' },
    './package.json': './package.json',
  },
  files: [...own, ...shipped],
  sideEffects: false,
  keywords: ['fracture', 'voronoi', 'crack', 'wasm', 'game', 'physics'],
};
fs.writeFileSync('pkg/package.json', JSON.stringify(pkg, null, 2) + '\n');
JS
