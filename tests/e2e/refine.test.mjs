// Pieces that break again, in the playground, in headless Chromium (harness.mjs): a click
// on a fallen piece of one cell shatters it into an object of its own whose pieces fall in
// turn, a click on one of those shatters it again, down to the depth limit, where a click
// changes nothing, and a seek puts every piece back whole; a ball thrown at a broken-off
// piece of one cell shatters it as a click does, and one at its pieces shatters them; a sprite's shattered pieces
// show their part of its picture; the coarse preset refines the fragments near a strike,
// finer towards it, and its link replays that.
//
//   node --test tests/e2e/refine.test.mjs

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { clickWorld, hook, open, painted, shot, start, state, stop } from './harness.mjs';

before(start);
after(stop);

/** Steps until no crack tip and no piece moves (at most `max` frames); returns the frames stepped and whether it came to rest. */
async function settle(page, max) {
  return hook(page, (max) => {
    const k = window.__kiretsu;
    for (let i = 1; i <= max; i++) {
      const s = k.stepFrame();
      if (s.activeTips === 0 && s.flying === 0) return { frames: i, rest: true };
    }
    return { frames: max, rest: false };
  }, max);
}

const solid = (pieces) => pieces.filter((p) => !p.debris && !p.gone);
const pieces = (page) => hook(page, () => window.__kiretsu.pieces());

/** The piece of one cell at rest, of an object `depth` deep, that fell farthest from where it broke off, or undefined. */
async function fallenSingle(page, depth) {
  const fall = (p) => Math.hypot(p.x - p.home[0], p.y - p.home[1]);
  return solid(await pieces(page)).filter((p) => p.resting && p.cells === 1 && p.depth === depth).sort((a, b) => fall(b) - fall(a))[0];
}

/** The L-beam's upright struck from the left: its pieces fall onto the floor beside it and onto the beam. */
const FALLEN = '?autoplay=0&shape=lbeam&reach=100&dir=0';

