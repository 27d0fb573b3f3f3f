// The fracture object's bodies in a Rapier world. The main body is one fixed rigid body
// (the stand) whose collider is its outline, a one-sided polyline rebuilt whenever the
// body loses cells; every fragment is a dynamic rigid body at its centroid with its
// convex parts as one compound collider, of mass area × density. A fragment breaking off
// the main body gets a kick from the strike that broke it (kick.ts); one breaking off a
// piece already moving carries on with the piece's velocity at its own centroid (plus a
// kick if the piece itself was struck), and the piece's collider is rebuilt around what is
// left. Beyond `maxPieces`, the smallest pieces are debris: no rigid body, a particle
// falling under the world's gravity with the motion it had, for `debrisLife` seconds, then
// gone (one already in the world counts as half again as large, so that pieces of about
// the same size do not trade places).

import type { Fracture, KiretsuEvent } from 'kiretsu';
import { Cells } from './cells.js';
import { kick, reachOf } from './kick.js';
import type { Kick, StrikeRecord } from './kick.js';
import { carried, fallen, kicked, objectDirection, objectPoint } from './motion.js';
import type { Motion } from './motion.js';
import { Projectiles } from './projectiles.js';
import type { Ball } from './projectiles.js';
import type { Collider, ColliderDesc, Rapier, RigidBody, World } from './rapier-api.js';

export interface FractureBodiesOptions {
  /** Mass per unit area, default 1. */
  density?: number;
  /** Of every collider: default 0.6 and 0.1. */
  friction?: number;
  restitution?: number;
  /** The most vertices of a collider's convex part, default 8. */
  maxVertices?: number;
  /** The speed a strike gives a piece at the strike point (units/s); default 0.6 × the object's size per second. */
  kickSpeed?: number;
  /** How far from the strike point the kick halves; default 0.2 × the object's size. */
  kickFalloff?: number;
  /** The most pieces with rigid bodies; beyond it the smallest become debris. Default: no limit. */
  maxPieces?: number;
  /** Seconds debris falls before it is gone, default 1. */
  debrisLife?: number;
  /** A projectile's reach per unit of impulse; default 0.25 s over the mass of a ball whose radius is a fortieth of the object's size. */
  reachPerImpulse?: number;
  /** The least reach a projectile strikes with; default twice a typical cell's width. */
  minReach?: number;
}

/** A fragment of the object. */
export interface Piece {
  /** kiretsu's body id. */
  readonly body: number;
  /** Its place in `FractureBodies.pieces`. */
  readonly index: number;
  /** Its rigid body and collider; null for debris and once gone. */
  rigid: RigidBody | null;
  collider: Collider | null;
  /** The centroid of its cells now (object coordinates): the point its motion is of. */
  cx: number;
  cy: number;
  /** The area of its cells now. */
  area: number;
  /** How far its cells reach from the centroid. */
  radius: number;
  /** How many cells it has now. */
  cells: number;
  /** World time at which it broke off. */
  readonly born: number;
  /** The piece it broke off, or null if it broke off the main body (or was put in place by `reset`). */
  readonly parent: Piece | null;
  /** Debris: falling freely, colliding with nothing, for `debrisLife` seconds (`age` so far). */
  debris: boolean;
  age: number;
  /** Gone: debris at the end of its life. */
  gone: boolean;
}

/** A projectile's contact with the object, as a strike to make (object coordinates; see kick.ts). */
export interface Hit {
  ball: Ball;
  body: number;
  x: number;
  y: number;
  dx: number;
  dy: number;
  reach: number;
}

/**
 * A projectile's contact with a collider that is not the object's (the game's own bodies,
 * the floor), strong enough to strike: world coordinates, the reach as a `Hit`'s.
 */
export interface OtherHit {
  ball: Ball;
  /** The handle of the collider touched. */
  collider: number;
  x: number;
  y: number;
  dx: number;
  dy: number;
  reach: number;
}

/** Where a piece is: its centroid (world) and its angle. */
export interface Place {
  x: number;
  y: number;
  angle: number;
}

/** Where a world point lands on the object: body `body`'s point (x, y) in object coordinates. */
export interface Landing {
  body: number;
  x: number;
  y: number;
}

