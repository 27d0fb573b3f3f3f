// The playground's frame work on a fixed replay: the e2e test's 10k-cell scene (slab,
// cell 2.2, reach ∞, gravity on under the default debris budget, 1280×720 at DPR 1),
// struck once while paused and then drawn frame by frame with the page's own "step" (one
// step() of Δd, one step of Rapier and a redraw, rasterised before the clock stops) until
// nothing moves. Every round plays the same frames (Rapier is deterministic), so
// per-frame minima over rounds are a steadier figure than the e2e test's medians over
// real time.
//
//   npm run bench:playground                      # both renderers, 5 rounds
//   node web/bench/playground.mjs --rounds 9 --renderer 2d
//   node web/bench/playground.mjs --dist web/dist,/tmp/old-dist   # builds side by side
//   node web/bench/playground.mjs --profile       # ms per frame by stage (slower frames)
//   node web/bench/playground.mjs --budget 150    # another debris budget (pieces with collisions)
//   node web/bench/playground.mjs --warm          # the page's second strike, after a reset
//                                                 # (the first warms V8's optimising tiers up)
//   node web/bench/playground.mjs --cpu 20        # the 20 functions taking most time (V8's
//                                                 # sampling profiler over every round)
//   node web/bench/playground.mjs --query 'sprite=bricks&cell=2.4'   # another scene: the
//                                                 # page's URL parameters, over these
//   node web/bench/playground.mjs --query 'sprite=bricks&texture=0' --query 'sprite=bricks'
//                                                 # two scenes side by side
//
// With several --dist directories (or --query scenes) the rounds alternate between them
// (A B A B …), so load that comes and goes falls on both alike. Without --dist the page is built first
// (tsc + vite into web/dist; the wasm package must be in pkg/).
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS, root, serve } from '../../tests/wasm/harness.mjs';

function parseArgs(argv) {
  const o = { rounds: 5, renderers: ['2d', 'skia'], dists: null, frames: 1500, profile: false, cpu: 0, warm: false, budget: null, queries: [] };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], v = () => argv[++i] ?? '';
    if (a === '--rounds') o.rounds = Number(v());
    else if (a === '--renderer') o.renderers = v().split(',');
    else if (a === '--dist') o.dists = v().split(',').map((d) => path.resolve(d));
    else if (a === '--frames') o.frames = Number(v());
    else if (a === '--profile') o.profile = true;
    else if (a === '--warm') o.warm = true;
    else if (a === '--budget') o.budget = Number(v());
    else if (a === '--cpu') o.cpu = Number(v());
    else if (a === '--query') o.queries.push(v());
    else throw new Error(`unknown argument ${a}; see the head of web/bench/playground.mjs`);
  }
  if (!(o.rounds >= 1 && o.frames >= 1)) throw new Error('--rounds and --frames take positive numbers');
  return o;
}

const opts = parseArgs(process.argv.slice(2));
if (!opts.dists) {
  const bin = (name) => path.join(root, 'node_modules/.bin', name);
  execFileSync(bin('tsc'), ['-p', 'web/tsconfig.json'], { cwd: root, stdio: 'inherit' });
  execFileSync(bin('vite'), ['build', 'web', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  opts.dists = [path.join(root, 'web/dist')];
}

const servers = await Promise.all(opts.dists.map((d) => serve(d)));
/** What the rounds alternate between: each build with each scene. */
const variants = opts.dists.flatMap((dist, d) => (opts.queries.length > 0 ? opts.queries : ['']).map((query) => ({ dist, url: () => servers[d].url, query })));
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });

