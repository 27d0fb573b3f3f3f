// The wasm benchmark itself, with no Node imports: runs in headless Chromium (bench.mjs) and
// in Node. Mirrors crate/benches/core.rs: square outlines of ~N cells of size 10, seed 1,
// Δd = 10, a strike at the top centre pointing down with unlimited reach.

const CELL = 10;
const side = (cells) => Math.sqrt(cells / 0.6495) * CELL;
const square = (cells) => { const s = side(cells); return [[0, 0], [s, 0], [s, s], [0, s]]; };
const options = { cellSize: CELL, seed: 1, step: CELL, model: 'breakpoints' };

const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return { n: s.length, mean: s.reduce((a, b) => a + b, 0) / s.length, p50: q(0.5), p95: q(0.95), max: s[s.length - 1], min: s[0] };
};

/**
 * crate/benches/trace.rs's pane: a 512 × 512 sprite (rows from the top, y up in the
 * shape), each pixel's alpha the covered fraction of 4 × 4 samples — a frame with a round
 * window and a star-shaped hole.
 */
function pane() {
  const side = 512, samples = 4, all = samples * samples;
  const inside = (x, y) => {
    const frame = x >= 16 && x < 496 && y >= 16 && y < 496;
    const window = (x - 256) ** 2 + (y - 330) ** 2 < 110 * 110;
    const dx = x - 256, dy = y - 130;
    const star = Math.hypot(dx, dy) < 50 + 22 * Math.cos(5 * Math.atan2(dy, dx));
    return frame && !window && !star;
  };
  const rgba = new Uint8ClampedArray(4 * side * side);
  for (let j = 0; j < side; j++) {
    for (let i = 0; i < side; i++) {
      let n = 0;
      for (let s = 0; s < samples; s++) {
        for (let t = 0; t < samples; t++) n += inside(i + (s + 0.5) / samples, side - j - (t + 0.5) / samples) ? 1 : 0;
      }
      rgba.set([120, 160, 200, Math.floor((255 * n + all / 2) / all)], 4 * (j * side + i));
    }
  }
  return rgba;
}

