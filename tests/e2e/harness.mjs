// What the end-to-end tests share: the page built with Vite and served, headless
// Chromium, pixel helpers installed in each page, and small drivers of the test hook.
//
// Needs the wasm package in pkg/ (built with `npm run build` when missing) and Chromium at
// /usr/bin/chromium (scripts/setup.sh installs it). Screenshots go to tests/out/screenshots/
// (not tracked), or wherever KIRETSU_SCREENSHOTS says.

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, statSync } from 'node:fs';
import { readFile, stat } from 'node:fs/promises';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const DIST = path.join(ROOT, 'web/dist');
export const SHOTS = path.resolve(ROOT, process.env.KIRETSU_SCREENSHOTS ?? 'tests/out/screenshots');
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'];
const VIEWPORT = { width: 1280, height: 720 };

let server;
let base;
let browser;

export function run(cmd, args) {
  execFileSync(cmd, args, { cwd: ROOT, stdio: ['ignore', 'inherit', 'inherit'] });
}

/** The newest modification time of `p` (a file, or every file under a folder), 0 if it is missing. */
function newest(p) {
  if (!existsSync(p)) return 0;
  const st = statSync(p);
  if (!st.isDirectory()) return st.mtimeMs;
  return Math.max(0, ...readdirSync(p).map((name) => newest(path.join(p, name))));
}

/** Builds the package (if missing) and the page (unless web/dist is newer than its sources: each test file asks). */
export function build() {
  if (!existsSync(path.join(ROOT, 'pkg/kiretsu.js'))) {
    const pkg = JSON.parse(execFileSync('node', ['-p', 'JSON.stringify(require("./package.json"))'], { cwd: ROOT }).toString());
    assert.ok(pkg.scripts?.build, 'pkg/ is missing and package.json has no "build" script to make it');
    run('npm', ['run', 'build']);
  }
  const sources = ['web/src', 'web/index.html', 'web/vite.config.ts', 'web/tsconfig.json', 'pkg'].map((p) => newest(path.join(ROOT, p)));
  if (existsSync(path.join(DIST, 'index.html')) && newest(DIST) > Math.max(...sources)) return;
  run(path.join(ROOT, 'node_modules/.bin/tsc'), ['-p', 'web/tsconfig.json']);
  run(path.join(ROOT, 'node_modules/.bin/vite'), ['build', 'web', '--logLevel', 'warn']);
}

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
};

/** A tiny static server for `root` on a free loopback port. */
export function serve(root) {
  return new Promise((resolve) => {
    const s = http.createServer(async (req, res) => {
      try {
        const url = new URL(req.url ?? '/', 'http://localhost');
        let file = path.normalize(path.join(root, decodeURIComponent(url.pathname)));
        if (!file.startsWith(root)) throw new Error('outside');
        if ((await stat(file)).isDirectory()) file = path.join(file, 'index.html');
        const body = await readFile(file);
        res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' });
        res.end(body);
      } catch {
        res.writeHead(404, { 'content-type': 'text/plain' });
        res.end('not found');
      }
    });
    s.listen(0, '127.0.0.1', () => resolve(s));
  });
}

