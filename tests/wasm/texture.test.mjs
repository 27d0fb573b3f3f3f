// `setTexture` in the wasm package: the textured scene of the native golden test
// (crate/tests/textured/: a brick wall made in code on tests/scenarios/texture.json, its
// fragments falling and turning) drawn through the JS API equals the native goldens
// `tests/golden/texture_fitted_*.png` pixel for pixel; a refused texture keeps the one
// before; `setTexture(null)` draws the flat colours again.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { inflateSync } from 'node:zlib';
import { loadPkg, root } from './harness.mjs';
import { scenarioOptions } from './scenario.mjs';

const kiretsu = await loadPkg();
const { Fracture } = kiretsu;
const SCENARIO = JSON.parse(readFileSync(join(root, 'tests/scenarios/texture.json'), 'utf8'));
const [WIDTH, HEIGHT] = [480, 360];

/** The brick wall of crate/tests/textured/mod.rs (`bricks`), the same bytes: straight RGBA, `w × h`. */
function bricks(w, h) {
  const bw = Math.floor(w / 8), bh = Math.floor(h / 8), mortar = Math.max(2, Math.floor(w / 160));
  const sunX = Math.floor((w * 7) / 32), sunY = Math.floor((h * 9) / 32), sunR = Math.floor((h * 13) / 80);
  const rgba = new Uint8ClampedArray(4 * w * h);
  for (let y = 0, i = 0; y < h; y++) {
    for (let x = 0; x < w; x++, i += 4) {
      const row = Math.floor(y / bh), shifted = x + (row % 2 === 1 ? Math.floor(bw / 2) : 0);
      const col = Math.floor(shifted / bw), inX = shifted % bw, inY = y % bh;
      const dx = x - sunX, dy = y - sunY;
      let pixel;
      if (dx * dx + dy * dy <= sunR * sunR) pixel = [250, 226, 120, 255];
      else if (inX < mortar || inY < mortar) pixel = [206, 200, 188, 255];
      else {
        const k = (row * 7 + col * 13) % 5, shade = Math.floor((inY * 40) / bh);
        pixel = [150 + 12 * k - shade, 62 + 6 * k - Math.floor(shade / 2), 44 + 3 * k - Math.floor(shade / 2), 255];
      }
      rgba.set(pixel, i);
    }
  }
  return rgba;
}

/** The fragments falling as crate/tests/textured/mod.rs moves them (`falling`): rows of body, dx, dy, angle. */
function falling(f) {
  const rows = [];
  f.bodies().forEach((info, b) => {
    if (info.detachedAt === null) return;
    const dt = (f.time - info.detachedAt) / 20, side = (b % 7) - 3, spin = ((b % 5) - 2) * 0.35;
    rows.push(b, side * 6 * dt, -14 * dt * dt, spin * dt);
  });
  return new Float64Array(rows);
}

/** A PNG's RGBA pixels (8-bit RGBA, not interlaced, as tiny-skia writes them). */
function decodePng(bytes) {
  let at = 8, width = 0, height = 0;
  const idat = [];
  while (at < bytes.length) {
    const len = bytes.readUInt32BE(at), type = bytes.toString('latin1', at + 4, at + 8), data = bytes.subarray(at + 8, at + 8 + len);
    if (type === 'IHDR') {
      [width, height] = [data.readUInt32BE(0), data.readUInt32BE(4)];
      assert.deepEqual([data[8], data[9], data[12]], [8, 6, 0], '8-bit RGBA, not interlaced');
    } else if (type === 'IDAT') idat.push(data);
    at += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat)), stride = 4 * width, out = new Uint8Array(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= 4 ? out[y * stride + x - 4] : 0, b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= 4 && y > 0 ? out[(y - 1) * stride + x - 4] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const predictor = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      out[y * stride + x] = (line[x] + predictor) & 0xff;
    }
  }
  return { width, height, data: out };
}

/** The moment's name in a golden's file name, as crate/tests/scenes names it (`t040`). */
const moment = (time) => `t${String(time).padStart(3, '0')}`;

/** The scenario's object, then `each(f)` after every action that moves time. */
function play(each) {
  const f = new Fracture(SCENARIO.outline, scenarioOptions(SCENARIO));
  try {
    const [w, h] = [320, 160];
    f.setTexture(bricks(w, h), w, h);
    for (const action of SCENARIO.actions) {
      if (action.strike) {
        const { point, direction, reach } = action.strike;
        f.strike(point[0], point[1], direction[0], direction[1], reach);
        continue;
      }
      for (let k = 0; k < action.steps; k++) f.step();
      each(f);
    }
  } finally {
    f.free();
  }
}

test('the textured shattering renders through the JS API as the native goldens', () => {
  const names = [];
  play((f) => {
    const name = `texture_fitted_${moment(f.time)}`;
    names.push(name);
    const golden = decodePng(readFileSync(join(root, 'tests/golden', `${name}.png`)));
    assert.deepEqual([golden.width, golden.height], [WIDTH, HEIGHT], name);
    const drawn = f.render(WIDTH, HEIGHT, falling(f));
    let differing = 0;
    for (let i = 0; i < drawn.length; i += 4) {
      if (drawn[i] !== golden.data[i] || drawn[i + 1] !== golden.data[i + 1] || drawn[i + 2] !== golden.data[i + 2] || drawn[i + 3] !== golden.data[i + 3]) differing++;
    }
    assert.equal(differing, 0, `${name}: pixels that differ from the native golden`);
  });
  assert.deepEqual(names, ['texture_fitted_t040', 'texture_fitted_t080', 'texture_fitted_t140', 'texture_fitted_t240']);
});

test('a refused texture keeps the one set before, and null draws the flat colours again', () => {
  const f = new Fracture(SCENARIO.outline, scenarioOptions(SCENARIO)), flat = new Fracture(SCENARIO.outline, scenarioOptions(SCENARIO));
  try {
    for (const g of [f, flat]) {
      g.strike(200, 199, 0, -1, 150);
      for (let k = 0; k < 20; k++) g.step();
    }
    const flatPicture = flat.render(WIDTH, HEIGHT).slice();
    f.setTexture(bricks(320, 160), 320, 160);
    const textured = f.render(WIDTH, HEIGHT).slice();
    assert.notDeepEqual(textured, flatPicture, 'the texture is drawn');
    for (const bad of [
      () => f.setTexture(new Uint8Array(12), 2, 2),
      () => f.setTexture(new Uint8Array(4), 1, 1, [0, 0, 0, 10]),
      () => f.setTexture(new Uint8Array(0), 0, 0),
      () => f.setTexture([0, 0, 0, 255], 1, 1),
    ]) {
      assert.throws(bad, Error);
      assert.deepEqual(f.render(WIDTH, HEIGHT).slice(), textured, `still the bricks after ${bad}`);
    }
    // A new size of picture keeps the texture too.
    f.render(WIDTH / 2, HEIGHT / 2);
    assert.deepEqual(f.render(WIDTH, HEIGHT).slice(), textured, 'still the bricks after another size');
    f.setTexture(null);
    assert.deepEqual(f.render(WIDTH, HEIGHT).slice(), flatPicture, 'the flat colours again');
  } finally {
    f.free();
    flat.free();
  }
});
