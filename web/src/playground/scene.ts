// The object and what happens to it: the engine's fracture object built from the
// settings (or from a sprite: its traced outline, its image as the texture), its geometry, the history of strikes, cracks and fragments, the physics that
// moves the pieces that broke off, and the body of every cell now. Every change of world
// time goes through here (step, seek, strike, replay), so the page's logs and the physics
// follow the engine's: a step steps physics too (and a ball's contact becomes a strike),
// a seek builds the physics again from the bodies at that time (and drops the pieces
// shattered into objects of their own: every piece is whole in its place again).

import { Fracture } from 'kiretsu';
import type { FractureOptions, KiretsuEvent } from 'kiretsu';
import type { Ball, Hit, OtherHit, Piece } from 'kiretsu/rapier';
import { Physics, warmRapier } from '../physics';
import type { RapierModule } from '../physics';
import { BodyIndex, Geometry } from '../render';
import type { SpriteTexture } from '../render';
import { REFINE, cloneSettings } from '../settings';
import type { Settings, StrikeRecord } from '../settings';
import { bottomAnchors, counterClockwise, shapeOutline } from '../shapes';
import type { Pt } from '../shapes';
import type { View } from '../view';
import { errorText, fmt } from './dom';
import { History } from './history';
import { InFlight } from './in-flight';
import type { Probe } from './probe';
import { Refinements } from './refined';
import type { ShardLanding, Shattered, Taken } from './refined';
import type { Sprite } from './sprite';

/** The most cells the playground builds (the engine allows far more; a page should not). */
const MAX_PLAYGROUND_CELLS = 250_000;

/** What changed world time, and so what physics does: steps, builds again, or nothing (a strike does not move time). */
type TimeChange = 'step' | 'seek' | 'strike';

/** What the scene tells the page. */
export interface SceneEvents {
  /** What is drawn has changed. */
  changed(): void;
  /** Something went wrong that the user should read. */
  report(text: string): void;
}

/** The outer ring of the object: the sprite's, else the settings' shape. */
function outlineOf(s: Settings, sprite: Sprite | null): Pt[] {
  if (sprite) {
    const ring = sprite.rings[0]!, out: Pt[] = [];
    for (let i = 0; i + 1 < ring.length; i += 2) out.push([ring[i]!, ring[i + 1]!]);
    return out;
  }
  return s.shape === 'custom' ? counterClockwise(s.custom) : shapeOutline(s.shape);
}

/** Why `s` would make more cells than the playground allows, or null. */
function tooManyCells(s: Settings, outline: readonly Pt[]): string | null {
  if (!(s.cell > 0 && Number.isFinite(s.cell))) return null;
  let area = 0;
  for (let i = 0; i < outline.length; i++) {
    const [x0, y0] = outline[i]!;
    const [x1, y1] = outline[(i + 1) % outline.length]!;
    area += (x0 * y1 - x1 * y0) / 2;
  }
  const estimate = Math.abs(area) / (0.55 * s.cell * s.cell);
  if (estimate <= MAX_PLAYGROUND_CELLS) return null;
  return `cell size ${s.cell} would make about ${Math.round(estimate).toLocaleString('en')} cells; the playground allows ${MAX_PLAYGROUND_CELLS.toLocaleString('en')}`;
}

