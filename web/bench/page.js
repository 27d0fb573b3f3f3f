// The browser side of `npm run bench`: kiretsu's wasm package and the JavaScript peer
// (web/bench/peer/) do the same job, stage by stage, in one page. Bundled by Vite
// (web/bench/vite.config.js) and driven by web/bench/run.mjs through headless Chromium,
// which calls `benchPrepare({target})` once per size, then `benchRep({target})` per
// repetition, between native ones.
//
// The job (the same as crate/examples/stages.rs natively): a square, cell size 10,
// seed 1, model A (node separation — the peer's model), α = β = γ = 1, a strike at the
// top centre pointing down with unlimited reach, Δd = cell size.
// - kiretsu's square has side sqrt(N / 0.6495) · 10;
// - the peer's sampler packs denser (≈ 0.87 sites per r²), so its square is chosen to
//   hold as many cells as kiretsu's actually has (the peer's own density fit, as in
//   peer/run.js), and the counts of both are reported.
// Coordinates: kiretsu is y up (strike at (s/2, s − 1), direction (0, −1)); the peer is
// y down (strike at (s/2, 0), direction (0, 1)) — the same top centre, downward.

import init, { Fracture } from 'kiretsu';
import { samplePoisson, buildPattern, Propagation } from './peer/peer.js';

export const CELL = 10;
const KIRETSU_DENSITY = 0.6495;
// fast-2d-poisson-disk-sampling (k = 30) in a square of side s·r holds
// N ≈ RHO·s² + EDGE·4s sites (the fit in peer/run.js).
const PEER_RHO = 0.869;
const PEER_EDGE = 0.25;
const RENDER = [1280, 720];

const kiretsuSide = (cells) => Math.sqrt(cells / KIRETSU_DENSITY) * CELL;
const peerSide = (cells) =>
  ((-4 * PEER_EDGE + Math.sqrt(16 * PEER_EDGE * PEER_EDGE + 4 * PEER_RHO * cells)) / (2 * PEER_RHO)) * CELL;

const options = { cellSize: CELL, seed: 1, step: CELL, model: 'nodes', alpha: 1, beta: 1, gamma: 1 };
const square = (s) => new Float64Array([0, 0, s, 0, s, s, 0, s]);

// No forced GC between timings: a forced full GC leaves V8's heap shrunk, and the peer's
// allocation-heavy stages after it (the sampler's point arrays, d3's cell polygons) then
// run 3–10× slower while the heap grows back — a cost no application pays.
const now = () => performance.now();

function fail(msg) {
  throw new Error(`bench: ${msg}`);
}

// ---------------------------------------------------------------------------
// kiretsu (wasm)

/** What the full propagation comes to (untimed, once per size): steps and counts. */
function kiretsuOutcome(side) {
  const f = new Fracture(square(side), options);
  try {
    f.strike(side / 2, side - 1, 0, -1);
    f.propagate(1e15);
    let reached = 0, last = 0, cracked = 0;
    for (const ev of f.drainEvents()) {
      if (ev.kind === 'node_reached') { reached++; if (ev.time > last) last = ev.time; }
      else if (ev.kind === 'edge_cracked') cracked++;
    }
    // n steps land on n·Δd exactly; a node is reached once its time is < the world time.
    const steps = Math.floor(last / CELL) + 1;
    return { cells: f.cellCount, nodes: f.nodeCount, edges: f.edgeCount, steps, reached, cracked, bodies: f.bodyCount, last_reach: last };
  } finally {
    f.free();
  }
}

/** One repetition of every kiretsu stage; times in ms. */
function kiretsuRep(side, o) {
  const t = {};
  // pattern, then propagate_all on the object just built
  let t0 = now();
  let f = new Fracture(square(side), options);
  t.pattern = now() - t0;
  t0 = now();
  f.strike(side / 2, side - 1, 0, -1);
  for (let i = 0; i < o.steps; i++) f.step();
  t.propagate_all = now() - t0;
  if (f.bodyCount !== o.bodies) fail(`kiretsu: ${f.bodyCount} bodies after ${o.steps} steps, want ${o.bodies}`);
  if (f.crackSegments().length !== 4 * o.cracked) fail('kiretsu: not every reachable edge cracked');
  f.free();

  // one_step (strike + first step), then render mid-propagation on the same object
  f = new Fracture(square(side), options);
  t0 = now();
  f.strike(side / 2, side - 1, 0, -1);
  f.step();
  t.one_step = now() - t0;
  for (let i = 1; i < o.steps >> 1; i++) f.step();
  f.render(RENDER[0], RENDER[1]); // the renderer keeps its masks between frames
  f.step();
  t0 = now();
  const px = f.render(RENDER[0], RENDER[1]);
  t.render = now() - t0;
  if (px.length !== RENDER[0] * RENDER[1] * 4) fail('kiretsu: bad picture');
  f.free();

  // end_to_end
  t0 = now();
  f = new Fracture(square(side), options);
  f.strike(side / 2, side - 1, 0, -1);
  for (let i = 0; i < o.steps; i++) f.step();
  t.end_to_end = now() - t0;
  if (f.bodyCount !== o.bodies) fail('kiretsu: end_to_end ended elsewhere');
  f.free();
  return t;
}

