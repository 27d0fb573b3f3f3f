#!/usr/bin/env node
// The last step of `npm run bench`: merges the native figures (crate/examples/stages.rs)
// and the browser's (web/bench/run.mjs), checks that every contender did the same job,
// and writes results.json, results.md and scaling.svg.
//
//   node web/bench/report.mjs --native native.json --browser browser.json --out docs/bench \
//     [--load-start "5.1 6.5 5.9"]
//
// Exits 1 — and leaves --out alone — when the counts disagree (see CHECKS below).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { join } from 'node:path';
import { root } from '../../tests/wasm/harness.mjs';
import { scalingSvg } from './plot.mjs';

// The peer's counts must agree with kiretsu's within these relative tolerances at the
// same cell count (the samplers differ, so the counts cannot agree exactly):
export const CHECKS = {
  cells: 0.01, // |peer − kiretsu| / kiretsu, cells
  nodes: 0.01, // … nodes
  edges: 0.01, // … edges
  ratio: 0.01, // nodes/cell and edges/cell of the two, relative
  nodesPerCell: [1.9, 2.1], // both: nodes ≈ 2·cells
  edgesPerCell: [2.8, 3.05], // both: edges ≈ 3·cells (a border lowers it at 1k)
  reached: 0.99, // both: share of nodes the full propagation separates
};

export const STAGES = [
  ['sampling', 'sampling (peer only)'],
  ['voronoi_graph', 'Voronoi + graph (peer only)'],
  ['pattern', 'pattern (sampling + Voronoi + graph)'],
  ['propagate_all', 'strike + full propagation'],
  ['one_step', 'strike + one step'],
  ['render', 'render 1280×720 (kiretsu only)'],
  ['end_to_end', 'end to end'],
];
export const CONTENDERS = [
  ['native', 'kiretsu native'],
  ['wasm', 'kiretsu wasm'],
  ['peer', 'JS peer'],
];

function parseArgs(argv) {
  const opt = { native: null, browser: null, out: null, loadStart: null };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const v = argv[++i];
    if (v === undefined) throw new Error(`${a} needs a value`);
    if (a === '--native') opt.native = v;
    else if (a === '--browser') opt.browser = v;
    else if (a === '--out') opt.out = v;
    else if (a === '--load-start') opt.loadStart = v;
    else throw new Error(`unknown argument ${a}`);
  }
  if (!opt.native || !opt.browser || !opt.out) throw new Error('usage: report.mjs --native F --browser F --out DIR');
  return opt;
}

const sh = (cmd, args) => {
  try { return execFileSync(cmd, args, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim(); } catch { return 'unknown'; }
};

function machine(browser, loadStart) {
  const cpuinfo = readFileSync('/proc/cpuinfo', 'utf8');
  const model = /^model name\s*:\s*(.+)$/m.exec(cpuinfo)?.[1]?.trim() ?? os.cpus()[0]?.model ?? 'unknown';
  const mhz = /^cpu MHz\s*:\s*(.+)$/m.exec(cpuinfo)?.[1]?.trim();
  const logical = (cpuinfo.match(/^processor\s*:/gm) ?? []).length || os.cpus().length;
  return {
    cpu: model,
    cpu_mhz: mhz ? Number(mhz) : null,
    cores: logical,
    memory_gb: Math.round((os.totalmem() / 2 ** 30) * 10) / 10,
    kernel: `${os.type()} ${os.release()} ${os.arch()}`,
    load_average_start: loadStart,
    load_average_end: browser.load_end ?? readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' '),
    node: process.version,
    chromium: browser.chromium,
    user_agent: browser.page?.agent,
    rustc: sh('rustc', ['--version']),
    commit: sh('git', ['describe', '--always', '--dirty']),
    date: browser.date ?? new Date().toISOString(),
  };
}

/** The rows: one per size, with the three contenders side by side. */
function merge(native, browser) {
  const rows = [];
  for (const b of browser.results) {
    const n = native.results.find((r) => r.target === b.target);
    if (!n) throw new Error(`no native figures for ${b.target} cells`);
    rows.push({ target: b.target, native: n, wasm: b.wasm, peer: b.peer });
  }
  return rows;
}