export class Scene {
  /** The scene's description (the object, the material, speed, look; strikes are in `history`). */
  settings: Settings;
  fracture: Fracture | null = null;
  geometry: Geometry | null = null;
  /** The sprite the object was made from, or null (the settings' shape). */
  sprite: Sprite | null = null;
  /** Whether a sprite's object is drawn with its image (else in the flat colours). */
  textured = true;
  /** The physics of the pieces (stepped and kept up to date only with gravity on). */
  physics: Physics | null = null;
  readonly history = new History();
  /** The pieces physics moves, this frame. */
  readonly air = new InFlight();
  /** The pieces shattered into objects of their own (with gravity on). */
  readonly refined = new Refinements((depth) => this.settings.cell * REFINE.factor ** depth);
  /** Whether a piece of the object is out of play (an object of its own took its place). */
  private readonly retired = (p: Piece): boolean => this.physics?.retired(p) ?? false;
  /** Per ball, the shattered objects its blows made (see `shardHit`). */
  private readonly shattered = new WeakMap<Ball, Set<Shattered>>();
  /** The body of every cell now. */
  owner = new Uint32Array(0);
  private bodyIndex: BodyIndex | null = null;
  /** Whether `bodyIndex` is of the cells' bodies now (it is indexed again in place when not). */
  private bodyIndexFresh = false;
  /** The crack tips still moving now (asked of the engine once per time and strike). */
  private tipMemo = { fracture: null as Fracture | null, time: NaN, strikes: null as StrikeRecord[] | null, count: -1, active: 0 };

  constructor(
    settings: Settings,
    private readonly rapier: RapierModule,
    private readonly events: SceneEvents,
    private readonly probe: Probe,
  ) {
    this.settings = settings;
  }

  /**
   * Makes a new fracture object for `s`, from `sprite` if given (its outline instead of
   * the shape's); on failure says why and keeps the old one.
   */
  build(s: Settings, sprite: Sprite | null): string | null {
    const outline = outlineOf(s, sprite);
    const tooMany = tooManyCells(s, outline);
    if (tooMany !== null) return tooMany;
    const options: FractureOptions = {
      cellSize: s.cell,
      seed: s.seed,
      alpha: s.alpha,
      beta: s.beta,
      gamma: s.gamma,
      model: s.model,
      stepSize: s.dd * s.slow,
      refine: { ...REFINE },
    };
    if (s.anchor) options.anchors = bottomAnchors(outline, s.cell);
    let f: Fracture;
    try {
      f = new Fracture(sprite ? sprite.rings : outline, options);
    } catch (e) {
      return errorText(e);
    }
    this.fracture?.free();
    this.fracture = f;
    this.sprite = sprite;
    this.applyTexture();
    const geometry = (this.geometry = new Geometry(f));
    // Its look-up tables are built after this task, not in a strike's first frame; so is
    // Rapier's optimised code.
    window.setTimeout(() => {
      if (this.geometry === geometry) geometry.warm();
      warmRapier(this.rapier);
    }, 0);
    this.refined.clear(this.physics);
    this.physics?.free();
    this.physics = new Physics(this.rapier, f, s.cell, s.budget);
    this.settings = cloneSettings(s);
    this.settings.strikes = [];
    this.settings.t = null;
    this.air.forget();
    this.history.reset(Math.max(s.alpha, s.beta, s.gamma));
    this.owner = f.cellBodies().slice();
    return null;
  }

  /** The texture drawn now: the sprite's image when it is shown, else null. */
  texture(): SpriteTexture | null {
    return this.sprite && this.textured ? this.sprite.texture : null;
  }

  /** Shows the sprite's image on the object, or the flat colours. */
  setTextured(on: boolean): void {
    this.textured = on;
    this.applyTexture();
    this.events.changed();
  }

  /** Gives the engine's picture (the tiny-skia renderer) the texture drawn now. */
  private applyTexture(): void {
    const f = this.fracture, tex = this.texture();
    if (!f) return;
    if (tex) f.setTexture(tex.pixels.data, tex.pixels.width, tex.pixels.height, new Float64Array(tex.rect));
    else f.setTexture(null);
  }

  /** Turns gravity on or off: on, the physics is built again from the bodies now, every piece in its place. */
  setGravity(on: boolean): void {
    this.settings.gravity = on;
    this.refined.clear(this.physics);
    if (on) this.physics?.reset();
    this.events.changed();
  }

  /** Sets the debris budget: the most pieces with collisions. */
  setBudget(n: number): void {
    this.settings.budget = n;
    if (this.physics) this.physics.bodies.maxPieces = n;
    this.events.changed();
  }

