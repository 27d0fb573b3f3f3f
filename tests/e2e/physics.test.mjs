// The playground's pieces under Rapier, in headless Chromium (harness.mjs): a full
// shattering comes to rest above the floor, a ball thrown at the object cracks it, and a
// click on a piece lying on the floor cracks that piece.
//
//   node --test tests/e2e/physics.test.mjs

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { clickWorld, hook, open, shot, start, state, stop } from './harness.mjs';

before(start);
after(stop);

/**
 * Steps frame by frame (the test hook's step: one Δd and a redraw) until no crack tip and
 * no piece moves, at most `max` frames; `shotAt` (a frame number) calls `onShot` there.
 * Returns the frames stepped and the lowest any piece with collisions reached below the
 * floor over all of them (world units, ≤ 0 when none went under it).
 */
async function playToRest(page, max, shotAt = -1, onShot = null) {
  let frames = 0, lowest = Infinity;
  while (frames < max) {
    const chunk = Math.min(50, max - frames, shotAt > frames ? shotAt - frames : Infinity);
    const out = await hook(page, (n) => {
      const k = window.__kiretsu, floor = k.ground().floor;
      let lowest = Infinity, s = k.state(), i = 0;
      for (; i < n; i++) {
        s = k.stepFrame();
        for (const p of k.pieces()) if (!p.debris && !p.gone) lowest = Math.min(lowest, p.minY - floor);
        if (s.activeTips === 0 && s.flying === 0 && s.strikes > 0) break;
      }
      return { stepped: i + (i < n ? 1 : 0), lowest, rest: s.activeTips === 0 && s.flying === 0 };
    }, chunk);
    frames += out.stepped;
    lowest = Math.min(lowest, out.lowest);
    if (frames === shotAt && onShot) await onShot();
    if (out.rest) break;
  }
  return { frames, lowest };
}

describe('physics', () => {
  test('a full shattering of the 10k-cell slab comes to rest above the floor', async () => {
    const { page, errors, close } = await open('?autoplay=0&cell=2.2&reach=inf');
    const cells = (await state(page)).cells;
    assert.ok(cells >= 10_000 && cells < 13_000, `about 10k cells: ${cells}`);
    await clickWorld(page, 200, 195);
    const { frames, lowest } = await playToRest(page, 2500, 60, () => shot(page, 'physics-shattering.png'));
    const s = await state(page);
    const pieces = await hook(page, () => window.__kiretsu.pieces());
    const floor = (await hook(page, () => window.__kiretsu.ground())).floor;
    const solid = pieces.filter((p) => !p.debris && !p.gone);
    console.log(`${s.fragments} fragments after ${frames} frames: ${solid.length} pieces with collisions (budget), ${s.resting} at rest, ` +
      `${pieces.filter((p) => p.gone).length} debris gone; lowest point ever ${lowest.toFixed(3)} from the floor`);
    await shot(page, 'physics-at-rest.png');
    assert.equal(s.activeTips, 0, 'the cracks stopped');
    assert.equal(s.flying, 0, `nothing moves after ${frames} frames`);
    assert.ok(s.fragments > 1000, `the slab shattered: ${s.fragments} fragments`);
    assert.ok(solid.length >= 100, `pieces kept colliding: ${solid.length}`);
    // A pile presses its lowest pieces a little into the floor (Rapier's solver gives way
    // under mass ratios of a thousand to one): at rest within a quarter of a cell (2.2),
    // and never by a whole cell on the way down.
    for (const p of solid) {
      assert.ok(p.resting, `piece ${p.body} is at rest`);
      assert.ok(p.minY >= floor - 0.55, `piece ${p.body} lies above the floor: its lowest point ${p.minY} (floor ${floor})`);
    }
    assert.ok(lowest >= -2.2, `no piece went into the floor by a cell on the way: ${lowest}`);
    assert.deepEqual(errors, []);
    await close();
  });

  test('a ball thrown at the object cracks it', async () => {
    const { page, errors, close } = await open('');
    const before = await state(page);
    assert.equal(before.strikes, 0);
    // Press on empty space above the slab, drag towards it, let go.
    const [x0, y0] = await hook(page, () => window.__kiretsu.worldToClient(150, 245));
    const [x1, y1] = await hook(page, () => window.__kiretsu.worldToClient(175, 215));
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    await page.mouse.move(x1, y1, { steps: 6 });
    await shot(page, 'physics-throw.png');
    await page.mouse.up();
    await page.mouse.move(2, 2);
    await page.waitForFunction(() => window.__kiretsu.state().strikes > 0, null, { timeout: 15_000 });
    await page.waitForFunction(() => window.__kiretsu.state().fragments > 0, null, { timeout: 15_000 });
    const s = await state(page);
    console.log(`the ball struck ${s.strikes} time(s): ${s.tips} tips, ${s.fragments} fragments`);
    assert.ok(s.strikes >= 1 && s.fragments > 0, 'the ball cracked the slab');
    // The strike is in the link, on the slab's top (y = 200), in the ball's direction (down).
    await page.waitForFunction(() => new URLSearchParams(location.search).get('k') !== null, null, { timeout: 10_000 });
    const [x, y, , dy] = new URL(page.url()).searchParams.get('k').split(';')[0].split(',').map(Number);
    assert.ok(x > 150 && x < 260 && Math.abs(y - 200) < 0.5, `struck on the top near the ball: (${x}, ${y})`);
    assert.ok(dy < 0, `downwards: ${dy}`);
    assert.deepEqual(errors, []);
    await close();
  });

  test('a click on a piece at rest cracks that piece', async () => {
    // The L-beam's upright struck from the left: it shatters and falls onto the beam, and
    // some pieces of more than one cell come to rest there.
    const { page, errors, close } = await open('?autoplay=0&shape=lbeam&reach=180&dir=0');
    await clickWorld(page, 2, 200);
    await playToRest(page, 2000);
    const pieces = await hook(page, () => window.__kiretsu.pieces());
    const target = pieces.filter((p) => p.resting && p.cells >= 2).sort((a, b) => b.cells - a.cells)[0];
    assert.ok(target, `a piece of several cells at rest: ${pieces.map((p) => p.cells).join(' ')}`);
    const strikes = (await state(page)).strikes;
    await clickWorld(page, ...target.inside);
    assert.equal((await state(page)).strikes, strikes + 1, 'the click struck');
    for (let i = 0; i < 60; i++) await hook(page, () => window.__kiretsu.stepFrame());
    const after = (await hook(page, () => window.__kiretsu.pieces())).find((p) => p.body === target.body);
    console.log(`piece ${target.body}: ${target.cells} cells before the click, ${after.cells} after`);
    assert.ok(after.cells < target.cells, `the piece cracked apart: ${target.cells} → ${after.cells} cells`);
    assert.deepEqual(errors, []);
    await close();
  });
});
