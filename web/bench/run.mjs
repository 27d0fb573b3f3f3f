#!/usr/bin/env node
// The measuring half of `npm run bench` (scripts/bench.sh runs it, then report.mjs).
// The machine is shared and its load drifts, so the three contenders take turns: at each
// size, every repetition runs
//   - the native stages once (crate/examples/stages.rs, its built binary given by
//     --native, kept running in `--serve` mode), and
//   - the browser page once: kiretsu's wasm package, then the JavaScript peer
//     (web/bench/page.js, bundled by Vite, served cross-origin isolated for 5 µs timers,
//     in headless Chromium),
// native first on even repetitions and last on odd ones.
//
//   node web/bench/run.mjs --native target/bench/stages --sizes 1000,4000 --repeat 7 \
//     [--large-repeat 5] [--warmup 1] --out-native FILE --out-browser FILE
//
// Progress goes to stderr. Needs pkg/ (`npm run build`).
import { spawn } from 'node:child_process';
import { createInterface } from 'node:readline';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'vite';
import { chromium } from 'playwright-core';
import { CHROMIUM, root, serve } from '../../tests/wasm/harness.mjs';
import { stats } from './stats.js';

const LARGE = 200_000;
const load = () => readFileSync('/proc/loadavg', 'utf8').split(' ')[0];

