// Package consumption: `npm pack` the built pkg/, check that the README inside it shows
// what it links to, install the tarball into a fresh project, and run a scenario there —
// in Node (initSync from the .wasm bytes) and in headless Chromium (the project served
// over HTTP, `kiretsu` mapped by an import map, init()). tests/package/ builds it with
// each bundler and runs it in Node without arguments to init.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { isExternal, linkTargets, namedPaths, resolveTarget } from '../../scripts/markdown-links.mjs';
import { loadPkg, openPage, pkgDir, root, serve } from './harness.mjs';
import { runScenario, sha256 } from './scenario.mjs';

const SCENARIO = 'star_breakpoints_branch.json';
const scenario = JSON.parse(readFileSync(join(root, 'tests/determinism', SCENARIO), 'utf8'));
const work = mkdtempSync(join(tmpdir(), 'kiretsu-pack-'));
const app = join(work, 'app');
const npm = (args, cwd) => execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const unpacked = join(work, 'unpacked');
let tarball, expected, packed;

before(async () => {
  const [{ filename, files }] = JSON.parse(npm(['pack', pkgDir, '--json', '--pack-destination', work], work));
  tarball = join(work, filename);
  packed = files.map((f) => f.path).sort();
  mkdirSync(unpacked);
  execFileSync('tar', ['-xzf', tarball, '-C', unpacked]);
  const { Fracture } = await loadPkg();
  const f = runScenario(Fracture, scenario);
  expected = await sha256(f.stateJson());
  f.free();
});

after(() => rmSync(work, { recursive: true, force: true }));

/** A GitHub-style anchor of a heading: lower case, punctuation dropped, spaces as dashes. */
const anchor = (heading) => heading.trim().toLowerCase().replace(/[^\p{L}\p{N}\s_-]/gu, '').replace(/\s/g, '-');

/**
 * Checks the packed package's Markdown pages (`files`: the tarball's paths, unpacked in
 * `dir`): every link and picture is an https URL, an anchor of the page, or a file in the
 * tarball (relative to the page); every path a code span names is in the tarball or, for
 * the repository's own files (`ARCHITECTURE.md`, `web/`), in the repository — never under
 * `pkg/`, which only the repository has. Returns the problems and the files linked.
 */