/** Every check; returns a list of { ok, what }. */
function check(rows) {
  const out = [];
  const rel = (a, b) => Math.abs(a - b) / b;
  const pct = (x) => `${(100 * x).toFixed(2)} %`;
  for (const r of rows) {
    const { native: n, wasm: w, peer: p } = r;
    for (const k of ['cells', 'nodes', 'edges', 'steps', 'reached', 'cracked', 'bodies']) {
      out.push({ ok: n[k] === w[k], what: `${r.target}: wasm ${k} ${w[k]} = native ${n[k]} (bit-identical engine)` });
    }
    for (const k of ['cells', 'nodes', 'edges']) {
      const d = rel(p[k], w[k]);
      out.push({ ok: d <= CHECKS[k], what: `${r.target}: peer ${k} ${p[k]} vs kiretsu ${w[k]}: ${pct(d)} ≤ ${pct(CHECKS[k])}` });
    }
    for (const [k, range] of [['nodes', CHECKS.nodesPerCell], ['edges', CHECKS.edgesPerCell]]) {
      const rk = w[k] / w.cells, rp = p[k] / p.cells;
      const d = rel(rp, rk);
      out.push({ ok: d <= CHECKS.ratio, what: `${r.target}: ${k}/cell peer ${rp.toFixed(4)} vs kiretsu ${rk.toFixed(4)}: ${pct(d)} ≤ ${pct(CHECKS.ratio)}` });
      for (const [who, x] of [['kiretsu', rk], ['peer', rp]]) {
        out.push({ ok: x >= range[0] && x <= range[1], what: `${r.target}: ${who} ${k}/cell ${x.toFixed(4)} in [${range}]` });
      }
    }
    for (const [who, x] of [['kiretsu', w], ['peer', p]]) {
      const share = x.reached / x.nodes;
      out.push({ ok: share >= CHECKS.reached, what: `${r.target}: ${who} separates ${x.reached} of ${x.nodes} nodes (${pct(share)} ≥ ${pct(CHECKS.reached)})` });
      const cracked = x.cracked / x.edges;
      out.push({ ok: cracked >= CHECKS.reached, what: `${r.target}: ${who} cracks ${x.cracked} of ${x.edges} edges (${pct(cracked)} ≥ ${pct(CHECKS.reached)})` });
    }
  }
  return out;
}

/** Least-squares slope of log t against log n. */
export function exponent(points) {
  const xs = points.map(([n]) => Math.log(n)), ys = points.map(([, t]) => Math.log(t));
  const mx = xs.reduce((a, b) => a + b, 0) / xs.length, my = ys.reduce((a, b) => a + b, 0) / ys.length;
  let sxy = 0, sxx = 0;
  for (let i = 0; i < xs.length; i++) { sxy += (xs[i] - mx) * (ys[i] - my); sxx += (xs[i] - mx) ** 2; }
  return sxy / sxx;
}

const med = (c, stage) => c.stages[stage]?.median_ms;

