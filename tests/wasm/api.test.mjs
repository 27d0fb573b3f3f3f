// The JS-facing API through the generated glue, in Node (initSync from the .wasm bytes):
// thrown Errors, objects that survive them, views into wasm memory, Symbol.dispose.
// The same Rust functions are exercised in Chromium by crate/tests/wasm.rs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadPkg, pkgDir } from './harness.mjs';

const kiretsu = await loadPkg();
const { Fracture } = kiretsu;
const SLAB = [[0, 0], [400, 0], [400, 200], [0, 200]];
const slab = () => new Fracture(SLAB, { cellSize: 20, seed: 7 });

/** The error `fn` throws; fails unless it is an `Error` (not a wasm trap). */
function thrown(fn) {
  try {
    fn();
  } catch (e) {
    assert.ok(e instanceof Error, `threw ${e}`);
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `a wasm trap (panic?): ${e}`);
    return e;
  }
  assert.fail('expected an error');
}

test('the module exports init, initSync and Fracture', () => {
  assert.equal(typeof kiretsu.default, 'function');
  assert.equal(typeof kiretsu.initSync, 'function');
  assert.equal(typeof Fracture, 'function');
});

test('builds from [x, y] pairs or a Float64Array, options optional', () => {
  const a = slab();
  const b = new Fracture(new Float64Array(SLAB.flat()), { cellSize: 20, seed: 7 });
  assert.equal(a.stateJson(), b.stateJson());
  const d = new Fracture(SLAB);
  assert.equal(d.stepSize, 4);
  assert.ok(d.cellCount > 50 && d.cellCount < a.cellCount * 2);
  for (const f of [a, b, d]) f.free();
});

test('bad inputs throw Errors naming the problem; nothing is half-built', () => {
  const cases = [
    [() => new Fracture(), /outline must be/],
    [() => new Fracture([[0, 0], [1, 1]]), /at least 3 points/],
    [() => new Fracture([[0, 0], [1, 0], ['a', 1]]), /outline point 2/],
    [() => new Fracture(SLAB, { cellsize: 10 }), /unknown option "cellsize"/],
    [() => new Fracture(SLAB, { cellSize: -1 }), /cell size/],
    [() => new Fracture(SLAB, { cellSize: 1e-3 }), /too small/],
    [() => new Fracture(SLAB, { seed: 2 ** 60 }), /seed/],
    [() => new Fracture(SLAB, { model: 'A' }), /model/],
    [() => new Fracture(SLAB, { beta: 0 }), /beta/],
    [() => new Fracture(SLAB, { step: -4 }), /step/],
    [() => new Fracture(SLAB, { anchors: [[999, 999]] }), /anchor 0/],
    [() => new Fracture(SLAB, 'fast'), /options must be an object/],
  ];
  for (const [fn, re] of cases) assert.match(thrown(fn).message, re);
  assert.ok(slab().cellCount > 0, 'later builds still work');
});

test('a caught error leaves the object unchanged and working', () => {
  const f = slab();
  f.strike(200, 195, 0, -1, 80);
  for (let i = 0; i < 5; i++) f.step();
  const before = f.stateJson();
  const cases = [
    [() => f.strike(900, 0, 0, -1), /outside/],
    [() => f.strike(NaN, 10, 0, -1), /strike x/],
    [() => f.strike(200, 100, 0, 0), /direction/],
    [() => f.strike(200, 100, 0, -1, -5), /reach/],
    [() => f.strike('left', 100, 0, -1), /strike x/],
    [() => f.propagate(-1), /propagation distance/],
    [() => f.seek(Infinity), /seek time/],
    [() => f.setMaterial(1, 1, 0), /gamma/],
    [() => { f.stepSize = 0; }, /step/],
    [() => f.render(0, 0), /pixels/],
    [() => f.render(1 << 16, 1 << 16), /pixels/],
  ];
  for (const [fn, re] of cases) assert.match(thrown(fn).message, re);
  assert.equal(f.stateJson(), before);
  assert.equal(f.stepSize, 4);
  f.step();
  assert.equal(f.time, 24);
  assert.equal(f.strike(100, 150, 1, 0), 1);
  f.free();
});