function parseArgs(argv) {
  const opt = {
    sizes: [1000, 4000, 16000, 64000, 256000], repeat: 7, largeRepeat: null, warmup: 1,
    native: null, outNative: null, outBrowser: null,
  };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const next = () => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${a} needs a value`);
      return v;
    };
    if (a === '--sizes') opt.sizes = next().split(',').map(Number);
    else if (a === '--repeat') opt.repeat = Number(next());
    else if (a === '--large-repeat') opt.largeRepeat = Number(next());
    else if (a === '--warmup') opt.warmup = Number(next());
    else if (a === '--native') opt.native = next();
    else if (a === '--out-native') opt.outNative = next();
    else if (a === '--out-browser') opt.outBrowser = next();
    else throw new Error(`unknown argument ${a}`);
  }
  if (!opt.sizes.every((n) => Number.isInteger(n) && n > 0)) throw new Error('bad --sizes');
  if (!(opt.repeat >= 1)) throw new Error('bad --repeat');
  if (!opt.native || !opt.outNative || !opt.outBrowser) throw new Error('--native, --out-native and --out-browser are needed');
  return opt;
}

const opt = parseArgs(process.argv.slice(2));
if (!existsSync(join(root, 'pkg/kiretsu_bg.wasm'))) throw new Error('pkg/ is missing: run `npm run build` first');
const repeatFor = (target) => (target >= LARGE ? (opt.largeRepeat ?? Math.min(opt.repeat, 3)) : opt.repeat);

/** The native stages binary in `--serve` mode: `ask('rep 1000')` resolves to its JSON answer. */
function nativeServer(bin) {
  const child = spawn(bin, ['--serve'], { stdio: ['pipe', 'pipe', 'inherit'] });
  const lines = createInterface({ input: child.stdout });
  const waiting = [];
  lines.on('line', (l) => waiting.shift()?.ok(JSON.parse(l)));
  child.on('exit', (code) => { for (const w of waiting.splice(0)) w.err(new Error(`bench: native stages exited (${code})`)); });
  return {
    ask: (cmd) => new Promise((ok, err) => { waiting.push({ ok, err }); child.stdin.write(`${cmd}\n`); }),
    close: () => new Promise((ok) => { if (child.exitCode !== null) ok(); else { child.on('close', ok); child.stdin.end(); } }),
  };
}

const outDir = join(root, 'target/bench/web');
await build({ configFile: join(root, 'web/bench/vite.config.js'), logLevel: 'warn' });

const server = await serve(outDir, { isolated: true });
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  args: [
    '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking',
    '--disable-component-update', '--no-first-run',
  ],
});
const browserDoc = { contender: 'browser', chromium: browser.version(), config: { ...opt, native: undefined, outNative: undefined, outBrowser: undefined }, results: [] };
const nativeDoc = {
  contender: 'kiretsu-native',
  config: {
    cell_size: 10, seed: 1, model: 'nodes', material: [1, 1, 1], step: 10, density: 0.6495,
    warmup: opt.warmup, repeat: opt.repeat, large_repeat: opt.largeRepeat, render: [1280, 720],
    strike: 'top centre (side/2, side-1), direction (0,-1), y up, unlimited reach', interleaved: true,
  },
  results: [],
};
const fmtMs = (x) => `${x < 1 ? x.toFixed(3) : x < 100 ? x.toFixed(1) : x.toFixed(0)} ms`;
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${server.url}/index.html`);
  await page.waitForFunction(() => window.benchReady || window.benchError, null, { timeout: 60_000 });
  const err = await page.evaluate(() => window.benchError);
  if (err) throw new Error(`bench page failed to start: ${err}`);
  browserDoc.page = await page.evaluate(() => window.benchInfo);
  if (!browserDoc.page.isolated) process.stderr.write('bench: warning: the page is not cross-origin isolated (coarse timers)\n');
  await page.evaluate(() => window.benchWarm({ target: 4000, rounds: 5 }));
  const native = nativeServer(opt.native);
  try {
    for (const target of opt.sizes) {
      const repeat = repeatFor(target);
      const t0 = Date.now();
      const loadBefore = load();
      const nInfo = await native.ask(`prepare ${target}`);
      const wInfo = await page.evaluate((a) => window.benchPrepare(a), { target });
      const nt = {}, wt = {}, pt = {};
      let peerInfo = null;
      for (let rep = -opt.warmup; rep < repeat; rep++) {
        const nativeFirst = (rep + opt.warmup) % 2 === 0;
        let n = nativeFirst ? await native.ask(`rep ${target}`) : null;
        const b = await page.evaluate((a) => window.benchRep(a), { target });
        if (!nativeFirst) n = await native.ask(`rep ${target}`);
        if (errors.length) throw new Error(`bench page: ${errors.join('; ')}`);
        peerInfo = b.peerInfo;
        if (rep < 0) continue;
        for (const [into, from] of [[nt, n], [wt, b.wasm], [pt, b.peer]]) {
          for (const [s, x] of Object.entries(from)) (into[s] ??= []).push(x);
        }
      }
      const st = (t) => Object.fromEntries(Object.entries(t).map(([s, xs]) => [s, stats(xs)]));
      const r = {
        target, repeat, load: [loadBefore, load()],
        wasm: { ...wInfo, repeat, stages: st(wt) },
        peer: { ...peerInfo, repeat, stages: st(pt) },
      };
      browserDoc.results.push(r);
      nativeDoc.results.push({ ...nInfo, repeat, stages: st(nt) });
      const line = (name, c, stages) => `  ${name} ${c.cells} cells: ` + stages.map((s) => `${s} ${fmtMs(c.stages[s].median_ms)}`).join(', ');
      process.stderr.write(
        `bench ${target} (${repeat} runs, ${((Date.now() - t0) / 1000).toFixed(0)} s, load ${r.load.join(' → ')}), medians:\n` +
        line('native', nativeDoc.results.at(-1), ['pattern', 'propagate_all', 'one_step', 'render', 'end_to_end']) + '\n' +
        line('wasm  ', r.wasm, ['pattern', 'propagate_all', 'one_step', 'render', 'end_to_end']) + '\n' +
        line('peer  ', r.peer, ['sampling', 'pattern', 'propagate_all', 'one_step', 'end_to_end']) + '\n',
      );
    }
  } finally {
    await native.close();
  }
} finally {
  await browser.close();
  await server.close();
}
browserDoc.load_end = readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
browserDoc.date = new Date().toISOString();
writeFileSync(opt.outNative, JSON.stringify(nativeDoc, null, 2) + '\n');
writeFileSync(opt.outBrowser, JSON.stringify(browserDoc, null, 2) + '\n');
