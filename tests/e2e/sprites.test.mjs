// Sprites in the playground, in headless Chromium (harness.mjs): each sample builds an
// object with its holes, a strike breaks textured pieces off whose falling pieces show the
// sprite's colours (in both renderers), the texture turns off to the paper's colours, a
// dropped PNG (made here) becomes the object, and a bad file says so on the page.
// Screenshots go where the harness puts them (KIRETSU_SCREENSHOTS).
//
//   node --test tests/e2e/sprites.test.mjs

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { clickWorld, hook, open, painted, shot, start, state, stop } from './harness.mjs';

before(start);
after(stop);

/** The colours drawn under the pieces in the air now: one pixel under each piece's first cell's centre. */
function airborneColours(page) {
  return hook(page, () => {
    const k = window.__kiretsu, d = devicePixelRatio, ctx = document.getElementById('stage').getContext('2d');
    return k.pieces()
      .filter((p) => !p.gone && !p.debris && !p.resting && Math.hypot(p.x - p.home[0], p.y - p.home[1]) > 4)
      .map((p) => {
        const [cx, cy] = k.worldToClient(p.inside[0], p.inside[1]);
        return [...ctx.getImageData(Math.floor(cx * d), Math.floor(cy * d), 1, 1).data];
      });
  });
}

const isYellow = ([r, g, b]) => r > 200 && g > 160 && b < 130 && r - b > 110;
/** The brick wall's bricks: red, far more red than green. */
const isBrick = ([r, g, b]) => r > 90 && r - g > 45 && r - b > 45 && !isYellow([r, g, b]);

/** Drops a file made in the page (`make` returns a Blob) on the page as `name`. */
function drop(page, name, make) {
  return hook(page, async ([name, source]) => {
    const blob = await new Function(`return (${source})()`)();
    const dt = new DataTransfer();
    dt.items.add(new File([blob], name, { type: 'image/png' }));
    window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, [name, make.toString()]);
}

/** Waits until the page's state satisfies `ok` (a dropped file is read asynchronously). */
async function until(page, ok, what) {
  for (let i = 0; i < 100; i++) {
    const s = await state(page);
    if (ok(s)) return s;
    await page.waitForTimeout(50);
  }
  assert.fail(`timed out waiting for ${what}: ${JSON.stringify(await state(page))}`);
}

describe('sprites', () => {
  test('each sample builds an object with its holes, from the URL and from the picker', async () => {
    const { page, errors, close } = await open('?sprite=glass&autoplay=0');
    try {
      let s = await state(page);
      assert.equal(s.sprite, 'glass');
      assert.equal(s.rings, 2, 'the glass pane: its outline and the round window');
      assert.equal(s.textured, true);
      assert.ok(s.cells > 300, `${s.cells} cells`);
      for (const [name, rings] of [['bricks', 1], ['tablet', 2], ['glass', 2]]) {
        await page.selectOption('#sprite', name);
        await painted(page);
        s = await state(page);
        assert.equal(s.sprite, name);
        assert.equal(s.rings, rings, `${name}: rings`);
        await shot(page, `sprite-${name}.png`);
      }
      // The URL holds the sample's name; a shape replaces the sprite.
      await page.waitForFunction(() => location.search.includes('sprite=glass'));
      await page.selectOption('#shape', 'disc');
      await painted(page);
      s = await state(page);
      assert.equal(s.sprite, null);
      assert.equal(s.rings, 1);
      await page.waitForFunction(() => !location.search.includes('sprite='));
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });

  for (const renderer of ['2d', 'skia']) {
    test(`a strike breaks textured pieces off that carry the bricks as they fall (${renderer})`, async () => {
      // (Unlimited reach: the wall shatters, and its pieces fall clear of it.)
      const { page, errors, close } = await open(`?sprite=bricks&autoplay=0&reach=inf&renderer=${renderer}`);
      try {
        await clickWorld(page, 200, 232);
        let s;
        for (let i = 0; i < 70; i++) s = await hook(page, () => window.__kiretsu.stepFrame());
        assert.ok(s.fragments > 10, `${s.fragments} fragments`);
        const colours = await airborneColours(page);
        assert.ok(colours.length >= 5, `${colours.length} pieces in the air`);
        const bricks = colours.filter(isBrick).length, yellow = colours.filter(isYellow).length;
        assert.equal(yellow, 0, `no piece is the paper's yellow: ${JSON.stringify(colours)}`);
        assert.ok(bricks >= 0.5 * colours.length, `${bricks} of ${colours.length} pieces in the air show brick red: ${JSON.stringify(colours)}`);
        await shot(page, `sprite-bricks-falling-${renderer}.png`);
        // Texture off: the same pieces in the paper's colours.
        await page.click('#texture');
        await painted(page);
        s = await state(page);
        assert.equal(s.textured, false);
        const flat = await airborneColours(page);
        assert.ok(flat.filter(isYellow).length >= 0.5 * flat.length, `flat: ${JSON.stringify(flat)}`);
        await page.waitForFunction(() => location.search.includes('texture=0'));
        await shot(page, `sprite-bricks-flat-${renderer}.png`);
        assert.deepEqual(errors, []);
      } finally {
        await close();
      }
    });
  }

  test('a dropped PNG becomes the object, holes and texture; a bad one says so on the page', async () => {
    const { page, errors, close } = await open('?autoplay=0');
    try {
      // A blue ring with a square window, on transparency.
      await drop(page, 'ring.png', () => {
        const c = document.createElement('canvas');
        c.width = 240;
        c.height = 200;
        const ctx = c.getContext('2d');
        ctx.fillStyle = 'rgb(40,90,200)';
        ctx.beginPath();
        ctx.arc(120, 100, 90, 0, 2 * Math.PI);
        ctx.fill();
        ctx.clearRect(90, 70, 60, 60);
        return new Promise((r) => c.toBlob(r, 'image/png'));
      });
      let s = await until(page, (s) => s.sprite === 'dropped', 'the dropped image');
      assert.equal(s.rings, 2, 'the disc and its window');
      assert.equal(s.textured, true);
      assert.ok(await hook(page, () => !document.getElementById('sprite-note').hidden), 'the page says a dropped image cannot be in a URL');
      await painted(page);
      await page.waitForFunction(() => !location.search.includes('sprite='));
      await shot(page, 'sprite-dropped.png');
      const cells = s.cells;
      // Not a PNG; a PNG's signature with nothing after it; a PNG with no opaque pixel.
      const bad = [
        ['notes.png', () => new Blob(['just some text']), 'notes.png is not a PNG image'],
        ['broken.png', () => new Blob([new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 1, 2, 3])]), 'broken.png is not a PNG the browser can read'],
        ['empty.png', () => {
          const c = document.createElement('canvas');
          c.width = c.height = 16;
          return new Promise((r) => c.toBlob(r, 'image/png'));
        }, 'empty.png has no outline to break'],
      ];
      for (const [name, make, words] of bad) {
        await drop(page, name, make);
        s = await until(page, (s) => s.message?.startsWith(words), `the message about ${name}`);
        assert.equal(s.sprite, 'dropped', `${name}: the object stays`);
        assert.equal(s.cells, cells, `${name}: the object stays`);
      }
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
});