function checkPages(dir, files) {
  const problems = [], linked = new Set();
  const inTarball = (p) => files.includes(p) || (p.endsWith('/') && files.some((f) => f.startsWith(p)));
  for (const page of files.filter((f) => f.endsWith('.md'))) {
    const text = readFileSync(join(dir, page), 'utf8');
    const anchors = new Set([...text.matchAll(/^#{1,6} (.+)$/gm)].map(([, h]) => anchor(h)));
    for (const target of linkTargets(text)) {
      if (isExternal(target)) {
        if (!/^(https|mailto):/.test(target)) problems.push(`${page}: ${target} is not an https URL`);
      } else if (target.startsWith('#')) {
        if (!anchors.has(target.slice(1))) problems.push(`${page}: ${target} is no heading of the page`);
      } else {
        const file = resolveTarget(page, target);
        if (file && files.includes(file)) linked.add(file);
        else problems.push(`${page}: ${target} is not in the tarball`);
      }
    }
    for (const path of namedPaths(text)) {
      if (path.startsWith('pkg/')) problems.push(`${page}: \`${path}\` is the repository's build folder; name the package's own path`);
      else if (!inTarball(path) && !existsSync(join(root, path))) problems.push(`${page}: \`${path}\` is neither in the tarball nor in the repository`);
    }
  }
  return { problems, linked };
}

test('markdown-links reads links and pictures outside code, and the paths code spans name', () => {
  const page = [
    '# A page', '![a picture](docs/a.png "title") and [a page](CHANGELOG.md#top), [up](../x.md),',
    '<img src="b.svg"> [web](https://example.org) [here](#a-page) `web/` `kiretsu.d.ts` `Symbol.dispose`',
    '`[not](a-link.md)`', '```js', '[[0, 0]](c.md) `d/e.md`', '```', '[ref]: ref.md', '',
  ].join('\n');
  assert.deepEqual(linkTargets(page), ['docs/a.png', 'CHANGELOG.md#top', '../x.md', 'https://example.org', '#a-page', 'ref.md', 'b.svg']);
  assert.deepEqual(namedPaths(page), ['web/', 'kiretsu.d.ts']);
  assert.equal(resolveTarget('docs/p.md', '../CHANGELOG.md#top'), 'CHANGELOG.md');
  assert.equal(resolveTarget('docs/p.md', 'a%20b.png'), 'docs/a b.png');
  assert.equal(resolveTarget('README.md', '../x.md'), null);
  assert.equal(resolveTarget('README.md', '/docs/a.png'), null);
  assert.ok(isExternal('https://example.org') && isExternal('//cdn.example.org/x') && !isExternal('docs/a.png'));
});

test("the README in the tarball is the repository's, and what it shows and links to is in the tarball", () => {
  assert.equal(readFileSync(join(unpacked, 'package/README.md'), 'utf8'), readFileSync(join(root, 'README.md'), 'utf8'));
  const { problems, linked } = checkPages(join(unpacked, 'package'), packed);
  assert.deepEqual(problems, []);
  // The README shows pictures and links a page: an empty set would mean the check saw nothing.
  assert.ok([...linked].some((f) => f.endsWith('.png')) && linked.has('CHANGELOG.md'), [...linked].join(', '));
});

test('a README link to a file left out of the tarball, or to pkg/, is caught', () => {
  const files = packed.filter((f) => f !== 'CHANGELOG.md');
  const { problems } = checkPages(join(unpacked, 'package'), files);
  assert.ok(problems.some((p) => p === 'README.md: CHANGELOG.md is not in the tarball'), problems.join('\n'));
  const dir = join(work, 'broken');
  mkdirSync(dir);
  writeFileSync(join(dir, 'README.md'), 'Types: `pkg/kiretsu.d.ts`, `docs/nowhere.md`.\n');
  assert.equal(checkPages(dir, ['README.md']).problems.length, 2);
});

test('the tarball holds everything the module loads, the files its pages link to, and nothing else', () => {
  // wasm-bindgen's inline JS (building events and bodies), in folders named by hash; in
  // the package's root (`kiretsu`) and in core/ (`kiretsu/core`, the build without the renderer).
  const snippets = ['', 'core/'].flatMap((dir) => readdirSync(join(pkgDir, dir, 'snippets'), { recursive: true })
    .filter((f) => f.endsWith('.js')).map((f) => `${dir}snippets/${f}`));
  assert.ok(snippets.some((f) => f.startsWith('snippets/')) && snippets.some((f) => f.startsWith('core/snippets/')), snippets.join());
  const { name, version } = JSON.parse(readFileSync(join(unpacked, 'package/package.json'), 'utf8'));
  assert.equal(name, 'kiretsu');
  assert.match(version, /^\d+\.\d+\.\d+/);
  const { linked } = checkPages(join(unpacked, 'package'), packed);
  // The entries (scripts/package/): browsers', Node's (ES module and CommonJS), inlined;
  // the browsers' buildPattern and its worker; and kiretsu/rapier (scripts/package/rapier/),
  // its declarations in rapier/.
  const rapier = readdirSync(join(pkgDir, 'rapier')).map((f) => `rapier/${f}`);
  assert.ok(rapier.includes('rapier/index.d.ts'));
  const build = ['kiretsu.js', 'kiretsu.d.ts', 'kiretsu-node.js', 'kiretsu-node.cjs', 'kiretsu-node.d.ts', 'kiretsu-node.d.cts',
    'kiretsu-inline.js', 'kiretsu-inline.d.ts', 'kiretsu-wasm-base64.js', 'kiretsu-load.js', 'kiretsu-glue.js', 'kiretsu-glue.d.ts',
    'kiretsu-build-pattern.js', 'kiretsu-worker.js', 'kiretsu_bg.wasm', 'kiretsu_bg.wasm.d.ts'];
  assert.deepEqual(packed, [
    'README.md', ...build, ...build.map((f) => `core/${f}`), 'kiretsu-rapier.js', 'kiretsu-rapier.d.ts', ...rapier, 'package.json', ...snippets, ...linked,
  ].sort());
  const pkg = JSON.parse(readFileSync(join(pkgDir, 'package.json'), 'utf8'));
  assert.equal(pkg.type, 'module');
  assert.equal(pkg.types, './kiretsu.d.ts');
  assert.deepEqual(pkg.exports['.'], {
    node: {
      import: { types: './kiretsu-node.d.ts', default: './kiretsu-node.js' },
      require: { types: './kiretsu-node.d.cts', default: './kiretsu-node.cjs' },
    },
    types: './kiretsu.d.ts',
    default: './kiretsu.js',
  });
  assert.deepEqual(pkg.exports['./inline'], { types: './kiretsu-inline.d.ts', default: './kiretsu-inline.js' });
  assert.deepEqual(pkg.exports['./core'], {
    node: {
      import: { types: './core/kiretsu-node.d.ts', default: './core/kiretsu-node.js' },
      require: { types: './core/kiretsu-node.d.cts', default: './core/kiretsu-node.cjs' },
    },
    types: './core/kiretsu.d.ts',
    default: './core/kiretsu.js',
  });
  assert.deepEqual(pkg.exports['./core/inline'], { types: './core/kiretsu-inline.d.ts', default: './core/kiretsu-inline.js' });
  // The core is the engine without the renderer: no `render` in its glue or declarations.
  for (const f of ['kiretsu-glue.js', 'kiretsu.d.ts']) {
    assert.match(readFileSync(join(pkgDir, f), 'utf8'), /\brender\(/, f);
    assert.doesNotMatch(readFileSync(join(pkgDir, 'core', f), 'utf8'), /\brender\(/, `core/${f}`);
  }
  assert.deepEqual(pkg.exports['./rapier'], { types: './kiretsu-rapier.d.ts', default: './kiretsu-rapier.js' });
  // The browsers' entry loads the .wasm next to itself, in the form bundlers recognise;
  // the glue the others share names no URL of its own.
  assert.match(readFileSync(join(pkgDir, 'kiretsu.js'), 'utf8'), /new URL\('kiretsu_bg\.wasm', import\.meta\.url\)/);
  assert.doesNotMatch(readFileSync(join(pkgDir, 'kiretsu-glue.js'), 'utf8'), /import\.meta/);
  // buildPattern makes its worker in the form webpack 5 and Vite bundle on their own.
  assert.match(readFileSync(join(pkgDir, 'kiretsu-build-pattern.js'), 'utf8'),
    /new Worker\(new URL\('\.\/kiretsu-worker\.js', import\.meta\.url\), \{ type: 'module' \}\)/);
});

test('installs from the tarball into a fresh project', () => {
  execFileSync('mkdir', ['-p', app]);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'game', private: true, type: 'module' }));
  npm(['install', tarball, '--no-audit', '--no-fund', '--ignore-scripts'], app);
  const top = [...new Set(packed.map((f) => f.split('/')[0]))].sort();
  assert.ok(top.includes('kiretsu_bg.wasm') && top.includes('snippets') && top.includes('core'), top.join(', '));
  assert.deepEqual(readdirSync(join(app, 'node_modules/kiretsu')).sort(), top);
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
