// Refinement in the JS API (issue 19): a body made a `Fracture` of its own with finer cells.
// The refined object partitions the body, its time does not depend on how it was reached,
// the depth limit holds, the debris rule refines what lies near the strike, and thousands of
// strikes on refined pieces (each made, struck, sought in and freed) keep wasm memory level.
// Native and wasm agreeing byte for byte through refinements is determinism.test.mjs's
// `refined_pieces.json`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadPkg, pkgDir } from './harness.mjs';
import { prng } from './scenario.mjs';

const WALL = [[0, 0], [400, 0], [400, 200], [0, 200]];
const REFINE = { factor: 0.4, minCellSize: 1, maxDepth: 3 };
const OPTIONS = { cellSize: 25, seed: 19, stepSize: 4, refine: REFINE };

/** The wall struck at its top with a limited reach, run until the cracks stop. */
function struckWall(Fracture) {
  // Bridson's pattern of this seed breaks debris both near the strike and farther off.
  const f = new Fracture(WALL, { ...OPTIONS, sampler: 'bridson' });
  f.strike(200, 195, 0, -1, 150);
  f.propagate(1000);
  return f;
}

test('a refined body is a finer object that covers the body exactly', async () => {
  const { Fracture } = await loadPkg();
  const f = struckWall(Fracture);
  const bodies = f.bodies();
  assert.ok(bodies.length > 10, `${bodies.length} bodies`);
  for (const b of [0, 1, bodies.length - 1]) {
    const before = f.stateJson();
    const child = f.refine(b);
    assert.equal(child.depth, 1);
    assert.ok(child.cellCount > 1, `body ${b} was cut into ${child.cellCount} cells`);
    // Its one body has the body's area (to rounding) and it has finer cells.
    const area = child.massProperties(0).area;
    assert.ok(Math.abs(area - bodies[b].area) <= 1e-9 * bodies[b].area, `${area} vs ${bodies[b].area}`);
    assert.equal(f.stateJson(), before, 'the parent is unchanged');
    child.free();
  }
  f.free();
});

test('time in a refined object: propagate(T), steps summing to T and seek(T) from later agree', async () => {
  const { Fracture } = await loadPkg();
  const f = struckWall(Fracture);
  const run = (move) => {
    const g = f.refineStruck(0, 200, 195, 0.2, -1, 120);
    move(g);
    const json = g.stateJson();
    g.free();
    return json;
  };
  const byPropagate = run((g) => g.propagate(30 * 4));
  const bySteps = run((g) => { for (let i = 0; i < 30; i++) g.step(); });
  const bySeek = run((g) => { g.propagate(500); g.seek(120); });
  assert.ok(JSON.parse(byPropagate).edges.some((e) => e.cracked_at !== null), 'the blow cracked the piece');
  assert.equal(bySteps, byPropagate);
  assert.equal(bySeek, byPropagate);
  f.free();
});

test('the depth limit holds and the same history refines to the same bytes', async () => {
  const { Fracture } = await loadPkg();
  let f = new Fracture(WALL, { ...OPTIONS, cellSize: 100 });
  for (let depth = 1; depth <= REFINE.maxDepth; depth++) {
    const g = f.refine(0);
    const again = f.refine(0);
    assert.equal(g.stateJson(), again.stateJson());
    again.free();
    f.free();
    f = g;
    assert.equal(f.depth, depth);
  }
  assert.throws(() => f.refine(0), { message: 'this object is at refinement depth 3, the deepest its options allow (max depth 3)' });
  f.free();
  const off = new Fracture(WALL);
  assert.throws(() => off.refine(0), { message: 'this object cannot be refined: it was made without the refine option' });
  off.free();
});

test('refineDebris refines the fragments near the strike and leaves the far ones whole', async () => {
  const { Fracture } = await loadPkg();
  const f = struckWall(Fracture);
  const radius = 0.5 * 150;
  let near = 0, far = 0;
  for (const event of f.drainEvents()) {
    if (event.kind !== 'fragment_detached') continue;
    const child = f.refineDebris(event.body, event.strike);
    const [cx, cy] = event.centroid;
    if (child) {
      near++;
      assert.equal(child.depth, 1);
      child.propagate(1000);
      assert.ok(child.bodies().length > 1, 'the blow ran on into the piece');
      child.free();
    } else {
      far++;
      assert.ok(Math.hypot(cx - 200, cy - 195) > radius - 25, `a piece at (${cx}, ${cy}) left whole`);
    }
  }
  assert.ok(near > 0 && far > 0, `${near} refined, ${far} left whole`);
  f.free();
});

test('thousands of strikes on refined pieces keep wasm memory level', async () => {
  const { Fracture, initSync } = await loadPkg();
  const wasm = initSync({ module: readFileSync(join(pkgDir, 'kiretsu_bg.wasm')) }); // the same instance
  const memory = () => wasm.memory.buffer.byteLength;
  const f = struckWall(Fracture);
  const count = f.bodies().length;
  const r = prng(11);
  const sizes = [];
  let strikes = 0;
  for (let round = 0; round < 40; round++) {
    const piece = f.refine(Math.floor(r() * count));
    // Strikes on the piece inside its cells, seeking back before each (a new
    // branch of history), then a piece of the piece.
    for (let k = 0; k < 50; k++) {
      piece.seek(50 - k);
      const cell = Math.floor(r() * piece.cellCount);
      const coords = piece.cellCoords(), offsets = piece.cellOffsets();
      const at = 2 * offsets[cell]; // inside the cell: the mean of three of its corners
      const x = (coords[at] + coords[at + 2] + coords[at + 4]) / 3;
      const y = (coords[at + 1] + coords[at + 3] + coords[at + 5]) / 3;
      piece.strike(x, y, r() - 0.5, -1, 30);
      piece.propagate(60);
      piece.drainEvents();
      strikes++;
    }
    const bodies = piece.bodies().length;
    const grandchild = piece.refine(bodies - 1);
    grandchild.free();
    piece.free();
    sizes.push(memory());
  }
  f.free();
  assert.ok(strikes >= 2000, `${strikes} strikes`);
  const warm = sizes[4];
  assert.deepEqual(sizes.slice(4).filter((s) => s !== warm), [], `memory after round 4 ${warm}: ${sizes}`);
});
