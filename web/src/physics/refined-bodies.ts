// A shattered piece's bodies in the page's Rapier world. A piece the page shatters becomes
// a fracture object of its own (`Fracture.refine`), cracked through at once; every body of
// that object is a piece where its part of the piece was, moving as the piece moved, with
// a burst away from the blow. The largest, as many as the room it is given, are dynamic
// rigid bodies (their burst comes after their first step: Rapier finds a new collider's
// contacts only in the step after it is made); the others are debris, as kiretsu/rapier's
// are: no rigid body, falling freely for `DEBRIS_LIFE` seconds, then gone (a rigid body
// costs a shattering about a quarter of a millisecond to make). A refined object keeps its
// parent's frame, so a body's motion maps object points into the world as a piece's does.

import type RAPIER from '@dimforge/rapier2d-compat';
import type { Fracture, Polygons } from 'kiretsu';
import { carried, fallen } from 'kiretsu/rapier';
import type { Motion, Piece, Place } from 'kiretsu/rapier';

/** A blow in the object's frame: where it landed and its direction (of unit length). */
export interface Blow {
  x: number;
  y: number;
  dx: number;
  dy: number;
}

/** How hard a shattering bursts: the speed at the blow (units/s) and the distance where it halves. */
export interface Burst {
  speed: number;
  falloff: number;
}

/** Seconds a shattered piece's debris falls before it is gone (as kiretsu/rapier's by default). */
const DEBRIS_LIFE = 1;

/** How far the points `coords` (flat x,y) reach from (cx, cy). */
function reachOf(coords: Float64Array, cx: number, cy: number): number {
  let r2 = 0;
  for (let k = 0; k + 1 < coords.length; k += 2) r2 = Math.max(r2, (coords[k]! - cx) ** 2 + (coords[k + 1]! - cy) ** 2);
  return Math.sqrt(r2);
}

export class RefinedBodies {
  /** Every body made a piece, largest first (`gone` once shattered again, or debris at the end of its life). */
  readonly pieces: Piece[] = [];
  readonly debrisLife = DEBRIS_LIFE;
  /** The page object's size (a piece far off the canvas is this far below). */
  readonly size: number;
  /** Rigid pieces whose burst is still to come (after the first step), with it. */
  private bursts: { p: Piece; vx: number; vy: number }[] = [];
  private readonly byBody = new Map<number, Piece>();
  /** Each debris piece's motion when it was made (the clock at 0). */
  private readonly falls = new Map<Piece, Motion>();
  /** Seconds stepped, and the world's gravity at the last step. */
  private clock = 0;
  private gx = 0;
  private gy = 0;

  /**
   * Every body of `fracture`, as pieces moving as the piece it came
   * from moved (`from`: that piece's motion about its point `home`, object frame), burst
   * apart by `blow`; the largest `room` of them rigid bodies, the rest debris. `size`: the
   * page object's size.
   */
  constructor(
    private readonly rapier: typeof RAPIER,
    private readonly world: RAPIER.World,
    fracture: Fracture,
    from: Motion,
    home: readonly [number, number],
    blow: Blow,
    burst: Burst,
    room: number,
    size: number,
  ) {
    this.size = size;
    this.readGravity();
    const owner = fracture.cellBodies(), cells = new Uint32Array(fracture.bodyCount);
    for (let c = 0; c < owner.length; c++) cells[owner[c]!]!++;
    const all: number[] = [];
    cells.forEach((n, body) => {
      if (n > 0) all.push(body);
    });
    // Every body's mass, parts and outline from one call (a shattering makes hundreds).
    const g = fracture.bodiesGeometry(all, 8, 'centroid');
    const order = Array.from(g.bodies.keys()).sort((i, j) => g.area[j]! - g.area[i]! || g.bodies[i]! - g.bodies[j]!);
    for (const i of order) {
      const body = g.bodies[i]!, cx = g.centroids[2 * i]!, cy = g.centroids[2 * i + 1]!, area = g.area[i]!;
      const o = g.outlines, rings = o.coords.subarray(2 * o.offsets[g.ringStarts[i]!]!, 2 * o.offsets[g.ringStarts[i + 1]!]!);
      const p: Piece = {
        body, index: this.pieces.length, rigid: null, collider: null, cx, cy, area, radius: reachOf(rings, cx, cy),
        cells: cells[body]!, born: fracture.time, parent: null, debris: false, age: 0, gone: false,
      };
      this.pieces.push(p);
      this.byBody.set(body, p);
      // Away from the blow, along its direction and outwards from it, weaker farther off.
      const m = carried(from, cx - home[0], cy - home[1]);
      const ux = cx - blow.x, uy = cy - blow.y, d = Math.hypot(ux, uy);
      const v = (burst.speed * burst.falloff) / (burst.falloff + d);
      const bx = 0.6 * blow.dx + (d > 0 ? (0.4 * ux) / d : 0), by = 0.6 * blow.dy + (d > 0 ? (0.4 * uy) / d : 0);
      const c = Math.cos(m.angle), s = Math.sin(m.angle), vx = v * (c * bx - s * by), vy = v * (s * bx + c * by);
      if (this.pieces.length > room) {
        p.debris = true;
        this.falls.set(p, { ...m, vx: m.vx + vx, vy: m.vy + vy });
        continue;
      }
      const desc = rapier.RigidBodyDesc.dynamic().setTranslation(m.x, m.y).setRotation(m.angle).setLinvel(m.vx, m.vy).setAngvel(m.spin);
      const rigid = (p.rigid = world.createRigidBody(desc));
      p.collider = world.createCollider(this.colliderOf(g.parts, g.partStarts[i]!, g.partStarts[i + 1]!, area).setDensity(1).setFriction(0.6).setRestitution(0.1), rigid);
      this.bursts.push({ p, vx, vy });
    }
  }

