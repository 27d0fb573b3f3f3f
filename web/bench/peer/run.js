#!/usr/bin/env node
// Benchmark CLI for the JS peer.
//
//   node web/bench/peer/run.js --cells 1000,4000,16000,64000,256000 --repeat 7
//
// Prints one JSON document to stdout; progress goes to stderr.

import os from 'node:os';
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import v8 from 'node:v8';
import vm from 'node:vm';
import { samplePoisson, buildPattern, Propagation } from './peer.js';

const CELL_SIZE = 10;
// Measured density of fast-2d-poisson-disk-sampling (k = 30) in a square of
// side s·r: N ≈ RHO·s² + EDGE·4s (interior density plus a border excess).
const RHO = 0.869;
const EDGE = 0.25;

/** Side of the square expected to hold about `cells` sites. */
export function sideFor(cells, r = CELL_SIZE) {
  const s = (-4 * EDGE + Math.sqrt(16 * EDGE * EDGE + 4 * RHO * cells)) / (2 * RHO);
  return s * r;
}

function parseArgs(argv) {
  const opt = { cells: [1000, 4000, 16000, 64000, 256000], repeat: 7, warmup: 1, seed: 1, gc: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const next = () => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${a} needs a value`);
      return v;
    };
    if (a === '--cells') opt.cells = next().split(',').map((x) => Number(x.trim()));
    else if (a === '--repeat') opt.repeat = Number(next());
    else if (a === '--warmup') opt.warmup = Number(next());
    else if (a === '--seed') opt.seed = Number(next());
    else if (a === '--gc') opt.gc = true;
    else if (a === '--help' || a === '-h') {
      process.stderr.write('usage: node run.js [--cells 1000,4000] [--repeat 7] [--warmup 1] [--seed 1] [--gc]\n');
      process.exit(0);
    } else throw new Error(`unknown argument ${a}`);
  }
  if (!opt.cells.every((n) => Number.isFinite(n) && n > 0)) throw new Error('bad --cells');
  if (!(opt.repeat >= 1)) throw new Error('bad --repeat');
  return opt;
}

// `--gc` forces a full collection before each timing. It is off by default: a forced
// full GC leaves V8's heap shrunk, and the allocation-heavy stages that follow
// (the sampler's point arrays, d3's cell polygons) then run 3–10× slower while the
// heap grows back — a cost no application pays.
let collect = () => {};
function enableGc() {
  v8.setFlagsFromString('--expose-gc');
  const gc = /** @type {(() => void) | undefined} */ (vm.runInNewContext('typeof gc === "function" ? gc : undefined'));
  collect = () => { if (gc) gc(); };
}

/** @param {() => any} fn */
function time(fn) {
  collect();
  const t0 = performance.now();
  const out = fn();
  return { ms: performance.now() - t0, out };
}

/** @param {import('./peer.js').Pattern} pattern */
function strikeOf(pattern) {
  return /** @type {import('./peer.js').Strike} */ ({
    point: [pattern.width / 2, 0], dir: [0, 1], alpha: 1, beta: 1, gamma: 1, reach: Infinity,
  });
}

/** Strike, then step by Δd = cellSize until nothing more can separate. */
function propagateAll(pattern) {
  const p = new Propagation(pattern, strikeOf(pattern));
  let steps = 0;
  while (!p.exhausted) { p.step(CELL_SIZE); steps++; }
  return { steps, separated: p.separatedCount, cracked: p.crackedCount };
}

/** Strike and one step of Δd = cellSize. */
function firstStep(pattern) {
  const p = new Propagation(pattern, strikeOf(pattern));
  return p.step(CELL_SIZE);
}

/** @param {number[]} xs */
function stats(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  const median = s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
  const r = (x) => Math.round(x * 1e4) / 1e4;
  return { median_ms: r(median), min_ms: r(s[0]), max_ms: r(s[s.length - 1]) };
}

function main() {
  const opt = parseArgs(process.argv.slice(2));
  if (opt.gc) enableGc();
  const cpus = os.cpus();
  const machine = {
    cpu: cpus[0]?.model ?? 'unknown',
    cores: cpus.length,
    memory_gb: Math.round(os.totalmem() / 2 ** 30 * 10) / 10,
    platform: `${os.platform()} ${os.release()} ${os.arch()}`,
    runtime: `node ${process.version} (V8 ${process.versions.v8})`,
  };
  const results = [];
  for (const target of opt.cells) {
    const side = sideFor(target);
    /** @type {Record<string, number[]>} */
    const t = { sampling: [], pattern: [], propagate_all: [], first_step: [], end_to_end: [] };
    let info = null;
    for (let rep = -opt.warmup; rep < opt.repeat; rep++) {
      const s = time(() => samplePoisson(side, side, CELL_SIZE, opt.seed));
      const p = time(() => buildPattern(s.out, side, side));
      const all = time(() => propagateAll(p.out));
      const first = time(() => firstStep(p.out));
      const e2e = time(() => {
        const sites = samplePoisson(side, side, CELL_SIZE, opt.seed);
        const pat = buildPattern(sites, side, side);
        return propagateAll(pat);
      });
      if (rep < 0) continue; // warm-up
      t.sampling.push(s.ms);
      t.pattern.push(p.ms);
      t.propagate_all.push(all.ms);
      t.first_step.push(first.ms);
      t.end_to_end.push(e2e.ms);
      info = {
        cells: p.out.cells.count, nodes: p.out.nodeCount, edges: p.out.edgeCount,
        steps: all.out.steps, separated_all: all.out.separated, separated_first: first.out.separated,
      };
    }
    if (!info) continue;
    if (info.separated_all !== info.nodes) {
      process.stderr.write(`  note: ${info.nodes - info.separated_all} node(s) unreachable from the root ` +
        `(Voronoi edges cut off by a corner of the square)\n`);
    }
    process.stderr.write(`cells ${info.cells} (target ${target}, side ${side.toFixed(1)}), nodes ${info.nodes}, ` +
      `edges ${info.edges}: ` + Object.entries(t).map(([k, v]) => `${k} ${stats(v).median_ms} ms`).join(', ') + '\n');
    for (const [stage, xs] of Object.entries(t)) {
      const extra = stage === 'propagate_all' ? { steps: info.steps, separated: info.separated_all }
        : stage === 'first_step' ? { separated: info.separated_first } : {};
      results.push({
        cells: info.cells, nodes: info.nodes, edges: info.edges, stage, ...stats(xs), runs: xs.length, ...extra,
      });
    }
  }
  const doc = {
    contender: 'js-peer',
    machine,
    config: {
      cell_size: CELL_SIZE, repeat: opt.repeat, warmup: opt.warmup, seed: opt.seed, forced_gc: opt.gc,
      strike: { point: 'top centre (side/2, 0)', dir: [0, 1], alpha: 1, beta: 1, gamma: 1, reach: null, step: CELL_SIZE },
      libraries: libraryVersions(),
    },
    results,
  };
  process.stdout.write(JSON.stringify(doc, null, 2) + '\n');
}

function libraryVersions() {
  /** @type {Record<string, string>} */
  const out = {};
  for (const name of ['fast-2d-poisson-disk-sampling', 'd3-delaunay', 'delaunator', 'flatqueue']) {
    try {
      const url = new URL(`../../../node_modules/${name}/package.json`, import.meta.url);
      out[name] = JSON.parse(readFileSync(url, 'utf8')).version;
    } catch { out[name] = 'unknown'; }
  }
  return out;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) main();
