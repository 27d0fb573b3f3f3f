// Called by scripts/build-wasm.sh from the repository's root, every time (it is quick):
// kiretsu/rapier from the TypeScript here — pkg/kiretsu-rapier.js bundled by esbuild, and
// its declarations (pkg/kiretsu-rapier.d.ts and pkg/rapier/) by tsc, which also
// type-checks it against the package's kiretsu.d.ts. It imports only types from kiretsu,
// and nothing from Rapier (the game passes its Rapier module in).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { build } from 'esbuild';

const here = 'scripts/package/rapier';
fs.rmSync('pkg/rapier', { recursive: true, force: true });
execFileSync(path.resolve('node_modules/.bin/tsc'), ['-p', `${here}/tsconfig.json`], { stdio: 'inherit' });
// In the package, kiretsu's declarations are beside these.
for (const f of fs.readdirSync('pkg/rapier')) {
  const file = path.join('pkg/rapier', f);
  fs.writeFileSync(file, fs.readFileSync(file, 'utf8').replaceAll("from 'kiretsu'", "from '../kiretsu.js'"));
}
fs.writeFileSync('pkg/kiretsu-rapier.d.ts', "// `kiretsu/rapier`: a fracture object's bodies as Rapier rigid bodies.\nexport * from './rapier/index.js';\n");
await build({
  entryPoints: [`${here}/index.ts`],
  outfile: 'pkg/kiretsu-rapier.js',
  bundle: true,
  format: 'esm',
  target: 'es2022',
  external: ['kiretsu'],
  banner: { js: '// kiretsu/rapier: a fracture object\'s bodies as Rapier rigid bodies (bundled from scripts/package/rapier/ by esbuild).' },
  logLevel: 'warning',
});