  /** The piece of body `body`, unless it is gone. */
  piece(body: number): Piece | null {
    const p = this.byBody.get(body);
    return p && !p.gone ? p : null;
  }

  /** After a step of the world of `dt` seconds: the bursts of the rigid pieces made before it; debris falls and ages. */
  afterStep(dt: number): void {
    for (const { p, vx, vy } of this.bursts) {
      const r = p.rigid;
      if (!r) continue;
      const v = r.linvel();
      r.setLinvel({ x: v.x + vx, y: v.y + vy }, true);
    }
    this.bursts = [];
    this.clock += dt;
    this.readGravity();
    for (const p of this.falls.keys()) {
      p.age += dt;
      if (p.age >= DEBRIS_LIFE) this.remove(p);
    }
  }

  /** Piece `p`'s motion now (its centroid, world), or null once it is gone. */
  motionOf(p: Piece): Motion | null {
    if (p.gone) return null;
    const r = p.rigid, m = this.falls.get(p);
    if (r) {
      const t = r.translation(), v = r.linvel();
      return { x: t.x, y: t.y, angle: r.rotation(), vx: v.x, vy: v.y, spin: r.angvel() };
    }
    return m ? fallen(m, this.clock, this.gx, this.gy) : null;
  }

  /** Writes where piece `p` is now into `out`; false once it is gone. */
  place(p: Piece, out: Place): boolean {
    const m = this.motionOf(p);
    if (!m) return false;
    out.x = m.x;
    out.y = m.y;
    out.angle = m.angle;
    return true;
  }

  /** Takes piece `p` out of the world (shattered again, or debris at the end of its life). */
  remove(p: Piece): void {
    if (p.rigid) this.world.removeRigidBody(p.rigid as RAPIER.RigidBody);
    this.falls.delete(p);
    p.rigid = null;
    p.collider = null;
    p.gone = true;
  }

  /** Pieces not gone. */
  live(): number {
    let n = 0;
    for (const p of this.pieces) if (!p.gone) n++;
    return n;
  }

  /** Pieces with rigid bodies. */
  rigid(): number {
    let n = 0;
    for (const p of this.pieces) if (p.rigid) n++;
    return n;
  }

  /** Pieces moving now: awake rigid ones and debris. */
  moving(): number {
    let n = this.falls.size;
    for (const p of this.pieces) if (p.rigid && !p.rigid.isSleeping()) n++;
    return n;
  }

  /** Takes every piece out of the world. */
  free(): void {
    for (const p of this.pieces) this.remove(p);
  }

  private readGravity(): void {
    const g = this.world.gravity;
    this.gx = g.x;
    this.gy = g.y;
  }

  /** A collider of polygons `from..to` of `parts` (a body's convex parts about its centroid); a disc of `area` when it has none. */
  private colliderOf(parts: Polygons, from: number, to: number, area: number): RAPIER.ColliderDesc {
    const R = this.rapier, part = (i: number): Float32Array => Float32Array.from(parts.coords.subarray(2 * parts.offsets[i]!, 2 * parts.offsets[i + 1]!));
    // (Most pieces are one convex cell: one polygon is cheaper to make and to step than a compound of one.)
    const one = to - from === 1 ? R.ColliderDesc.convexPolyline(part(from)) : null;
    if (one) return one;
    const shapes: RAPIER.Shape[] = [];
    for (let i = from; i < to; i++) shapes.push(new R.ConvexPolygon(part(i), true));
    if (shapes.length === 0) return R.ColliderDesc.ball(Math.sqrt(area / Math.PI));
    return R.ColliderDesc.compound(shapes, shapes.map(() => ({ x: 0, y: 0 })), shapes.map(() => 0));
  }
}
