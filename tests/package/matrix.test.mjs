// The package as each kind of project consumes it, with no configuration beyond what the
// README's "Bundlers" section gives. pkg/ is packed (`npm pack`) and installed once into a
// throwaway project (tests/package/app/ copied there); then, in sequence:
//   - webpack, Vite (build and dev server), esbuild and Rollup build its pages with their
//     defaults, and headless Chromium loads each: init(), a scenario's pattern and strikes,
//     a picture, no console error, and the state's hash equal to Node's; webpack and Vite
//     also a page whose pattern buildPattern builds in the package's worker;
//   - the same for `kiretsu/core` (no renderer; the page draws with Canvas 2D) in webpack
//     and, inlined, in esbuild;
//   - esbuild bundles the default entry without the .wasm: the page's error names the
//     README's "Bundlers" section, and copying the file (the section's one line) mends it;
//   - Node runs ES-module and CommonJS scripts that call init() or initSync() with nothing,
//     of `kiretsu` and of `kiretsu/core`;
//   - tsc --strict, without skipLibCheck, type-checks consumers of every entry under
//     moduleResolution bundler (with no DOM lib, with `dom`, with `webworker`) and node16;
//     `kiretsu/core`'s declarations have no `render`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CHROMIUM, CHROMIUM_ARGS, loadPkg, pkgDir, root, serve } from '../wasm/harness.mjs';
import { runScenario, sha256 } from '../wasm/scenario.mjs';

const scenario = JSON.parse(readFileSync(join(root, 'tests/determinism/star_breakpoints_branch.json'), 'utf8'));
const work = mkdtempSync(join(tmpdir(), 'kiretsu-matrix-'));
const app = join(work, 'app');
const out = (name) => join(app, 'out', name);
let expected, browser;

before(async () => {
  const npm = (args, cwd) => execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const [{ filename }] = JSON.parse(npm(['pack', pkgDir, '--json', '--pack-destination', work], work));
  cpSync(join(root, 'tests/package/app'), app, { recursive: true });
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'game', private: true, type: 'module' }));
  npm(['install', join(work, filename), '--offline', '--no-audit', '--no-fund', '--ignore-scripts'], app);
  copyFileSync(join(root, 'tests/wasm/scenario.mjs'), join(app, 'src/scenario.mjs'));
  writeFileSync(join(app, 'src/scenario-data.js'), `export default ${JSON.stringify(scenario)};\n`);

  const { Fracture } = await loadPkg();
  const f = runScenario(Fracture, scenario);
  expected = { hash: await sha256(f.stateJson()), cells: f.cellCount, bodies: f.bodyCount, renders: true };
  f.free();

  const { chromium } = await import('playwright-core');
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
});

after(async () => {
  await browser?.close();
  rmSync(work, { recursive: true, force: true });
});

/** Loads `url` in a new page; resolves to the page's `window.result` and its console errors. */
async function load(url) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  try {
    await page.goto(url);
    await page.waitForFunction(() => window.result !== undefined, null, { timeout: 60_000 });
    return { result: await page.evaluate(() => window.result), errors };
  } finally {
    await page.close();
  }
}

/** Serves `dir` and loads its index.html. */
async function loadServed(dir) {
  const server = await serve(dir);
  try {
    return await load(`${server.url}/index.html`);
  } finally {
    await server.close();
  }
}

/**
 * The page ran the scenario as Node does, drew its picture and logged no error; `renders`:
 * whether the entry it imported has the renderer (`kiretsu/core` has not).
 */
function assertWorked({ result, errors }, { renders = true } = {}) {
  assert.equal(result.error, undefined);
  assert.deepEqual(result, { ...expected, renders, pixels: 320 * 160 * 4 });
  assert.deepEqual(errors, []);
}

/** An index.html for a bundle: `script` is the tag that loads it. */
const page = (script) => `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<canvas width="320" height="160"></canvas>
${script}
`;

test('the scenario builds a pattern, strikes it and breaks pieces off', () => {
  assert.ok(expected.cells > 100 && expected.bodies > 1, JSON.stringify(expected));
});