/** Seconds the main body's collider may lag behind the cells only debris took off it. */
const STAND_LAG = 0.1;

/** How much larger than its area a piece with a rigid body counts when the budget picks the pieces to keep. */
const INCUMBENT = 1.5;

/**
 * How a piece that is not debris moves: a rigid body (whose origin and collider are about
 * the object point (fx, fy): the centroid of its cells when its collider was made), or not
 * yet placed (within `update`). A new rigid body gets its kick (world frame) after its
 * first step: Rapier finds a new collider's contacts only in the step after it is made,
 * and a piece kicked at once went a step deep into what it touched. (Debris moves by the
 * numbers in `debrisRows`.)
 */
type Mover = { kind: 'rigid'; rigid: RigidBody; fx: number; fy: number; kick: Kick | null } | { kind: 'pending'; motion: Motion; kick: Kick | null };

/** A debris piece's row in `debrisRows`: its centroid's motion when it last changed, and then (clock). */
const D_X = 0, D_Y = 1, D_ANGLE = 2, D_VX = 3, D_VY = 4, D_SPIN = 5, D_SINCE = 6, DEBRIS_ROW = 7;

export class FractureBodies {
  /** Every piece, in the order they broke off (gone ones too). */
  readonly pieces: Piece[] = [];
  /** The main body: fixed, at the identity (object coordinates are world coordinates there). */
  readonly stand: RigidBody;
  /** The object's size: the larger side of its bounds. */
  readonly size: number;
  private readonly opts: Required<FractureBodiesOptions>;
  private readonly cells: Cells;
  /** Per cell: whether it is in the main body (kept up to date event by event within `update`). */
  private readonly onStand: Uint8Array;
  private standCollider: Collider | null = null;
  /** When the main body lost cells its collider does not show yet (clock), or null. */
  private standStale: number | null = null;
  /** Rigid pieces whose collider still has cells that only debris took off them, and since when (clock). */
  private readonly stale = new Map<Piece, number>();
  private readonly byBody = new Map<number, Piece>();
  private readonly byCollider = new Map<number, Piece>();
  private readonly movers = new Map<Piece, Mover>();
  /** Seconds stepped (debris falls by it). */
  private clock = 0;
  /** The world's gravity, read at each step (Rapier's getter crosses into wasm: thousands of debris a frame read it). */
  private gx = 0;
  private gy = 0;
  /** The debris still falling (aged every step), and the pieces placed by the `update` under way. */
  private debris: Piece[] = [];
  /** Per piece (by index): its row (`DEBRIS_ROW` numbers) while it is debris. */
  private debrisRows = new Float64Array(64 * DEBRIS_ROW);
  private pending: Piece[] = [];
  /** Within `update`: the motion of each piece pieces broke off. */
  private readonly parentMotions = new Map<Piece, Motion | null>();
  /** Rigid pieces made since the last step whose kick is still to come. */
  private kicks: Piece[] = [];
  /** The last step's contacts with colliders not the object's. */
  private others: OtherHit[] = [];
  private strikes: StrikeRecord[] = [];
  private readonly projectiles: Projectiles;

  constructor(private readonly rapier: Rapier, readonly world: World, readonly fracture: Fracture, options: FractureBodiesOptions = {}) {
    const b = fracture.bounds();
    this.size = Math.max(b[2]! - b[0]!, b[3]! - b[1]!);
    this.cells = new Cells(fracture);
    this.onStand = new Uint8Array(this.cells.count);
    const density = options.density ?? 1;
    const ball = (this.size / 40) ** 2 * Math.PI * density;
    this.opts = {
      density,
      friction: options.friction ?? 0.6,
      restitution: options.restitution ?? 0.1,
      maxVertices: options.maxVertices ?? 8,
      kickSpeed: options.kickSpeed ?? 0.6 * this.size,
      kickFalloff: options.kickFalloff ?? 0.2 * this.size,
      maxPieces: options.maxPieces ?? Infinity,
      debrisLife: options.debrisLife ?? 1,
      reachPerImpulse: options.reachPerImpulse ?? 0.25 / ball,
      minReach: options.minReach ?? 2 * this.cells.size,
    };
    this.stand = world.createRigidBody(rapier.RigidBodyDesc.fixed());
    this.projectiles = new Projectiles(rapier, world);
    this.readGravity();
    this.reset();
  }

