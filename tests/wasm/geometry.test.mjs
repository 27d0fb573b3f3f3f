// Body geometry through the JS API (bodyOutline, convexParts, massProperties, mesh): the
// same numbers, bit for bit, natively (crate/examples/geometry_peer.rs), in wasm in Node
// and in wasm in headless Chromium, for every body of every scenario in tests/determinism/
// (full shatterings, seeks back, rewritten history); the layout the .d.ts promises; fresh
// copies that outlive later calls; the state JSON's bodies carrying the same geometry.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { loadPkg, pkgDir, root } from './harness.mjs';
import { blankPage } from './chromium.mjs';
import { runScenario } from './scenario.mjs';
import { arrays, dump, hash } from './geometry-dump.mjs';

const kiretsu = await loadPkg();
const { Fracture } = kiretsu;
const memory = kiretsu.initSync({ module: readFileSync(join(pkgDir, 'kiretsu_bg.wasm')) }).memory;
const dir = join(root, 'tests/determinism');
const files = readdirSync(dir).filter((f) => f.endsWith('.json')).sort();
const scenario = (file) => JSON.parse(readFileSync(join(dir, file), 'utf8'));

before(() => {
  execFileSync('cargo', ['build', '--quiet', '--release', '--example', 'geometry_peer'], { cwd: root, stdio: 'inherit' });
});
const browser = blankPage();

const native = (file) => JSON.parse(execFileSync(join(root, 'target/release/examples/geometry_peer'), [join(dir, file)],
  { encoding: 'utf8', maxBuffer: 1 << 30 }));

/** A shattered slab: every cell a fragment but a few. */
function shattered() {
  const f = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 20, seed: 7 });
  f.strike(200, 195, 0, -1);
  f.propagate(4000);
  return f;
}

for (const file of files) {
  test(`${file}: native, wasm in Node and wasm in Chromium give the same geometry, bit for bit`, async () => {
    const want = native(file);
    const f = runScenario(Fracture, scenario(file));
    const got = dump(f);
    assert.equal(got.bodies.length, f.bodyCount);
    f.free();
    // Number for number first, for a readable failure; Object.is tells −0 from 0.
    const [a, b] = [arrays(got), arrays(want)];
    assert.equal(a.length, b.length);
    for (let i = 0; i < a.length; i++) {
      assert.equal(a[i].constructor, b[i].constructor);
      assert.equal(a[i].length, b[i].length, `array ${i}`);
      const k = a[i].findIndex((x, j) => !Object.is(x, b[i][j]));
      assert.equal(k, -1, `array ${i}, item ${k}: wasm ${a[i][k]}, native ${b[i][k]}`);
    }
    const nativeHash = await hash(want);
    assert.equal(await hash(got), nativeHash);
    const inBrowser = await browser.page.evaluate(async (name) => {
      const kiretsu = await import('/pkg/kiretsu.js');
      await kiretsu.default();
      const { runScenario } = await import('/tests/wasm/scenario.mjs');
      const { dump, hash } = await import('/tests/wasm/geometry-dump.mjs');
      const scenario = await (await fetch(`/tests/determinism/${name}`)).json();
      const f = runScenario(kiretsu.Fracture, scenario);
      const h = await hash(dump(f));
      f.free();
      return h;
    }, file);
    assert.deepEqual(browser.errors, []);
    assert.equal(inBrowser, nativeHash, 'Chromium vs native');
    console.log(`# ${file}: ${got.bodies.length} bodies, ${nativeHash.slice(0, 16)}… in all three`);
  });
}

test('the arrays are laid out as the .d.ts says, and the main body is the whole object before a strike', () => {
  const f = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 20, seed: 7 });
  const ring = f.bodyOutline(0);
  assert.ok(ring.coords instanceof Float64Array && ring.offsets instanceof Uint32Array);
  assert.deepEqual([...ring.offsets], [0, 4]);
  assert.deepEqual([...ring.coords], [0, 0, 400, 0, 400, 200, 0, 200]);
  const m = f.massProperties(0);
  assert.deepEqual(Object.keys(m), ['area', 'centroid', 'inertia']);
  assert.ok(Math.abs(m.area - 80000) < 1e-6 && Math.abs(m.centroid[0] - 200) < 1e-9 && Math.abs(m.centroid[1] - 100) < 1e-9);
  assert.ok(Math.abs(m.inertia - 80000 * (400 ** 2 + 200 ** 2) / 12) < 1e-6 * m.inertia);
  f.free();

  const g = shattered();
  const bodies = g.bodies();
  assert.ok(bodies.length > 100);
  for (const [b, info] of bodies.entries()) {
    const mass = g.massProperties(b);
    assert.equal(mass.area, info.area);
    assert.deepEqual(mass.centroid, info.centroid);
    for (const p of [g.bodyOutline(b), g.convexParts(b), g.convexParts(b, 4, 'centroid')]) {
      assert.equal(p.offsets[0], 0);
      assert.ok(p.offsets.length >= 2);
      assert.equal(p.coords.length, 2 * p.offsets.at(-1));
      for (let i = 0; i + 1 < p.offsets.length; i++) assert.ok(p.offsets[i + 1] - p.offsets[i] >= 3);
    }
    const parts = g.convexParts(b, 4, 'centroid');
    for (let i = 0; i + 1 < parts.offsets.length; i++) assert.ok(parts.offsets[i + 1] - parts.offsets[i] <= 4);
  }
  // Defaults: 8 corners, world coordinates; null or undefined mean the default. Seen
  // partly broken, so that bodies of several cells remain.
  g.seek(120);
  const b = g.bodies().findIndex((x) => x.cells.length > 8);
  assert.ok(b >= 0, 'a body of several cells');
  assert.deepEqual(g.convexParts(b), g.convexParts(b, 8, 'world'));
  assert.deepEqual(g.convexParts(b, undefined, 'world'), g.convexParts(b, null, null));
  // The mesh of every body: ids in order, ranges tiling the indices, UVs within [0, 1].
  const mesh = g.mesh();
  assert.deepEqual([...mesh.bodies], g.bodies().map((_, i) => i));
  assert.equal(mesh.ranges.length, 2 * g.bodyCount);
  let next = 0;
  for (let i = 0; i < g.bodyCount; i++) {
    assert.equal(mesh.ranges[2 * i], next);
    assert.ok(mesh.ranges[2 * i + 1] > 0 && mesh.ranges[2 * i + 1] % 3 === 0);
    next += mesh.ranges[2 * i + 1];
  }
  assert.equal(next, mesh.indices.length);
  assert.equal(mesh.uvs.length, mesh.positions.length);
  assert.ok(mesh.uvs instanceof Float32Array && mesh.uvs.every((x) => x >= 0 && x <= 1));
  assert.ok(mesh.indices.every((k) => k < mesh.positions.length / 2));
  assert.deepEqual(g.mesh(undefined, [0, 0, 400, 200]), mesh);
  assert.deepEqual(g.mesh(null, g.bounds()), mesh);
  const one = g.mesh(b);
  assert.deepEqual([...one.bodies], [b]);
  assert.deepEqual([...one.ranges], [0, one.indices.length]);
  g.free();
});

