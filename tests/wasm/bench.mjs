// `npm run bench:wasm`: the wasm core in headless Chromium (and in Node, for reference),
// beside the same measurements made natively (crate/examples/wasm_peer.rs) in the same run.
// Prints a JSON line and human lines.
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { loadPkg, openPage, root, serve } from './harness.mjs';
import { run } from './bench-run.mjs';

const ms = (x) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;

// The native peer runs before and after the browser and the better of each figure is
// kept, so a busy moment on this (shared, 2-core) machine hurts neither side alone.
const nativeRun = () => {
  if (process.env.KIRETSU_BENCH_NO_NATIVE) return null;
  const out = execFileSync('cargo', ['run', '--quiet', '--release', '--example', 'wasm_peer'], { cwd: root, encoding: 'utf8' });
  return JSON.parse(out.trim().split('\n').pop());
};
const nativeBefore = nativeRun();

const server = await serve(root, { isolated: true }); // cross-origin isolated: fine timers
const browser = await openPage(`${server.url}/tests/wasm/blank.html`);
let chromium;
try {
  chromium = await browser.page.evaluate(async () => {
    const kiretsu = await import('/pkg/kiretsu.js');
    await kiretsu.default();
    const { run } = await import('/tests/wasm/bench-run.mjs');
    return { ...run(kiretsu), agent: navigator.userAgent, isolated: crossOriginIsolated };
  });
} finally {
  await browser.close();
  await server.close();
}
const node = run(await loadPkg(), { buildRuns: 3, frameRuns: 3 });

const nativeAfter = nativeRun();
let native = null;
if (nativeBefore && nativeAfter) {
  const better = (key, by) => (nativeBefore[key][by] <= nativeAfter[key][by] ? nativeBefore : nativeAfter)[key];
  native = {
    build100k: better('build100k', 'min'), load100k: better('load100k', 'min'), frame10k: better('frame10k', 'mean'),
    queries10k: better('queries10k', 'mean'),
    geometry10k: better('geometry10k', 'total'),
  };
}

const report = { chromium, node, native };
console.log(JSON.stringify(report));
const c = chromium;
console.log(`wasm in ${c.agent.match(/Chrome\/[\d.]+/)?.[0] ?? 'Chromium'} (headless${c.isolated ? ', cross-origin isolated' : ''}):`);
console.log(`  build ${c.build100k.cells} cells: min ${ms(c.build100k.min)}, median ${ms(c.build100k.p50)} (${c.build100k.n} runs)` +
  (native ? `; native min ${ms(native.build100k.min)} → wasm/native ${(c.build100k.min / native.build100k.min).toFixed(2)}×` : ''));
console.log(`  load ${c.load100k.cells} cells baked (${(c.load100k.bytes / 1e6).toFixed(1)} MB, Fracture.fromPattern): ` +
  `min ${ms(c.load100k.min)}, median ${ms(c.load100k.p50)} (${c.load100k.n} runs; the first, growing memory, ${ms(c.load100k.first)})` +
  (native ? `; native min ${ms(native.load100k.min)} (Pattern::from_bytes alone ${ms(native.load100k.pattern)})` : ''));
console.log(`  frame at ${c.frame10k.cells} cells (step + cellBodies, bodyMain, crackSegments, tips, drainEvents), ` +
  `${c.frame10k.n} frames from the strike to full shattering, per-frame min of ${c.frame10k.runs} runs: ` +
  `mean ${ms(c.frame10k.mean)}, p95 ${ms(c.frame10k.p95)}, max ${ms(c.frame10k.max)}; queries alone mean ${ms(c.queries10k.mean)}, p95 ${ms(c.queries10k.p95)}` +
  (native ? `; native frame mean ${ms(native.frame10k.mean)}, p95 ${ms(native.frame10k.p95)}` : ''));
console.log(`  render(960, 540) at ${c.frame10k.cells} cells, each frame of a run: mean ${ms(c.render10k.mean)}, p95 ${ms(c.render10k.p95)}`);
const g = c.geometry10k;
console.log(`  body geometry of every fragment at ${g.cells} cells (${g.fragments} fragments; massProperties, bodyOutline, ` +
  `convexParts(b, 8, 'centroid') each), fastest of ${g.runs}: ${ms(g.total)} in total (alone: mass ${ms(g.mass)}, ` +
  `outline ${ms(g.outline)}, parts ${ms(g.parts)})` + (native ? `; native ${ms(native.geometry10k.total)}` : ''));
console.log(`  the same in one bodiesGeometry(fragments, 8, 'centroid') call, fastest of ${g.runs}: ${ms(g.batch)}` +
  (native ? `; native ${ms(native.geometry10k.batch)}` : ''));
c.trace512.forEach((t, i) => {
  console.log(`  outlineFromAlpha of a 512×512 sprite (a pane with two holes), tolerance ${t.tolerance}: ${t.rings} rings, ` +
    `${t.points} points; min ${ms(t.min)}, median ${ms(t.p50)} (${t.n} runs; Node min ${ms(node.trace512[i].min)})`);
});
console.log(`  refine one cell into ${c.refine1.cells} cells: min ${ms(c.refine1.min)}, median ${ms(c.refine1.p50)} ` +
  `(${c.refine1.n} runs; Node min ${ms(node.refine1.min)})`);
console.log(`  (raw, all runs: frame mean ${ms(c.frame10kRaw.mean)}, p95 ${ms(c.frame10kRaw.p95)}, max ${ms(c.frame10kRaw.max)})`);
console.log(`  (Node ${process.version}: build min ${ms(node.build100k.min)}, frame mean ${ms(node.frame10k.mean)}, p95 ${ms(node.frame10k.p95)})`);
