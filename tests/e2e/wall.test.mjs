// examples/wall as a game outside this repository would have it: the built package packed
// (`npm pack pkg`) and installed with Rapier (packed from the workspace's copy, the
// version package.json pins) into a copy of the example in a temporary directory, offline;
// type-checked and built as its `npm run build` does (tsc, then vite build, the
// workspace's), then played in headless Chromium with the mouse: balls thrown at the wall
// crack it, the pieces fall and come to rest above the floor, none goes through it on the
// way, and the page logs no error.
//
//   node --test tests/e2e/wall.test.mjs

import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdtempSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, ROOT, build, serve, shot } from './harness.mjs';

const work = mkdtempSync(path.join(tmpdir(), 'kiretsu-wall-'));
const app = path.join(work, 'wall');
let browser, server;

before(async () => {
  build(); // the package, if pkg/ lacks it
  const npm = (args, cwd) => execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  cpSync(path.join(ROOT, 'examples/wall'), app, {
    recursive: true,
    filter: (src) => !/[/\\](node_modules|dist|kiretsu\.tgz|rapier\.tgz)$/.test(src),
  });
  const pack = (dir, name) => {
    const [{ filename }] = JSON.parse(npm(['pack', dir, '--json', '--pack-destination', work], work));
    renameSync(path.join(work, filename), path.join(app, name));
  };
  pack(path.join(ROOT, 'pkg'), 'kiretsu.tgz');
  pack(path.join(ROOT, 'node_modules/@dimforge/rapier2d-compat'), 'rapier.tgz');
  // Its dependencies from the tarballs (the tools are the workspace's: nothing to fetch).
  const manifest = JSON.parse(readFileSync(path.join(app, 'package.json'), 'utf8'));
  const rapier = manifest.dependencies['@dimforge/rapier2d-compat'];
  const installed = JSON.parse(readFileSync(path.join(ROOT, 'node_modules/@dimforge/rapier2d-compat/package.json'), 'utf8')).version;
  assert.equal(installed, rapier, 'the workspace has the Rapier the example pins');
  manifest.dependencies['@dimforge/rapier2d-compat'] = 'file:rapier.tgz';
  delete manifest.devDependencies;
  writeFileSync(path.join(app, 'package.json'), JSON.stringify(manifest, null, 2));
  npm(['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts'], app);
  const bin = (name) => path.join(ROOT, 'node_modules/.bin', name);
  execFileSync(bin('tsc'), ['-p', path.join(app, 'tsconfig.json')], { stdio: 'inherit' });
  execFileSync(bin('vite'), ['build', app, '--logLevel', 'warn'], { stdio: 'inherit' });
  server = await serve(path.join(app, 'dist'));
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
});

after(async () => {
  await browser?.close();
  await new Promise((resolve) => (server ? server.close(resolve) : resolve()));
  rmSync(work, { recursive: true, force: true });
});

/** In the page: every piece with a collider, its lowest point (world y) and whether it sleeps; and the balls. */
function pieces() {
  const { wall, bodies } = window.game;
  const coords = wall.cellCoords().slice(), offsets = wall.cellOffsets().slice(), owner = wall.cellBodies().slice();
  const out = [];
  for (const p of bodies.pieces) {
    if (!p.rigid || p.debris) continue;
    const t = p.rigid.translation(), a = p.rigid.rotation(), c = Math.cos(a), s = Math.sin(a);
    let minY = Infinity;
    for (let cell = 0; cell < owner.length; cell++) {
      if (owner[cell] !== p.body) continue;
      for (let k = offsets[cell]; k < offsets[cell + 1]; k++) {
        minY = Math.min(minY, t.y + s * (coords[2 * k] - p.cx) + c * (coords[2 * k + 1] - p.cy));
      }
    }
    out.push({ body: p.body, y: t.y, minY, asleep: p.rigid.isSleeping() });
  }
  const balls = [...bodies.balls].map((b) => b.rigid.isSleeping());
  const debris = bodies.pieces.filter((p) => p.debris && !p.gone).length;
  return { pieces: out, balls, debris };
}

test('examples/wall: balls crack the wall; the pieces come to rest above the floor', async () => {
  const page = await browser.newPage({ viewport: { width: 980, height: 600 } });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => errors.push(`page: ${e.message}`));
  await page.goto(`http://127.0.0.1:${server.address().port}/index.html`);
  await page.waitForFunction(() => window.game !== undefined, null, { timeout: 30_000 });
  // Every frame, the lowest centroid of any piece with a collider (a piece through the floor falls away below it).
  await page.evaluate(() => {
    window.lowest = Infinity;
    const watch = () => {
      for (const p of window.game.bodies.pieces) if (p.rigid && !p.debris) window.lowest = Math.min(window.lowest, p.rigid.translation().y);
      requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
  });
  const client = (x, y) => page.evaluate(([x, y]) => {
    const [px, py] = window.game.toScreen(x, y), r = document.querySelector('canvas').getBoundingClientRect();
    return [r.left + px, r.top + py];
  }, [x, y]);
  // Four balls from either side, at the wall's upper half (the wall spans x 0..240, y 0..260).
  for (const [from, to] of [[[-60, 200], [-30, 195]], [[300, 150], [270, 150]], [[-60, 120], [-35, 125]], [[300, 230], [275, 225]]]) {
    const [ax, ay] = await client(...from), [bx, by] = await client(...to);
    await page.mouse.move(ax, ay);
    await page.mouse.down();
    await page.mouse.move(bx, by, { steps: 5 });
    await page.mouse.up();
    await page.waitForTimeout(700);
  }
  await page.waitForFunction(() => window.game.bodies.pieces.length > 0, null, { timeout: 15_000 });
  await shot(page, 'wall-falling.png');
  // Until nothing moves (debris gone, every piece and ball asleep), within 15 s of the
  // game's time (900 frames at 60 a second; counted in frames, as a loaded machine plays
  // them slower than real time).
  const start = await page.evaluate(() => window.game.frames());
  let s;
  for (let waited = 0; waited < 240_000; waited += 250) {
    await page.waitForTimeout(250);
    s = await page.evaluate(pieces);
    if (s.debris === 0 && s.pieces.every((p) => p.asleep) && s.balls.every((b) => b)) break;
    if ((await page.evaluate(() => window.game.frames())) - start > 900) break;
  }
  await shot(page, 'wall.png');
  const lowest = await page.evaluate(() => window.lowest);
  const minY = Math.min(...s.pieces.map((p) => p.minY));
  console.log(`wall: ${s.pieces.length} pieces with colliders at rest, lowest point ${minY.toFixed(3)}, lowest centroid ever ${lowest.toFixed(2)}`);
  assert.ok(s.pieces.length >= 5, `the balls broke pieces off: ${s.pieces.length}`);
  for (const p of s.pieces) {
    assert.ok(p.asleep, `piece ${p.body} came to rest`);
    assert.ok(p.minY >= -0.5, `piece ${p.body} lies above the floor (y = 0): its lowest point ${p.minY}`);
  }
  assert.ok(lowest > 0, `no piece went through the floor: lowest centroid ${lowest}`);
  assert.deepEqual(errors, []);
  await page.close();
});