test('no input makes a panic reach JS (seeded fuzz of every method)', () => {
  let seed = 12345;
  const rand = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  const junk = [NaN, Infinity, -Infinity, -1, 0, 1e308, -1e-308, 2 ** 32, 'x', null, undefined, {}, [], [1], 3.5];
  const pick = () => (rand() < 0.5 ? junk[Math.floor(rand() * junk.length)] : rand() * 500 - 50);
  const f = slab();
  const body = () => (rand() < 0.7 ? Math.floor(rand() * f.bodyCount * 1.2) : pick());
  const frame = () => (rand() < 0.6 ? ['world', 'centroid', 'local'][Math.floor(rand() * 3)] : pick());
  const calls = [
    () => f.strike(pick(), pick(), pick(), pick(), rand() < 0.5 ? pick() : undefined),
    () => f.bodyOutline(body()), () => f.massProperties(body()),
    () => f.convexParts(body(), rand() < 0.5 ? Math.floor(rand() * 12) : pick(), frame()),
    () => f.mesh(rand() < 0.3 ? undefined : body(), rand() < 0.5 ? [pick(), pick(), pick(), pick()] : pick()),
    () => f.propagate(pick()),
    () => f.seek(rand() < 0.7 ? rand() * 300 : pick()),
    () => f.setMaterial(pick(), pick(), pick()),
    () => { f.stepSize = pick(); },
    () => f.step(),
    () => f.render(Math.floor(rand() * 64), Math.floor(rand() * 64)),
    () => f.crackSegments(), () => f.tips(), () => f.cellBodies(), () => f.bodyMain(),
    () => f.bodies(), () => f.drainEvents(), () => f.bounds(), () => f.outline(),
    () => new Fracture(SLAB, { cellSize: pick(), seed: pick(), alpha: pick() }).free(),
    () => new Fracture([[pick(), pick()], [pick(), pick()], [pick(), pick()], [pick(), pick()]]).free(),
  ];
  for (let i = 0; i < 3000; i++) {
    try {
      calls[Math.floor(rand() * calls.length)]();
    } catch (e) {
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `call ${i}: a wasm trap: ${e}`);
      assert.ok(e instanceof Error, `call ${i}: ${e}`);
      assert.doesNotMatch(e.message, /recursive use|unreachable/);
    }
  }
  const t = f.time;
  f.step();
  assert.ok(f.time > t, 'still alive');
  assert.ok(f.stateJson().startsWith('{"time":'));
});

test('per-frame queries are typed arrays viewing wasm memory', () => {
  const memory = kiretsu.initSync({ module: readFileSync(join(pkgDir, 'kiretsu_bg.wasm')) }).memory;
  // initSync on an initialised module returns the same instance.
  const f = slab();
  f.strike(200, 195, 0, -1);
  f.propagate(60);
  const views = {
    cellCoords: [f.cellCoords(), Float64Array],
    cellOffsets: [f.cellOffsets(), Uint32Array],
    cellBodies: [f.cellBodies(), Uint32Array],
    bodyMain: [f.bodyMain(), Uint8Array],
    crackSegments: [f.crackSegments(), Float64Array],
    tips: [f.tips(), Float64Array],
  };
  for (const [name, [v, type]] of Object.entries(views)) {
    assert.ok(v instanceof type, name);
    if (v.length > 0) assert.equal(v.buffer, memory.buffer, `${name} is a view`);
  }
  assert.equal(f.cellOffsets().length, f.cellCount + 1);
  assert.equal(f.cellOffsets()[f.cellCount] * 2, f.cellCoords().length);
  assert.equal(f.cellBodies().length, f.cellCount);
  assert.equal(f.bodyMain().length, f.bodyCount);
  assert.equal(f.tips().length, 3 * f.tipCount);
  assert.equal(f.crackSegments().length % 4, 0);
  assert.deepEqual([...f.bounds()], [0, 0, 400, 200]);
  assert.equal(f.outline().length, 8);
  const px = f.render(64, 32);
  assert.ok(px instanceof Uint8ClampedArray);
  assert.equal(px.length, 64 * 32 * 4);
  // A view is valid until the next call that can allocate: growing the memory detaches it.
  const old = f.crackSegments();
  assert.ok(old.length > 0);
  const big = new Fracture([[0, 0], [3000, 0], [3000, 3000], [0, 3000]], { cellSize: 10 });
  assert.notEqual(memory.buffer, old.buffer, 'memory grew');
  assert.equal(old.length, 0, 'the old view is detached, not dangling');
  assert.ok(f.crackSegments().length > 0, 'fetch it again');
  big.free();
  f.free();
});

