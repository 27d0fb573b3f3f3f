// kiretsu/rapier's motion arithmetic as the package ships it: `carried` moves a piece's
// motion to another of its points, `objectPoint` takes a world point back into the
// object's frame (`objectDirection` a direction) — one undoes the other, for any angle,
// and a carried point moves with the piece's velocity and spin; `fallen` is a free fall
// under gravity.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { pkgDir } from './harness.mjs';

const { carried, fallen, objectDirection, objectPoint } = await import(pathToFileURL(join(pkgDir, 'kiretsu-rapier.js')).href);

const close = (a, b, what) => assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b)), `${what}: ${a} against ${b}`);

test('objectPoint undoes the move carried makes, for pieces turned every way', () => {
  const centroid = [30, -12];
  for (const angle of [0, 0.3, Math.PI / 2, 2.5, Math.PI, -1.1, 7]) {
    const m = { x: 410, y: 95, angle, vx: 3, vy: -2, spin: 0.7 };
    for (const [ox, oy] of [[30, -12], [0, 0], [45.5, 8], [-20, 100]]) {
      const at = carried(m, ox - centroid[0], oy - centroid[1]);
      const [bx, by] = objectPoint(m, centroid[0], centroid[1], at.x, at.y);
      close(bx, ox, `x at angle ${angle}`);
      close(by, oy, `y at angle ${angle}`);
    }
  }
});

test('a point carried a quarter turn from the centroid moves with the spin across its arm', () => {
  const m = { x: 0, y: 0, angle: Math.PI / 2, vx: 1, vy: 2, spin: 3 };
  const p = carried(m, 10, 0); // the arm (10, 0) turned a quarter: (0, 10)
  close(p.x, 0, 'x');
  close(p.y, 10, 'y');
  close(p.vx, 1 - 3 * 10, 'vx'); // v + ω × r, r = (0, 10)
  close(p.vy, 2, 'vy');
  assert.equal(p.angle, m.angle);
  assert.equal(p.spin, m.spin);
  // A point off the piece's frame comes back where it was: (0, 10) is (10, 0) from the centroid.
  const [x, y] = objectPoint(m, 5, 5, 0, 10);
  close(x, 15, 'object x');
  close(y, 5, 'object y');
});

test('fallen is a free fall: the velocity grows by g·t, the place by v·t + g·t²/2, the spin turns it', () => {
  const m = { x: 10, y: 50, angle: 0.5, vx: 2, vy: 3, spin: -1 };
  assert.deepEqual(fallen(m, 0, 0, -9), m);
  const f = fallen(m, 2, 1, -9);
  close(f.x, 10 + 2 * 2 + 0.5 * 1 * 4, 'x');
  close(f.y, 50 + 3 * 2 - 0.5 * 9 * 4, 'y');
  close(f.vx, 2 + 2, 'vx');
  close(f.vy, 3 - 18, 'vy');
  close(f.angle, 0.5 - 2, 'angle');
  assert.equal(f.spin, m.spin);
});

test("objectDirection turns a world direction back by the piece's angle", () => {
  const [dx, dy] = objectDirection({ x: 5, y: 5, angle: Math.PI / 2, vx: 0, vy: 0, spin: 0 }, 0, -1);
  close(dx, -1, 'dx'); // down in the world is −x in a frame turned a quarter
  close(dy, 0, 'dy');
});