  /** Replays the strikes of a link, stepping frame by frame so fragments fly as they did. */
  restoreStrikes(list: StrikeRecord[], t: number | null, problems: string[]): void {
    const f = this.fracture;
    if (!f || list.length === 0) {
      if (f && t !== null) this.fastForward(t);
      return;
    }
    for (const k of list) {
      this.fastForward(k.time);
      try {
        f.setMaterial(k.alpha, k.beta, k.gamma);
        this.strikeEngine(k.x, k.y, k.dx, k.dy, k.reach);
        this.history.strike({ ...k, time: f.time });
      } catch (e) {
        problems.push(`strike at (${fmt(k.x)}, ${fmt(k.y)}): ${errorText(e)}`);
      }
    }
    this.fastForward(t ?? list[list.length - 1]!.time);
    this.afterTimeChange('strike');
    try {
      f.setMaterial(this.settings.alpha, this.settings.beta, this.settings.gamma);
    } catch (e) {
      problems.push(errorText(e));
    }
  }

  private fastForward(target: number): void {
    const f = this.fracture;
    if (!f) return;
    const eps = 1e-9 * Math.max(1, target);
    for (let n = 0; n < 20_000 && f.time + f.stepSize <= target + eps; n++) this.step();
    if (Math.abs(f.time - target) > eps) {
      try {
        f.seek(Math.max(0, target));
      } catch (e) {
        this.events.report(errorText(e));
      }
      this.afterTimeChange('seek');
    }
  }

  /** One step of Δd, and of physics with gravity on (a ball's contact with the object strikes it). */
  step(): void {
    const f = this.fracture;
    if (!f) return;
    const t0 = this.probe.start();
    f.step();
    this.probe.book('engine step()', t0);
    this.afterTimeChange('step');
    const physics = this.physics;
    if (!physics || !this.settings.gravity) return;
    const t1 = this.probe.start();
    const hits = physics.advance(f.stepSize);
    this.probe.book('physics step', t1);
    const t2 = this.probe.start();
    this.refined.work(physics);
    this.refined.prune(physics);
    this.probe.book('refinement', t2);
    for (const hit of hits) this.strikeHit(hit);
    for (const hit of physics.bodies.otherHits()) this.shardHit(hit);
  }

  /** Moves to world time `time`; says whether the engine could. */
  seek(time: number): boolean {
    const f = this.fracture;
    if (!f) return false;
    try {
      f.seek(Math.max(0, time));
    } catch (e) {
      this.events.report(errorText(e));
      return false;
    }
    this.afterTimeChange('seek');
    return true;
  }

  /**
   * Strikes object point (x, y) towards (dx, dy) with the settings' material and `reach`
   * (the settings' unless given); made while looking at the past, it starts a new branch.
   * Returns the engine's refusal (then nothing changed), or null.
   */
  strike(x: number, y: number, dx: number, dy: number, reach: number | null = this.settings.reach): string | null {
    const f = this.fracture;
    if (!f) return null;
    const t = f.time;
    const branching = this.history.branchesAt(t);
    try {
      f.setMaterial(this.settings.alpha, this.settings.beta, this.settings.gamma);
      this.strikeEngine(x, y, dx, dy, reach);
    } catch (e) {
      return errorText(e);
    }
    // A new branch of history: later strikes, fragments and cracks are gone.
    if (branching) this.history.cutAt(t);
    // As given to the engine, so that a link replays it exactly (the engine normalises).
    const { alpha, beta, gamma } = this.settings;
    this.history.strike({ x, y, dx, dy, reach, time: t, alpha, beta, gamma });
    this.afterTimeChange('strike');
    return null;
  }

  /** The engine's strike, through the physics (which remembers it for the kicks of the pieces it breaks off). */
  private strikeEngine(x: number, y: number, dx: number, dy: number, reach: number | null): void {
    if (this.physics) this.physics.bodies.strike(x, y, dx, dy, reach);
    else this.fracture?.strike(x, y, dx, dy, reach);
  }

