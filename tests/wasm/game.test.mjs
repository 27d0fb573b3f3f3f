// What a game asks of the JS API (issue 17, item 2), in Node: strikes on the surface, the
// cell and body at a point, fragments that name their parent and strike, crack segments
// with their edges and bodies, strikes on a moved piece, polyline anchors, the step size
// by one name. The Rust side of each is crate/tests/game.rs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadPkg } from './harness.mjs';

const { Fracture } = await loadPkg();
const WALL = [[0, 0], [400, 0], [400, 200], [0, 200]];
const wall = (options = {}) => new Fracture(WALL, { cellSize: 12, seed: 7, ...options });

test("a strike on the wall's top edge, or half a cell above it, cracks it; farther is a miss", () => {
  const f = wall();
  f.strike(200, 200, 0, -1); // the case: the top edge of a 0..200-high wall
  f.propagate(300);
  assert.ok(f.bodyCount > 1, 'the top edge strike broke pieces off');
  f.free();
  for (const [x, y, sx, sy] of [[200, 205.9, 200, 200], [-5.9, 100, 0, 100], [404, -4, 400, 0], [400, 200, 400, 200]]) {
    const a = wall(), b = wall();
    a.strike(x, y, 0.3, -1, 80);
    b.strike(sx, sy, 0.3, -1, 80);
    a.propagate(60);
    b.propagate(60);
    assert.equal(a.stateJson(), b.stateJson(), `(${x}, ${y}) lands at (${sx}, ${sy})`);
    assert.ok(a.crackSegments().length > 0);
    assert.equal(a.cellAt(x, y), b.cellAt(sx, sy));
    a.free();
    b.free();
  }
  const g = wall();
  const before = g.stateJson();
  assert.throws(() => g.strike(200, 206.5, 0, -1), { message: 'the strike point (200, 206.5) is outside the object' });
  assert.equal(g.stateJson(), before);
  assert.equal(g.cellAt(200, 206.5), null);
  g.free();
});

test('cellAt and bodyAt name what a strike there would hit, null for a miss', () => {
  const f = wall();
  f.strike(200, 199, 0, -1);
  f.propagate(400);
  const state = JSON.parse(f.stateJson());
  for (let c = 0; c < state.cells.length; c += 5) {
    const [x, y] = centroid(state.cells[c].polygon);
    assert.equal(f.cellAt(x, y), c);
    assert.equal(f.bodyAt(x, y), state.cells[c].body);
  }
  assert.equal(f.cellAt(200, 250), null);
  assert.equal(f.bodyAt(NaN, 5), null);
  f.free();
});

/** The centroid of a polygon given as [x, y] points. */
function centroid(poly) {
  let a = 0, x = 0, y = 0;
  for (let i = 0; i < poly.length; i++) {
    const [x0, y0] = poly[i], [x1, y1] = poly[(i + 1) % poly.length];
    const c = x0 * y1 - x1 * y0;
    a += c;
    x += (x0 + x1) * c;
    y += (y0 + y1) * c;
  }
  return [x / (3 * a), y / (3 * a)];
}

test('a detached fragment names its parent and its strike; body(parent) is what is left', () => {
  const f = wall({ anchors: [[[0, 0], [400, 0]]] });
  f.strike(80, 200, 0, -1, 90);
  f.propagate(40);
  f.strike(320, 200, 0, -1, 90);
  const sides = { 0: 0, 1: 0 };
  for (let i = 0; i < 60; i++) {
    f.step();
    for (const ev of f.drainEvents()) {
      if (ev.kind !== 'fragment_detached') continue;
      assert.notEqual(ev.parent, ev.body);
      const parent = f.body(ev.parent);
      assert.deepEqual(parent, f.bodies()[ev.parent]);
      assert.equal(f.body(ev.body).main, false);
      if (ev.centroid[0] < 150) assert.equal(ev.strike, 0, `a left piece at ${ev.centroid}`);
      if (ev.centroid[0] > 250) assert.equal(ev.strike, 1, `a right piece at ${ev.centroid}`);
      sides[ev.strike] += 1;
    }
  }
  assert.ok(sides[0] > 0 && sides[1] > 0, JSON.stringify(sides));
  assert.equal(f.body(f.bodyCount), null);
  // The state JSON's events carry the same.
  const frag = JSON.parse(f.stateJson()).events.filter((e) => e.kind === 'fragment_detached');
  const t = f.time;
  f.seek(0);
  f.propagate(t);
  const again = f.drainEvents().filter((e) => e.kind === 'fragment_detached');
  assert.deepEqual(again.map((e) => [e.body, e.parent, e.strike]), frag.map((e) => [e.body, e.parent, e.strike]));
  f.free();
});