/** One round: a fresh page, the strike, then every frame until nothing moves (or `frames`). */
async function round(url, renderer, warm, extra) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const query = new URLSearchParams(`cell=2.2&reach=inf&renderer=${renderer}&gravity=1${opts.budget === null ? '' : `&budget=${opts.budget}`}`);
  for (const [k, v] of new URLSearchParams(extra)) query.set(k, v);
  await page.goto(`${url}/?${query}`);
  await page.waitForFunction(() => window.__kiretsu?.ready === true, null, { timeout: 30_000 });
  await page.evaluate(() => {
    window.__kiretsu.pause();
    window.__kiretsu.flushRaster(true);
  });
  const [cx, cy] = await page.evaluate(() => window.__kiretsu.worldToClient(200, 195));
  if (warm) {
    // A first strike played out unmeasured, then a reset to the same object: the code
    // the measured strike runs is warmed up (as the e2e test's second strike).
    await page.mouse.click(cx, cy);
    await page.mouse.move(2, 2);
    await page.evaluate((max) => {
      for (let i = 0; i < max; i++) {
        const s = window.__kiretsu.stepFrame();
        if (s.activeTips === 0 && s.flying === 0) break;
      }
    }, opts.frames);
    await page.keyboard.press('r');
    await page.waitForFunction(() => window.__kiretsu.state().strikes === 0);
    await page.waitForTimeout(500);
    await page.evaluate(() => window.__kiretsu.pause());
  }
  await page.mouse.click(cx, cy);
  await page.mouse.move(2, 2);
  const cdp = opts.cpu > 0 ? await context.newCDPSession(page) : null;
  if (cdp) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
  }
  const out = await page.evaluate(
    ([max, profile]) => {
      const k = window.__kiretsu;
      const frames = [];
      if (profile) k.profile(true);
      k.samples();
      for (let i = 0; i < max; i++) {
        const s = k.stepFrame();
        // The page's own figures for the frame, as the e2e test counts them: step() with
        // its queries and the whole drawing (not the readout or this hook's state).
        const x = k.samples().at(-1);
        frames.push({ ms: x.stepMs + x.renderMs, tips: s.activeTips, flying: s.flying, cells: s.cells });
        if (s.activeTips === 0 && s.flying === 0) break;
      }
      return { frames, profile: profile ? k.profile(false) : null };
    },
    [opts.frames, opts.profile],
  );
  if (cdp) out.cpu = (await cdp.send('Profiler.stop')).profile;
  await context.close();
  if (errors.length > 0) throw new Error(`the page reported errors: ${errors.join('; ')}`);
  return out;
}

const phases = [
  ['while cracking, pieces moving', (f) => f.tips > 0],
  ['after the cracks stop, pieces moving', (f) => f.tips === 0 && f.flying > 0],
];
const sum = (xs) => xs.reduce((a, b) => a + b, 0);
const quantile = (xs, q) => [...xs].sort((a, b) => a - b)[Math.floor(q * (xs.length - 1))];
const median = (xs) => quantile(xs, 0.5);

/** The `n` functions with the most samples of their own over the profiles, as [name, ms]. */
function topFunctions(profiles, n) {
  const self = new Map();
  let total = 0;
  for (const p of profiles) {
    const dt = (p.endTime - p.startTime) / 1000 / Math.max(1, p.samples.length);
    const byId = new Map(p.nodes.map((node) => [node.id, node]));
    for (const id of p.samples) {
      const f = byId.get(id).callFrame;
      const key = `${f.functionName || '(anonymous)'} ${f.url ? path.basename(f.url).replace(/-[\w-]{8}(?=\.)/, '') : ''}${f.url ? `:${f.lineNumber + 1}` : ''}`.trim();
      self.set(key, (self.get(key) ?? 0) + dt);
      total += dt;
    }
  }
  const rows = [...self].sort((a, b) => b[1] - a[1]).slice(0, n);
  return { total: total / profiles.length, rows: rows.map(([k, ms]) => [k, ms / profiles.length]) };
}