/** In-page pixel helpers, installed before the page's own scripts. */
function pixelHelpers() {
  const isDark = (r, g, b) => r < 80 && g < 80 && b < 80;
  const isYellow = (r, g, b) => r > 200 && g > 160 && b < 130 && r - b > 110;
  const isBackground = (r, g, b) => Math.abs(r - 246) < 8 && Math.abs(g - 244) < 8 && Math.abs(b - 238) < 8;
  window.__px = {
    grab() {
      const c = document.getElementById('stage');
      const s = window.__kiretsu.stage();
      const data = c.getContext('2d').getImageData(s.x, s.y, s.w, s.h).data;
      return { data, w: s.w, h: s.h };
    },
    /** Remembers the picture before a strike: what is dark already, what is the object. */
    baseline() {
      const { data, w, h } = this.grab();
      this.dark = new Uint8Array(w * h);
      this.inside = new Uint8Array(w * h);
      let inside = 0;
      for (let i = 0; i < w * h; i++) {
        const r = data[4 * i], g = data[4 * i + 1], b = data[4 * i + 2];
        this.dark[i] = isDark(r, g, b) ? 1 : 0;
        this.inside[i] = isBackground(r, g, b) ? 0 : 1;
        inside += this.inside[i];
      }
      return inside;
    },
    /** Crack pixels (dark now, inside the object, not dark before), their spread, yellow pixels, a hash. */
    measure() {
      const { data, w, h } = this.grab();
      if (!this.inside || this.inside.length !== w * h) {
        this.inside = new Uint8Array(w * h); // no baseline: count no crack pixels
        this.dark = new Uint8Array(w * h);
      }
      let crack = 0, yellow = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
      let hash = 0x811c9dc5;
      const words = new Uint32Array(data.buffer, data.byteOffset, data.byteLength / 4);
      for (let i = 0; i < words.length; i++) hash = Math.imul(hash ^ words[i], 0x01000193) >>> 0;
      for (let i = 0; i < w * h; i++) {
        const r = data[4 * i], g = data[4 * i + 1], b = data[4 * i + 2];
        if (isYellow(r, g, b)) yellow++;
        if (this.inside[i] && !this.dark[i] && isDark(r, g, b)) {
          const x = i % w, y = (i - x) / w;
          crack++;
          sx += x; sy += y; sxx += x * x; syy += y * y;
        }
      }
      const mx = crack ? sx / crack : 0, my = crack ? sy / crack : 0;
      return {
        crack,
        yellow,
        hash: hash.toString(16),
        spreadX: crack ? Math.sqrt(Math.max(0, sxx / crack - mx * mx)) : 0,
        spreadY: crack ? Math.sqrt(Math.max(0, syy / crack - my * my)) : 0,
      };
    },
    /** Frames side by side, as PNG data (for the README). */
    strip(frames) {
      const fw = frames[0].width, fh = frames[0].height;
      const out = document.createElement('canvas');
      out.width = frames.length * fw + (frames.length - 1) * 6;
      out.height = fh;
      const ctx = out.getContext('2d');
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, out.width, out.height);
      frames.forEach((f, i) => ctx.drawImage(f, i * (fw + 6), 0));
      return out.toDataURL('image/png');
    },
    /** A copy of the world box [x0, y0]–[x1, y1] (y up) as drawn now. */
    snapshot(x0, y0, x1, y1) {
      const [l, t] = window.__kiretsu.worldToClient(x0, y1), [r, b] = window.__kiretsu.worldToClient(x1, y0);
      const d = devicePixelRatio, c = document.createElement('canvas');
      c.width = Math.round((r - l) * d);
      c.height = Math.round((b - t) * d);
      c.getContext('2d').drawImage(document.getElementById('stage'), l * d, t * d, c.width, c.height, 0, 0, c.width, c.height);
      return c;
    },
  };
}

/**
 * Keeps kiretsu's wasm memory as `window.__wasmMemory` and Rapier's as
 * `window.__rapierMemory` when the page instantiates them (the playground itself does not
 * expose them), for the long-session memory figures.
 */
function keepWasmMemory() {
  const keep = (result) => {
    const exports = (result.instance ?? result)?.exports;
    if (exports?.memory) {
      if (exports.__wbg_fracture_free) window.__wasmMemory = exports.memory;
      else window.__rapierMemory = exports.memory;
    }
    return result;
  };
  for (const name of ['instantiate', 'instantiateStreaming']) {
    const original = WebAssembly[name];
    WebAssembly[name] = function (...args) {
      return original.apply(this, args).then(keep);
    };
  }
}

/** Opens the playground with a query string; collects console errors and page errors. */
export async function open(query = '', options = {}) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: options.dpr ?? 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page: ${e.message}`));
  await page.addInitScript(pixelHelpers);
  await page.addInitScript(keepWasmMemory);
  await page.goto(`${base}/${query}`);
  await page.waitForFunction(() => window.__kiretsu?.ready === true, null, { timeout: 20_000 });
  return { page, errors, close: () => context.close() };
}

export const hook = (page, fn, ...args) => page.evaluate(fn, ...args);
export const state = (page) => hook(page, () => window.__kiretsu.state());
export const measure = (page) => hook(page, () => window.__px.measure());
export const stepFrame = (page) => hook(page, () => window.__kiretsu.stepFrame());
/** Waits until the page has drawn what the last UI action changed (two animation frames). */
export const painted = (page) => hook(page, () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

/** Clicks world point (x, y) (y up) with the real mouse, then moves the mouse away. */
export async function clickWorld(page, x, y) {
  const [cx, cy] = await hook(page, ([x, y]) => window.__kiretsu.worldToClient(x, y), [x, y]);
  await page.mouse.click(cx, cy);
  await page.mouse.move(2, 2);
}

export async function shot(page, name) {
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: path.join(SHOTS, name) });
}

/** Builds and serves the page and starts Chromium (a test file's `before`). */
export async function start() {
  build();
  server = await serve(DIST);
  base = `http://127.0.0.1:${server.address().port}`;
  browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
}

/** Closes Chromium and the server (a test file's `after`). */
export async function stop() {
  await browser?.close();
  await new Promise((resolve) => (server ? server.close(resolve) : resolve()));
}