describe('refinement in the playground', () => {
  test('a click on a fallen piece shatters it, down to the depth limit; a seek makes it whole', async () => {
    const { page, errors, close } = await open(FALLEN);
    await clickWorld(page, 2, 250);
    const first = await settle(page, 2500);
    assert.ok(first.rest, `the strike's pieces came to rest (${first.frames} frames)`);
    assert.equal((await state(page)).refinements, 0, 'nothing refined before a click on a piece');
    const floor = (await hook(page, () => window.__kiretsu.ground())).floor;

    let count = solid(await pieces(page)).length;
    for (let depth = 0; depth < 3; depth++) {
      const target = await fallenSingle(page, depth);
      assert.ok(target, `a piece of one cell at rest at depth ${depth}`);
      const strikes = (await state(page)).strikes;
      await clickWorld(page, ...target.inside);
      const s = await state(page);
      assert.equal(s.refinements, depth + 1, `the click at depth ${depth} shattered the piece: ${s.message ?? ''}`);
      assert.equal(s.deepest, depth + 1);
      // The object's piece is struck as before (in its history and link); a shattered piece's is no strike on the object.
      assert.equal(s.strikes, strikes + (depth === 0 ? 1 : 0), 'the click strikes only the object\'s own piece');
      const rest = await settle(page, 1500);
      assert.ok(rest.rest, `the shattered pieces came to rest (${rest.frames} frames)`);
      const now = solid(await pieces(page)), own = now.filter((p) => p.depth === depth + 1);
      const lowest = Math.min(...own.map((p) => p.minY - floor));
      console.log(`depth ${depth + 1}: a piece of one cell became ${own.length} pieces; ${now.length} pieces in all (${count} before); lowest ${lowest.toFixed(3)} from the floor`);
      assert.ok(own.length >= 2, `it broke into pieces: ${own.length}`);
      assert.ok(now.length > count, `the count of pieces grew: ${count} → ${now.length}`);
      assert.ok(!now.some((p) => p.depth === depth && p.body === target.body && p.x === target.x && p.y === target.y), 'the piece shattered is gone');
      for (const p of own) {
        assert.ok(p.resting, `piece ${p.body} at depth ${p.depth} is at rest`);
        // As the physics test allows a pile's lowest pieces (Rapier gives way a little).
        assert.ok(p.minY >= floor - 0.55, `piece ${p.body} at depth ${p.depth} lies on the floor, not in it: its lowest point ${p.minY} (floor ${floor})`);
      }
      count = now.length;
      if (depth === 0) await shot(page, 'refine-shattered.png');
    }
    await painted(page);
    await page.waitForFunction(() => /refined\s*3 · depth 3/.test(document.getElementById('readout').textContent), null, { timeout: 5000 });
    await shot(page, 'refine-depth-3.png');

    // At the depth limit a click changes nothing.
    const limit = await fallenSingle(page, 3);
    assert.ok(limit, 'a piece at the depth limit');
    const before = await state(page), piecesBefore = await pieces(page);
    await clickWorld(page, ...limit.inside);
    const afterClick = await state(page), piecesAfter = await pieces(page);
    assert.equal(afterClick.refinements, before.refinements, 'no refinement at the depth limit');
    assert.equal(afterClick.strikes, before.strikes);
    assert.deepEqual(piecesAfter.map((p) => [p.body, p.depth, p.x, p.y]), piecesBefore.map((p) => [p.body, p.depth, p.x, p.y]), 'every piece where it was');
    assert.match(afterClick.message ?? '', /does not break again/, `the click says why: ${afterClick.message}`);

    // A seek builds the physics again: every piece whole in its place, no refinement.
    const back = await hook(page, (t) => window.__kiretsu.seek(t), afterClick.time);
    assert.equal(back.refinements, 0, 'a seek drops the shattered pieces');
    assert.ok((await pieces(page)).every((p) => p.depth === 0), 'only the object\'s own pieces');
    assert.deepEqual(errors, []);
    await close();
  });

  test('a ball thrown at a broken-off piece of one cell shatters it, and one at its pieces shatters them', async () => {
    // The slab struck down at the top: the pieces it breaks off settle in the crater, the
    // top ones open to the sky.
    const { page, errors, close } = await open('?autoplay=0&reach=80');
    await clickWorld(page, 200, 199);
    assert.ok((await settle(page, 2500)).rest);
    /** Throws a ball down onto the piece of `depth` (one cell at depth 0) nearest x = 200 with nothing above it; returns it and the frames until a piece at that depth shattered. */
    const throwAt = async (depth) => {
      const all = solid(await pieces(page));
      const clear = (t) => !all.some((p) => p !== t && Math.abs(p.x - t.x) < 12 && p.y > t.y);
      const target = all
        .filter((p) => p.resting && p.depth === depth && (depth > 0 || p.cells === 1) && clear(p))
        .sort((a, b) => Math.abs(a.x - 200) - Math.abs(b.x - 200))[0];
      assert.ok(target, `a piece at depth ${depth} at rest, open above`);
      const before = await state(page);
      // A drag from empty space above it, towards it, throws the ball.
      const [x, y] = target.inside;
      const [x0, y0] = await hook(page, (xy) => window.__kiretsu.worldToClient(xy[0], xy[1]), [x, y + 50]);
      const [x1, y1] = await hook(page, (xy) => window.__kiretsu.worldToClient(xy[0], xy[1]), [x, y + 20]);
      await page.mouse.move(x0, y0);
      await page.mouse.down();
      await page.mouse.move(x1, y1, { steps: 6 });
      await page.mouse.up();
      await page.mouse.move(2, 2);
      const thrown = await state(page);
      assert.equal(thrown.strikes, before.strikes, 'the drag struck nothing itself');
      assert.equal(thrown.balls, before.balls + 1, 'it threw a ball');
      const frames = await hook(page, (deeper) => {
        const k = window.__kiretsu;
        for (let i = 1; i <= 300; i++) if (k.stepFrame().deepest >= deeper) return i;
        return 0;
      }, depth + 1);
      return { target, before, frames };
    };

    const first = await throwAt(0);
    let s = await state(page);
    assert.ok(first.frames > 0, `the ball shattered a piece (${s.strikes - first.before.strikes} strikes since the throw)`);
    assert.ok(s.strikes > first.before.strikes, `the ball struck the piece, as a click does: ${s.strikes - first.before.strikes} strikes`);
    assert.equal(s.deepest, 1);
    assert.ok((await settle(page, 1500)).rest);
    const own = solid(await pieces(page)).filter((p) => p.depth === 1);
    console.log(`a ball thrown at piece ${first.target.body} shattered ${s.refinements} piece(s) after ${first.frames} frames into ${own.length} pieces`);
    assert.ok(own.length >= 2, `it broke into pieces: ${own.length}`);
    await painted(page);
    await shot(page, 'refine-ball.png');

    // Once the first ball is taken away (it rests on those pieces), a ball on one of them
    // shatters it in turn.
    const gone = await hook(page, () => {
      const k = window.__kiretsu;
      for (let i = 1; i <= 900; i++) if (k.stepFrame().balls === 0) return i;
      return 0;
    });
    assert.ok(gone > 0, 'the first ball came to rest and was taken away');
    const second = await throwAt(1);
    s = await state(page);
    assert.ok(second.frames > 0, `the second ball shattered a piece of the shattered one: ${s.refinements} refinements`);
    assert.equal(s.deepest, 2);
    assert.ok((await settle(page, 1500)).rest);
    console.log(`the second ball shattered a piece at depth 1 after ${second.frames} frames: ${solid(await pieces(page)).filter((p) => p.depth === 2).length} pieces at depth 2`);
    assert.deepEqual(errors, []);
    await close();
  });

  test('a shattered piece of a sprite shows its part of the picture', async () => {
    const { page, errors, close } = await open('?autoplay=0&sprite=bricks&reach=100&dir=180', { dpr: 2 });
    assert.ok((await state(page)).textured, 'the sprite is drawn with its picture');
    await painted(page);
    // The picture whole: what every object point looks like before anything broke.
    const colourAt = (xy) => hook(page, (xy) => {
      const k = window.__kiretsu, s = k.stage(), c = document.getElementById('stage');
      const r = c.getBoundingClientRect(), [cx, cy] = k.worldToClient(xy[0], xy[1]);
      const px = Math.round((cx - r.left) * s.dpr), py = Math.round((cy - r.top) * s.dpr);
      return Array.from(c.getContext('2d').getImageData(px, py, 1, 1).data.subarray(0, 3));
    }, xy);
    await clickWorld(page, 5, 100);
    assert.ok((await settle(page, 2500)).rest);
    const target = await fallenSingle(page, 0);
    assert.ok(target, 'a piece of one cell at rest');
    await clickWorld(page, ...target.inside);
    assert.equal((await state(page)).refinements, 1);
    assert.ok((await settle(page, 1500)).rest);
    await painted(page);
    await shot(page, 'refine-sprite.png');
    const own = solid(await pieces(page)).filter((p) => p.depth === 1);
    assert.ok(own.length >= 2, `the piece broke into pieces: ${own.length}`);
    // Each piece's middle shows the picture's colour at that point of the sprite (read from
    // a fresh page of the same sprite, whole).
    const whole = await open('?autoplay=0&sprite=bricks', { dpr: 2 });
    await painted(whole.page);
    const wholeColourAt = (xy) => hook(whole.page, (xy) => {
      const k = window.__kiretsu, s = k.stage(), c = document.getElementById('stage');
      const r = c.getBoundingClientRect(), [cx, cy] = k.worldToClient(xy[0], xy[1]);
      const px = Math.round((cx - r.left) * s.dpr), py = Math.round((cy - r.top) * s.dpr);
      return Array.from(c.getContext('2d').getImageData(px, py, 1, 1).data.subarray(0, 3));
    }, xy);
    let same = 0;
    const rows = [];
    for (const p of own) {
      const now = await colourAt(p.inside), then = await wholeColourAt(p.insideHome);
      const near = now.every((v, i) => Math.abs(v - then[i]) <= 40);
      if (near) same++;
      rows.push(`${now.join(',')} vs ${then.join(',')}`);
    }
    console.log(`sprite: ${same} of ${own.length} shattered pieces show the picture's colour of their place: ${rows.join(' · ')}`);
    assert.ok(same >= Math.ceil(0.6 * own.length), `the picture follows the pieces: ${same} of ${own.length} (${rows.join(' · ')})`);
    await whole.close();
    assert.deepEqual(errors, []);
    await close();
  });

  test('the coarse preset refines the fragments near a strike, finer towards it; its link replays that', async () => {
    const { page, errors, close } = await open('?autoplay=0');
    await page.click('#preset-coarse');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('refineDebris') === '1', null, { timeout: 5000 });
    assert.equal(new URL(page.url()).searchParams.get('cell'), '40', 'the preset builds coarse cells');
    const cells = (await state(page)).cells;
    await clickWorld(page, 200, 200);
    const rest = await settle(page, 2500);
    assert.ok(rest.rest, `came to rest (${rest.frames} frames)`);
    const s = await state(page), all = solid(await pieces(page));
    const byDepth = [0, 1, 2, 3].map((d) => all.filter((p) => p.depth === d));
    const meanDistance = (list) => list.reduce((sum, p) => sum + Math.hypot(p.home[0] - 200, p.home[1] - 200), 0) / list.length;
    console.log(`coarse preset: ${cells} cells, ${s.fragments} fragments, ${s.refinements} refinements (deepest ${s.deepest}); pieces by depth ${byDepth.map((l) => l.length).join(' / ')}, ` +
      `their mean distance from the blow ${byDepth.map((l) => (l.length ? meanDistance(l).toFixed(1) : '-')).join(' / ')}`);
    assert.ok(s.refinements > 0, 'fragments near the strike were refined');
    assert.ok(s.deepest >= 2, `finer towards the blow: deepest ${s.deepest}`);
    const shallow = byDepth.slice(0, s.deepest).flat(), deepest = byDepth[s.deepest];
    assert.ok(shallow.length > 0 && deepest.length > 0, 'pieces of several sizes');
    assert.ok(meanDistance(deepest) < meanDistance(shallow), `the finest pieces lie nearer the blow: ${meanDistance(deepest)} against ${meanDistance(shallow)}`);
    await shot(page, 'refine-coarse.png');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('k') !== null, null, { timeout: 5000 });
    const link = new URL(page.url()).search;
    assert.deepEqual(errors, []);
    await close();

    // The link replays the strike on the same coarse object, with the same rule.
    const again = await open(link);
    assert.equal((await state(again.page)).cells, cells);
    assert.ok((await settle(again.page, 2500)).rest);
    const replayed = await state(again.page);
    assert.ok(replayed.refinements > 0 && replayed.deepest === s.deepest, `the link refines too: ${replayed.refinements} (deepest ${replayed.deepest})`);
    assert.deepEqual(again.errors, []);
    await again.close();
  });
});