  /** The most pieces with rigid bodies (beyond it the smallest become debris). */
  get maxPieces(): number {
    return this.opts.maxPieces;
  }

  set maxPieces(n: number) {
    this.opts.maxPieces = n;
    this.budget();
  }

  /** Seconds debris falls before it is gone. */
  get debrisLife(): number {
    return this.opts.debrisLife;
  }

  /** The piece of body `body`, if it has broken off. */
  piece(body: number): Piece | undefined {
    return this.byBody.get(body);
  }

  /** The body whose collider `handle` is (the main body's for the stand's), if any. */
  bodyOfCollider(handle: number): number | null {
    if (this.standCollider && handle === this.standCollider.handle) return this.cells.main;
    return this.byCollider.get(handle)?.body ?? null;
  }

  /** The main body's id now. */
  get mainBody(): number {
    return this.cells.main;
  }

  /**
   * Takes the events of the fracture object's last change (what `drainEvents()` returned):
   * each fragment that broke off becomes a piece.
   */
  update(events: readonly KiretsuEvent[]): void {
    const owner = this.cells.owner, onStand = this.onStand;
    // Which body each fragment broke off (null: the main body), from the cells' bodies
    // before it; then, with the bodies now, the pieces in order (a parent may be one of
    // them).
    const broken: { ev: KiretsuEvent & { kind: 'fragment_detached' }; from: number | null }[] = [];
    let mainMoved = false;
    for (const ev of events) {
      if (ev.kind !== 'fragment_detached' || this.byBody.has(ev.body)) continue;
      const first = ev.cells[0];
      if (first === undefined) continue;
      // The main body's old id breaking off: the rest of it has a new id, which no event names.
      if (onStand[first] && owner[first] === ev.body) mainMoved = true;
      broken.push({ ev, from: onStand[first] ? null : owner[first]! });
      for (const c of ev.cells) {
        owner[c] = ev.body;
        onStand[c] = 0;
      }
    }
    if (broken.length === 0) return;
    if (mainMoved) this.sync();
    else this.cells.changed();
    const split = new Map<Piece, Piece[]>(), offStand: Piece[] = [];
    this.parentMotions.clear();
    for (const { ev, from } of broken) {
      const parent = from === null ? null : this.byBody.get(from) ?? null;
      const p = this.breakOff(ev, parent);
      if (!parent) offStand.push(p);
      else if (split.has(parent)) split.get(parent)!.push(p);
      else split.set(parent, [p]);
    }
    this.budget();
    // A rigid piece off a body lies inside the body's old collider: that follows at once.
    // Only debris (which collides with nothing) off it: a moment later (a big body's
    // collider is not cheap to make, and a shattering takes hundreds off it a frame).
    for (const [p, children] of split) this.reshape(p, children.some((c) => c.rigid));
    if (offStand.some((p) => p.rigid)) this.rebuildStand();
    else if (offStand.length > 0) this.standStale ??= this.clock;
  }

  /**
   * Builds the world again from the fracture object's state now (after a seek): the main
   * body's outline, and every fragment back in its place in the object, at rest. Balls stay.
   */
  reset(): void {
    for (const p of this.pieces) if (p.rigid) this.world.removeRigidBody(p.rigid);
    this.pieces.length = 0;
    this.byBody.clear();
    this.byCollider.clear();
    this.movers.clear();
    this.stale.clear();
    this.debris = [];
    this.kicks = [];
    this.others = [];
    this.sync();
    this.rebuildStand();
    const main = this.cells.main;
    for (const [body, b] of this.fracture.bodies().entries()) {
      if (body === main || b.cells.length === 0) continue;
      const p = this.blank(body, b.detachedAt ?? this.fracture.time, b.cells, null, b.area, b.centroid);
      this.pending.push(p);
      this.add(p, { kind: 'pending', motion: { x: p.cx, y: p.cy, angle: 0, vx: 0, vy: 0, spin: 0 }, kick: null });
    }
    this.budget();
  }