/** Runs every measurement with the `kiretsu` module; times in milliseconds. */
export function run({ Fracture, outlineFromAlpha }, { buildRuns = 5, frameCells = 10_000, frameRuns = 5, geometryRuns = 7, loadRuns = 9, traceRuns = 20, refineRuns = 50 } = {}) {
  const now = () => performance.now();
  // 1. Building a 100k-cell object (sampling, Voronoi, clipping, graph, timeline).
  const builds = [];
  let cells100k = 0, baked;
  for (let i = 0; i < buildRuns; i++) {
    const t0 = now();
    const f = new Fracture(square(100_000), options);
    builds.push(now() - t0);
    cells100k = f.cellCount;
    baked ??= f.patternBytes();
    f.free();
  }
  // 1b. The same object made over its baked pattern: Fracture.fromPattern (the bytes
  //     checked and loaded, the lookups rebuilt, then the object over the pattern). The
  //     first load grows wasm memory; it is kept apart.
  const loads = [];
  for (let i = 0; i < loadRuns; i++) {
    const t0 = now();
    const f = Fracture.fromPattern(baked, options);
    loads.push(now() - t0);
    if (f.cellCount !== cells100k) throw new Error('bad load');
    f.free();
  }

  // 2. Frames at 10k cells: step() + the per-frame queries, from the strike until every
  //    tip has stopped (the body shattered). The same deterministic run is repeated
  //    `frameRuns` times; the per-frame minimum over the runs filters out the noise of a
  //    busy machine (raw figures are kept too).
  const runs = [];
  let cells10k = 0, segments = 0, events = 0, bodyCount = 0;
  for (let r = 0; r < frameRuns; r++) {
    const f = new Fracture(square(frameCells), options);
    const s = side(frameCells);
    f.cellCoords(); f.cellOffsets(); // static geometry, fetched once by a game
    f.strike(s / 2, s - 1, 0, -1);
    const frames = [], queries = [];
    events = 0;
    for (let i = 0; i < 10_000; i++) {
      const t0 = now();
      f.step();
      const t1 = now();
      const bodies = f.cellBodies();
      const main = f.bodyMain();
      const cracks = f.crackSegments();
      const tips = f.tips();
      const evs = f.drainEvents();
      const t2 = now();
      frames.push(t2 - t0);
      queries.push(t2 - t1);
      events += evs.length;
      segments = cracks.length / 4;
      if (bodies.length !== f.cellCount || main.length < 1) throw new Error('bad views');
      if (tips.length === 0 && f.time > 2 * CELL) break;
    }
    cells10k = f.cellCount;
    bodyCount = f.bodyCount;
    runs.push({ frames, queries });
    f.free();
  }
  // 3. render(960, 540) each frame of one more run (tiny-skia into the kept pixmap).
  const renders = [];
  {
    const f = new Fracture(square(frameCells), options);
    const s = side(frameCells);
    f.strike(s / 2, s - 1, 0, -1);
    for (let i = 0; i < 10_000; i++) {
      f.step();
      const t0 = now();
      const px = f.render(960, 540);
      renders.push(now() - t0);
      if (px.length !== 960 * 540 * 4) throw new Error('bad picture');
      if (f.tipCount === 0 && f.time > 2 * CELL) break;
    }
    f.free();
  }
  // 4. Body geometry of every fragment of the shattering (mass properties, outline, convex
  //    parts at the default limit relative to the centroid: what a physics engine takes),
  //    one call of each per fragment; the fastest of `geometryRuns` rounds, in total and
  //    per kind of call.
  let geometry;
  {
    const f = new Fracture(square(frameCells), options);
    const s = side(frameCells);
    f.strike(s / 2, s - 1, 0, -1);
    for (let i = 0; i < 10_000 && !(f.tipCount === 0 && f.time > 2 * CELL); i++) f.step();
    const main = f.bodyMain();
    const fragments = [];
    for (let b = 0; b < main.length; b++) if (!main[b]) fragments.push(b);
    const best = { total: Infinity, mass: Infinity, outline: Infinity, parts: Infinity, batch: Infinity };
    const ids = new Uint32Array(fragments);
    const time = (key, fn) => {
      const t0 = now();
      for (const b of fragments) fn(b);
      best[key] = Math.min(best[key], now() - t0);
    };
    let corners = 0;
    for (let r = 0; r < geometryRuns; r++) {
      time('total', (b) => {
        const m = f.massProperties(b), ring = f.bodyOutline(b), parts = f.convexParts(b, 8, 'centroid');
        corners += parts.offsets[parts.offsets.length - 1] + ring.offsets.length + (m.area > 0 ? 0 : NaN);
      });
      time('mass', (b) => f.massProperties(b));
      time('outline', (b) => f.bodyOutline(b));
      time('parts', (b) => f.convexParts(b, 8, 'centroid'));
      const t0 = now();
      const all = f.bodiesGeometry(ids, 8, 'centroid');
      best.batch = Math.min(best.batch, now() - t0);
      corners += all.parts.offsets.length + all.ringStarts.length;
    }
    if (!(corners > 0)) throw new Error('bad geometry');
    geometry = { cells: f.cellCount, fragments: fragments.length, runs: geometryRuns, ...best };
    f.free();
  }
  // 5. outlineFromAlpha on the 512 × 512 pane, at tolerances of 0.5 and 2 pixels.
  const trace512 = [];
  {
    const rgba = pane();
    for (const tolerance of [0.5, 2]) {
      const times = [];
      let rings = [];
      for (let i = 0; i < traceRuns; i++) {
        const t0 = now();
        rings = outlineFromAlpha(rgba, 512, 512, 128, tolerance);
        times.push(now() - t0);
      }
      const points = rings.reduce((n, r) => n + r.length / 2, 0);
      trace512.push({ tolerance, rings: rings.length, points, ...stats(times) });
    }
  }
  // 6. Refining one cell into about 100 cells (crate/benches/refine.rs natively): the
  //    largest one-cell piece a blow of reach 150 knocks off a wall of cell size 40, at
  //    factor 0.12.
  let refine1;
  {
    const wall = [[0, 0], [400, 0], [400, 200], [0, 200]];
    const f = new Fracture(wall, { cellSize: 40, seed: 3, refine: { factor: 0.12, minCellSize: 1, maxDepth: 1 } });
    f.strike(200, 200, 0, -1, 150);
    f.propagate(2000);
    const bodies = f.bodies();
    let body = -1;
    bodies.forEach((b, id) => {
      if (!b.main && b.cells.length === 1 && (body < 0 || b.area > bodies[body].area)) body = id;
    });
    const times = [];
    let cells = 0;
    for (let i = 0; i < refineRuns; i++) {
      const t0 = now();
      const child = f.refine(body);
      times.push(now() - t0);
      cells = child.cellCount;
      child.free();
    }
    refine1 = { cells, ...stats(times) };
    f.free();
  }
  const minOver = (key) => runs[0][key].map((_, i) => Math.min(...runs.map((r) => r[key][i])));
  const result = {
    build100k: { cells: cells100k, ...stats(builds) },
    load100k: { cells: cells100k, bytes: baked.length, first: loads[0], ...stats(loads.slice(1)) },
    frame10k: { cells: cells10k, crackSegments: segments, events, bodies: bodyCount, runs: frameRuns, ...stats(minOver('frames')) },
    queries10k: stats(minOver('queries')),
    frame10kRaw: stats(runs.flatMap((r) => r.frames)),
    render10k: { width: 960, height: 540, ...stats(renders) },
    geometry10k: geometry,
    trace512,
    refine1,
  };
  return result;
}
