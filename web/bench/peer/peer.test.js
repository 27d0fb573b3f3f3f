// node --test web/bench/peer/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  samplePoisson, buildPattern, strikeAndPropagate, Propagation, nearestNode,
  directionFactor, directedWeight, mulberry32,
} from './peer.js';

const R = 10;

/** @param {number} side @param {number} seed */
function pattern(side, seed = 1) {
  return buildPattern(samplePoisson(side, side, R, seed), side, side);
}

const small = pattern(150, 7); // ≈200 cells
const medium = pattern(600, 3); // ≈3000 cells
const rect = buildPattern(samplePoisson(500, 230, R, 11), 500, 230);

test('mulberry32 is deterministic and in [0,1)', () => {
  const a = mulberry32(42), b = mulberry32(42);
  for (let i = 0; i < 1000; i++) {
    const x = a();
    assert.equal(x, b());
    assert.ok(x >= 0 && x < 1);
  }
});

test('Poisson sites: inside, at least cellSize apart, same seed same sites', () => {
  const side = 300;
  const s = samplePoisson(side, side, R, 5);
  assert.deepEqual(s, samplePoisson(side, side, R, 5));
  assert.notDeepEqual(s, samplePoisson(side, side, R, 6));
  const n = s.length / 2;
  for (let i = 0; i < n; i++) {
    assert.ok(s[2 * i] >= 0 && s[2 * i] < side && s[2 * i + 1] >= 0 && s[2 * i + 1] < side);
    for (let j = i + 1; j < n; j++) {
      const d = Math.hypot(s[2 * i] - s[2 * j], s[2 * i + 1] - s[2 * j + 1]);
      assert.ok(d >= R * (1 - 1e-12), `sites ${i},${j} at ${d}`);
    }
  }
});

for (const [name, p] of [['small', small], ['medium', medium], ['rect', rect]]) {
  test(`${name}: one cell per site, areas sum to the square`, () => {
    const { cells, sites, width, height } = p;
    assert.equal(cells.count, sites.length / 2);
    let total = 0;
    for (let i = 0; i < cells.count; i++) {
      const a = cells.offsets[i], b = cells.offsets[i + 1];
      assert.ok(b - a >= 3, `cell ${i} has ${b - a} vertices`);
      let area = 0;
      for (let k = a; k < b; k++) {
        const l = k + 1 < b ? k + 1 : a;
        area += cells.coords[2 * k] * cells.coords[2 * l + 1] - cells.coords[2 * l] * cells.coords[2 * k + 1];
      }
      area = Math.abs(area) / 2;
      assert.ok(area > 0);
      total += area;
    }
    assert.ok(Math.abs(total - width * height) / (width * height) <= 1e-9, `area ${total}`);
  });

  test(`${name}: every edge separates two distinct neighbouring cells`, () => {
    const { edgeCells, edges, edgeCount, lengths } = p;
    const seen = new Set();
    for (let k = 0; k < edgeCount; k++) {
      const c = edgeCells[2 * k], d = edgeCells[2 * k + 1];
      assert.notEqual(c, d);
      assert.notEqual(edges[2 * k], edges[2 * k + 1]);
      assert.ok(lengths[k] > 0);
      const key = Math.min(c, d) * 1e7 + Math.max(c, d);
      assert.ok(!seen.has(key), 'two edges between the same pair of cells');
      seen.add(key);
    }
  });

  test(`${name}: nodes inside, interior nodes degree 3, surface nodes on the border with degree 1`, () => {
    const { nodes, surface, nodeCount, adjOffsets, width, height } = p;
    let interior = 0;
    for (let u = 0; u < nodeCount; u++) {
      const x = nodes[2 * u], y = nodes[2 * u + 1];
      assert.ok(x >= 0 && x <= width && y >= 0 && y <= height);
      const deg = adjOffsets[u + 1] - adjOffsets[u];
      if (surface[u]) {
        assert.ok(x === 0 || x === width || y === 0 || y === height, `surface node ${u} off the border`);
        assert.equal(deg, 1);
      } else {
        assert.equal(deg, 3, `interior node ${u} has degree ${deg}`);
        interior++;
      }
    }
    assert.ok(interior > 0);
  });

  test(`${name}: edges lie on the boundaries of both their cells`, () => {
    const { cells, nodes, edges, edgeCells, edgeCount } = p;
    const onPolygon = (/** @type {number} */ c, /** @type {number} */ x, /** @type {number} */ y) => {
      for (let k = cells.offsets[c]; k < cells.offsets[c + 1]; k++) {
        if (Math.hypot(cells.coords[2 * k] - x, cells.coords[2 * k + 1] - y) < 1e-7) return true;
      }
      return false;
    };
    for (let k = 0; k < edgeCount; k++) {
      for (const n of [edges[2 * k], edges[2 * k + 1]]) {
        const x = nodes[2 * n], y = nodes[2 * n + 1];
        assert.ok(onPolygon(edgeCells[2 * k], x, y), `edge ${k} node ${n} not on cell`);
        assert.ok(onPolygon(edgeCells[2 * k + 1], x, y), `edge ${k} node ${n} not on cell`);
      }
    }
  });

  test(`${name}: every cell polygon vertex is a node or a corner of the square`, () => {
    const { cells, nodes, nodeCount, width, height } = p;
    const key = (/** @type {number} */ x, /** @type {number} */ y) => `${Math.round(x * 1e6)},${Math.round(y * 1e6)}`;
    const set = new Set();
    for (let u = 0; u < nodeCount; u++) set.add(key(nodes[2 * u], nodes[2 * u + 1]));
    for (const [x, y] of [[0, 0], [width, 0], [0, height], [width, height]]) set.add(key(x, y));
    let misses = 0;
    for (let k = 0; k < cells.coords.length / 2; k++) {
      if (!set.has(key(cells.coords[2 * k], cells.coords[2 * k + 1]))) misses++;
    }
    assert.equal(misses, 0);
  });
}

