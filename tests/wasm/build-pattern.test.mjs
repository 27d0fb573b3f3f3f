// Building off the main thread (issue 20, item 4), in headless Chromium: the package's
// `buildPattern` builds a 100k-cell pattern in its Web Worker while the page counts its
// animation frames — they keep coming, no gap over 50 ms, where building on the page's
// thread stops them for the whole build — and the object `Fracture.fromPattern` makes from
// the bytes is the one `new Fracture` makes on the page (the same state JSON after a
// strike and steps). A bad outline rejects with the words `new Fracture` throws.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { blankPage } from './chromium.mjs';

const browser = blankPage();

test('buildPattern builds 100k cells in a worker while frames keep coming, and the object equals one built here', async () => {
  const r = await browser.page.evaluate(async () => {
    const kiretsu = await import('/pkg/kiretsu.js');
    await kiretsu.default();
    const { Fracture, buildPattern } = kiretsu;
    const side = Math.sqrt(100_000 / 0.6495) * 10;
    const outline = [[0, 0], [side, 0], [side, side], [0, side]];
    const options = { cellSize: 10, seed: 1, stepSize: 10 };

    // Frames are counted from a few before the build starts until it resolves.
    const frames = [];
    let counting = true;
    const tick = (t) => { frames.push(t); if (counting) requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
    while (frames.length < 5) await new Promise((ok) => setTimeout(ok, 10));
    const start = performance.now();
    const bytes = await buildPattern(outline, options);
    const built = performance.now() - start;
    counting = false;
    const during = frames.filter((t) => t >= start - 20);
    const gaps = during.slice(1).map((t, i) => t - during[i]);

    const loadStart = performance.now();
    const loaded = Fracture.fromPattern(bytes, options);
    const load = performance.now() - loadStart;
    const here = new Fracture(outline, options);
    const states = [loaded, here].map((f) => {
      f.strike(side / 2, side - 1, 0, -1, 400);
      for (let i = 0; i < 40; i++) f.step();
      return f.stateJson();
    });
    const cells = here.cellCount;
    loaded.free();
    here.free();
    let refused;
    try {
      await buildPattern([[0, 0], [100, 100], [100, 0], [0, 100]], options);
    } catch (e) {
      refused = e.message;
    }
    return {
      built, load, cells, bytes: bytes.length, frames: during.length, worst: Math.max(...gaps),
      same: states[0] === states[1], refused,
    };
  });
  console.log(`buildPattern: ${r.cells} cells (${r.bytes} bytes) in ${r.built.toFixed(0)} ms, ` +
    `${r.frames} frames meanwhile, longest gap ${r.worst.toFixed(1)} ms; fromPattern ${r.load.toFixed(1)} ms`);
  assert.ok(r.cells > 90_000, `${r.cells} cells`);
  assert.ok(r.frames >= 3, `${r.frames} frames while it built`);
  assert.ok(r.worst <= 50, `a ${r.worst.toFixed(1)} ms gap between frames while the worker built`);
  assert.ok(r.same, 'the object over the worker\'s bytes differs from the one built on the page');
  assert.equal(r.refused, 'the outline intersects itself: edge 0 crosses edge 2');
  assert.deepEqual(browser.errors, []);
});

test('buildPattern before init() rejects, saying so', async () => {
  await browser.page.goto(`${browser.url}/tests/wasm/blank.html`); // a fresh module
  const message = await browser.page.evaluate(async () => {
    const { buildPattern } = await import('/pkg/kiretsu.js');
    return buildPattern([[0, 0], [1, 0], [0, 1]], {}).then(() => 'resolved', (e) => e.message);
  });
  assert.equal(message, 'kiretsu: buildPattern() needs the module instantiated first: await init()');
  assert.deepEqual(browser.errors, []);
});