test('crackEdges and crackBodies give each crack segment its edge and the bodies beside it', () => {
  const f = wall();
  f.strike(200, 200, 0, -1, 150);
  for (let i = 0; i < 30; i++) f.step();
  const state = JSON.parse(f.stateJson());
  const segments = f.crackSegments(), edges = f.crackEdges(), bodies = f.crackBodies(), cells = f.cellBodies();
  assert.ok(edges.length > 50 && state.tips.length > 0, `${edges.length} segments, ${state.tips.length} tips`);
  assert.equal(segments.length, 4 * edges.length);
  assert.equal(bodies.length, 2 * edges.length);
  let between = 0;
  for (let i = 0; i < edges.length; i++) {
    const edge = state.edges[edges[i]];
    // The segment starts at one of its edge's nodes and runs along it.
    const [a, b] = edge.nodes.map((n) => state.nodes[n].pos);
    const from = [segments[4 * i], segments[4 * i + 1]], to = [segments[4 * i + 2], segments[4 * i + 3]];
    const start = [a, b].find((p) => p[0] === from[0] && p[1] === from[1]);
    assert.ok(start, `segment ${i} starts at a node of edge ${edges[i]}`);
    const end = start === a ? b : a;
    const cross = (to[0] - start[0]) * (end[1] - start[1]) - (to[1] - start[1]) * (end[0] - start[0]);
    assert.ok(Math.abs(cross) < 1e-9 * edge.length * edge.length, `segment ${i} lies on its edge`);
    assert.deepEqual([bodies[2 * i], bodies[2 * i + 1]], edge.cells.map((c) => cells[c]));
    between += bodies[2 * i] !== bodies[2 * i + 1];
  }
  assert.ok(between > 0, 'some cracks run between two bodies');
  // Whole cracks first, in the order their edges cracked.
  const cracked = state.events.filter((e) => e.kind === 'edge_cracked').map((e) => e.edge);
  assert.deepEqual([...edges.slice(0, cracked.length)], cracked);
  f.free();
});

/**
 * A low wall anchored at its left end, cut through so that its right half falls off (on
 * Bridson's pattern of this seed, as crate/tests/game.rs).
 */
function withAPiece() {
  const f = new Fracture([[0, 0], [400, 0], [400, 60], [0, 60]], { cellSize: 12, seed: 7, sampler: 'bridson', anchors: [[5, 5]] });
  f.strike(200, 60, 0, -1, 70);
  f.propagate(400);
  const piece = f.bodies().map((b, i) => [b, i]).filter(([b]) => !b.main).sort(([a], [b]) => b.cells.length - a.cells.length)[0][1];
  return { f, piece };
}

test('strikeMoved strikes a piece where it is shown, by the row render takes', () => {
  const { f, piece } = withAPiece();
  const info = f.body(piece);
  assert.ok(info.cells.length >= 20);
  const state = JSON.parse(f.stateJson());
  const [dx, dy, angle] = [37.5, -80.25, 0.7];
  const [c, s] = [Math.cos(angle), Math.sin(angle)];
  const turn = ([x, y]) => [c * x - s * y, s * x + c * y];
  for (const cell of info.cells.slice(0, 8)) {
    const p = centroid(state.cells[cell].polygon);
    const rel = turn([p[0] - info.centroid[0], p[1] - info.centroid[1]]);
    const world = [rel[0] + info.centroid[0] + dx, rel[1] + info.centroid[1] + dy];
    const dir = turn([0.2, -1]);
    const a = runOn(f), b = runOn(f);
    const k = a.strikeMoved(new Float64Array([piece, dx, dy, angle]), world[0], world[1], dir[0], dir[1]);
    b.strike(p[0], p[1], 0.2, -1);
    const [sa, sb] = [a, b].map((g) => JSON.parse(g.stateJson()).strikes[k]);
    assert.equal(sa.root, sb.root, `cell ${cell}`);
    assert.ok(Math.hypot(sa.point[0] - p[0], sa.point[1] - p[1]) < 1e-9);
    a.free();
    b.free();
  }
  // A plain array row, unmoved: exactly strike().
  const a = runOn(f), b = runOn(f);
  const p = centroid(state.cells[info.cells[0]].polygon);
  a.strikeMoved([piece, 0, 0, 0], p[0], p[1], 0, -1);
  b.strike(p[0], p[1], 0, -1);
  a.propagate(100);
  b.propagate(100);
  assert.equal(a.stateJson(), b.stateJson());
  for (const g of [a, b, f]) g.free();
});

/** A twin of `f`: the same wall, the same strike, the same time. */
function runOn(f) {
  const { f: g } = withAPiece();
  assert.equal(g.stateJson(), f.stateJson());
  return g;
}

test('anchors: a polyline along the foot, as pairs or a Float64Array, and the old point form', () => {
  const foot = wall({ anchors: [[[0, 0], [400, 0]]] });
  const flat = wall({ anchors: [new Float64Array([0, 0, 400, 0])] });
  for (const f of [foot, flat]) {
    f.strike(200, 200, 0, -1);
    f.propagate(1000);
  }
  assert.equal(foot.stateJson(), flat.stateJson());
  // The main body holds cells of the foot.
  const state = JSON.parse(foot.stateJson());
  const main = state.bodies.findIndex((b) => b.main);
  const onFoot = state.cells.filter((c) => c.body === main && c.polygon.some(([, y]) => y === 0));
  assert.ok(onFoot.length > 0);
  const point = wall({ anchors: [[200, 2]] }), points = wall({ anchors: new Float64Array([200, 2]) });
  assert.equal(point.stateJson(), points.stateJson());
  for (const f of [foot, flat, point, points]) f.free();
});

test('the step size has one name, stepSize, and step is still read as it', () => {
  const a = wall({ stepSize: 2.5 }), b = wall({ step: 2.5 });
  assert.equal(a.stepSize, 2.5);
  assert.equal(b.stepSize, 2.5);
  assert.throws(() => wall({ stepSize: 2, step: 2 }), { message: 'give option stepSize or its old name step, not both' });
  for (const f of [a, b]) {
    f.strike(200, 199, 0, -1);
    for (let i = 0; i < 10; i++) f.step();
  }
  assert.equal(a.stateJson(), b.stateJson());
  assert.equal(a.time, 25);
  a.free();
  b.free();
});