const load0 = os.loadavg()[0];
const results = [];
for (const renderer of opts.renderers) {
  const runs = variants.map(() => []);
  for (let r = 0; r < opts.rounds; r++) {
    for (let d = 0; d < variants.length; d++) runs[d].push(await round(variants[d].url(), renderer, opts.warm, variants[d].query));
  }
  for (let d = 0; d < variants.length; d++) {
    const rs = runs[d], { dist, query } = variants[d];
    const n = Math.min(...rs.map((x) => x.frames.length));
    if (Math.max(...rs.map((x) => x.frames.length)) !== n) throw new Error('rounds played different numbers of frames: the replay is not deterministic');
    // Frame i's least time over the rounds: what it costs when the machine leaves it alone.
    const best = Array.from({ length: n }, (_, i) => ({ ...rs[0].frames[i], ms: Math.min(...rs.map((x) => x.frames[i].ms)) }));
    for (const [phase, pick] of phases) {
      const fs = best.filter(pick);
      if (fs.length === 0) continue;
      const perRound = rs.map((x) => x.frames.filter(pick)).map((xs) => median(xs.map((f) => f.ms)));
      results.push({
        renderer, dist, query, phase, frames: fs.length, cells: best[0].cells,
        flying: Math.max(...fs.map((f) => f.flying)),
        bestMean: sum(fs.map((f) => f.ms)) / fs.length,
        bestMedian: median(fs.map((f) => f.ms)),
        bestP95: quantile(fs.map((f) => f.ms), 0.95),
        roundMedians: perRound,
        over16: fs.filter((f) => f.ms > 16).length,
      });
    }
    if (opts.cpu > 0) results.push({ renderer, dist, query, cpu: topFunctions(rs.map((x) => x.cpu), opts.cpu) });
    if (opts.profile) {
      const keys = Object.keys(rs[0].profile ?? {}).filter((k) => k !== 'frames');
      const prof = Object.fromEntries(keys.map((k) => [k, Math.min(...rs.map((x) => x.profile[k] ?? Infinity))]));
      results.push({ renderer, dist, query, profile: prof });
    }
  }
}
await browser.close();
await Promise.all(servers.map((s) => s.close()));

const name = (r) => (r === '2d' ? 'Canvas 2D' : 'tiny-skia');
const load = `${load0.toFixed(1)} → ${os.loadavg()[0].toFixed(1)}`;
console.log(`playground replay: ${results[0]?.cells ?? '?'}-cell ${opts.queries.length > 0 ? `scene (${opts.queries.join(' | ')})` : 'slab'} struck once (reach ∞), gravity on (Rapier, debris budget ${opts.budget ?? 'the default'}), 1280×720 at DPR 1, headless Chromium (software raster), ${os.cpus().length} cores (${os.cpus()[0]?.model ?? '?'}), load average ${load}, ${opts.rounds} rounds; frame work = step() with its queries + Rapier's step + the whole drawing, rasterised`);
for (const r of results) {
  const where = [opts.dists.length > 1 ? path.relative(process.cwd(), r.dist) || '.' : '', opts.queries.length > 1 ? r.query : '']
    .filter((x) => x !== '').map((x) => ` [${x}]`).join('');
  if (r.cpu) {
    console.log(`  ${name(r.renderer)} sampled CPU time by function (self), ms per round of ${r.cpu.total.toFixed(0)} ms${where}:`);
    for (const [k, ms] of r.cpu.rows) console.log(`    ${ms.toFixed(1).padStart(7)}  ${k}`);
    continue;
  }
  if (r.profile) {
    const rows = Object.entries(r.profile).map(([k, v]) => `${k} ${v.toFixed(2)}`);
    console.log(`  ${name(r.renderer).padEnd(10)} profile, least ms per frame over the rounds${where}: ${rows.join(', ')}`);
    continue;
  }
  console.log(
    `  ${name(r.renderer).padEnd(10)} ${opts.warm ? 'second strike, ' : ''}${r.phase.padEnd(38)} least per frame: mean ${r.bestMean.toFixed(1).padStart(5)} ms, median ${r.bestMedian.toFixed(1).padStart(5)} ms, p95 ${r.bestP95.toFixed(1).padStart(5)} ms, ${r.over16} of ${r.frames} frames over 16 ms (up to ${r.flying} pieces in the air); round medians ${r.roundMedians.map((x) => x.toFixed(1)).join(' ')}${where}`,
  );
}