function goals(rows) {
  const big = rows.filter((r) => r.target >= 16000);
  const g = [];
  // 1. end to end, wasm ≥ 2× faster than the JS peer at ≥ 16k cells
  {
    const figs = big.map((r) => ({ target: r.target, x: med(r.peer, 'end_to_end') / med(r.wasm, 'end_to_end') }));
    let text = figs.map((f) => `${f.x.toFixed(2)}× at ${cellK(f.target)}`).join(', ');
    const last = big.at(-1);
    if (last) {
      const part = (c) => `pattern ${fmt(med(last[c], 'pattern'))} + propagation ${fmt(med(last[c], 'propagate_all'))} ms`;
      text += `; at ${cellK(last.target)}, kiretsu wasm spends ${part('wasm')}, the peer ${part('peer')}`;
    }
    g.push({
      id: 'e2e_vs_peer', goal: 'end to end, kiretsu wasm ≥ 2× faster than the JS peer at ≥ 16k cells',
      met: figs.length ? figs.every((f) => f.x >= 2) : null, figures: figs,
      text: figs.length ? text : 'not measured (no size ≥ 16k)',
    });
  }
  // 2. wasm within 1.6× of native (judged end to end, every size; the other stages listed)
  {
    const figs = rows.map((r) => ({ target: r.target, x: med(r.wasm, 'end_to_end') / med(r.native, 'end_to_end') }));
    const perStage = {};
    for (const s of ['pattern', 'propagate_all', 'one_step', 'render']) {
      perStage[s] = rows.map((r) => ({ target: r.target, x: med(r.wasm, s) / med(r.native, s) }));
    }
    g.push({
      id: 'wasm_vs_native', goal: 'kiretsu wasm within 1.6× of native (end to end, every size)',
      met: figs.every((f) => f.x <= 1.6), figures: figs, per_stage: perStage,
      text: figs.map((f) => `${f.x.toFixed(2)}× at ${cellK(f.target)}`).join(', '),
    });
  }
  // 3. pattern building close to O(n log n) from 16k to 256k
  {
    const fit = (c) => exponent(big.map((r) => [r[c].cells, med(r[c], 'pattern')]));
    const nlogn = exponent(big.map((r) => [r.native.cells, r.native.cells * Math.log(r.native.cells)]));
    const figs = { native: fit('native'), wasm: fit('wasm'), peer: fit('peer'), n_log_n: nlogn };
    const limit = nlogn + 0.1;
    g.push({
      id: 'pattern_scaling', goal: `pattern building close to O(n log n) from 16k to 256k cells (fitted exponent ≤ ${limit.toFixed(2)}: n log n itself shows ${nlogn.toFixed(2)} over this range, plus 0.1 for noise)`,
      met: big.length >= 2 ? figs.native <= limit && figs.wasm <= limit : null, figures: figs, limit,
      text: big.length < 2 ? 'not measured (fewer than two sizes ≥ 16k)' : `exponent ${figs.native.toFixed(2)} native, ${figs.wasm.toFixed(2)} wasm (the JS peer: ${figs.peer.toFixed(2)}; n log n: ${nlogn.toFixed(2)})`,
    });
  }
  // 4. one step at 256k ≤ 1 ms
  {
    const r = rows.find((x) => x.target === 256000) ?? rows[rows.length - 1];
    const figs = { target: r.target, wasm: med(r.wasm, 'one_step'), native: med(r.native, 'one_step'), peer: med(r.peer, 'one_step') };
    g.push({
      id: 'one_step', goal: `strike + one step at ${cellK(r.target)} cells ≤ 1 ms (kiretsu, wasm and native)`,
      met: figs.wasm <= 1 && figs.native <= 1, figures: figs,
      text: `${fmt(figs.wasm)} ms wasm, ${fmt(figs.native)} ms native (the JS peer: ${fmt(figs.peer)} ms)`,
    });
  }
  return g;
}

/** About 3 significant digits. */
export function fmt(x) {
  if (x === undefined || x === null || !Number.isFinite(x)) return '—';
  const a = Math.abs(x);
  const d = a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : a >= 0.1 ? 3 : 4;
  return x.toFixed(d);
}

const cellK = (n) => (n >= 1000 ? `${Math.round(n / 1000)}k` : `${n}`);

