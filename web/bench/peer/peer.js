// JavaScript peer of kiretsu's core, for side-by-side benchmarks.
//
// The same job as the Rust/wasm engine (SPEC §1–3, model A), written the way a
// competent JS developer would: glue the best-known npm libraries together and
// write the rest tightly with typed arrays.
//
//   sampling     fast-2d-poisson-disk-sampling (seeded by mulberry32)
//   Voronoi      d3-delaunay (Delaunator inside; Voronoi clipped to the square)
//   graph        built from Delaunator's halfedges + d3's circumcenters, so a
//                Voronoi vertex shared by three cells is one node index
//   Dijkstra     flatqueue binary heap, lazy (a step settles only dist < t)
//
// Coordinates are y-down or y-up alike: nothing here depends on orientation.

import FastPoissonDiskSampling from 'fast-2d-poisson-disk-sampling';
import { Delaunay } from 'd3-delaunay';
import FlatQueue from 'flatqueue';

// ---------------------------------------------------------------------------
// PRNG

/**
 * mulberry32: tiny, fast, good-enough 32-bit PRNG returning floats in [0, 1).
 * @param {number} seed any number; only its low 32 bits matter
 * @returns {() => number}
 */
export function mulberry32(seed) {
  let a = seed >>> 0;
  return function next() {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// ---------------------------------------------------------------------------
// 1. Sites

/**
 * Poisson-disk sites in [0,width)×[0,height) with minimum distance `cellSize`
 * and k = 30 tries, by fast-2d-poisson-disk-sampling (a modified Bridson).
 * @param {number} width
 * @param {number} height
 * @param {number} cellSize minimum distance between sites
 * @param {number} seed
 * @returns {Float64Array} x,y pairs
 */
export function samplePoisson(width, height, cellSize, seed) {
  const sampler = new FastPoissonDiskSampling(
    { shape: [width, height], radius: cellSize, tries: 30 },
    mulberry32(seed),
  );
  const pts = sampler.fill();
  const out = new Float64Array(pts.length * 2);
  for (let i = 0; i < pts.length; i++) {
    const p = pts[i];
    out[2 * i] = p[0];
    out[2 * i + 1] = p[1];
  }
  return out;
}

// ---------------------------------------------------------------------------
// 2. Pattern: cells, nodes, edges, adjacency

/**
 * @typedef {object} Cells
 * @property {number} count number of cells (= number of sites)
 * @property {Uint32Array} offsets polygon i is coords[2*offsets[i] .. 2*offsets[i+1])
 * @property {Float64Array} coords x,y of every cell polygon vertex (ring not closed)
 */

/**
 * @typedef {object} Pattern
 * @property {number} width
 * @property {number} height
 * @property {Float64Array} sites x,y pairs
 * @property {Cells} cells clipped Voronoi cell polygons (d3-delaunay)
 * @property {number} nodeCount
 * @property {Float64Array} nodes x,y pairs
 * @property {Uint8Array} surface 1 for a node on the square's border
 * @property {number} edgeCount
 * @property {Uint32Array} edges node a, node b pairs
 * @property {Uint32Array} edgeCells cell c, cell d pairs (the two cells an edge separates)
 * @property {Float64Array} lengths Euclidean length of each edge (W_org)
 * @property {Uint32Array} adjOffsets CSR: neighbours of u are at [adjOffsets[u], adjOffsets[u+1])
 * @property {Uint32Array} adjNodes CSR: neighbour node
 * @property {Uint32Array} adjEdges CSR: edge index to that neighbour
 * @property {NodeGrid} grid bucket grid over nodes for nearest-node queries
 */

/**
 * @typedef {object} NodeGrid
 * @property {number} gx
 * @property {number} gy
 * @property {number} bw bucket width
 * @property {number} bh bucket height
 * @property {Uint32Array} start CSR offsets per bucket (gx*gy + 1)
 * @property {Uint32Array} items node indices
 */

/** Growable Float64Array for x,y pairs. */
class PointBuffer {
  /** @param {number} capacity in points */
  constructor(capacity) {
    this.data = new Float64Array(Math.max(16, capacity) * 2);
    this.length = 0;
  }
  /** @param {number} x @param {number} y @returns {number} index */
  push(x, y) {
    if (2 * this.length + 2 > this.data.length) {
      const d = new Float64Array(this.data.length * 2);
      d.set(this.data);
      this.data = d;
    }
    this.data[2 * this.length] = x;
    this.data[2 * this.length + 1] = y;
    return this.length++;
  }
}

/**
 * Build the fracture pattern of `sites` in the square [0,width]×[0,height].
 *
 * Cells are d3-delaunay's clipped Voronoi polygons. The graph is built from the
 * same triangulation: a Voronoi vertex is the circumcenter of a Delaunay
 * triangle (one node per triangle whose circumcenter is inside the square), a
 * Voronoi edge is the dual of a Delaunay edge (halfedge pair → segment between
 * two circumcenters; hull halfedge → ray). Each Voronoi edge is clipped to the
 * square (Liang–Barsky); an end that was cut becomes a new surface node. The
 * square's own border is not an edge.
 *
 * @param {Float64Array} sites x,y pairs, inside the square
 * @param {number} width
 * @param {number} height
 * @returns {Pattern}
 */
export function buildPattern(sites, width, height) {
  const delaunay = new Delaunay(sites);
  const voronoi = delaunay.voronoi([0, 0, width, height]);
  const { triangles, halfedges } = delaunay;
  const circ = voronoi.circumcenters;
  const nSites = sites.length / 2;
  const nTri = triangles.length / 3;

  // --- cells (d3's public API)
  const cellOffsets = new Uint32Array(nSites + 1);
  const cellCoords = new PointBuffer(nSites * 7);
  for (let i = 0; i < nSites; i++) {
    const poly = voronoi.cellPolygon(i);
    if (poly) {
      // d3 closes the ring by repeating the first point
      for (let k = 0, n = poly.length - 1; k < n; k++) cellCoords.push(poly[k][0], poly[k][1]);
    }
    cellOffsets[i + 1] = cellCoords.length;
  }

  // --- nodes from circumcenters inside the closed square
  const nodeOfTri = new Int32Array(nTri);
  const nodes = new PointBuffer(nTri + 64);
  for (let t = 0; t < nTri; t++) {
    const x = circ[2 * t], y = circ[2 * t + 1];
    if (x >= 0 && x <= width && y >= 0 && y <= height) nodeOfTri[t] = nodes.push(x, y);
    else nodeOfTri[t] = -1;
  }
  const interiorNodes = nodes.length;

  // --- edges: one per Delaunay edge whose dual piece meets the square
  const maxEdges = (halfedges.length + delaunay.hull.length) / 2;
  const edges = new Uint32Array(maxEdges * 2);
  const edgeCells = new Uint32Array(maxEdges * 2);
  const lengths = new Float64Array(maxEdges);
  let nEdges = 0;

  for (let e = 0, nh = halfedges.length; e < nh; e++) {
    const o = halfedges[e];
    if (o !== -1 && o < e) continue; // each pair once
    const ta = (e / 3) | 0;
    const ax = circ[2 * ta], ay = circ[2 * ta + 1];
    const c = triangles[e];
    const d = triangles[e % 3 === 2 ? e - 2 : e + 1];
    let dx, dy, tmax, tb = -1;
    if (o !== -1) {
      tb = (o / 3) | 0;
      dx = circ[2 * tb] - ax;
      dy = circ[2 * tb + 1] - ay;
      tmax = 1;
    } else {
      // hull edge c→d: ray from the circumcenter, perpendicular to cd, away
      // from the triangle's third vertex
      const px = sites[2 * c], py = sites[2 * c + 1];
      const qx = sites[2 * d], qy = sites[2 * d + 1];
      const r = triangles[e % 3 === 0 ? e + 2 : e - 1];
      dx = qy - py;
      dy = px - qx;
      if (dx * (sites[2 * r] - px) + dy * (sites[2 * r + 1] - py) > 0) { dx = -dx; dy = -dy; }
      tmax = Infinity;
    }
    const na = nodeOfTri[ta];
    const nb = tb >= 0 ? nodeOfTri[tb] : -1;
    let u, v;
    if (na >= 0 && nb >= 0) {
      u = na; v = nb; // both ends inside: the square is convex
    } else {
      // Liang–Barsky on [0, tmax]; remember which side cut each end so the
      // cut point lies exactly on the border
      let t0 = 0, t1 = tmax, s0 = 0, s1 = 0; // side: 1 x-border, 2 y-border
      let x0b = 0, x1b = 0, y0b = 0, y1b = 0;
      if (dx === 0) { if (ax < 0 || ax > width) continue; }
      else {
        const lo = dx > 0 ? 0 : width, hi = dx > 0 ? width : 0;
        const a = (lo - ax) / dx, b = (hi - ax) / dx;
        if (a > t0) { t0 = a; s0 = 1; x0b = lo; }
        if (b < t1) { t1 = b; s1 = 1; x1b = hi; }
      }
      if (dy === 0) { if (ay < 0 || ay > height) continue; }
      else {
        const lo = dy > 0 ? 0 : height, hi = dy > 0 ? height : 0;
        const a = (lo - ay) / dy, b = (hi - ay) / dy;
        if (a > t0) { t0 = a; s0 = 2; y0b = lo; }
        if (b < t1) { t1 = b; s1 = 2; y1b = hi; }
      }
      if (na >= 0) t0 = 0;
      if (!(t0 < t1)) continue; // misses the square (or only touches it)
      u = na >= 0 ? na : nodes.push(
        s0 === 1 ? x0b : clampTo(ax + t0 * dx, width),
        s0 === 2 ? y0b : clampTo(ay + t0 * dy, height));
      v = nb >= 0 ? nb : nodes.push(
        s1 === 1 ? x1b : clampTo(ax + t1 * dx, width),
        s1 === 2 ? y1b : clampTo(ay + t1 * dy, height));
    }
    edges[2 * nEdges] = u;
    edges[2 * nEdges + 1] = v;
    edgeCells[2 * nEdges] = c;
    edgeCells[2 * nEdges + 1] = d;
    const nd = nodes.data;
    lengths[nEdges] = Math.hypot(nd[2 * v] - nd[2 * u], nd[2 * v + 1] - nd[2 * u + 1]);
    nEdges++;
  }

  const nNodes = nodes.length;
  const nodeXY = nodes.data.slice(0, 2 * nNodes);
  const surface = new Uint8Array(nNodes);
  surface.fill(1, interiorNodes);

  // --- CSR adjacency
  const adjOffsets = new Uint32Array(nNodes + 1);
  for (let i = 0; i < 2 * nEdges; i++) adjOffsets[edges[i] + 1]++;
  for (let i = 0; i < nNodes; i++) adjOffsets[i + 1] += adjOffsets[i];
  const fill = adjOffsets.slice(0, nNodes);
  const adjNodes = new Uint32Array(2 * nEdges);
  const adjEdges = new Uint32Array(2 * nEdges);
  for (let k = 0; k < nEdges; k++) {
    const a = edges[2 * k], b = edges[2 * k + 1];
    let p = fill[a]++;
    adjNodes[p] = b; adjEdges[p] = k;
    p = fill[b]++;
    adjNodes[p] = a; adjEdges[p] = k;
  }

  return {
    width,
    height,
    sites,
    cells: { count: nSites, offsets: cellOffsets, coords: cellCoords.data.slice(0, 2 * cellCoords.length) },
    nodeCount: nNodes,
    nodes: nodeXY,
    surface,
    edgeCount: nEdges,
    edges: edges.slice(0, 2 * nEdges),
    edgeCells: edgeCells.slice(0, 2 * nEdges),
    lengths: lengths.slice(0, nEdges),
    adjOffsets,
    adjNodes,
    adjEdges,
    grid: buildNodeGrid(nodeXY, nNodes, width, height),
  };
}

/** Snap a clipped coordinate that rounding pushed a hair outside [0, max]. */
function clampTo(x, max) {
  return x < 0 ? 0 : x > max ? max : x;
}

/**
 * Bucket grid over the nodes (≈2 nodes per bucket) for nearest-node queries.
 * @param {Float64Array} xy @param {number} n @param {number} width @param {number} height
 * @returns {NodeGrid}
 */
function buildNodeGrid(xy, n, width, height) {
  const gx = Math.max(1, Math.round(Math.sqrt((n / 2) * (width / height))));
  const gy = Math.max(1, Math.round(n / 2 / gx));
  const bw = width / gx, bh = height / gy;
  const start = new Uint32Array(gx * gy + 1);
  const bucket = new Uint32Array(n);
  for (let i = 0; i < n; i++) {
    const bx = Math.min(gx - 1, (xy[2 * i] / bw) | 0);
    const by = Math.min(gy - 1, (xy[2 * i + 1] / bh) | 0);
    const b = by * gx + bx;
    bucket[i] = b;
    start[b + 1]++;
  }
  for (let b = 0; b < gx * gy; b++) start[b + 1] += start[b];
  const fill = start.slice(0, gx * gy);
  const items = new Uint32Array(n);
  for (let i = 0; i < n; i++) items[fill[bucket[i]]++] = i;
  return { gx, gy, bw, bh, start, items };
}

/**
 * Index of the node nearest to (x, y) (exact; ring search on the bucket grid).
 * @param {Pattern} pattern @param {number} x @param {number} y
 * @returns {number} node index, -1 if the pattern has no nodes
 */
export function nearestNode(pattern, x, y) {
  const { nodes } = pattern;
  const { gx, gy, bw, bh, start, items } = pattern.grid;
  const cx = Math.max(0, Math.min(gx - 1, Math.floor(x / bw)));
  const cy = Math.max(0, Math.min(gy - 1, Math.floor(y / bh)));
  let best = -1, bestD = Infinity;
  const scan = (/** @type {number} */ b) => {
    for (let k = start[b], end = start[b + 1]; k < end; k++) {
      const i = items[k];
      const dx = nodes[2 * i] - x, dy = nodes[2 * i + 1] - y;
      const d = dx * dx + dy * dy;
      if (d < bestD) { bestD = d; best = i; }
    }
  };
  for (let r = 0; ; r++) {
    const x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
    for (let by = Math.max(0, y0); by <= Math.min(gy - 1, y1); by++) {
      if (by === y0 || by === y1) {
        for (let bx = Math.max(0, x0); bx <= Math.min(gx - 1, x1); bx++) scan(by * gx + bx);
      } else {
        if (x0 >= 0) scan(by * gx + x0);
        if (x1 <= gx - 1 && x1 !== x0) scan(by * gx + x1);
      }
    }
    // every node not yet scanned lies beyond one of the block's inner sides
    let lb = Infinity;
    if (x0 > 0) lb = Math.min(lb, x - x0 * bw);
    if (x1 < gx - 1) lb = Math.min(lb, (x1 + 1) * bw - x);
    if (y0 > 0) lb = Math.min(lb, y - y0 * bh);
    if (y1 < gy - 1) lb = Math.min(lb, (y1 + 1) * bh - y);
    if (lb === Infinity || (best >= 0 && bestD <= lb * lb)) break;
  }
  return best;
}

// ---------------------------------------------------------------------------
// 3. Strike and propagation (model A)

/**
 * @typedef {object} Strike
 * @property {[number, number]} point strike point p
 * @property {[number, number]} dir force direction F (normalised here)
 * @property {number} [alpha] factor along F (default 1)
 * @property {number} [beta] factor across F (default 1)
 * @property {number} [gamma] factor against F (default 1)
 * @property {number} [reach] largest propagation distance R (default ∞)
 */

/**
 * SPEC eq. (1)–(2): the factor C for s = E·F.
 * @param {number} s @param {number} alpha @param {number} beta @param {number} gamma
 */
export function directionFactor(s, alpha, beta, gamma) {
  return s >= 0 ? (alpha - beta) * s + beta : (beta - gamma) * s + beta;
}

/**
 * W_new(u→v) = len · C(E·F), E = normalise(v − u).
 * @param {number} dx v.x − u.x @param {number} dy v.y − u.y @param {number} len |v − u|
 * @param {number} fx @param {number} fy normalised force
 * @param {number} alpha @param {number} beta @param {number} gamma
 */
export function directedWeight(dx, dy, len, fx, fy, alpha, beta, gamma) {
  if (len === 0) return 0;
  const s = (dx * fx + dy * fy) / len;
  return len * (s >= 0 ? (alpha - beta) * s + beta : (beta - gamma) * s + beta);
}

/**
 * Lazy Dijkstra from the strike's root. Time t is weighted distance; a node
 * separates once dist < min(t, R); an edge cracks once both its nodes have
 * separated (model A). A step settles only the nodes it separates.
 */
export class Propagation {
  /**
   * @param {Pattern} pattern
   * @param {Strike} strike
   */
  constructor(pattern, strike) {
    const { point, dir, alpha = 1, beta = 1, gamma = 1, reach = Infinity } = strike;
    if (!(alpha > 0 && beta > 0 && gamma > 0)) throw new RangeError('alpha, beta, gamma must be > 0');
    const fl = Math.hypot(dir[0], dir[1]);
    if (!(fl > 0)) throw new RangeError('dir must be non-zero');
    this.pattern = pattern;
    this.fx = dir[0] / fl;
    this.fy = dir[1] / fl;
    this.alpha = alpha;
    this.beta = beta;
    this.gamma = gamma;
    this.reach = reach;
    this.t = 0;
    const n = pattern.nodeCount;
    /** tentative (final once settled) distances */
    this.dist = new Float64Array(n).fill(Infinity);
    /** 1 once separated */
    this.settled = new Uint8Array(n);
    /** @type {number[]} separated nodes, in order of separation (grows as needed) */
    this.order = [];
    /** @type {number[]} cracked edges, in order of cracking (grows as needed) */
    this.crackedEdges = [];
    /** @type {FlatQueue<number>} */
    this.heap = new FlatQueue();
    this.root = nearestNode(pattern, point[0], point[1]);
    if (this.root >= 0) {
      this.dist[this.root] = 0;
      this.heap.push(this.root, 0);
    }
  }

  /**
   * Advance time by dd.
   * @param {number} dd
   * @returns {{separated: number, cracked: number}} newly separated nodes, newly cracked edges
   */
  step(dd) {
    return this.advanceTo(this.t + dd);
  }

  /**
   * Advance time to t (forward only).
   * @param {number} t
   * @returns {{separated: number, cracked: number}}
   */
  advanceTo(t) {
    if (t < this.t) throw new RangeError('time only moves forward here');
    this.t = t;
    const limit = Math.min(t, this.reach);
    const { nodes, lengths, adjOffsets, adjNodes, adjEdges } = this.pattern;
    const { dist, settled, order, crackedEdges, heap, fx, fy, alpha, beta, gamma } = this;
    const ab = alpha - beta, bg = beta - gamma;
    const sep0 = order.length, crk0 = crackedEdges.length;
    while (heap.length > 0 && /** @type {number} */ (heap.peekValue()) < limit) {
      const u = /** @type {number} */ (heap.pop());
      if (settled[u]) continue; // stale heap entry
      settled[u] = 1;
      order.push(u);
      const du = dist[u];
      const ux = nodes[2 * u], uy = nodes[2 * u + 1];
      for (let k = adjOffsets[u], end = adjOffsets[u + 1]; k < end; k++) {
        const v = adjNodes[k];
        if (settled[v]) { crackedEdges.push(adjEdges[k]); continue; }
        const len = lengths[adjEdges[k]];
        let w = 0;
        if (len > 0) {
          const s = ((nodes[2 * v] - ux) * fx + (nodes[2 * v + 1] - uy) * fy) / len;
          w = len * (s >= 0 ? ab * s + beta : bg * s + beta);
        }
        const dv = du + w;
        if (dv < dist[v]) {
          dist[v] = dv;
          heap.push(v, dv);
        }
      }
    }
    return { separated: order.length - sep0, cracked: crackedEdges.length - crk0 };
  }

  /** Number of nodes separated so far. */
  get separatedCount() {
    return this.order.length;
  }

  /** Number of edges cracked so far. */
  get crackedCount() {
    return this.crackedEdges.length;
  }

  /** True when no further step can separate anything. */
  get exhausted() {
    return this.heap.length === 0 || /** @type {number} */ (this.heap.peekValue()) >= this.reach;
  }
}

/**
 * Strike and propagate to the end: Dijkstra distances from the root (node
 * nearest to the point) under W_new. Nodes never separated (beyond the reach,
 * or unreachable) get Infinity.
 * @param {Pattern} pattern
 * @param {Strike} strike
 * @returns {Float64Array}
 */
export function strikeAndPropagate(pattern, strike) {
  const p = new Propagation(pattern, strike);
  p.advanceTo(Infinity);
  const { dist, settled } = p;
  for (let i = 0; i < dist.length; i++) if (!settled[i]) dist[i] = Infinity;
  return dist;
}
