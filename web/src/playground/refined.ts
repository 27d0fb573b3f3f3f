// The pieces shattered into objects of their own ("Refinement" in ARCHITECTURE.md): a
// piece becomes a fracture object with finer cells (`refineStruck` where a click landed,
// or `refineDebris` for a fragment broken off near a strike), cracked through at once, and
// every body of it falls as a piece of its own where its part of the piece was. With the
// debris rule on, the new object's own fragments take the rule in turn, a level later.
// All share the page object's frame (a refined object's outline is its body's).
//
// The debris rule waits in a queue worked through `WORK_PER_STEP` fragments a step,
// oldest first, so level by level (a coarse strike's refinements cost hundreds of
// milliseconds at once); a fragment waiting is a piece like any other until its turn. A
// count, not a time budget: a replay refines on the same steps, so the same picture.
//
// Bounded: at most `MAX_OBJECTS` shattered objects at once (beyond it a click is refused
// with a note and the debris rule leaves pieces whole; an object goes when none of its
// pieces is left), their pieces with rigid bodies by a debris budget of their own (see
// physics/world.ts), the others debris that is gone after a second. A seek, a new object
// or gravity switched drops them all with the physics.

import type { Fracture } from 'kiretsu';
import { objectDirection, objectPoint } from 'kiretsu/rapier';
import type { Motion, Piece } from 'kiretsu/rapier';
import type { Blow, Physics, RefinedBodies } from '../physics';
import { BodyIndex, Geometry } from '../render';
import type { View } from '../view';
import { errorText } from './dom';
import { InFlight } from './in-flight';

/**
 * The most shattered objects at once: each costs 2 to 3 ms to make (the core's pattern,
 * events and body geometry of a small object: in Node, the coarse preset's take 0.7, 0.5
 * and 1.1 ms) and a pass of the picture each frame.
 */
export const MAX_OBJECTS = 64;
/** At most this many rounds of doubling distance crack a new object through. */
const CRACK_ROUNDS = 24;

/** A shattered piece: its object and the pieces its bodies are. */
export interface Shattered {
  readonly fracture: Fracture;
  readonly geometry: Geometry;
  /** The body of each of its cells (the object is cracked through: they never change). */
  readonly owner: Uint32Array;
  readonly index: BodyIndex;
  readonly bodies: RefinedBodies;
  /** Its pieces this frame. */
  readonly air: InFlight;
  /** Its cell size, for the crack widths. */
  readonly cellSize: number;
}

/** Where a world point lands on a shattered object's piece: the piece, the point and a direction (object frame). */
export interface ShardLanding {
  shard: Shattered;
  piece: Piece;
  x: number;
  y: number;
  dx: number;
  dy: number;
}

/** A new object to add: made of a piece that moved with `from` about its point `home`, struck by `blow` (object frame). */
interface Made {
  fracture: Fracture;
  from: Motion;
  home: readonly [number, number];
  blow: Blow;
}

/** A piece as a refinement takes it: its motion about its point `home`, and taking it out of play. */
export interface Taken {
  from: Motion;
  home: readonly [number, number];
  /** Takes it out of play (an object of its own in its place). */
  retire(): void;
}

/**
 * A fragment the debris rule is still to look at: body `body` of `parent`, broken off by
 * strike `strike` there (`blow`, object frame); `piece()` is it as a piece now, or null
 * once it is gone.
 */
export interface Waiting {
  parent: Fracture;
  body: number;
  strike: number;
  blow: Blow;
  piece(): Taken | null;
}

/** Fragments the debris rule looks at each step (one it refines costs 2 to 3 ms: see `MAX_OBJECTS`). */
const WORK_PER_STEP = 2;

/** Strikes `f` all the way: propagates until no tip moves, by doubling distances. */
function crackThrough(f: Fracture): void {
  const b = f.bounds();
  let d = Math.max(b[2]! - b[0]!, b[3]! - b[1]!, 1e-9);
  for (let i = 0; i < CRACK_ROUNDS; i++, d *= 2) {
    f.propagate(d);
    if (f.activeTipCount === 0) break;
  }
}