// ---------------------------------------------------------------------------
// The JavaScript peer

const peerStrike = (p) => ({ point: [p.width / 2, 0], dir: [0, 1], alpha: 1, beta: 1, gamma: 1, reach: Infinity });

function peerPropagateAll(p) {
  const prop = new Propagation(p, peerStrike(p));
  let steps = 0;
  while (!prop.exhausted) { prop.step(CELL); steps++; }
  return { steps, separated: prop.separatedCount, cracked: prop.crackedCount };
}

function peerRep(side) {
  const t = {};
  let t0 = now();
  const sites = samplePoisson(side, side, CELL, 1);
  const t1 = now();
  const p = buildPattern(sites, side, side);
  const t2 = now();
  t.sampling = t1 - t0;
  t.voronoi_graph = t2 - t1;
  t.pattern = t2 - t0;
  t0 = now();
  const all = peerPropagateAll(p);
  t.propagate_all = now() - t0;
  t0 = now();
  const prop = new Propagation(p, peerStrike(p));
  prop.step(CELL);
  t.one_step = now() - t0;
  t0 = now();
  const e2e = peerPropagateAll(buildPattern(samplePoisson(side, side, CELL, 1), side, side));
  t.end_to_end = now() - t0;
  if (e2e.separated !== all.separated) fail('peer: end_to_end ended elsewhere');
  const info = {
    cells: p.cells.count, nodes: p.nodeCount, edges: p.edgeCount,
    steps: all.steps, reached: all.separated, cracked: all.cracked,
  };
  return { t, info };
}

// ---------------------------------------------------------------------------

/** @type {Map<number, {kSide: number, pSide: number, o: object, info: object | null}>} */
const jobs = new Map();

/**
 * Gets a size ready (untimed): kiretsu's square and outcome, the peer's square. Returns
 * the counts.
 */
function benchPrepare({ target }) {
  const kSide = kiretsuSide(target);
  const o = kiretsuOutcome(kSide);
  jobs.set(target, { kSide, pSide: peerSide(o.cells), o, info: null });
  return { side: kSide, ...o };
}

/**
 * One repetition of every stage at a prepared size: kiretsu's, then the peer's (the
 * driver interleaves native repetitions between these calls). Returns the times in ms
 * and the peer's counts.
 */
function benchRep({ target }) {
  const job = jobs.get(target) ?? fail(`size ${target} is not prepared`);
  const wasm = kiretsuRep(job.kSide, job.o);
  const p = peerRep(job.pSide);
  if (job.info && JSON.stringify(job.info) !== JSON.stringify(p.info)) fail('peer: not deterministic');
  job.info = p.info;
  return { wasm, peer: p.t, peerInfo: { side: job.pSide, ...p.info } };
}

/**
 * Untimed rounds of both contenders at `target` cells before the first size, so the JS
 * engine has tiered up the peer's (and the glue's) hot functions when timing starts.
 */
function benchWarm({ target = 4000, rounds = 3 } = {}) {
  benchPrepare({ target });
  for (let i = 0; i < rounds; i++) benchRep({ target });
  jobs.delete(target);
}

async function main() {
  await init();
  window.benchPrepare = benchPrepare;
  window.benchRep = benchRep;
  window.benchWarm = benchWarm;
  window.benchInfo = {
    agent: navigator.userAgent,
    isolated: globalThis.crossOriginIsolated === true,
    hardwareConcurrency: navigator.hardwareConcurrency,
  };
  window.benchReady = true;
  document.body.textContent = 'kiretsu bench page ready: benchPrepare({target}), then benchRep({target})';
}

main().catch((e) => {
  window.benchError = String(e?.stack ?? e);
  throw e;
});
