#!/usr/bin/env node
// Renders an SVG to PNG in headless Chromium, to look at the bench's plot:
//   node web/bench/svg-png.mjs docs/bench/scaling.svg target/bench/scaling.png
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM } from '../../tests/wasm/harness.mjs';

const [src, dst] = process.argv.slice(2);
if (!src || !dst) throw new Error('usage: svg-png.mjs IN.svg OUT.png');
const svg = readFileSync(src, 'utf8');
const w = Number(/width="(\d+)"/.exec(svg)?.[1] ?? 1200), h = Number(/height="(\d+)"/.exec(svg)?.[1] ?? 800);
const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ['--no-sandbox', '--disable-gpu', '--no-first-run'] });
try {
  const page = await browser.newPage({ viewport: { width: w, height: h } });
  await page.setContent(`<html><body style="margin:0">${svg}</body></html>`);
  await page.screenshot({ path: resolve(dst), clip: { x: 0, y: 0, width: w, height: h } });
} finally {
  await browser.close();
}