/** The distance from (x, y) to the nearest side of `cells` of `geo`, 0 inside one. */
function distanceToCells(geo: Geometry, cells: ArrayLike<number>, x: number, y: number): number {
  let best = Infinity;
  const xy = geo.coords, off = geo.offsets;
  for (let i = 0; i < cells.length; i++) {
    const c = cells[i]!, a = off[c]!, e = off[c + 1]!;
    let inside = false;
    for (let k = a, j = e - 1; k < e; j = k++) {
      const x0 = xy[2 * j]!, y0 = xy[2 * j + 1]!, x1 = xy[2 * k]!, y1 = xy[2 * k + 1]!;
      if (y0 > y !== y1 > y && x < x0 + ((y - y0) * (x1 - x0)) / (y1 - y0)) inside = !inside;
      const ex = x1 - x0, ey = y1 - y0, len2 = ex * ex + ey * ey;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - x0) * ex + (y - y0) * ey) / len2)) : 0;
      best = Math.min(best, Math.hypot(x - x0 - t * ex, y - y0 - t * ey));
    }
    if (inside) return 0;
  }
  return best;
}

export class Refinements {
  /** `cellSize(depth)`: the cell size of an object `depth` refinements deep. */
  constructor(private readonly cellSize: (depth: number) => number) {}

  /** The shattered objects, oldest first (later ones drawn on top). */
  readonly list: Shattered[] = [];
  /** The fragments waiting for the debris rule, oldest first. */
  private queue: Waiting[] = [];
  /** Refinements made since the physics was last built, and the deepest level reached. */
  made = 0;
  deepest = 0;

  /** Frees every shattered object (their bodies went with the physics, or go now if it is given). */
  clear(physics: Physics | null): void {
    for (const s of this.list) {
      if (physics) physics.release(s.bodies);
      s.fracture.free();
    }
    this.list.length = 0;
    this.queue = [];
    this.made = 0;
    this.deepest = 0;
  }

  /** Fragments waiting for the debris rule. */
  waiting(): number {
    return this.queue.length;
  }

  /** Queues a fragment for the debris rule. */
  wait(w: Waiting): void {
    this.queue.push(w);
  }

  /** Works through `WORK_PER_STEP` of the fragments waiting for the debris rule. */
  work(physics: Physics): void {
    let k = 0;
    while (k < this.queue.length && k < WORK_PER_STEP && this.full() === null) {
      const w = this.queue[k++]!, taken = w.piece();
      let g: Fracture | undefined;
      try {
        g = taken ? w.parent.refineDebris(w.body, w.strike) : undefined;
      } catch {
        // A body the rule cannot refine stays whole.
        g = undefined;
      }
      if (g && taken) {
        taken.retire();
        this.add(physics, { fracture: g, from: taken.from, home: taken.home, blow: w.blow }, true);
      }
    }
    // With no room left, the rest stay whole.
    this.queue = this.full() === null ? this.queue.slice(k) : [];
  }

  /** Why no further object may be made now, or null. */
  full(): string | null {
    if (this.list.length >= MAX_OBJECTS) return `${MAX_OBJECTS} shattered pieces in play already, the most the playground keeps at once`;
    return null;
  }

  /** Drops the objects none of whose pieces is left (their debris fell out of its life). */
  prune(physics: Physics): void {
    for (let i = this.list.length - 1; i >= 0; i--) if (this.list[i]!.bodies.live() === 0) this.drop(physics, this.list[i]!);
  }

  /**
   * Adds `m`'s object cracked through, its bodies falling as pieces; with `debris`, its
   * fragments wait for the debris rule. Takes the object (freed with the others).
   */
  add(physics: Physics, m: Made, debris: boolean): void {
    const f = m.fracture;
    crackThrough(f);
    const events = f.drainEvents();
    const bodies = physics.shatter(f, m.from, m.home, m.blow);
    const geometry = new Geometry(f), owner = f.cellBodies().slice();
    const shard: Shattered = { fracture: f, geometry, owner, index: new BodyIndex(owner, f.bodyCount), bodies, air: new InFlight(), cellSize: this.cellSize(f.depth) };
    this.list.push(shard);
    this.made++;
    this.deepest = Math.max(this.deepest, f.depth);
    for (const ev of debris ? events : []) {
      if (ev.kind !== 'fragment_detached') continue;
      const body = ev.body;
      this.wait({ parent: f, body, strike: ev.strike, blow: m.blow, piece: () => this.taken(physics, shard, body) });
    }
  }