test('direction factor: α along F, β across, γ against', () => {
  assert.equal(directionFactor(1, 2, 0.2, 1), 2);
  assert.equal(directionFactor(0, 2, 0.2, 1), 0.2);
  assert.equal(directionFactor(-1, 2, 0.2, 1), 1);
  assert.ok(Math.abs(directionFactor(0.5, 2, 0.2, 1) - 1.1) < 1e-15);
  assert.ok(Math.abs(directionFactor(-0.5, 2, 0.2, 1) - 0.6) < 1e-15);
  // W depends on the direction of travel
  assert.ok(Math.abs(directedWeight(0, 3, 3, 0, 1, 0.7, 2.5, 1.0) - 2.1) < 1e-12);
  assert.ok(Math.abs(directedWeight(0, -3, 3, 0, 1, 0.7, 2.5, 1.0) - 3) < 1e-12);
  assert.ok(Math.abs(directedWeight(3, 0, 3, 0, 1, 0.7, 2.5, 1.0) - 7.5) < 1e-12);
});

test('nearest node matches a linear scan', () => {
  const rng = mulberry32(99);
  for (const p of [small, medium, rect]) {
    for (let q = 0; q < 300; q++) {
      const x = (rng() * 1.4 - 0.2) * p.width, y = (rng() * 1.4 - 0.2) * p.height;
      let best = Infinity;
      for (let u = 0; u < p.nodeCount; u++) {
        best = Math.min(best, Math.hypot(p.nodes[2 * u] - x, p.nodes[2 * u + 1] - y));
      }
      const n = nearestNode(p, x, y);
      assert.equal(Math.hypot(p.nodes[2 * n] - x, p.nodes[2 * n + 1] - y), best);
    }
  }
});

/**
 * O(n²) Dijkstra on a dense directed weight matrix.
 * @param {import('./peer.js').Pattern} p @param {number} root
 * @param {number[]} F @param {number} a @param {number} b @param {number} g
 */