/** Bundles app/src/`script` with webpack 5's defaults into out/`name`; loads the page. */
async function webpackPage(script, name) {
  const { default: webpack } = await import('webpack');
  const stats = await new Promise((ok, fail) => {
    webpack({ mode: 'production', context: app, entry: `./src/${script}`, output: { path: out(name) } },
      (e, s) => (e ? fail(e) : ok(s)));
  });
  assert.ok(!stats.hasErrors(), stats.toString('errors-only'));
  writeFileSync(join(out(name), 'index.html'), page('<script src="main.js"></script>'));
  return loadServed(out(name));
}

/** Bundles app/src/`script` with esbuild's defaults (an iife) into out/`name`, with no warning; loads the page. */
async function esbuildPage(script, name) {
  const { build } = await import('esbuild');
  const { warnings } = await build({
    entryPoints: [join(app, 'src', script)], bundle: true, outfile: join(out(name), 'main.js'), logLevel: 'silent',
  });
  assert.deepEqual(warnings.map((w) => w.text), []);
  writeFileSync(join(out(name), 'index.html'), page('<script src="main.js"></script>'));
  return loadServed(out(name));
}

test('webpack 5, its defaults: the default entry, the .wasm emitted as an asset', async () => {
  assertWorked(await webpackPage('default.js', 'webpack'));
});

test('webpack 5, its defaults: kiretsu/core, drawn with Canvas 2D', async () => {
  assertWorked(await webpackPage('core.js', 'webpack-core'), { renders: false });
});

test('Vite build: the default entry', async () => {
  const { build } = await import('vite');
  await build({ root: app, configFile: false, logLevel: 'error', build: { outDir: out('vite'), emptyOutDir: true } });
  assertWorked(await loadServed(out('vite')));
});

test('Vite dev server: the default entry, pre-bundled', async () => {
  const { createServer } = await import('vite');
  const server = await createServer({ root: app, configFile: false, logLevel: 'error', server: { host: '127.0.0.1', port: 0 } });
  await server.listen();
  try {
    assertWorked(await load(`${server.resolvedUrls.local[0]}index.html`));
  } finally {
    await server.close();
  }
});

test('webpack 5, its defaults: buildPattern, its worker emitted as a chunk', async () => {
  const { default: webpack } = await import('webpack');
  const stats = await new Promise((ok, fail) => {
    webpack({ mode: 'production', context: app, entry: './src/worker.js', output: { path: out('webpack-worker') } },
      (e, s) => (e ? fail(e) : ok(s)));
  });
  assert.ok(!stats.hasErrors(), stats.toString('errors-only'));
  writeFileSync(join(out('webpack-worker'), 'index.html'), page('<script src="main.js"></script>'));
  assertWorked(await loadServed(out('webpack-worker')));
});

test('Vite build: buildPattern, its worker bundled', async () => {
  const { build } = await import('vite');
  await build({
    root: app, configFile: false, logLevel: 'error',
    build: { outDir: out('vite-worker'), emptyOutDir: true, rollupOptions: { input: join(app, 'worker.html') } },
  });
  const server = await serve(out('vite-worker'));
  try {
    assertWorked(await load(`${server.url}/worker.html`));
  } finally {
    await server.close();
  }
});

test('Vite dev server: buildPattern, pre-bundled', async () => {
  const { createServer } = await import('vite');
  const server = await createServer({ root: app, configFile: false, logLevel: 'error', server: { host: '127.0.0.1', port: 0 } });
  await server.listen();
  try {
    assertWorked(await load(`${server.resolvedUrls.local[0]}worker.html`));
  } finally {
    await server.close();
  }
});

test('esbuild, its defaults (an iife): kiretsu/inline, with no warning', async () => {
  assertWorked(await esbuildPage('inline.js', 'esbuild'));
});

test('esbuild, its defaults (an iife): kiretsu/core/inline, with no warning', async () => {
  assertWorked(await esbuildPage('core-inline.js', 'esbuild-core'), { renders: false });
});