test('bodies and events are plain objects of the declared shapes', () => {
  const f = slab();
  f.strike(200, 195, 0, -1);
  f.propagate(400);
  const bodies = f.bodies();
  assert.equal(bodies.length, f.bodyCount);
  assert.ok(bodies.length > 1);
  assert.equal(bodies.filter((b) => b.main).length, 1);
  for (const b of bodies) {
    assert.deepEqual(Object.keys(b).sort(), ['area', 'cells', 'centroid', 'detachedAt', 'main']);
    assert.ok(b.cells instanceof Uint32Array);
    assert.equal(b.centroid.length, 2);
    assert.equal(b.detachedAt === null, b.main);
  }
  const events = f.drainEvents();
  const keys = {
    node_reached: ['kind', 'node', 'pos', 'strike', 'time'],
    edge_cracked: ['edge', 'kind', 'point', 'time'],
    fragment_detached: ['area', 'body', 'cells', 'centroid', 'kind', 'parent', 'strike', 'time'],
  };
  const seen = new Set();
  for (const ev of events) {
    assert.deepEqual(Object.keys(ev).sort(), keys[ev.kind], ev.kind);
    seen.add(ev.kind);
  }
  assert.equal(seen.size, 3);
  assert.equal(events.filter((e) => e.kind === 'fragment_detached').length, f.bodyCount - 1);
  assert.equal(f.drainEvents().length, 0);
  f.seek(0);
  f.propagate(400);
  assert.equal(f.drainEvents().length, events.length, 'events replay after seeking back');
  f.free();
});

test('Symbol.dispose frees the object like free()', () => {
  const f = slab();
  assert.equal(typeof f[Symbol.dispose], 'function');
  f[Symbol.dispose]();
  assert.throws(() => f.step(), { message: 'kiretsu: Fracture.step() called after free()' });
  const g = slab();
  g.free();
  assert.throws(() => g.time, { message: 'kiretsu: Fracture.time read after free()' });
  g.free(); // harmless (every member: hostile.test.mjs)
});

test('render moves bodies by transforms; bad rows throw and draw nothing', () => {
  const f = slab();
  f.strike(200, 195, 0, -1);
  f.propagate(400);
  const bodies = f.bodies();
  const b = bodies.findIndex((x) => !x.main);
  assert.ok(b >= 0, 'a fragment'); // findIndex: -1 when there is none
  const still = f.render(200, 100).slice();
  // Far away: the fragment leaves a hole (background) where it was.
  const away = f.render(200, 100, new Float64Array([b, 1e4, 0, 0])).slice();
  assert.notDeepEqual(away, still);
  // The zero-copy buffer: filled in place, read in place, same picture as a copy.
  const rows = f.transformBuffer(2);
  assert.equal(rows.length, 8);
  rows.set([b, 1e4, 0, 0, b, 30, -20, 0.5]);
  const buffered = f.render(200, 100, rows).slice();
  assert.deepEqual(buffered, f.render(200, 100, new Float64Array([b, 30, -20, 0.5])).slice(), 'the last row for a body counts');
  assert.notDeepEqual(buffered, away);
  const shown = f.render(200, 100, rows).slice();
  const cases = [
    [() => f.render(200, 100, new Float64Array([b, 1, 2])), /rows of 4 numbers .* 3 numbers/],
    [() => f.render(200, 100, new Float64Array([b, NaN, 0, 0])), /transform 0 .*dx must be a finite number, got NaN/],
    [() => f.render(200, 100, new Float64Array([b, 0, 0, 0, b, 0, 0, Infinity])), /transform 1 .*angle must be a finite number, got ∞/],
    [() => f.render(200, 100, new Float64Array([1.5, 0, 0, 0])), /transform 0: body must be a body id from 0 to \d+, got 1.5/],
    [() => f.render(200, 100, new Float64Array([f.bodyCount, 0, 0, 0])), /body must be a body id/],
    [() => f.render(200, 100, new Float64Array([-1, 0, 0, 0])), /body must be a body id/],
    [() => f.transformBuffer(2 ** 31), /at most/],
  ];
  for (const [fn, re] of cases) assert.match(thrown(fn).message, re);
  // What a refused call left: the last picture, and the buffer's rows as they were.
  assert.deepEqual(f.render(200, 100, rows).slice(), shown);
  assert.deepEqual([...f.transformBuffer(2)], [b, 1e4, 0, 0, b, 30, -20, 0.5]);
  f.free();
});

test('render refuses transforms that are not a Float64Array, or whose reading throws', () => {
  const f = slab();
  f.strike(200, 195, 0, -1);
  f.propagate(100);
  const shown = f.render(40, 20).slice();
  const evil = new Proxy(new Float64Array(4), { get() { throw new Error('boom'); } });
  const cases = [
    [() => f.render(40, 20, [0, 0, 0, 0]), /transforms must be a Float64Array .*got an array/],
    [() => f.render(40, 20, 'rows'), /transforms must be a Float64Array .*got "rows"/],
    [() => f.render(40, 20, new Uint32Array(4)), /transforms must be a Float64Array .*got a typed array/],
    [() => f.render(40, 20, evil), /cannot read the transforms: boom/],
  ];
  for (const [fn, re] of cases) assert.match(thrown(fn).message, re);
  assert.deepEqual(f.render(40, 20, undefined).slice(), shown, 'still draws, the same');
  f.step();
  f.free();
});