  /**
   * Steps the world (its `timestep`), moves and ages the debris, and returns the
   * projectiles' new contacts with the object as strikes to make (`strike(hit.x, hit.y,
   * hit.dx, hit.dy, hit.reach)`), in the order they happened; those with other colliders
   * are `otherHits()`.
   */
  step(): Hit[] {
    if (this.standStale !== null && this.clock - this.standStale >= STAND_LAG) this.rebuildStand();
    for (const [p, since] of this.stale) if (this.clock - since >= STAND_LAG) this.refit(p);
    this.projectiles.beforeStep();
    this.world.step(this.projectiles.queue);
    // The kicks of the rigid bodies made since the last step, now that their contacts are known.
    for (const p of this.kicks) {
      const m = this.movers.get(p);
      if (m?.kind !== 'rigid' || !m.kick) continue;
      const v = m.rigid.linvel();
      m.rigid.setLinvel({ x: v.x + m.kick.vx, y: v.y + m.kick.vy }, true);
      m.rigid.setAngvel(m.rigid.angvel() + m.kick.spin, true);
      m.kick = null;
    }
    this.kicks = [];
    const dt = this.world.timestep;
    this.clock += dt;
    this.readGravity();
    const life = this.opts.debrisLife;
    let kept = 0;
    for (const p of this.debris) {
      p.age += dt;
      if (p.age < life) this.debris[kept++] = p;
      else p.gone = true;
    }
    this.debris.length = kept;
    const hits: Hit[] = [];
    this.others = [];
    for (const c of this.projectiles.contacts()) {
      const body = this.bodyOfCollider(c.other);
      const reach = reachOf(c.impulse, this.opts.reachPerImpulse, this.opts.minReach);
      if (reach === null) continue;
      if (body === null) {
        this.others.push({ ball: c.ball, collider: c.other, x: c.x, y: c.y, dx: c.dx, dy: c.dy, reach });
        continue;
      }
      const at = this.landOn(body, c.x, c.y);
      if (!at) continue;
      const [dx, dy] = this.directionToObject(body, c.dx, c.dy);
      hits.push({ ball: c.ball, body, x: at.x, y: at.y, dx, dy, reach });
    }
    return hits;
  }

  /**
   * Strikes the object at (x, y) (object coordinates) with direction (dx, dy), as
   * `Fracture.strike` (which throws for bad input, recording nothing); remembered for the
   * kicks of the pieces it breaks off. A strike made while looking at the past forgets
   * the later ones, as the fracture object does.
   */
  strike(x: number, y: number, dx: number, dy: number, reach?: number | null): number {
    const f = this.fracture, t = f.time;
    const id = f.strike(x, y, dx, dy, reach);
    this.strikes = this.strikes.filter((k) => k.time <= t);
    const cell = this.cells.cellAt(x, y), len = Math.hypot(dx, dy);
    const body = cell === null ? this.cells.main : this.cells.owner[cell]!;
    this.strikes.push({ time: t, x, y, dx: dx / len, dy: dy / len, body, main: cell === null || this.onStand[cell] === 1 });
    return id;
  }

  /** Strikes where world point (x, y) lands (see `locate`); returns the body struck, or null for a miss. */
  strikeAt(x: number, y: number, dx: number, dy: number, reach?: number | null): number | null {
    const at = this.locate(x, y);
    if (!at) return null;
    const [ox, oy] = this.directionToObject(at.body, dx, dy);
    this.strike(at.x, at.y, ox, oy, reach);
    return at.body;
  }

  /**
   * Where world point (x, y) lands on the object: on the piece drawn on top there (the last
   * to break off), or the main body; within `tolerance` (default half a cell) outside a
   * body, on its surface. Debris is never hit. Null for a miss.
   */
  locate(x: number, y: number, tolerance = 0.5 * this.cells.size): Landing | null {
    let best: Landing | null = null, bestDistance = tolerance;
    for (let i = this.pieces.length - 1; i >= 0; i--) {
      const p = this.pieces[i]!;
      if (!p.rigid) continue;
      const [ox, oy] = this.toObject(p.body, x, y);
      if (Math.hypot(ox - p.cx, oy - p.cy) > p.radius + bestDistance) continue;
      const at = this.cells.nearest(p.body, ox, oy);
      if (at && at.distance <= bestDistance) {
        best = { body: p.body, x: at.x, y: at.y };
        bestDistance = at.distance;
        if (at.distance === 0) return best;
      }
    }
    const main = this.landOn(this.cells.main, x, y, bestDistance);
    return main ?? best;
  }