test('esbuild and the default entry: the missing .wasm names "Bundlers"; copying it mends the page', async () => {
  const { build } = await import('esbuild');
  const dir = out('esbuild-copy');
  for (const format of ['esm', 'iife']) {
    await build({ entryPoints: [join(app, 'src/default.js')], bundle: true, format, outfile: join(dir, 'main.js'), logLevel: 'silent' });
    writeFileSync(join(dir, 'index.html'), page(`<script ${format === 'esm' ? 'type="module" ' : ''}src="main.js"></script>`));
    const { result } = await loadServed(dir);
    assert.match(result.error ?? '', /kiretsu: .*"Bundlers" in the kiretsu README/, `${format}: ${JSON.stringify(result)}`);
  }
  // The README's line for esbuild: an ES-module bundle, and the file copied beside it.
  await build({ entryPoints: [join(app, 'src/default.js')], bundle: true, format: 'esm', outfile: join(dir, 'main.js'), logLevel: 'silent' });
  writeFileSync(join(dir, 'index.html'), page('<script type="module" src="main.js"></script>'));
  copyFileSync(join(app, 'node_modules/kiretsu/kiretsu_bg.wasm'), join(dir, 'kiretsu_bg.wasm'));
  assertWorked(await loadServed(dir));
});

test('Rollup with @rollup/plugin-node-resolve: kiretsu/inline, with no warning', async () => {
  const { rollup } = await import('rollup');
  const { nodeResolve } = await import('@rollup/plugin-node-resolve');
  const warnings = [];
  const bundle = await rollup({ input: join(app, 'src/inline.js'), plugins: [nodeResolve()], onwarn: (w) => warnings.push(w.message) });
  await bundle.write({ dir: out('rollup') });
  await bundle.close();
  assert.deepEqual(warnings, []);
  writeFileSync(join(out('rollup'), 'index.html'), page('<script type="module" src="inline.js"></script>'));
  assertWorked(await loadServed(out('rollup')));
});

const nodeScripts = {
  'esm-init.mjs': true, 'esm-init-sync.mjs': true, 'esm-inline.mjs': true, 'cjs-init.cjs': true, 'cjs-init-sync.cjs': true,
  // kiretsu/core: the same state, no renderer
  'esm-core.mjs': false, 'esm-core-inline.mjs': false, 'cjs-core.cjs': false,
};
for (const [script, renders] of Object.entries(nodeScripts)) {
  test(`Node: ${script}`, () => {
    const printed = execFileSync(process.execPath, [join('node', script)], { cwd: app, encoding: 'utf8', stdio: 'pipe' });
    assert.deepEqual(JSON.parse(printed), { ...expected, renders });
  });
}

const tsconfigs = {
  'bundler, no DOM lib': { module: 'esnext', moduleResolution: 'bundler', lib: ['es2022'], files: ['browser.ts', 'inline.ts', 'core.ts'] },
  'bundler, dom': { module: 'esnext', moduleResolution: 'bundler', lib: ['es2022', 'dom'], files: ['browser.ts', 'inline.ts', 'core.ts'] },
  'bundler, webworker': { module: 'esnext', moduleResolution: 'bundler', lib: ['es2022', 'webworker'], files: ['browser.ts', 'inline.ts', 'core.ts'] },
  'node16, ES module and CommonJS': {
    module: 'node16', moduleResolution: 'node16', lib: ['es2022'], files: ['node.mts', 'node.cts', 'core.mts', 'core.cts'],
  },
};
for (const [name, { files, ...options }] of Object.entries(tsconfigs)) {
  test(`tsc --strict without skipLibCheck, ${name}`, () => {
    const config = join(app, 'types', `tsconfig.${name.replace(/\W+/g, '-')}.json`);
    writeFileSync(config, JSON.stringify({
      compilerOptions: { ...options, target: 'es2022', strict: true, noEmit: true, types: [], exactOptionalPropertyTypes: true },
      files,
    }));
    try {
      execFileSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', config], { encoding: 'utf8', stdio: 'pipe' });
    } catch (e) {
      assert.fail(`tsc failed:\n${e.stdout}${e.stderr}`);
    }
  });
}