function markdown(doc) {
  const { machine: m, rows, goals: gs, config } = doc;
  const L = [];
  L.push('# Benchmarks: kiretsu native vs kiretsu wasm vs the JavaScript peer', '');
  L.push('Generated by `npm run bench` (`scripts/bench.sh`); do not edit by hand. Raw figures (every sample) are in');
  L.push('[`results.json`](results.json); the plot is [`scaling.svg`](scaling.svg).', '');
  L.push('## Machine', '');
  L.push(`- CPU: ${m.cpu}${m.cpu_mhz ? ` (${Math.round(m.cpu_mhz)} MHz)` : ''}, ${m.cores} cores, ${m.memory_gb} GB`);
  L.push(`- ${m.kernel}; Node ${m.node}; Chromium ${m.chromium} (headless, cross-origin isolated: 5 µs timers); ${m.rustc}`);
  L.push(`- Load average (1, 5, 15 min): ${m.load_average_start ?? '?'} at the start, ${m.load_average_end} at the end — the machine is`);
  L.push('  shared with other jobs, so the figures are noisy: read the medians, and the min–max for how noisy.');
  L.push(`- kiretsu ${m.commit}, ${m.date}`, '');
  L.push('## The job', '');
  L.push('Every contender does the same job at each size: a square, cell size 10, seed 1, node separation (model A),');
  L.push('α = β = γ = 1, a strike at the top centre pointing down with unlimited reach, Δd = cell size, stepped until');
  L.push('every reachable node has separated. kiretsu\'s square has side √(N / 0.6495) · 10; the peer\'s sampler packs');
  L.push('denser (≈ 0.87 sites per r²), so its square is chosen to hold as many cells as kiretsu\'s actually has.');
  L.push('');
  L.push('- **kiretsu native**: `crate/examples/stages.rs` (release build).');
  L.push('- **kiretsu wasm**: the npm package (`pkg/`, `npm run build`) in headless Chromium, `web/bench/page.js`.');
  L.push(`- **JS peer**: \`web/bench/peer/\` — ${Object.entries(config.peer_libraries).map(([k, v]) => `${k} ${v}`).join(', ')} —`);
  L.push('  bundled by Vite into the same page, in the same Chromium; repetitions alternate with kiretsu\'s.');
  L.push('');
  L.push('Stages: **pattern** is everything from the outline to an object ready to strike (kiretsu: `new Fracture`,');
  L.push('whose sampling cannot be timed apart — the core has no public sampler; the peer: `samplePoisson` +');
  L.push('`buildPattern`, also shown apart as **sampling** and **Voronoi + graph**). **strike + full propagation**:');
  L.push('the strike and every step. **strike + one step**: what a click pays. **render**: one 1280×720 frame');
  L.push('half-way through the propagation (`Fracture.render` in wasm; natively a `render::Renderer` kept between');
  L.push('frames, as the wasm object keeps one), after one step\'s change. **end to end**: pattern + strike + full');
  L.push('propagation in one go. kiretsu also maintains bodies, events and crack times that the peer does not.');
  L.push('');
  const sizes = rows.map((r) => cellK(r.target)).join('/');
  L.push(`Runs per size (${sizes}): ${rows.map((r) => r.wasm.repeat).join('/')}, after ${config.warmup} warm-up run (and, in the page, 5 untimed`);
  L.push('rounds at 4k before the first size, so the JS engine has tiered up). The contenders take turns within');
  L.push('each repetition — native, then kiretsu wasm, then the JS peer (native last on odd repetitions) — so a busy');
  L.push('moment on the machine falls on all three alike.');
  L.push('Garbage collection is never forced: a forced full GC shrinks V8\'s heap and made the peer\'s allocation-heavy');
  L.push('stages after it 3–10× slower, a cost no application pays.', '');
  L.push('## Counts', '');
  L.push(`Correctness cross-check (the bench fails if any is off): kiretsu wasm = native exactly; the peer within`);
  L.push(`${CHECKS.cells * 100} % of kiretsu in cells, nodes and edges, its nodes/cell and edges/cell within ${CHECKS.ratio * 100} % of kiretsu's`);
  L.push(`(nodes ≈ 2·cells, edges ≈ 3·cells), and both separate ≥ ${CHECKS.reached * 100} % of the nodes and crack ≥ ${CHECKS.reached * 100} % of the edges.`, '');
  L.push('| size | contender | side | cells | nodes | edges | nodes/cell | edges/cell | steps | separated | cracked |');
  L.push('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const r of rows) {
    for (const [c, name] of [['wasm', 'kiretsu (native = wasm)'], ['peer', 'JS peer']]) {
      const x = r[c];
      L.push(`| ${cellK(r.target)} | ${name} | ${x.side.toFixed(1)} | ${x.cells} | ${x.nodes} | ${x.edges} | ${(x.nodes / x.cells).toFixed(3)} | ${(x.edges / x.cells).toFixed(3)} | ${x.steps} | ${x.reached} | ${x.cracked} |`);
    }
  }
  L.push('');
  L.push('## Times', '');
  L.push('Milliseconds: median (min–max). "wasm vs peer" is how many times faster kiretsu wasm is than the JS peer');
  L.push('(peer median / wasm median); "wasm/native" is the wasm median over the native one. Sub-10 µs browser figures');
  L.push('are at the timer\'s resolution (5 µs).', '');
  L.push('| stage | size | kiretsu native | kiretsu wasm | JS peer | wasm vs peer | wasm/native |');
  L.push('| --- | --- | ---: | ---: | ---: | ---: | ---: |');
  const cell = (c, s) => {
    const x = c.stages[s];
    return x ? `${fmt(x.median_ms)} (${fmt(x.min_ms)}–${fmt(x.max_ms)})` : '—';
  };
  for (const [s, name] of STAGES) {
    for (const r of rows) {
      const w = med(r.wasm, s), n = med(r.native, s), p = med(r.peer, s);
      const vs = w && p ? `${(p / w).toFixed(2)}×` : '—';
      const wn = w && n ? `${(w / n).toFixed(2)}×` : '—';
      L.push(`| ${name} | ${cellK(r.target)} | ${cell(r.native, s)} | ${cell(r.wasm, s)} | ${cell(r.peer, s)} | ${vs} | ${wn} |`);
    }
  }
  L.push('');
  L.push('## Goals', '');
  for (const g of gs) L.push(`- **${g.met === null ? 'not measured' : g.met ? 'met' : 'missed'}** — ${g.goal}: ${g.text}.`);
  const wn = gs.find((g) => g.id === 'wasm_vs_native');
  if (wn) {
    const parts = Object.entries(wn.per_stage).map(([s, fs]) => `${s} ${fs.map((f) => `${f.x.toFixed(2)}×`).join('/')}`);
    L.push(`  (wasm/native by stage, ${rows.map((r) => cellK(r.target)).join('/')}: ${parts.join('; ')}.)`);
  }
  L.push('');
  L.push('## Scaling', '');
  L.push('![time against cells, log–log, per stage and contender](scaling.svg)', '');
  return L.join('\n');
}