  /**
   * The projectiles' new contacts in the last `step()` with colliders that are not the
   * object's, as strong as a `Hit` (world coordinates): for a game whose own bodies break
   * or take damage when a ball hits them.
   */
  otherHits(): readonly OtherHit[] {
    return this.others;
  }

  /** World point (x, y) in body `body`'s object coordinates (the same point for the main body). */
  toObject(body: number, x: number, y: number): [number, number] {
    const p = this.byBody.get(body), m = p ? this.motionOf(p) : null;
    return p && m ? objectPoint(m, p.cx, p.cy, x, y) : [x, y];
  }

  /** Where object point (x, y) of piece `p` is now (world), or null once it is gone. */
  toWorld(p: Piece, x: number, y: number): [number, number] | null {
    const m = this.motionOf(p);
    if (!m) return null;
    const c = Math.cos(m.angle), s = Math.sin(m.angle), ox = x - p.cx, oy = y - p.cy;
    return [m.x + c * ox - s * oy, m.y + s * ox + c * oy];
  }

  /** World direction (dx, dy) in body `body`'s object coordinates. */
  directionToObject(body: number, dx: number, dy: number): [number, number] {
    const p = this.byBody.get(body), m = p ? this.motionOf(p) : null;
    return m ? objectDirection(m, dx, dy) : [dx, dy];
  }

  /** Piece `p`'s motion now (its centroid's place, its angle and their rates; world), or null once gone. */
  motionOf(p: Piece): Motion | null {
    if (p.debris) {
      if (p.gone) return null;
      const r = this.debrisRows, o = DEBRIS_ROW * p.index;
      const at = { x: r[o + D_X]!, y: r[o + D_Y]!, angle: r[o + D_ANGLE]!, vx: r[o + D_VX]!, vy: r[o + D_VY]!, spin: r[o + D_SPIN]! };
      return fallen(at, this.clock - r[o + D_SINCE]!, this.gx, this.gy);
    }
    const m = this.movers.get(p);
    if (!m) return null;
    if (m.kind === 'rigid') {
      const t = m.rigid.translation(), v = m.rigid.linvel();
      const origin = { x: t.x, y: t.y, angle: m.rigid.rotation(), vx: v.x, vy: v.y, spin: m.rigid.angvel() };
      return m.fx === p.cx && m.fy === p.cy ? origin : carried(origin, p.cx - m.fx, p.cy - m.fy);
    }
    return m.motion;
  }

  /**
   * Writes where piece `p` is now into `out` (its centroid, world, and its angle); false
   * once it is gone. Allocates nothing for debris (a shattering has thousands a frame).
   */
  place(p: Piece, out: Place): boolean {
    if (p.debris) {
      if (p.gone) return false;
      const r = this.debrisRows, o = DEBRIS_ROW * p.index, t = this.clock - r[o + D_SINCE]!;
      out.x = r[o + D_X]! + r[o + D_VX]! * t + 0.5 * this.gx * t * t;
      out.y = r[o + D_Y]! + r[o + D_VY]! * t + 0.5 * this.gy * t * t;
      out.angle = r[o + D_ANGLE]! + r[o + D_SPIN]! * t;
      return true;
    }
    const m = this.movers.get(p);
    if (!m) return false;
    if (m.kind === 'rigid') {
      const t = m.rigid.translation(), a = m.rigid.rotation(), ox = p.cx - m.fx, oy = p.cy - m.fy;
      const c = Math.cos(a), s = Math.sin(a);
      out.x = t.x + c * ox - s * oy;
      out.y = t.y + s * ox + c * oy;
      out.angle = a;
    } else {
      out.x = m.motion.x;
      out.y = m.motion.y;
      out.angle = m.motion.angle;
    }
    return true;
  }

  /** A ball (continuous collision detection on) whose contacts with the object `step` reports. */
  throwBall(x: number, y: number, vx: number, vy: number, radius = this.size / 40): Ball {
    return this.projectiles.throw(x, y, vx, vy, radius, this.opts.density, 0.3);
  }

  removeBall(ball: Ball): void {
    this.projectiles.remove(ball);
  }

