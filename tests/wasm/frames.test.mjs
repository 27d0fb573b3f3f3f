// The README's per-frame order (issue 17: views went empty in 1 frame of 300 when a later
// query's allocation grew wasm memory), run as written for hundreds of frames of a
// shattering, in Node and in headless Chromium: every view a frame fetched is still
// attached, whole and up to date when the frame draws with it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadPkg, openPage, root, serve } from './harness.mjs';
import { runFrames } from './frames.mjs';

/** The first `js` block of the README's "Drawing" section: the per-frame order. */
function frameBlock() {
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  const start = readme.indexOf('\n## Drawing\n');
  assert.ok(start >= 0, 'the README has no "Drawing" section');
  const end = readme.indexOf('\n## ', start + 1);
  const block = /^```js\n([\s\S]*?)^```$/m.exec(readme.slice(start, end));
  assert.ok(block, 'the README\'s "Drawing" has no js block');
  return block[1];
}

const block = frameBlock();

/** What a run must have done to mean anything: pieces, cracks, events. */
function meaningful(r) {
  assert.deepEqual(r.failures, []);
  assert.ok(r.bodies > 500, `${r.bodies} bodies`);
  assert.ok(r.segments > 2000, `${r.segments} crack segments at most`);
  assert.ok(r.events > 10000, `${r.events} events`);
}

test("Node: the README's frame, 400 frames of a shattering, every view valid when drawn", async () => {
  const { Fracture } = await loadPkg();
  meaningful(runFrames(Fracture, block));
});

let server, browser;
before(async () => {
  server = await serve(root);
  browser = await openPage(`${server.url}/tests/wasm/blank.html`);
});
after(async () => {
  await browser?.close();
  await server?.close();
});

test("Chromium: the README's frame, 400 frames of a shattering, every view valid when drawn", async () => {
  const result = await browser.page.evaluate(async (block) => {
    const kiretsu = await import('/pkg/kiretsu.js');
    await kiretsu.default();
    const { runFrames } = await import('/tests/wasm/frames.mjs');
    return runFrames(kiretsu.Fracture, block);
  }, block);
  meaningful(result);
  assert.deepEqual(browser.errors, []);
});
