// Package consumption: `npm pack` the built pkg/, install the tarball into a fresh project,
// and run a scenario there — in Node (initSync from the .wasm bytes) and in headless
// Chromium (the project served over HTTP, `kiretsu` mapped by an import map, init()).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { loadPkg, openPage, pkgDir, root, serve } from './harness.mjs';
import { runScenario, sha256 } from './scenario.mjs';

const SCENARIO = 'star_breakpoints_branch.json';
const scenario = JSON.parse(readFileSync(join(root, 'tests/determinism', SCENARIO), 'utf8'));
const work = mkdtempSync(join(tmpdir(), 'kiretsu-pack-'));
const app = join(work, 'app');
const npm = (args, cwd) => execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
let tarball, expected;

before(async () => {
  const [{ filename }] = JSON.parse(npm(['pack', pkgDir, '--json', '--pack-destination', work], work));
  tarball = join(work, filename);
  const { Fracture } = await loadPkg();
  const f = runScenario(Fracture, scenario);
  expected = await sha256(f.stateJson());
  f.free();
});

after(() => rmSync(work, { recursive: true, force: true }));

test('the tarball holds everything the module loads, and nothing else', () => {
  // wasm-bindgen's inline JS (building events and bodies), in folders named by hash.
  const snippets = readdirSync(join(pkgDir, 'snippets'), { recursive: true })
    .filter((f) => f.endsWith('.js')).map((f) => `snippets/${f}`);
  assert.ok(snippets.length > 0);
  const [{ name, version, files }] = JSON.parse(npm(['pack', pkgDir, '--dry-run', '--json'], work));
  assert.equal(name, 'kiretsu');
  assert.match(version, /^\d+\.\d+\.\d+/);
  assert.deepEqual(files.map((f) => f.path).sort(), [
    'README.md', 'kiretsu.d.ts', 'kiretsu.js', 'kiretsu_bg.wasm', 'kiretsu_bg.wasm.d.ts', 'package.json', ...snippets,
  ]);
  const pkg = JSON.parse(readFileSync(join(pkgDir, 'package.json'), 'utf8'));
  assert.equal(pkg.type, 'module');
  assert.equal(pkg.types, './kiretsu.d.ts');
  assert.deepEqual(pkg.exports['.'], { types: './kiretsu.d.ts', default: './kiretsu.js' });
  // The glue loads the .wasm next to itself.
  assert.match(readFileSync(join(pkgDir, 'kiretsu.js'), 'utf8'), /new URL\('kiretsu_bg\.wasm', import\.meta\.url\)/);
});

test('installs from the tarball into a fresh project', () => {
  execFileSync('mkdir', ['-p', app]);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'game', private: true, type: 'module' }));
  npm(['install', tarball, '--no-audit', '--no-fund', '--ignore-scripts'], app);
  assert.deepEqual(readdirSync(join(app, 'node_modules/kiretsu')).sort(), [
    'README.md', 'kiretsu.d.ts', 'kiretsu.js', 'kiretsu_bg.wasm', 'kiretsu_bg.wasm.d.ts', 'package.json', 'snippets',
  ]);
  copyFileSync(join(root, 'tests/wasm/scenario.mjs'), join(app, 'scenario.mjs'));
  writeFileSync(join(app, 'scenario.json'), JSON.stringify(scenario));
});

test('Node: import the installed package, initSync from the .wasm bytes, run a scenario', () => {
  writeFileSync(join(app, 'main.mjs'), `
import init, { Fracture, initSync } from 'kiretsu';
import { readFileSync } from 'node:fs';
import { runScenario, sha256 } from './scenario.mjs';
if (typeof init !== 'function') throw new Error('no default init');
const bytes = readFileSync(new URL(import.meta.resolve('kiretsu/kiretsu_bg.wasm')));
initSync({ module: bytes });
const f = runScenario(Fracture, JSON.parse(readFileSync('scenario.json', 'utf8')));
console.log(JSON.stringify({ hash: await sha256(f.stateJson()), bodies: f.bodyCount }));
f[Symbol.dispose]();
`);
  const out = JSON.parse(execFileSync(process.execPath, ['main.mjs'], { cwd: app, encoding: 'utf8' }));
  assert.equal(out.hash, expected);
  assert.ok(out.bodies >= 1);
});

test('Chromium: serve the project, import kiretsu through an import map, init(), run a scenario', async () => {
  writeFileSync(join(app, 'index.html'), `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="importmap">{"imports": {"kiretsu": "/node_modules/kiretsu/kiretsu.js"}}</script>
<canvas id="c" width="320" height="160"></canvas>
<script type="module">
import init, { Fracture } from 'kiretsu';
import { runScenario, sha256 } from './scenario.mjs';
try {
  await init();
  const f = runScenario(Fracture, await (await fetch('scenario.json')).json());
  const canvas = document.getElementById('c');
  const pixels = f.render(canvas.width, canvas.height);
  canvas.getContext('2d').putImageData(new ImageData(pixels, canvas.width, canvas.height), 0, 0);
  const drawn = pixels.length; // read before the next call: it may detach the view
  window.result = { hash: await sha256(f.stateJson()), pixels: drawn };
  f.free();
} catch (e) {
  window.result = { error: String(e) };
}
</script>`);
  const server = await serve(app);
  const warnings = [];
  const browser = await openPage(`${server.url}/index.html`);
  try {
    browser.page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
    await browser.page.waitForFunction(() => window.result !== undefined, null, { timeout: 60_000 });
    const result = await browser.page.evaluate(() => window.result);
    assert.equal(result.error, undefined);
    assert.equal(result.hash, expected);
    assert.equal(result.pixels, 320 * 160 * 4);
    assert.deepEqual(browser.errors, []);
    assert.deepEqual(warnings.filter((w) => /wasm|MIME/i.test(w)), []);
  } finally {
    await browser.close();
    await server.close();
  }
});