test('bodiesGeometry gives each body what massProperties, convexParts and bodyOutline give it, in one call', () => {
  const g = shattered();
  g.seek(200); // partly broken: bodies of one cell and of many
  const slice = (p, from, to) => {
    const offsets = p.offsets.slice(from, to + 1);
    return { coords: p.coords.slice(2 * offsets[0], 2 * offsets.at(-1)), offsets: offsets.map((o) => o - offsets[0]) };
  };
  const main = g.bodyMain();
  const fragments = new Uint32Array([...main.keys()].filter((b) => !main[b]));
  assert.ok(fragments.length > 20 && fragments.length === g.bodyCount - 1);
  for (const [ids, max, frame] of [[undefined, undefined, undefined], [fragments, 4, 'centroid'], [[...fragments].reverse().concat([0]), 8, 'world']]) {
    const all = g.bodiesGeometry(ids, max, frame);
    const want = ids ?? g.bodies().map((_, i) => i);
    assert.deepEqual([...all.bodies], [...want]);
    assert.equal(all.partStarts.length, want.length + 1);
    assert.equal(all.ringStarts.length, want.length + 1);
    for (const [i, b] of [...all.bodies].entries()) {
      const m = g.massProperties(b);
      assert.deepEqual([all.area[i], all.centroids[2 * i], all.centroids[2 * i + 1], all.inertia[i]], [m.area, ...m.centroid, m.inertia]);
      assert.deepEqual(slice(all.parts, all.partStarts[i], all.partStarts[i + 1]), g.convexParts(b, max, frame), `body ${b}'s parts`);
      assert.deepEqual(slice(all.outlines, all.ringStarts[i], all.ringStarts[i + 1]), g.bodyOutline(b), `body ${b}'s rings`);
    }
  }
  const none = g.bodiesGeometry([]);
  assert.deepEqual([none.bodies.length, none.parts.offsets.length, none.partStarts.length], [0, 1, 1]);
  assert.deepEqual(g.bodiesGeometry(null), g.bodiesGeometry());
  g.free();
});

test('the arrays are fresh copies: not views of wasm memory, unchanged by later calls and by memory growth', () => {
  const f = shattered();
  const ring = f.bodyOutline(3), parts = f.convexParts(3), mesh = f.mesh();
  const kept = [ring, parts].map((p) => [[...p.coords], [...p.offsets]]);
  const keptMesh = [...mesh.positions];
  for (const a of [ring.coords, ring.offsets, parts.coords, mesh.positions, mesh.uvs, mesh.indices, mesh.ranges, mesh.bodies]) {
    assert.notEqual(a.buffer, memory.buffer);
  }
  assert.notEqual(ring.coords.buffer, parts.coords.buffer);
  // Other bodies, then an object large enough to grow the memory.
  for (let b = 0; b < f.bodyCount; b++) f.convexParts(b, 3, 'centroid');
  const size = memory.buffer.byteLength;
  const big = new Fracture([[0, 0], [2000, 0], [2000, 2000], [0, 2000]], { cellSize: 8 });
  big.mesh();
  assert.ok(memory.buffer.byteLength > size, 'the memory grew');
  assert.deepEqual([ring, parts].map((p) => [[...p.coords], [...p.offsets]]), kept);
  assert.deepEqual([...mesh.positions], keptMesh);
  big.free();
  f.free();
});

test('the state JSON bodies hold the same geometry as the API', () => {
  const f = shattered();
  f.seek(120); // a partly broken object: a main body with holes and notches, fragments
  const state = JSON.parse(f.stateJson());
  assert.ok(state.bodies.length > 10);
  for (const [b, body] of state.bodies.entries()) {
    const m = f.massProperties(b);
    assert.deepEqual([body.area, body.centroid, body.inertia], [m.area, m.centroid, m.inertia]);
    const flat = (polys) => ({ coords: polys.flat(2), offsets: polys.reduce((o, p) => [...o, o.at(-1) + p.length], [0]) });
    const ring = f.bodyOutline(b), parts = f.convexParts(b);
    assert.deepEqual(flat(body.outline), { coords: [...ring.coords], offsets: [...ring.offsets] });
    assert.deepEqual(flat(body.parts), { coords: [...parts.coords], offsets: [...parts.offsets] });
  }
  f.free();
});