function bruteDijkstra(p, root, F, a, b, g) {
  const n = p.nodeCount;
  const W = new Float64Array(n * n).fill(Infinity);
  const fl = Math.hypot(F[0], F[1]);
  const fx = F[0] / fl, fy = F[1] / fl;
  for (let k = 0; k < p.edgeCount; k++) {
    const u = p.edges[2 * k], v = p.edges[2 * k + 1];
    const dx = p.nodes[2 * v] - p.nodes[2 * u], dy = p.nodes[2 * v + 1] - p.nodes[2 * u + 1];
    const len = Math.hypot(dx, dy);
    W[u * n + v] = len * directionFactor((dx * fx + dy * fy) / len, a, b, g);
    W[v * n + u] = len * directionFactor((-dx * fx - dy * fy) / len, a, b, g);
  }
  const dist = new Float64Array(n).fill(Infinity);
  const done = new Uint8Array(n);
  dist[root] = 0;
  for (;;) {
    let u = -1;
    for (let i = 0; i < n; i++) if (!done[i] && (u < 0 || dist[i] < dist[u])) u = i;
    if (u < 0 || dist[u] === Infinity) break;
    done[u] = 1;
    for (let v = 0; v < n; v++) {
      const w = W[u * n + v];
      if (w !== Infinity && dist[u] + w < dist[v]) dist[v] = dist[u] + w;
    }
  }
  return dist;
}

test('Dijkstra distances match a brute-force O(n²) Dijkstra (~200 cells)', () => {
  assert.ok(small.cells.count > 150 && small.cells.count < 300, `${small.cells.count} cells`);
  const cases = [
    { point: [75, 0], dir: [0, 1], alpha: 1, beta: 1, gamma: 1 },
    { point: [75, 0], dir: [0, 1], alpha: 2.0, beta: 0.2, gamma: 1.0 },
    { point: [75, 0], dir: [0, 1], alpha: 0.7, beta: 2.5, gamma: 1.0 },
    { point: [30, 120], dir: [1, -0.5], alpha: 1.3, beta: 0.6, gamma: 3.0 },
  ];
  for (const c of cases) {
    const strike = /** @type {import('./peer.js').Strike} */ (c);
    const got = strikeAndPropagate(small, strike);
    const root = nearestNode(small, c.point[0], c.point[1]);
    const want = bruteDijkstra(small, root, c.dir, c.alpha, c.beta, c.gamma);
    assert.equal(got[root], 0);
    let finite = 0;
    for (let i = 0; i < want.length; i++) {
      if (want[i] === Infinity) { assert.equal(got[i], Infinity); continue; }
      finite++;
      assert.ok(Math.abs(got[i] - want[i]) <= 1e-9 * Math.max(1, want[i]), `node ${i}: ${got[i]} vs ${want[i]}`);
    }
    assert.ok(finite > small.nodeCount * 0.9);
  }
});

test('isotropic distances are at least the Euclidean distance to the root', () => {
  for (const p of [small, medium, rect]) {
    const d = strikeAndPropagate(p, { point: [p.width / 2, 0], dir: [0, 1] });
    const root = nearestNode(p, p.width / 2, 0);
    const rx = p.nodes[2 * root], ry = p.nodes[2 * root + 1];
    for (let i = 0; i < p.nodeCount; i++) {
      if (d[i] === Infinity) continue;
      const e = Math.hypot(p.nodes[2 * i] - rx, p.nodes[2 * i + 1] - ry);
      assert.ok(d[i] >= e * (1 - 1e-12), `node ${i}: ${d[i]} < ${e}`);
    }
  }
});