  /** Body `body` of `shard` as a refinement takes it, or null once it is gone. */
  private taken(physics: Physics, shard: Shattered, body: number): Taken | null {
    const p = shard.bodies.piece(body), from = p && !p.debris ? shard.bodies.motionOf(p) : null;
    if (!p || !from || !this.list.includes(shard)) return null;
    return {
      from,
      home: [p.cx, p.cy],
      retire: () => {
        shard.bodies.remove(p);
        if (shard.bodies.live() === 0) this.drop(physics, shard);
      },
    };
  }

  /**
   * The piece drawn on top at world point (x, y), within half a cell of its object of it,
   * with the point and the world direction (dx, dy) in the object frame; or null.
   */
  locate(x: number, y: number, dx: number, dy: number): ShardLanding | null {
    for (let i = this.list.length - 1; i >= 0; i--) {
      const s = this.list[i]!, pieces = s.bodies.pieces, tolerance = 0.5 * s.cellSize;
      for (let k = pieces.length - 1; k >= 0; k--) {
        const p = pieces[k]!, m = p.debris ? null : s.bodies.motionOf(p);
        if (!m || Math.hypot(x - m.x, y - m.y) > p.radius + tolerance) continue;
        const [ox, oy] = objectPoint(m, p.cx, p.cy, x, y);
        if (distanceToCells(s.geometry, s.index.cells(p.body), ox, oy) > tolerance) continue;
        const [odx, ody] = objectDirection(m, dx, dy);
        return { shard: s, piece: p, x: ox, y: oy, dx: odx, dy: ody };
      }
    }
    return null;
  }

  /**
   * Shatters body `body` of `parent`, the piece `taken`, where a click landed on it ((x,
   * y) towards (dx, dy), object frame, with `reach`): `parent.refineStruck`, in its place.
   * Returns why not (then nothing changed), or null.
   */
  shatter(physics: Physics, parent: Fracture, body: number, taken: Taken, x: number, y: number, dx: number, dy: number, reach: number | null): string | null {
    const full = this.full();
    if (full !== null) return full;
    let f: Fracture;
    try {
      f = parent.refineStruck(body, x, y, dx, dy, reach);
    } catch (e) {
      return errorText(e);
    }
    const len = Math.hypot(dx, dy);
    taken.retire();
    this.add(physics, { fracture: f, from: taken.from, home: taken.home, blow: { x, y, dx: dx / len, dy: dy / len } }, false);
    return null;
  }

  /** Shatters the piece of a shattered object `at` landed on (see `shatter`). */
  shatterShard(physics: Physics, at: ShardLanding, reach: number | null): string | null {
    const taken = this.taken(physics, at.shard, at.piece.body);
    if (!taken) return 'that piece is gone';
    return this.shatter(physics, at.shard.fracture, at.piece.body, taken, at.x, at.y, at.dx, at.dy, reach);
  }

  /** Refills every shattered object's pieces on a `w` × `h` canvas. */
  refreshAir(view: View, w: number, h: number): void {
    for (const s of this.list) s.air.refill(s.bodies, view, w, h);
  }

  /** Of all shattered objects: their pieces with rigid bodies, those at rest, and their debris still falling. */
  counts(): { rigid: number; resting: number; debris: number } {
    const n = { rigid: 0, resting: 0, debris: 0 };
    for (const s of this.list) {
      for (const p of s.bodies.pieces) {
        if (p.rigid) n.rigid++;
        if (p.rigid?.isSleeping()) n.resting++;
        if (p.debris && !p.gone) n.debris++;
      }
    }
    return n;
  }

  /** Frees a shattered object none of whose pieces is in play any more. */
  private drop(physics: Physics, s: Shattered): void {
    physics.release(s.bodies);
    s.fracture.free();
    this.list.splice(this.list.indexOf(s), 1);
  }
}
