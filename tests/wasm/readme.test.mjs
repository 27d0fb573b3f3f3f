// The README's JavaScript quick start, run as written against the built package, as its
// Rust quick start runs as a doctest: the block is taken from the README, served as a
// module in headless Chromium with a real canvas (shown larger than its pixels, as games
// scale theirs), and struck by a click at the top of the object the page draws. The
// game's own functions the block calls (`playCrackSound`, `spawnDebris`) are stand-ins
// that record their calls. It fails if the block throws, misses the object (a click on its
// top pixel row included), or cracks and breaks nothing where it was clicked.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openPage, pkgDir, root, serve } from './harness.mjs';

const SECTION = '## Quick start: JavaScript';

/** The first `js` block of the README's JavaScript quick start. */
function quickStart(readme) {
  const start = readme.indexOf(`\n${SECTION}\n`);
  assert.ok(start >= 0, `the README has no "${SECTION}" section`);
  const end = readme.indexOf('\n## ', start + 1);
  const block = /^```js\n([\s\S]*?)^```$/m.exec(readme.slice(start, end < 0 ? undefined : end));
  assert.ok(block, `the README's "${SECTION}" has no js block`);
  return block[1];
}

const work = mkdtempSync(join(tmpdir(), 'kiretsu-readme-'));
const code = quickStart(readFileSync(join(root, 'README.md'), 'utf8'));
let server, browser;

before(async () => {
  symlinkSync(pkgDir, join(work, 'kiretsu'));
  writeFileSync(join(work, 'quickstart.js'), code);
  writeFileSync(join(work, 'index.html'), `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<style>body { margin: 0 } canvas { width: 960px; height: 480px }</style>
<script type="importmap">{"imports": {"kiretsu": "/kiretsu/kiretsu.js"}}</script>
<canvas width="640" height="320"></canvas>
<script>
// The game's functions that the quick start calls, recording what they are given.
const sounds = [], debris = [];
function playCrackSound(point) { sounds.push(point); }
function spawnDebris(body, cells, centroid) { debris.push({ body, cells: cells.length, centroid }); }
// Frames counted as they are drawn, so the test can wait for some to pass.
let frames = 0;
const nextFrame = window.requestAnimationFrame.bind(window);
window.requestAnimationFrame = (f) => nextFrame((t) => { frames += 1; f(t); });
</script>
<script type="module" src="quickstart.js"></script>`);
  server = await serve(work);
  browser = await openPage(`${server.url}/index.html`);
});

after(async () => {
  await browser?.close();
  await server?.close();
  rmSync(work, { recursive: true, force: true });
});

/** Keeps the canvas's pixels in the page (as `shot`) and returns the box of those that differ
 * from the background (the top-left pixel's colour). */
const snapshot = () => browser.page.evaluate(() => {
  const c = document.querySelector('canvas');
  window.shot = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const box = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
  for (let i = 0; i < shot.length; i += 4) {
    if (shot[i] === shot[0] && shot[i + 1] === shot[1] && shot[i + 2] === shot[2]) continue;
    const x = (i / 4) % c.width, y = Math.floor(i / 4 / c.width);
    box.left = Math.min(box.left, x); box.right = Math.max(box.right, x);
    box.top = Math.min(box.top, y); box.bottom = Math.max(box.bottom, y);
  }
  return box;
});

/** How many pixels differ from the kept snapshot now, and their mean position. */
const changes = () => browser.page.evaluate(() => {
  const c = document.querySelector('canvas');
  const now = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let count = 0, x = 0, y = 0;
  for (let i = 0; i < now.length; i += 4) {
    if (now[i] === shot[i] && now[i + 1] === shot[i + 1] && now[i + 2] === shot[i + 2]) continue;
    count += 1;
    x += (i / 4) % c.width;
    y += Math.floor(i / 4 / c.width);
  }
  return { count, x: x / count, y: y / count };
});

/** Waits until `check(arg)` holds in the page; fails at once with the page's errors, if it
 * has any (a quick start that throws stops its frames), or with `what` after a minute. */
async function until(what, check, arg) {
  for (const deadline = Date.now() + 60_000; ;) {
    assert.deepEqual(browser.errors, [], `errors while waiting for ${what}`);
    if (await browser.page.evaluate(check, arg)) return;
    assert.ok(Date.now() < deadline, `no ${what} within a minute`);
    await new Promise((ok) => setTimeout(ok, 100));
  }
}

test("the README's JavaScript quick start draws, takes a click, cracks there and breaks pieces off", async () => {
  const { page, errors } = browser;
  const size = await page.evaluate(() => {
    const c = document.querySelector('canvas');
    return { width: c.width, height: c.height };
  });
  await until('frames drawn', () => frames >= 3);
  const box = await snapshot();
  assert.ok(box.right - box.left > size.width / 2 && box.bottom - box.top > size.height / 4,
    `the quick start draws the object across the canvas: ${JSON.stringify(box)}`);

  // A click a little below the middle of the object's top edge, in the page's coordinates
  // (the canvas is shown at 1.5× its pixels).
  const at = { x: (box.left + box.right) / 2, y: box.top + 0.05 * (box.bottom - box.top) };
  const rect = await page.evaluate(() => document.querySelector('canvas').getBoundingClientRect().toJSON());
  const clicked = await page.evaluate(() => frames);
  await page.mouse.click(rect.left + (at.x * rect.width) / size.width, rect.top + (at.y * rect.height) / size.height);
  await until('crack sound (a strike that missed the object?)', () => sounds.length > 0);
  await until('piece broken off', () => debris.length > 0);
  await until('30 frames after the click', (n) => frames >= n + 30, clicked);

  // What changed is the cracks and the pieces round the click, not the far bottom corners.
  const changed = await changes();
  assert.ok(changed.count > 500, `${changed.count} pixels changed after the click`);
  assert.ok(Math.abs(changed.x - at.x) < 0.15 * (box.right - box.left) && changed.y < (box.top + box.bottom) / 2,
    `the picture changed round (${changed.x.toFixed(0)}, ${changed.y.toFixed(0)}), the click was at (${at.x}, ${at.y})`);

  const { heard, broken } = await page.evaluate(() => ({ heard: sounds.length, broken: debris }));
  assert.ok(heard > 10, `${heard} crack sounds`);
  assert.ok(broken.every((d) => d.cells > 0 && d.centroid.every(Number.isFinite)), JSON.stringify(broken.slice(0, 3)));

  // A click on the object's top pixel row near its left end lands on its top edge: cracks
  // sound there, beyond the first strike's reach (150 from x = 200; a miss would leave the
  // handler's catch silent).
  const top = { x: box.left + 0.08 * (box.right - box.left), y: box.top };
  const before = heard;
  await page.mouse.click(rect.left + ((top.x + 0.5) * rect.width) / size.width, rect.top + ((top.y + 0.5) * rect.height) / size.height);
  await until("crack sounds left of x = 45, near the top row's click",
    (n) => sounds.slice(n).filter(([x]) => x < 45).length > 5, before);
  assert.deepEqual(errors, []);
});