  get balls(): IterableIterator<Ball> {
    return this.projectiles.list;
  }

  /**
   * `render`'s transforms (rows of body, dx, dy, angle) for every piece, in
   * `fracture.transformBuffer` (a view, valid until the next call on the fracture object).
   * Gone pieces are moved far below, out of every picture.
   */
  renderTransforms(): Float64Array {
    const rows = this.fracture.transformBuffer(this.pieces.length);
    let k = 0;
    for (const p of this.pieces) {
      const m = this.motionOf(p);
      // The engine turns a body about the centroid of its cells, then moves it.
      rows[k++] = p.body;
      rows[k++] = m ? m.x - p.cx : 0;
      rows[k++] = m ? m.y - p.cy : -100 * this.size;
      rows[k++] = m ? m.angle : 0;
    }
    return rows;
  }

  /** Pieces moving now: awake ones and debris. */
  moving(): number {
    let n = this.debris.length;
    for (const p of this.byCollider.values()) if (!p.rigid!.isSleeping()) n++;
    return n;
  }

  /** Takes everything it added out of the world. */
  free(): void {
    this.projectiles.free();
    for (const p of this.pieces) if (p.rigid) this.world.removeRigidBody(p.rigid);
    this.pieces.length = 0;
    this.byBody.clear();
    this.byCollider.clear();
    this.movers.clear();
    this.debris = [];
    this.world.removeRigidBody(this.stand);
  }

  // ------------------------------------------------------------------ the pieces

  private readGravity(): void {
    const g = this.world.gravity;
    this.gx = g.x;
    this.gy = g.y;
  }

  /**
   * Body `body` breaking off the main body (`parent` null: in place, kicked by the last
   * strike on it) or off `parent` (at its place in the parent, with the parent's velocity
   * there, kicked by a strike on the parent since it broke off). Placed by `budget`.
   */
  private breakOff(ev: KiretsuEvent & { kind: 'fragment_detached' }, parent: Piece | null): Piece {
    const time = ev.time;
    const p = this.blank(ev.body, time, ev.cells, parent, ev.area, ev.centroid);
    // (A parent's motion once per update: a shattering piece sheds dozens of pieces a frame.)
    let from: Motion | null = null;
    if (parent) {
      if (!this.parentMotions.has(parent)) this.parentMotions.set(parent, this.motionOf(parent));
      from = this.parentMotions.get(parent)!;
    }
    if (parent && !from) {
      p.gone = true;
      this.add(p, null);
      return p;
    }
    const motion = from ? carried(from, p.cx - parent!.cx, p.cy - parent!.cy) : { x: p.cx, y: p.cy, angle: 0, vx: 0, vy: 0, spin: 0 };
    const strike = parent
      ? this.lastStrike((k) => !k.main && k.body === parent.body && k.time >= parent.born && k.time <= time)
      : this.lastStrike((k) => k.main && k.time <= time);
    const k = strike ? this.kickOf(p, motion.angle, strike) : null;
    if (parent?.debris) {
      this.add(p, null);
      this.setDebris(p, kicked(motion, k));
      p.age = parent.age;
    } else {
      this.pending.push(p);
      this.add(p, { kind: 'pending', motion, kick: k });
    }
    return p;
  }

  /** A piece of `cells` (of `area`, centroid `centroid`), not placed yet. */
  private blank(body: number, time: number, cells: ArrayLike<number>, parent: Piece | null, area: number, centroid: [number, number]): Piece {
    const [cx, cy] = centroid;
    return {
      body, index: this.pieces.length, rigid: null, collider: null, cx, cy, area, radius: this.cells.radius(cells, cx, cy),
      cells: cells.length, born: time, parent, debris: false, age: 0, gone: false,
    };
  }

  private add(p: Piece, mover: Mover | null): void {
    this.pieces.push(p);
    this.byBody.set(p.body, p);
    if (mover) this.movers.set(p, mover);
  }

