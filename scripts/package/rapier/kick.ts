// The two mappings between a strike and physics, in one place:
//
// - the kick: a piece breaking off gets an impulse along the strike's direction, of
//   `mass · kickSpeed · falloff / (falloff + d)`, d the distance from the strike point to
//   the piece's centroid (full speed at the strike point, half at `falloff` away), applied
//   half-way from the centroid towards the strike point's side of the piece (at most half
//   its radius off the centroid), so pieces nearer the blow fly faster and turn: the
//   piece's velocity changes by the impulse over its mass, its spin by the impulse's
//   moment about the centroid over the moment of inertia of a disc of the piece's area
//   and mass (mass · area / 2π; a kick needs no more, and a shattering kicks thousands);
// - the reach of a contact: a projectile hitting the object strikes with reach
//   `impulse · reachPerImpulse`, the impulse being its mass times its speed into the
//   surface just before the contact (no strike below `minReach`).

/** A strike as kiretsu/rapier remembers it (object coordinates, the direction of unit length). */
export interface StrikeRecord {
  time: number;
  x: number;
  y: number;
  dx: number;
  dy: number;
  /** The body struck, and whether it was the main body then. */
  body: number;
  main: boolean;
}

/** A kick: the change of velocity (vx, vy) (object coordinates) and of spin (rad/s). */
export interface Kick {
  vx: number;
  vy: number;
  spin: number;
}

/**
 * The kick `strike` gives a piece of `area` and `radius` whose centroid is (cx, cy) (see
 * the head of this file; the density cancels out).
 */
export function kick(strike: StrikeRecord, cx: number, cy: number, area: number, radius: number, kickSpeed: number, falloff: number): Kick {
  const ox = strike.x - cx, oy = strike.y - cy, d = Math.hypot(ox, oy);
  // The impulse over the mass: a speed.
  const v = (kickSpeed * falloff) / (falloff + d);
  const arm = d > 0 ? Math.min(d, radius) / (2 * d) : 0;
  // (r × J) / I with r = arm · (ox, oy), J = m v · dir, I = m · area / 2π.
  const spin = (arm * (ox * strike.dy - oy * strike.dx) * v * 2 * Math.PI) / area;
  return { vx: v * strike.dx, vy: v * strike.dy, spin };
}

/** The reach of a projectile's strike for `impulse` (see the head of this file); null below `minReach`. */
export function reachOf(impulse: number, reachPerImpulse: number, minReach: number): number | null {
  const reach = impulse * reachPerImpulse;
  return reach >= minReach ? reach : null;
}
