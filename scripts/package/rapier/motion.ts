// A piece's motion as numbers: where its centroid is, its angle and their rates. Moving a
// motion to another point of the same piece, a world point or direction back into the
// object's frame, and a particle's fall under gravity.

/** A piece's motion: its centroid at (x, y) (world), turned by `angle`; velocity (vx, vy) and `spin` (rad/s). */
export interface Motion {
  x: number;
  y: number;
  angle: number;
  vx: number;
  vy: number;
  spin: number;
}

/**
 * The motion of the point (ox, oy) of a piece moving with `m`, given as an offset from its
 * centroid in the object's frame: the same angle and spin, the velocity `v + ω × r`.
 */
export function carried(m: Motion, ox: number, oy: number): Motion {
  const c = Math.cos(m.angle), s = Math.sin(m.angle), rx = c * ox - s * oy, ry = s * ox + c * oy;
  return { x: m.x + rx, y: m.y + ry, angle: m.angle, vx: m.vx - m.spin * ry, vy: m.vy + m.spin * rx, spin: m.spin };
}

/**
 * Where the world point (x, y) is in the object's frame, for a piece moving with `m` whose
 * centroid is (cx, cy) there: the piece's move undone.
 */
export function objectPoint(m: Motion, cx: number, cy: number, x: number, y: number): [number, number] {
  const c = Math.cos(m.angle), s = Math.sin(m.angle), ux = x - m.x, uy = y - m.y;
  return [cx + c * ux + s * uy, cy - s * ux + c * uy];
}

/** The world direction (dx, dy) in the object's frame, for a piece moving with `m`: its turn undone. */
export function objectDirection(m: Motion, dx: number, dy: number): [number, number] {
  const c = Math.cos(m.angle), s = Math.sin(m.angle);
  return [c * dx + s * dy, -s * dx + c * dy];
}

/** `m` with a change of velocity and spin added (none if `change` is null). */
export function kicked(m: Motion, change: { vx: number; vy: number; spin: number } | null): Motion {
  return change ? { ...m, vx: m.vx + change.vx, vy: m.vy + change.vy, spin: m.spin + change.spin } : m;
}

/** Where something moving with `m` is `t` seconds later, falling freely under gravity (gx, gy). */
export function fallen(m: Motion, t: number, gx: number, gy: number): Motion {
  return {
    x: m.x + m.vx * t + 0.5 * gx * t * t,
    y: m.y + m.vy * t + 0.5 * gy * t * t,
    angle: m.angle + m.spin * t,
    vx: m.vx + gx * t,
    vy: m.vy + gy * t,
    spin: m.spin,
  };
}
