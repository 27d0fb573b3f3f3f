// The playground's physics: one Rapier world with a floor under the object and a wall on
// each side, and the fracture object's bodies in it (kiretsu/rapier's FractureBodies: the
// main body fixed where it stands, every fragment a dynamic body). Physics time follows
// world time: a step of Δd steps the world by Δd × `secondsPerUnit` seconds (1/60 s at
// the default Δd on a 400-unit object), so pausing freezes it and stepping moves it one
// frame; a seek builds the world again from the bodies at that time, every fragment back
// in its place in the object, at rest.

import type RAPIER from '@dimforge/rapier2d-compat';
import type { Fracture, KiretsuEvent } from 'kiretsu';
import { FractureBodies } from 'kiretsu/rapier';
import type { Ball, Hit, Motion, Piece } from 'kiretsu/rapier';
import { RefinedBodies } from './refined-bodies';
import type { Blow } from './refined-bodies';

/** Rapier's module, initialised (`await RAPIER.init()`). */
export type RapierModule = typeof RAPIER;

/** Whether Rapier's code has been run hot once on this page (see `warmRapier`). */
let warmed = false;

/**
 * Runs a small pile of bodies in a world of its own for a moment, once a page: V8 compiles
 * Rapier's WebAssembly with its optimising tier only once it runs hot, and a page's first
 * shattering otherwise ran its physics in the baseline tier.
 */
export function warmRapier(rapier: RapierModule): void {
  if (warmed) return;
  warmed = true;
  const world = new rapier.World({ x: 0, y: -9.81 });
  const ground = world.createRigidBody(rapier.RigidBodyDesc.fixed());
  world.createCollider(rapier.ColliderDesc.polyline(new Float32Array([-20, 0, 20, 0, 20, 40, -20, 40]), new Uint32Array([0, 1, 1, 2, 2, 3, 3, 0]), rapier.PolylineFlags.ORIENTED), ground);
  const square = new Float32Array([-0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5]);
  for (let i = 0; i < 120; i++) {
    const body = world.createRigidBody(rapier.RigidBodyDesc.dynamic().setTranslation(-15 + (i % 30), 2 + Math.floor(i / 30) * 1.5));
    const parts = [new rapier.ConvexPolygon(square, true), new rapier.ConvexPolygon(square, true)];
    world.createCollider(rapier.ColliderDesc.compound(parts, [{ x: 0, y: 0 }, { x: 0.4, y: 0 }], [0, 0]), body);
  }
  for (let i = 0; i < 120; i++) world.step();
  world.free();
}

/**
 * The shattered pieces' debris budget over the object's: their rigid bodies are small and
 * lie in piles (a step's costliest kind), and half again as many cost the coarse preset's
 * strike a visible hitch.
 */
const SHARD_BUDGET = 0.5;

/** Seconds a ball stays after it comes to rest, and the most balls at once (the oldest go first). */
const BALL_REST_SECONDS = 4;
const MAX_BALLS = 12;

export class Physics {
  /** Seconds of motion per unit of world time (weighted distance). */
  readonly secondsPerUnit: number;
  /** Downward acceleration, world units/s². */
  readonly g: number;
  /** The floor's height and the walls' x (world units). */
  readonly floor: number;
  readonly left: number;
  readonly right: number;
  readonly bodies: FractureBodies;
  private readonly world: RAPIER.World;
  /** Per ball: seconds it has been asleep. */
  private readonly resting = new Map<Ball, number>();
  /** The bodies of the pieces shattered into objects of their own. */
  private readonly shards = new Set<RefinedBodies>();
  /** The object's pieces taken out of play because an object of their own took their place. */
  private readonly retiredPieces = new Set<Piece>();

  /** `fracture`'s bodies in a new world; `maxPieces`: the debris budget. */
  constructor(private readonly rapier: RapierModule, fracture: Fracture, cellSize: number, maxPieces: number) {
    const b = fracture.bounds();
    const [x0, y0, x1, y1] = [b[0]!, b[1]!, b[2]!, b[3]!];
    const size = Math.max(x1 - x0, y1 - y0, 1e-9);
    // 0.6 × size of world time a second: the speed cracks run at on screen.
    this.secondsPerUnit = 1 / (0.6 * size);
    this.g = 3 * size;
    const world = (this.world = new rapier.World({ x: 0, y: -this.g }));
    // Rapier's tolerances scale with its length unit: the world's metre (gravity 9.81 of
    // them per s²), but no more than ten cells, so the smallest pieces still rest cleanly.
    world.lengthUnit = Math.min(this.g / 9.81, 10 * cellSize);
    world.timestep = 1 / 60;
    this.floor = y0;
    const margin = 0.03 * size;
    this.left = x0 - margin;
    this.right = x1 + margin;
    const ground = world.createRigidBody(rapier.RigidBodyDesc.fixed());
    const thick = size, cx = (x0 + x1) / 2, wallHeight = 4 * size;
    world.createCollider(rapier.ColliderDesc.cuboid(size + margin + thick, thick / 2).setTranslation(cx, y0 - thick / 2).setFriction(0.6), ground);
    for (const x of [this.left - thick / 2, this.right + thick / 2]) {
      world.createCollider(rapier.ColliderDesc.cuboid(thick / 2, wallHeight).setTranslation(x, y0 + wallHeight - thick), ground);
    }
    this.bodies = new FractureBodies(rapier, world, fracture, { maxPieces });
  }