test('anisotropic material: (2, 0.2, 1) spreads across the force, (0.7, 2.5, 1) along it', () => {
  const p = medium;
  const reach = 150;
  const spread = (/** @type {number} */ a, /** @type {number} */ b, /** @type {number} */ g) => {
    const d = strikeAndPropagate(p, { point: [p.width / 2, 0], dir: [0, 1], alpha: a, beta: b, gamma: g, reach });
    let mx = 0, my = 0; // extents across and along the force
    for (let i = 0; i < p.nodeCount; i++) {
      if (d[i] === Infinity) continue;
      mx = Math.max(mx, Math.abs(p.nodes[2 * i] - p.width / 2));
      my = Math.max(my, p.nodes[2 * i + 1]);
    }
    return mx / my;
  };
  const iso = spread(1, 1, 1);
  assert.ok(iso > 0.8 && iso < 1.2, `isotropic ${iso}`);
  assert.ok(spread(2.0, 0.2, 1.0) > 1.6 * iso);
  assert.ok(spread(0.7, 2.5, 1.0) < 0.7 * iso);
});

test('reach: nothing at or beyond R separates', () => {
  const p = medium;
  const full = strikeAndPropagate(p, { point: [300, 300], dir: [1, 1] });
  const part = strikeAndPropagate(p, { point: [300, 300], dir: [1, 1], reach: 120 });
  for (let i = 0; i < p.nodeCount; i++) {
    if (full[i] < 120) assert.equal(part[i], full[i]);
    else assert.equal(part[i], Infinity);
  }
});

test('many small steps give the same state as one step', () => {
  for (const p of [small, medium]) {
    const strike = /** @type {import('./peer.js').Strike} */ ({ point: [p.width / 2, 0], dir: [0, 1], alpha: 2, beta: 0.2, gamma: 1 });
    const T = p.width * 0.8;
    const one = new Propagation(p, strike);
    const r1 = one.step(T);
    const many = new Propagation(p, strike);
    let sep = 0, crk = 0;
    for (let i = 0; i < 1000; i++) {
      const r = many.step(T / 1000);
      sep += r.separated;
      crk += r.cracked;
    }
    const t = many.t;
    // sum of 1000 × T/1000 may differ from T in the last bit; compare at the same t
    const ref = new Propagation(p, strike);
    const rr = ref.advanceTo(t);
    assert.equal(sep, rr.separated);
    assert.equal(crk, rr.cracked);
    assert.deepEqual(many.settled, ref.settled);
    assert.ok(Math.abs(r1.separated - rr.separated) <= 2);
    assert.ok(sep > 0 && sep < p.nodeCount);

    // separated set is exactly {v : dist(v) < t}; cracked = edges with both ends separated
    const d = strikeAndPropagate(p, strike);
    let cracked = 0;
    for (let i = 0; i < p.nodeCount; i++) assert.equal(many.settled[i] === 1, d[i] < t, `node ${i}`);
    for (let k = 0; k < p.edgeCount; k++) {
      if (many.settled[p.edges[2 * k]] && many.settled[p.edges[2 * k + 1]]) cracked++;
    }
    assert.equal(crk, cracked);
    assert.equal(many.crackedCount, cracked);
  }
});

test('lazy: a step settles only the nodes it separates', () => {
  const p = medium;
  const prop = new Propagation(p, { point: [300, 0], dir: [0, 1] });
  assert.equal(prop.separatedCount, 0);
  const r = prop.step(R);
  assert.ok(r.separated > 0 && r.separated < 20, `${r.separated}`);
  let settled = 0;
  for (const s of prop.settled) settled += s;
  assert.equal(settled, r.separated);
  for (let i = 0; i < prop.separatedCount; i++) assert.ok(prop.dist[prop.order[i]] < R);
});

test('propagating to the end separates every node reachable from the root', () => {
  const p = medium;
  const prop = new Propagation(p, { point: [300, 0], dir: [0, 1] });
  let steps = 0;
  while (!prop.exhausted) { prop.step(R); steps++; }
  assert.ok(steps > 10);
  // unreachable nodes can only be small components cut off by the border
  // (a Voronoi edge across a corner of the square)
  for (let u = 0; u < p.nodeCount; u++) {
    if (prop.settled[u]) continue;
    assert.equal(p.surface[u], 1);
  }
  assert.ok(prop.separatedCount >= p.nodeCount - 8);
});
