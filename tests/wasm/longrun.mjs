// Long runs in wasm (issue 7): objects rebuilt again and again (struck, stepped, freed),
// then thousands of strikes and a million steps on one object and a million more idle
// steps — reporting the wasm linear memory and the mean step time over the run.
//
//   node tests/wasm/longrun.mjs [--strikes 3000] [--between 333] [--rebuilds 100] [--model breakpoints|nodes]
//   npm run bench:long        (both models, the default sizes)
//
// `longrun.test.mjs` runs the same with assertions on the memory figures. The native twin
// is `cargo run --release --example longrun`.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadPkg, pkgDir } from './harness.mjs';
import { prng } from './scenario.mjs';

export const W = 1000;
export const H = 560;

/** The object: about 8k cells (native `examples/longrun.rs` uses the same). */
export function options(model) {
  return { cellSize: 6.5, seed: 11, alpha: 2, beta: 0.2, gamma: 1, model, step: 6.5, anchors: [[W / 2, 1]] };
}

export const OUTLINE = [[0, 0], [W, 0], [W, H], [0, H]];

function strike(f, r) {
  const a = r() * 2 * Math.PI;
  f.strike(r() * W, r() * H, Math.cos(a), Math.sin(a), 20 + r() * 160);
}

/**
 * Runs the long run and returns its samples: `rebuilt` (every tenth of the rebuilt
 * objects: memory bytes, mean step µs), `one` (every tenth of the strikes on one object:
 * strikes, steps, memory, bodies, mean step µs), `idle` (memory before and after the idle
 * steps, their mean µs).
 */
export async function longRun({ strikes = 3000, between = 333, idle = 1_000_000, rebuilds = 100, model = 'breakpoints' } = {}) {
  const { Fracture, initSync } = await loadPkg();
  const wasm = initSync({ module: readFileSync(join(pkgDir, 'kiretsu_bg.wasm')) }); // the same instance
  const memory = () => wasm.memory.buffer.byteLength;
  const r = prng(7);
  const out = { model, one: [], idle: null, rebuilt: [], start: memory() };

  const every = Math.max(1, Math.floor(rebuilds / 10));
  for (let k = 1; k <= rebuilds; k++) {
    const g = new Fracture(OUTLINE, options(model));
    let time = 0;
    for (let s = 0; s < 30; s++) {
      strike(g, r);
      const t0 = performance.now();
      for (let i = 0; i < between; i++) g.step();
      time += performance.now() - t0;
    }
    g.drainEvents();
    g.free();
    if (k % every === 0) out.rebuilt.push({ objects: k, memory: memory(), stepUs: (1000 * time) / (30 * between) });
  }

  const f = new Fracture(OUTLINE, options(model));
  let steps = 0, time = 0, n = 0;
  const block = Math.max(1, Math.floor(strikes / 10));
  for (let k = 1; k <= strikes; k++) {
    strike(f, r);
    const t0 = performance.now();
    for (let i = 0; i < between; i++) f.step();
    time += performance.now() - t0;
    n += between;
    steps += between;
    f.drainEvents();
    if (k % block === 0) {
      out.one.push({ strikes: k, steps, memory: memory(), bodies: f.bodyCount, stepUs: (1000 * time) / n });
      time = 0;
      n = 0;
    }
  }
  const before = memory();
  const t0 = performance.now();
  for (let i = 0; i < idle; i++) f.step();
  out.idle = { steps: idle, before, after: memory(), stepUs: (1000 * (performance.now() - t0)) / idle };
  out.cells = f.cellCount;
  f.free();

  return out;
}

const mib = (b) => (b / 2 ** 20).toFixed(2);

/** The samples as a plain-text report. */
export function report(run) {
  const lines = [`# ${run.model}: linear memory ${mib(run.start)} MiB at start`];
  lines.push(`# rebuilt objects (${run.cells} cells each): 30 strikes each, freed after`);
  lines.push('objects  memory_MiB  mean_step_us');
  for (const s of run.rebuilt) {
    lines.push(`${String(s.objects).padStart(7)}  ${mib(s.memory).padStart(10)}  ${s.stepUs.toFixed(2).padStart(12)}`);
  }
  lines.push('# then one object struck again and again');
  lines.push('strikes    steps  memory_MiB  bodies  mean_step_us');
  for (const s of run.one) {
    lines.push(`${String(s.strikes).padStart(7)}  ${String(s.steps).padStart(7)}  ${mib(s.memory).padStart(10)}  ${String(s.bodies).padStart(6)}  ${s.stepUs.toFixed(2).padStart(12)}`);
  }
  const i = run.idle;
  lines.push(`then ${i.steps} idle steps: ${mib(i.before)} → ${mib(i.after)} MiB, ${i.stepUs.toFixed(3)} µs a step`);
  return lines.join('\n');
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const arg = (name, fallback) => {
    const i = process.argv.indexOf(`--${name}`);
    return i > 0 ? process.argv[i + 1] : fallback;
  };
  const models = arg('model', null) ? [arg('model')] : ['breakpoints', 'nodes'];
  console.log(`node ${process.version}, ${new Date().toISOString()}`);
  for (const model of models) {
    // A fresh process per model would start from the same memory; here the second model
    // starts from the first one's high-water mark.
    const run = await longRun({
      strikes: Number(arg('strikes', 3000)),
      between: Number(arg('between', 333)),
      rebuilds: Number(arg('rebuilds', 100)),
      model,
    });
    console.log(report(run));
  }
}