  get pieces(): readonly Piece[] {
    return this.bodies.pieces;
  }

  /** The fragments that broke off in the fracture object's last change. */
  update(events: readonly KiretsuEvent[]): void {
    this.bodies.update(events);
  }

  /**
   * The world again from the fracture object now, every fragment in its place, at rest;
   * the shattered pieces' bodies are gone (the caller frees their objects).
   */
  reset(): void {
    for (const r of this.shards) r.free();
    this.shards.clear();
    this.retiredPieces.clear();
    this.bodies.reset();
  }

  /**
   * The bodies of `fracture`, an object made of a piece that moved with `from` about its
   * point `home` (object frame): pieces that go on as it moved, burst
   * apart by `blow` as hard as a strike kicks what it breaks off. The shattered pieces'
   * pieces have a debris budget of their own, `SHARD_BUDGET` of the object's: beyond it
   * the smallest new ones are debris.
   */
  shatter(fracture: Fracture, from: Motion, home: readonly [number, number], blow: Blow): RefinedBodies {
    const size = this.bodies.size;
    let room = Math.ceil(SHARD_BUDGET * this.bodies.maxPieces);
    for (const r of this.shards) room -= r.rigid();
    const burst = { speed: 0.6 * size, falloff: 0.2 * size };
    const r = new RefinedBodies(this.rapier, this.world, fracture, from, home, blow, burst, Math.max(0, room), size);
    this.shards.add(r);
    return r;
  }

  /** Takes the bodies of a shattered piece out of the world. */
  release(r: RefinedBodies): void {
    r.free();
    this.shards.delete(r);
  }

  /**
   * Takes the object's piece `p` out of play, an object of its own in its place: asleep
   * and disabled (no motion, no contacts), it is drawn and struck nowhere, nor is any
   * piece that breaks off it later.
   */
  retire(p: Piece): void {
    this.retiredPieces.add(p);
    const rigid = p.rigid as RAPIER.RigidBody | null;
    if (!rigid) return;
    rigid.sleep();
    rigid.setEnabled(false);
  }

  /** Whether piece `p` (or a piece it broke off) was taken out of play. */
  retired(p: Piece): boolean {
    if (this.retiredPieces.size === 0) return false;
    for (let q: Piece | null = p; q; q = q.parent) if (this.retiredPieces.has(q)) return true;
    return false;
  }

  /** Takes out of play the pieces from `from` on that broke off a piece taken out (see `retire`). */
  retireOffspring(from: number): void {
    const pieces = this.bodies.pieces;
    for (let i = from; i < pieces.length; i++) if (!this.retiredPieces.has(pieces[i]!) && this.retired(pieces[i]!)) this.retire(pieces[i]!);
  }

  /**
   * Advances `worldTime` of world time (one step's Δd): the world steps by that many
   * seconds; returns the balls' contacts with the object as strikes to make.
   */
  advance(worldTime: number): Hit[] {
    const dt = worldTime * this.secondsPerUnit;
    if (!(dt > 0)) return [];
    this.world.timestep = dt;
    const hits = this.bodies.step();
    for (const r of this.shards) r.afterStep(dt);
    this.tidyBalls(dt);
    return hits;
  }

  /** A ball at (x, y) moving at (vx, vy), world units. */
  throwBall(x: number, y: number, vx: number, vy: number): Ball {
    const ball = this.bodies.throwBall(x, y, vx, vy);
    this.resting.set(ball, 0);
    if (this.resting.size > MAX_BALLS) this.removeBall(this.resting.keys().next().value!);
    return ball;
  }

  get balls(): IterableIterator<Ball> {
    return this.resting.keys();
  }

  /** Pieces (the shattered ones' too) and balls moving now. */
  moving(): number {
    let n = this.bodies.moving();
    // A piece out of play may be woken by its object (a piece breaking off it); it stays put.
    for (const p of this.retiredPieces) {
      if (!p.rigid || p.debris || p.rigid.isSleeping()) continue;
      n--;
      (p.rigid as RAPIER.RigidBody).sleep();
    }
    for (const r of this.shards) n += r.moving();
    for (const ball of this.resting.keys()) if (!ball.rigid.isSleeping()) n++;
    return n;
  }

  /** Frees the world and everything in it. */
  free(): void {
    for (const r of this.shards) r.free();
    this.shards.clear();
    this.bodies.free();
    this.world.free();
  }

  /** Balls at rest for a while, or fallen out past the walls, are taken away. */
  private tidyBalls(dt: number): void {
    for (const [ball, t] of this.resting) {
      const p = ball.rigid.translation();
      const out = p.y < this.floor - 1 || p.x < this.left - 1 || p.x > this.right + 1;
      const rest = ball.rigid.isSleeping() ? t + dt : 0;
      if (out || rest > BALL_REST_SECONDS) this.removeBall(ball);
      else this.resting.set(ball, rest);
    }
  }

  private removeBall(ball: Ball): void {
    this.resting.delete(ball);
    this.bodies.removeBall(ball);
  }
}