  /**
   * A ball's contact with the object: a strike there, in its direction, with the reach of
   * its impulse. A piece of one cell, which the strike cannot crack, shatters as a click
   * shatters it (nothing is said when it may not: the ball just bounces off).
   */
  private strikeHit(hit: Hit): void {
    const refused = this.strike(hit.x, hit.y, hit.dx, hit.dy, hit.reach);
    if (refused !== null) {
      this.events.report(`a ball's strike: ${refused}`);
      return;
    }
    const piece = this.physics?.bodies.piece(hit.body);
    if (piece && piece.cells === 1 && this.shatterPiece(piece, hit.x, hit.y, hit.dx, hit.dy, hit.reach) === null) this.madeBy(hit.ball);
  }

  /**
   * A ball's contact with a shattered piece's piece shatters it, as a click does (its
   * other contacts do nothing) — but not the pieces of what the same ball shattered: the
   * ball meets them as new colliders right after its blow, and one blow shatters once.
   */
  private shardHit(hit: OtherHit): void {
    const at = this.refined.locate(hit.x, hit.y, hit.dx, hit.dy);
    if (!at || at.piece.collider?.handle !== hit.collider || this.shattered.get(hit.ball)?.has(at.shard)) return;
    if (this.shatterShard(at, hit.reach) === null) this.madeBy(hit.ball);
  }

  /** Notes the newest shattered object as made by `ball`. */
  private madeBy(ball: Ball): void {
    const made = this.refined.list[this.refined.list.length - 1];
    if (!made) return;
    const set = this.shattered.get(ball) ?? new Set<Shattered>();
    set.add(made);
    this.shattered.set(ball, set);
  }

  /** After any change of world time (`change`: what changed it): the page's logs, and physics. */
  afterTimeChange(change: TimeChange): void {
    const f = this.fracture;
    const geo = this.geometry;
    if (!f || !geo) return;
    const h = this.history;
    const p0 = this.probe.start();
    const events = f.drainEvents();
    this.probe.book('drainEvents()', p0);
    const t = f.time;
    if (events.length > 0 || this.activeTips() > 0) h.lastActivity = t;
    for (const ev of events) {
      if (ev.kind === 'edge_cracked') {
        h.crack(ev.edge, ev.time);
        continue;
      }
      if (ev.kind !== 'fragment_detached') continue;
      h.fragment({ time: ev.time, body: ev.body, cells: ev.cells, centroid: ev.centroid });
    }
    this.movePieces(change, events);
    const p1 = this.probe.start();
    // Copied into the array the page holds (a view of wasm memory lasts only until the
    // next call), not into a new one each frame.
    const owners = f.cellBodies();
    if (this.owner.length === owners.length) this.owner.set(owners);
    else this.owner = owners.slice();
    this.bodyIndexFresh = false;
    this.probe.book('cellBodies()', p1);
    h.takeSegments(f.crackSegments(), t);
    this.events.changed();
  }

  /** With gravity on, the fragments that broke off become pieces; a seek builds the physics again. */
  private movePieces(change: TimeChange, events: readonly KiretsuEvent[]): void {
    const physics = this.physics;
    if (!physics || !this.settings.gravity) return;
    const t0 = this.probe.start();
    if (change === 'seek') {
      this.refined.clear(null);
      physics.reset();
    } else {
      const before = physics.bodies.pieces.length;
      physics.update(events);
      if (this.settings.refineDebris) this.refineDebris(physics, events);
      physics.retireOffspring(before);
    }
    this.probe.book('physics: pieces', t0);
  }

  /** Each fragment that broke off waits for the debris rule (one near the strike becomes an object of its own, in its place). */
  private refineDebris(physics: Physics, events: readonly KiretsuEvent[]): void {
    const f = this.fracture;
    if (!f) return;
    for (const ev of events) {
      if (ev.kind !== 'fragment_detached') continue;
      const k = this.history.strikes[ev.strike], len = k ? Math.hypot(k.dx, k.dy) : 0;
      const blow = k && len > 0 ? { x: k.x, y: k.y, dx: k.dx / len, dy: k.dy / len } : { x: ev.centroid[0], y: ev.centroid[1], dx: 0, dy: -1 };
      const body = ev.body;
      this.refined.wait({ parent: f, body, strike: ev.strike, blow, piece: () => Scene.taken(physics, body) });
    }
  }