  /**
   * Piece `p` lost cells: its centroid and mass properties from what is left; a rigid
   * piece's collider follows now if `now`, else a moment later (`refit`).
   */
  private reshape(p: Piece, now: boolean): void {
    const motion = this.motionOf(p);
    const m = this.fracture.massProperties(p.body), cells = this.cells.cellsOf(p.body);
    const [cx, cy] = m.centroid;
    p.area = m.area;
    p.cells = cells.length;
    p.radius = this.cells.radius(cells, cx, cy);
    const mover = this.movers.get(p);
    if (motion && !p.rigid) {
      const moved = carried(motion, cx - p.cx, cy - p.cy);
      if (mover?.kind === 'pending') mover.motion = moved;
      else if (p.debris) this.writeDebris(p, moved);
    }
    p.cx = cx;
    p.cy = cy;
    if (!p.rigid) return;
    if (now) this.refit(p);
    else if (!this.stale.has(p)) this.stale.set(p, this.clock);
  }

  /** Rigid piece `p`'s origin moved to its centroid now, and its collider made from its cells now. */
  private refit(p: Piece): void {
    this.stale.delete(p);
    const mover = this.movers.get(p);
    if (!mover || mover.kind !== 'rigid') return;
    const m = this.motionOf(p)!;
    mover.rigid.setTranslation({ x: m.x, y: m.y }, true);
    mover.rigid.setLinvel({ x: m.vx, y: m.vy }, true);
    mover.fx = p.cx;
    mover.fy = p.cy;
    this.giveCollider(p, mover.rigid);
  }

  /**
   * The largest `maxPieces` pieces keep (or get) rigid bodies; the others become debris. A
   * piece that has a rigid body already counts as half again as large, so pieces of about
   * the same size do not trade places frame after frame. Pieces not placed yet are placed
   * here, so one that is debris from the start never costs a rigid body.
   */
  private budget(): void {
    const candidates: { p: Piece; size: number }[] = [];
    for (const p of this.byCollider.values()) candidates.push({ p, size: INCUMBENT * p.area });
    for (const p of this.pending) candidates.push({ p, size: p.area });
    this.pending = [];
    candidates.sort((a, b) => b.size - a.size || a.p.body - b.p.body);
    candidates.forEach(({ p }, i) => {
      const mover = this.movers.get(p)!;
      const keep = i < this.opts.maxPieces;
      if (mover.kind === 'pending' && keep) this.makeRigid(p, mover.motion, mover.kick);
      else if (!keep) this.makeDebris(p);
    });
  }

  private makeRigid(p: Piece, m: Motion, kick: Kick | null): void {
    const desc = this.rapier.RigidBodyDesc.dynamic().setTranslation(m.x, m.y).setRotation(m.angle).setLinvel(m.vx, m.vy).setAngvel(m.spin);
    const rigid = this.world.createRigidBody(desc);
    p.rigid = rigid;
    this.movers.set(p, { kind: 'rigid', rigid, fx: p.cx, fy: p.cy, kick });
    this.giveCollider(p, rigid);
    if (kick) this.kicks.push(p);
  }

  private makeDebris(p: Piece): void {
    const mover = this.movers.get(p), now = this.motionOf(p);
    if (!mover || !now) return;
    if (p.rigid) {
      if (p.collider) this.byCollider.delete(p.collider.handle);
      this.world.removeRigidBody(p.rigid);
      this.stale.delete(p);
    }
    this.movers.delete(p);
    p.rigid = null;
    p.collider = null;
    // A kick not given yet goes with it.
    this.setDebris(p, kicked(now, mover.kick));
  }

  /** `p` becomes debris moving with `m` now. */
  private setDebris(p: Piece, m: Motion): void {
    p.debris = true;
    p.age = 0;
    this.debris.push(p);
    this.writeDebris(p, m);
  }

  private writeDebris(p: Piece, m: Motion): void {
    const o = DEBRIS_ROW * p.index;
    if (o + DEBRIS_ROW > this.debrisRows.length) {
      const grown = new Float64Array(2 * (o + DEBRIS_ROW));
      grown.set(this.debrisRows);
      this.debrisRows = grown;
    }
    const r = this.debrisRows;
    r[o + D_X] = m.x;
    r[o + D_Y] = m.y;
    r[o + D_ANGLE] = m.angle;
    r[o + D_VX] = m.vx;
    r[o + D_VY] = m.vy;
    r[o + D_SPIN] = m.spin;
    r[o + D_SINCE] = this.clock;
  }