/** The signed area of a ring of flat x,y pairs (positive counter-clockwise). */
function signedArea(flat) {
  let twice = 0;
  const n = flat.length / 2;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    twice += flat[2 * i] * flat[2 * j + 1] - flat[2 * j] * flat[2 * i + 1];
  }
  return twice / 2;
}

test('builds with holes from a list of rings; outline() is the outer ring, outlineRings() every ring', () => {
  const window = [[150, 60], [250, 60], [250, 140], [150, 140]];
  const f = new Fracture([SLAB, window], { cellSize: 20, seed: 7 });
  const rings = f.outlineRings();
  assert.equal(rings.length, 2);
  assert.ok(rings.every((r) => r instanceof Float64Array));
  assert.deepEqual([...f.outline()], [...rings[0]]);
  assert.equal(signedArea(rings[0]), 80000);
  assert.equal(signedArea(rings[1]), -8000); // holes come back clockwise
  // The cells fill the slab less the window.
  const coords = f.cellCoords(), offsets = f.cellOffsets();
  let area = 0;
  for (let c = 0; c + 1 < offsets.length; c++) area += signedArea(coords.slice(2 * offsets[c], 2 * offsets[c + 1]));
  assert.ok(Math.abs(area - 72000) < 1e-6, `${area}`);
  // What outlineRings() returns builds the same object; a strike in the window is refused.
  const g = new Fracture(f.outlineRings(), { cellSize: 20, seed: 7 });
  assert.equal(g.stateJson(), f.stateJson());
  const before = f.stateJson();
  assert.match(thrown(() => f.strike(200, 100, 0, -1)).message, /outside the object/);
  assert.equal(f.stateJson(), before);
  f.strike(200, 190, 0, -1);
  f.propagate(1000);
  assert.ok(f.bodyCount > 1);
  // A single ring in a list is that ring.
  const one = new Fracture([SLAB], { cellSize: 20, seed: 7 }), plain = slab();
  assert.equal(one.stateJson(), plain.stateJson());
  for (const o of [f, g, one, plain]) o.free();
});

/** A `w × h` RGBA sprite (rows from the top) opaque where `solid(x, y)`, y up. */
function sprite(w, h, solid) {
  const rgba = new Uint8ClampedArray(4 * w * h);
  for (let row = 0; row < h; row++) {
    for (let x = 0; x < w; x++) {
      const y = h - 1 - row; // y up, as the outline is
      const i = 4 * (row * w + x);
      rgba.set([200, 80, 40, solid(x + 0.5, y + 0.5) ? 255 : 0], i);
    }
  }
  return rgba;
}

test('outlineFromAlpha traces a sprite with its hole, ready for new Fracture', () => {
  // A disc of radius 40 with a 20 × 20 square hole, in a 100 × 90 sprite.
  const inside = (x, y) => Math.hypot(x - 50, y - 45) < 40 && !(Math.abs(x - 55) < 10 && Math.abs(y - 40) < 10);
  const rgba = sprite(100, 90, inside);
  const rings = kiretsu.outlineFromAlpha(rgba, 100, 90, 128, 0.5);
  assert.equal(rings.length, 2);
  const area = signedArea(rings[0]) + signedArea(rings[1]);
  const expected = Math.PI * 40 * 40 - 400;
  assert.ok(Math.abs(area - expected) < 0.01 * expected, `${area} vs ${expected}`);
  assert.ok(signedArea(rings[1]) < 0);
  const f = new Fracture(rings, { cellSize: 6 });
  assert.ok(f.cellCount > 50);
  assert.equal(f.outlineRings().length, 2);
  f.free();
  // Two blobs: outlineFromAlpha keeps the larger, islandsFromAlpha both, larger first.
  const blobs = sprite(100, 40, (x, y) => Math.hypot(x - 25, y - 20) < 15 || Math.hypot(x - 75, y - 20) < 10);
  const islands = kiretsu.islandsFromAlpha(blobs, 100, 40);
  assert.equal(islands.length, 2);
  assert.ok(signedArea(islands[0][0]) > signedArea(islands[1][0]));
  assert.deepEqual(kiretsu.outlineFromAlpha(blobs, 100, 40).map((r) => [...r]), islands[0].map((r) => [...r]));
  assert.match(thrown(() => kiretsu.outlineFromAlpha(rgba, 100, 91)).message, /the RGBA buffer has 36000 bytes/);
});