  /** The object's piece of body `body` as a refinement takes it, or null when there is none in play. */
  private static taken(physics: Physics, body: number): Taken | null {
    const p = physics.bodies.piece(body), from = p && !physics.retired(p) ? physics.bodies.motionOf(p) : null;
    return p && from ? { from, home: [p.cx, p.cy], retire: () => physics.retire(p) } : null;
  }

  /**
   * Shatters the object's piece `piece` (moving under physics) where a click landed on it
   * ((x, y) towards (dx, dy), object frame) into an object of its own in its place (see
   * `Refinements`), with the blow's `reach` (the settings' unless given). Returns why not
   * (then nothing changed), or null.
   */
  shatterPiece(piece: Piece, x: number, y: number, dx: number, dy: number, reach: number | null = this.settings.reach): string | null {
    const f = this.fracture, physics = this.physics, taken = physics ? Scene.taken(physics, piece.body) : null;
    if (!f || !physics || !taken) return 'that piece is gone';
    const refused = this.refined.shatter(physics, f, piece.body, taken, x, y, dx, dy, reach);
    if (refused === null) this.events.changed();
    return refused;
  }

  /** Shatters a shattered object's piece where a click landed on it; as `shatterPiece`. */
  shatterShard(at: ShardLanding, reach: number | null = this.settings.reach): string | null {
    const physics = this.physics;
    if (!physics) return 'that piece is gone';
    const refused = this.refined.shatterShard(physics, at, reach);
    if (refused === null) this.events.changed();
    return refused;
  }

  /** Refills the pieces physics moves (none without gravity), for a `w` × `h` canvas. */
  refreshAir(view: View | null, w: number, h: number): void {
    const physics = this.physics;
    if (!this.settings.gravity || !physics || !view) {
      this.air.clear();
      return;
    }
    this.air.refill(physics.bodies, view, w, h, this.retired);
    this.refined.refreshAir(view, w, h);
  }

  /** Whether a body is a fragment that physics moves (with gravity on). */
  falling(body: number): boolean {
    return this.settings.gravity && this.physics?.bodies.piece(body) !== undefined;
  }

  /** Whether playing should advance time: cracks moving, replays pending, or pieces or balls moving. */
  isActive(): boolean {
    const f = this.fracture;
    if (!f) return false;
    const t = f.time, h = this.history;
    if (t < h.maxTime - 1e-9) return true;
    if (h.strikes.some((k) => k.time > t)) return true;
    const quiet = 2.5 * this.settings.cell * h.maxFactor + 2 * f.stepSize;
    if (t - h.lastActivity < quiet) return true;
    return this.settings.gravity && (this.physics?.moving() ?? 0) + this.refined.waiting() > 0;
  }

  activeTips(): number {
    const f = this.fracture, m = this.tipMemo, strikes = this.history.strikes;
    if (!f) return 0;
    // (A strike in the past replaces the list, one now grows it.)
    if (m.fracture !== f || m.time !== f.time || m.strikes !== strikes || m.count !== strikes.length) {
      m.fracture = f;
      m.time = f.time;
      m.strikes = strikes;
      m.count = strikes.length;
      m.active = f.activeTipCount;
    }
    return m.active;
  }

  /** The cells of every body now, grouped by body. */
  bodies(): BodyIndex {
    const bodies = this.fracture?.bodyCount ?? 1;
    if (!this.bodyIndex) this.bodyIndex = new BodyIndex(this.owner, bodies);
    else if (!this.bodyIndexFresh) this.bodyIndex.update(this.owner, bodies);
    this.bodyIndexFresh = true;
    return this.bodyIndex;
  }
}