  /** Gives `p` (on `rigid`) a collider from its convex parts now, replacing any it had. */
  private giveCollider(p: Piece, rigid: RigidBody): void {
    if (p.collider) {
      this.byCollider.delete(p.collider.handle);
      this.world.removeCollider(p.collider, true);
    }
    const o = this.opts, desc = this.colliderOf(p).setDensity(o.density).setFriction(o.friction).setRestitution(o.restitution);
    p.collider = this.world.createCollider(desc, rigid);
    this.byCollider.set(p.collider.handle, p);
  }

  /** A collider for `p`'s convex parts about its centroid. */
  private colliderOf(p: Piece): ColliderDesc {
    const R = this.rapier;
    const parts = this.fracture.convexParts(p.body, this.opts.maxVertices, 'centroid');
    const shapes: unknown[] = [];
    let only: Float32Array | null = null;
    for (let i = 0; i + 1 < parts.offsets.length; i++) {
      only = Float32Array.from(parts.coords.subarray(2 * parts.offsets[i]!, 2 * parts.offsets[i + 1]!));
      shapes.push(new R.ConvexPolygon(only, true));
    }
    const single = shapes.length === 1 && only ? R.ColliderDesc.convexPolyline(only) : null;
    if (single) return single;
    if (shapes.length > 1) {
      const zero = shapes.map(() => ({ x: 0, y: 0 }));
      // (Without Rapier's internal-edge fixing: it tripled the cost of making a collider and
      // added a third to a step, for a ledge a piece may catch on sliding over another.)
      return R.ColliderDesc.compound(shapes, zero, shapes.map(() => 0));
    }
    // Parts too thin for a polygon: a disc of the same area.
    return R.ColliderDesc.ball(Math.sqrt(p.area / Math.PI));
  }

  /** `strike`'s kick (kick.ts) to piece `p` turned by `angle`, in the world's frame. */
  private kickOf(p: Piece, angle: number, strike: StrikeRecord): Kick {
    const k = kick(strike, p.cx, p.cy, p.area, p.radius, this.opts.kickSpeed, this.opts.kickFalloff);
    const c = Math.cos(angle), s = Math.sin(angle);
    return { vx: c * k.vx - s * k.vy, vy: s * k.vx + c * k.vy, spin: k.spin };
  }

  private lastStrike(fits: (k: StrikeRecord) => boolean): StrikeRecord | null {
    for (let i = this.strikes.length - 1; i >= 0; i--) if (fits(this.strikes[i]!)) return this.strikes[i]!;
    return null;
  }

  // ------------------------------------------------------------------ the main body

  /** The cells' bodies and the main body from the fracture object now. */
  private sync(): void {
    this.cells.sync(this.fracture);
    const owner = this.cells.owner, main = this.cells.main;
    for (let c = 0; c < owner.length; c++) this.onStand[c] = owner[c] === main ? 1 : 0;
  }

  /** The stand's collider: the main body's outline now, one-sided (the body on its left). */
  private rebuildStand(): void {
    const R = this.rapier;
    this.standStale = null;
    if (this.standCollider) this.world.removeCollider(this.standCollider, false);
    this.standCollider = null;
    const rings = this.fracture.bodyOutline(this.cells.main);
    const points = rings.coords.length / 2;
    if (points < 3) return;
    const index = new Uint32Array(2 * points);
    let k = 0;
    for (let i = 0; i + 1 < rings.offsets.length; i++) {
      const a = rings.offsets[i]!, b = rings.offsets[i + 1]!;
      for (let j = a; j < b; j++) {
        index[k++] = j;
        index[k++] = j + 1 < b ? j + 1 : a;
      }
    }
    const desc = R.ColliderDesc.polyline(Float32Array.from(rings.coords), index, R.PolylineFlags.ORIENTED);
    this.standCollider = this.world.createCollider(desc.setFriction(this.opts.friction).setRestitution(this.opts.restitution), this.stand);
  }

  /** Where world point (x, y) lands on body `body` (within `tolerance` of it), object coordinates. */
  private landOn(body: number, x: number, y: number, tolerance = 0.5 * this.cells.size): Landing | null {
    const [ox, oy] = this.toObject(body, x, y);
    const at = this.cells.nearest(body, ox, oy);
    return at && at.distance <= tolerance ? { body, x: at.x, y: at.y } : null;
  }
}