function main() {
  const opt = parseArgs(process.argv.slice(2));
  const native = JSON.parse(readFileSync(opt.native, 'utf8'));
  const browser = JSON.parse(readFileSync(opt.browser, 'utf8'));
  const rows = merge(native, browser);
  const checks = check(rows);
  const bad = checks.filter((c) => !c.ok);
  const libs = {};
  for (const name of ['fast-2d-poisson-disk-sampling', 'd3-delaunay', 'delaunator', 'flatqueue']) {
    try { libs[name] = JSON.parse(readFileSync(join(root, 'node_modules', name, 'package.json'), 'utf8')).version; } catch { libs[name] = 'unknown'; }
  }
  const doc = {
    machine: machine(browser, opt.loadStart),
    config: { ...native.config, warmup: native.config.warmup, peer_libraries: libs, browser: browser.config, page: browser.page },
    checks,
    goals: goals(rows),
    rows,
  };
  if (bad.length) {
    const dir = join(root, 'target/bench');
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, 'failed-results.json'), JSON.stringify(doc, null, 2) + '\n');
    process.stderr.write(`\nbench: CROSS-CHECK FAILED — the contenders did not do the same job:\n${bad.map((c) => `  ✗ ${c.what}`).join('\n')}\n` +
      `(results in target/bench/failed-results.json; ${opt.out} left as it was)\n`);
    process.exit(1);
  }
  mkdirSync(opt.out, { recursive: true });
  writeFileSync(join(opt.out, 'results.json'), JSON.stringify(doc, null, 2) + '\n');
  const md = markdown(doc);
  writeFileSync(join(opt.out, 'results.md'), md);
  writeFileSync(join(opt.out, 'scaling.svg'), scalingSvg(doc));
  process.stderr.write(`bench: ${checks.length} cross-checks passed\n`);
  process.stdout.write(md);
  process.stderr.write(`bench: wrote ${join(opt.out, 'results.json')}, results.md, scaling.svg\n`);
}

main();
