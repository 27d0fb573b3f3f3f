// The playground: one fracture object on a full-window canvas, the controls around it,
// and the frame loop (one `step()` of Δd per frame while something moves).

import { Fracture } from 'kiretsu';
import type { FractureOptions } from 'kiretsu';
import { grown } from './arrays';
import { BODY, Flights, Gravity, M_BODY, M_COS, M_CX, M_CY, M_RADIUS, M_SIN, M_TX, M_TY, MOTION, ROW, rigidOfMotion } from './physics';
import type { Airborne, Flight } from './physics';
import { BodyIndex, Canvas2DRenderer, COLORS, Geometry, PiecePaths, SkiaRenderer, countBefore, widthsFor } from './render';
import type { CrackLog, FragmentRecord, Frame, Mark, Renderer } from './render';
import { DEFAULTS, PRESETS, SLOW_FACTORS, cloneSettings, fromQuery, toQuery } from './settings';
import type { ModelName, RendererName, Settings, StrikeRecord } from './settings';
import { SHAPES, bottomAnchors, counterClockwise, shapeOutline } from './shapes';
import type { Pt, ShapeName } from './shapes';
import { View, invertRigid } from './view';
import type { Rect } from './view';

/** The most cells the playground builds (the engine allows far more; a page should not). */
const MAX_PLAYGROUND_CELLS = 250_000;
/** Pointer travel (CSS px) that turns a click into an aimed drag. */
const DRAG_THRESHOLD = 6;
const PANEL_WIDTH = 300;
/** The readout's strip along the bottom edge (CSS px), kept free of the object. */
const READOUT_HEIGHT = 30;

export interface FrameSample {
  stepMs: number;
  renderMs: number;
  intervalMs: number;
  time: number;
  /** Crack tips still moving, and pieces in the air, when the frame was drawn. */
  activeTips: number;
  flying: number;
}

export interface PlaygroundState {
  time: number;
  stepSize: number;
  playing: boolean;
  active: boolean;
  cells: number;
  bodies: number;
  fragments: number;
  tips: number;
  activeTips: number;
  strikes: number;
  maxTime: number;
  renderer: RendererName;
  model: ModelName;
  flying: number;
  message: string | null;
  frames: number;
}

/** What the end-to-end test drives (and a console user may too). */
export interface TestHook {
  ready: true;
  pause(): void;
  play(): void;
  /** One step of Δd and a redraw, now, whatever the play state (logged as a frame sample). */
  stepFrame(): PlaygroundState;
  seek(time: number): PlaygroundState;
  state(): PlaygroundState;
  /** Client (CSS) coordinates of a world point, for clicks. */
  worldToClient(x: number, y: number): [number, number];
  /** The canvas rectangle holding the object, in canvas pixels. */
  stage(): Rect & { dpr: number };
  /** Frame samples since the last call. */
  samples(): FrameSample[];
  /** Whether each drawn frame waits for its rasterisation (so render ms is the full cost). */
  flushRaster(on: boolean): void;
  /** Starts timing each stage of each frame, or stops and returns ms per frame by stage. */
  profile(on: boolean): Record<string, number>;
  /** Calls `cb` after each drawn frame (returns an unsubscribe). */
  onFrame(cb: (s: PlaygroundState) => void): () => void;
}

declare global {
  interface Window {
    __kiretsu?: TestHook;
  }
}

function byId<T extends HTMLElement>(id: string, type: new () => T): T {
  const el = document.getElementById(id);
  if (!(el instanceof type)) throw new Error(`the page lacks #${id}`);
  return el;
}

function errorText(e: unknown): string {
  if (e instanceof Error) return e.message;
  return String(e);
}

function fmt(v: number, digits = 1): string {
  return Number.isFinite(v) ? v.toFixed(digits) : '–';
}

interface PointerPress {
  id: number;
  x0: number;
  y0: number;
  x: number;
  y: number;
  dragging: boolean;
}

export class Playground {
  private readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private readonly hitCtx: CanvasRenderingContext2D;
  private settings: Settings;
  private fracture: Fracture | null = null;
  private geometry: Geometry | null = null;
  private outline: Pt[] = [];
  private gravityModel: Gravity = new Gravity(1);
  private view: View | null = null;
  private width = 1;
  private height = 1;
  private dpr = 1;

  /** Fragments in the order they broke off, up to `maxTime`; replays do not repeat them. */
  private log: FragmentRecord[] = [];
  /** Body → when the fragment logged for it broke off (a body breaks off once in a history). */
  private readonly logged = new Map<number, number>();
  /** Cracked edges in the order they cracked, up to `maxTime`, and which edges they are. */
  private cracks: CrackLog = { times: [], segs: [] };
  private crackEdges = new Set<number>();
  private crackEdgeList: number[] = [];
  private crackFilled = 0;
  private marks: Mark[] = [];
  private front = new Float64Array(0);
  private logEpoch = 0;
  /** The body of every cell now. */
  private owner = new Uint32Array(0);
  private bodyIndex: BodyIndex | null = null;
  /** Whether `bodyIndex` is of the cells' bodies now (it is indexed again in place when not). */
  private bodyIndexFresh = false;
  private readonly flights = new Flights();
  /** The pieces in the air this frame (one array, refilled by `airborne()`), and their motion rows, then those of the pieces gone (see `Frame.motion`). */
  private readonly flying: Airborne[] = [];
  private motion = new Float64Array(0);
  private goneSlots = new Int32Array(0);
  /** Pieces that have left the canvas for good (drawn nowhere). */
  private readonly gone: Airborne[] = [];
  private rasterFlush = false;
  private profile: Record<string, number> | null = null;
  private profileFrames = 0;

  private strikes: StrikeRecord[] = [];
  private maxTime = 0;
  private lastActivity = -Infinity;
  private maxFactor = 1;
  private playing: boolean;
  private dirty = true;
  private frames = 0;

  /** The pieces' paths in the engine's frame (drawn by Canvas 2D, hit-tested by clicks). */
  private readonly paths = new PiecePaths();
  private readonly renderers: Record<RendererName, Renderer> = {
    '2d': new Canvas2DRenderer(this.paths),
    skia: new SkiaRenderer(),
  };

  private press: PointerPress | null = null;
  private drawing: Pt[] | null = null;
  private drawingHover: Pt | null = null;

  private lastStamp = 0;
  private fps = 0;
  private stepMs = 0;
  private renderMs = 0;
  private lastStepMs = 0;
  private readonly sampleLog: FrameSample[] = [];
  private readonly frameListeners = new Set<(s: PlaygroundState) => void>();
  private readoutAt = 0;
  private urlTimer = 0;
  private messageTimer = 0;
  private messageText: string | null = null;

  constructor() {
    this.canvas = byId('stage', HTMLCanvasElement);
    const ctx = this.canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('this browser has no 2D canvas');
    this.ctx = ctx;
    const hit = document.createElement('canvas').getContext('2d');
    if (!hit) throw new Error('this browser has no 2D canvas');
    this.hitCtx = hit;

    if (window.innerWidth < 760) document.body.classList.add('panel-closed');
    const parsed = fromQuery(location.search);
    this.settings = parsed.settings;
    this.playing = this.settings.autoplay && this.settings.t === null;
    this.buildControls();
    this.resize();
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    window.addEventListener('resize', () => this.resize());

    const problems = [...parsed.problems];
    if (!this.rebuild(this.settings, problems)) {
      const fallback = cloneSettings(DEFAULTS);
      fallback.renderer = this.settings.renderer;
      fallback.autoplay = this.settings.autoplay;
      this.settings = fallback;
      this.rebuild(fallback, problems);
    } else {
      this.restoreStrikes(parsed.settings.strikes, parsed.settings.t, problems);
    }
    this.syncControls();
    if (problems.length > 0) this.showMessage(problems.join(' · '));

    this.bindPointer();
    this.bindKeys();
    window.__kiretsu = this.hook();
    requestAnimationFrame((t) => this.frame(t));
  }

  // ---------------------------------------------------------------- building

  private outlineOf(s: Settings): Pt[] {
    return s.shape === 'custom' ? counterClockwise(s.custom) : shapeOutline(s.shape);
  }

  /** Makes a new fracture object for `s`; on failure reports it and keeps the old one. */
  private rebuild(s: Settings, problems?: string[]): boolean {
    const outline = this.outlineOf(s);
    const report = (text: string): false => {
      if (problems) problems.push(text);
      else this.showMessage(text);
      return false;
    };
    if (s.cell > 0 && Number.isFinite(s.cell)) {
      let area = 0;
      for (let i = 0; i < outline.length; i++) {
        const [x0, y0] = outline[i]!;
        const [x1, y1] = outline[(i + 1) % outline.length]!;
        area += (x0 * y1 - x1 * y0) / 2;
      }
      const estimate = Math.abs(area) / (0.55 * s.cell * s.cell);
      if (estimate > MAX_PLAYGROUND_CELLS) {
        return report(
          `cell size ${s.cell} would make about ${Math.round(estimate).toLocaleString('en')} cells; the playground allows ${MAX_PLAYGROUND_CELLS.toLocaleString('en')}`,
        );
      }
    }
    const options: FractureOptions = {
      cellSize: s.cell,
      seed: s.seed,
      alpha: s.alpha,
      beta: s.beta,
      gamma: s.gamma,
      model: s.model,
      step: s.dd * s.slow,
    };
    if (s.anchor) options.anchors = bottomAnchors(outline, s.cell);
    let f: Fracture;
    try {
      f = new Fracture(outline, options);
    } catch (e) {
      return report(errorText(e));
    }
    this.fracture?.free();
    this.fracture = f;
    this.outline = outline;
    const geometry = (this.geometry = new Geometry(f));
    // Its look-up tables are built after this task, not in a strike's first frame.
    window.setTimeout(() => {
      if (this.geometry === geometry) geometry.warm();
    }, 0);
    this.gravityModel = new Gravity(this.geometry.size);
    this.settings = cloneSettings(s);
    this.settings.strikes = [];
    this.settings.t = null;
    this.strikes = [];
    this.flights.clear();
    this.paths.clear();
    this.flying.length = 0;
    this.log = [];
    this.logged.clear();
    this.cracks = { times: [], segs: [] };
    this.crackEdges = new Set();
    this.crackEdgeList = [];
    this.crackFilled = 0;
    this.marks = [];
    this.front = new Float64Array(0);
    this.logEpoch++;
    this.owner = f.cellBodies().slice();
    this.maxTime = 0;
    this.lastActivity = -Infinity;
    this.maxFactor = Math.max(s.alpha, s.beta, s.gamma);
    for (const r of Object.values(this.renderers)) r.invalidate();
    this.updateView();
    this.afterTimeChange();
    this.scheduleUrl();
    return true;
  }

  /** Replays the strikes of a link, stepping frame by frame so fragments fly as they did. */
  private restoreStrikes(list: StrikeRecord[], t: number | null, problems: string[]): void {
    const f = this.fracture;
    if (!f || list.length === 0) {
      if (f && t !== null) this.fastForward(t);
      return;
    }
    for (const k of list) {
      this.fastForward(k.time);
      try {
        f.setMaterial(k.alpha, k.beta, k.gamma);
        f.strike(k.x, k.y, k.dx, k.dy, k.reach);
        this.strikes.push({ ...k, time: f.time });
        this.lastActivity = f.time;
      } catch (e) {
        problems.push(`strike at (${fmt(k.x)}, ${fmt(k.y)}): ${errorText(e)}`);
      }
    }
    this.fastForward(t ?? list[list.length - 1]!.time);
    this.afterTimeChange();
    try {
      f.setMaterial(this.settings.alpha, this.settings.beta, this.settings.gamma);
    } catch (e) {
      problems.push(errorText(e));
    }
    for (const k of this.strikes) this.maxFactor = Math.max(this.maxFactor, k.alpha, k.beta, k.gamma);
  }

  private fastForward(target: number): void {
    const f = this.fracture;
    if (!f) return;
    const eps = 1e-9 * Math.max(1, target);
    for (let n = 0; n < 20_000 && f.time + f.stepSize <= target + eps; n++) {
      f.step();
      this.afterTimeChange();
    }
    if (Math.abs(f.time - target) > eps) {
      try {
        f.seek(Math.max(0, target));
      } catch (e) {
        this.showMessage(errorText(e));
      }
      this.afterTimeChange();
    }
  }

  // ---------------------------------------------------------------- time

  /** After any change of world time: events, fragments, flights. */
  private afterTimeChange(): void {
    const f = this.fracture;
    const geo = this.geometry;
    if (!f || !geo) return;
    const p0 = this.profile ? performance.now() : 0;
    const events = f.drainEvents();
    if (this.profile) this.profile['drainEvents()'] = (this.profile['drainEvents()'] ?? 0) + performance.now() - p0;
    const t = f.time;
    if (events.length > 0 || this.activeTips() > 0) this.lastActivity = t;
    for (const ev of events) {
      if (ev.kind === 'edge_cracked') {
        if (!this.crackEdges.has(ev.edge)) {
          this.crackEdges.add(ev.edge);
          this.crackEdgeList.push(ev.edge);
          this.marks.push({ kind: 'crack', time: ev.time, index: this.cracks.times.length });
          this.cracks.times.push(ev.time);
        }
        continue;
      }
      if (ev.kind !== 'fragment_detached') continue;
      if (this.logged.get(ev.body) !== ev.time) {
        this.logged.set(ev.body, ev.time);
        this.marks.push({ kind: 'fragment', time: ev.time, index: this.log.length });
        this.log.push({ time: ev.time, body: ev.body, cells: ev.cells, centroid: ev.centroid });
      }
      if (this.flights.get(ev.body)?.birth !== ev.time) this.launch(ev.body, ev.cells, ev.time, ev.centroid);
      for (let i = 0; i < ev.cells.length; i++) this.owner[ev.cells[i]!] = ev.body;
    }
    const p1 = this.profile ? performance.now() : 0;
    // Copied into the array the page holds (a view of wasm memory lasts only until the
    // next call), not into a new one each frame.
    const owners = f.cellBodies();
    if (this.owner.length === owners.length) this.owner.set(owners);
    else this.owner = owners.slice();
    this.bodyIndexFresh = false;
    if (this.profile) this.profile['cellBodies()'] = (this.profile['cellBodies()'] ?? 0) + performance.now() - p1;
    // crackSegments(): the k-th whole segment is the k-th cracked edge (copy new ones for
    // the marks layer); after the whole ones come the partial ones, drawn every frame.
    const seg = f.crackSegments();
    const whole = Math.min(countBefore(this.cracks.times, t), seg.length >> 2);
    for (let k = this.crackFilled; k < whole; k++) this.cracks.segs.push(seg[4 * k]!, seg[4 * k + 1]!, seg[4 * k + 2]!, seg[4 * k + 3]!);
    this.crackFilled = Math.max(this.crackFilled, whole);
    this.front = seg.slice(4 * whole);
    this.maxTime = Math.max(this.maxTime, t);
    this.dirty = true;
  }

  /** A flight for a fragment that has just broken off: from rest, or carried on by the piece it left. */
  private launch(body: number, cells: Uint32Array, birth: number, centroid: [number, number]): void {
    const geo = this.geometry;
    if (!geo) return;
    const [cx, cy] = centroid;
    const radius = geo.radius(cells, cx, cy);
    const first = cells[0];
    const parentId = first !== undefined ? this.owner[first] : undefined;
    const parent = parentId !== undefined && parentId !== body ? this.flights.get(parentId) : undefined;
    const flight =
      parent && parent.birth < birth
        ? this.gravityModel.fromParent(parent, body, cells, birth, cx, cy, radius)
        : this.gravityModel.fromRest(body, cells, birth, cx, cy, radius, this.strikeBefore(birth));
    this.flights.set(body, flight);
  }

  /**
   * Refills `flying` with the pieces in the air now that are still on the canvas (the same
   * array: thousands of entries a frame). Those that have left it for good (below it and
   * falling, or off a side and moving away) go to `gone` with where they left: they are not
   * moved any more.
   */
  private airborne(): void {
    const out = this.flying;
    out.length = 0;
    this.gone.length = 0;
    const f = this.fracture, view = this.view;
    if (!this.settings.gravity || !f || !view || this.owner.length === 0) return;
    const t = f.time, g = this.gravityModel, bodies = this.bodies();
    const s = view.scale, w = this.width, h = this.height;
    const fl = this.flights, rows = fl.rows, goneAt = fl.goneAt, airs = fl.airs, n = fl.size;
    if (MOTION * n > this.motion.length) this.motion = new Float64Array(2 * MOTION * n);
    const motion = this.motion;
    const gone = this.goneSlots.length < n ? (this.goneSlots = new Int32Array(2 * n)) : this.goneSlots;
    let goneCount = 0;
    for (let i = 0; i < n; i++) {
      const o = ROW * i;
      if (!(rows[o]! < t)) continue; // not born yet
      if (t >= goneAt[i]!) {
        gone[goneCount++] = i;
        continue;
      }
      const body = rows[o + BODY]! | 0;
      if (bodies.count(body) === 0) continue; // all split off into pieces of its own
      const m = MOTION * out.length;
      g.motionOf(rows, o, t, motion, m);
      motion[m + M_BODY] = body;
      // Its centre on the canvas: where the motion takes its centre of mass.
      const co = motion[m + M_COS]!, si = motion[m + M_SIN]!, cx = motion[m + M_CX]!, cy = motion[m + M_CY]!;
      const px = view.ox + s * (co * cx - si * cy + motion[m + M_TX]!);
      const py = view.oy - s * (si * cx + co * cy + motion[m + M_TY]!);
      const r = motion[m + M_RADIUS]! * s + 4;
      const below = py - r > h, left = px + r < 0, right = px - r > w;
      if (below || left || right) {
        // Past the top of its arc below the canvas, or moving away beside it: it never comes back.
        const [vx, vy] = g.velocity(fl.at(i), t);
        if ((below && vy <= 0) || (left && vx <= 0) || (right && vx >= 0)) {
          fl.leave(i, t, motion, m);
          gone[goneCount++] = i;
        }
        continue;
      }
      // One entry per piece (its `rigid` is written from the row where it is read).
      out.push(airs[i]!);
    }
    // Then the pieces gone, in the same order, each where it left.
    if (MOTION * (out.length + goneCount) > motion.length) this.motion = grown(motion, 2 * MOTION * (out.length + goneCount));
    for (let k = 0; k < goneCount; k++) {
      const i = gone[k]!;
      this.motion.set(fl.goneRows.subarray(MOTION * i, MOTION * (i + 1)), MOTION * (out.length + k));
      this.gone.push(fl.goneAirs[i]!);
    }
  }

  private strikeBefore(time: number): StrikeRecord | null {
    let best: StrikeRecord | null = null;
    for (const k of this.strikes) if (k.time <= time) best = k;
    return best;
  }

  /** Whether playing should advance time: cracks moving, replays pending or pieces in the air. */
  private isActive(): boolean {
    const f = this.fracture;
    if (!f) return false;
    const t = f.time;
    if (t < this.maxTime - 1e-9) return true;
    if (this.strikes.some((k) => k.time > t)) return true;
    const quiet = 2.5 * this.settings.cell * this.maxFactor + 2 * f.stepSize;
    if (t - this.lastActivity < quiet) return true;
    return this.settings.gravity && this.flying.length > 0;
  }

  private stepOnce(): void {
    const f = this.fracture;
    if (!f) return;
    const t0 = performance.now();
    f.step();
    if (this.profile) this.profile['engine step()'] = (this.profile['engine step()'] ?? 0) + performance.now() - t0;
    this.afterTimeChange();
    if (this.profile) this.profile['step total'] = (this.profile['step total'] ?? 0) + performance.now() - t0;
    this.lastStepMs = performance.now() - t0;
    this.stepMs = this.stepMs === 0 ? this.lastStepMs : 0.9 * this.stepMs + 0.1 * this.lastStepMs;
    if (!this.playing) this.scheduleUrl(); // a paused link holds its time
  }

  private seek(time: number): void {
    const f = this.fracture;
    if (!f) return;
    try {
      f.seek(Math.max(0, time));
    } catch (e) {
      this.showMessage(errorText(e));
      return;
    }
    this.afterTimeChange();
    this.scheduleUrl();
  }

  setPlaying(on: boolean): void {
    this.playing = on;
    this.dirty = true;
    this.syncPlayButton();
    this.scheduleUrl();
  }

  private reset(): void {
    this.rebuild(this.settings);
    this.syncControls();
  }

  // ---------------------------------------------------------------- frame loop

  private frame(stamp: number): void {
    const interval = this.lastStamp > 0 ? stamp - this.lastStamp : 0;
    this.lastStamp = stamp;
    if (interval > 0) this.fps = this.fps === 0 ? 1000 / interval : 0.92 * this.fps + 0.08 * (1000 / interval);
    let stepped = false;
    if (this.playing && this.isActive()) {
      this.stepOnce();
      stepped = true;
    }
    let drawn = false;
    if (this.dirty) {
      this.draw();
      drawn = true;
    }
    if (stepped || drawn) this.logSample(stepped, drawn, interval);
    if (this.timelineStale && stamp - this.timelineAt >= 100) this.syncTimeline();
    if (stamp - this.readoutAt > 200) {
      this.readoutAt = stamp;
      this.updateReadout();
    }
    if (drawn && this.frameListeners.size > 0) {
      const s = this.state();
      for (const cb of this.frameListeners) cb(s);
    }
    requestAnimationFrame((t) => this.frame(t));
  }

  private lastRenderMs = 0;

  private logSample(stepped: boolean, drawn: boolean, intervalMs: number): void {
    this.sampleLog.push({
      stepMs: stepped ? this.lastStepMs : 0,
      renderMs: drawn ? this.lastRenderMs : 0,
      intervalMs,
      time: this.fracture?.time ?? 0,
      activeTips: this.activeTips(),
      flying: this.flying.length,
    });
    if (this.sampleLog.length > 2000) this.sampleLog.splice(0, 1000);
  }

  private draw(): void {
    const f = this.fracture, geo = this.geometry, view = this.view;
    if (!f || !geo || !view) return;
    const t0 = performance.now();
    this.airborne();
    if (this.profile) this.profile['page: airborne()'] = (this.profile['page: airborne()'] ?? 0) + performance.now() - t0;
    // Every frame from the same drawing state: what a frame shows depends on its time only.
    // That is the pristine state saved under it (nothing else saves one), not `reset()`:
    // both renderers paint every pixel, and clearing them first took ~0.8 ms a frame.
    this.ctx.restore();
    this.ctx.save();
    this.ctx.beginPath();
    const fr: Frame = {
      ctx: this.ctx,
      width: this.width,
      height: this.height,
      dpr: this.dpr,
      view,
      fracture: f,
      geometry: geo,
      log: this.log,
      cracks: this.cracks,
      marks: this.marks,
      front: this.front,
      logEpoch: this.logEpoch,
      owner: this.owner,
      bodies: this.bodies(),
      gravity: this.settings.gravity,
      flying: this.flying,
      gone: this.gone,
      motion: this.motion,
      time: f.time,
      widths: widthsFor((this.settings.cell * view.scale) / this.dpr, this.dpr),
      falling: (body) => {
        const fl = this.flights.get(body);
        return fl !== undefined && fl.birth < f.time;
      },
      ...(this.profile ? { profile: this.profile } : {}),
    };
    if (this.profile) this.profileFrames++;
    try {
      this.renderers[this.settings.renderer].draw(fr);
    } catch (e) {
      this.showMessage(`${this.renderers[this.settings.renderer].name}: ${errorText(e)}`);
      if (this.settings.renderer !== '2d') {
        this.settings.renderer = '2d';
        this.syncControls();
      }
    }
    this.drawOverlay(view);
    // Canvas 2D records now and rasterises later; a one-pixel read makes it finish here,
    // so the measured time is the whole drawing (the test turns this on).
    if (this.rasterFlush) this.ctx.getImageData(0, 0, 1, 1);
    // While playing the timeline follows at the readout's pace (writing a range input is
    // a style and layout change, ~0.5 ms a frame); otherwise at once.
    if (this.playing) this.timelineStale = true;
    else this.syncTimeline();
    this.dirty = false;
    this.frames++;
    this.lastRenderMs = performance.now() - t0;
    this.renderMs = this.renderMs === 0 ? this.lastRenderMs : 0.9 * this.renderMs + 0.1 * this.lastRenderMs;
  }

  private drawOverlay(view: View): void {
    const ctx = this.ctx, d = this.dpr;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (this.settings.anchor && this.geometry) {
      // The wall's foot: a hatched ground strip under the bottom edge.
      const b = this.geometry.bounds;
      const [x0, y] = view.toCanvas(b[0] ?? 0, b[1] ?? 0);
      const [x1] = view.toCanvas(b[2] ?? 0, b[1] ?? 0);
      const pad = 10 * d, hgt = 9 * d;
      ctx.fillStyle = 'rgba(60,60,60,0.18)';
      ctx.fillRect(x0 - pad, y + 1.5 * d, x1 - x0 + 2 * pad, hgt);
      ctx.strokeStyle = 'rgba(60,60,60,0.65)';
      ctx.lineWidth = 1.5 * d;
      ctx.beginPath();
      ctx.moveTo(x0 - pad, y + 1.5 * d);
      ctx.lineTo(x1 + pad, y + 1.5 * d);
      for (let x = x0 - pad; x < x1 + pad; x += 8 * d) {
        ctx.moveTo(x + 6 * d, y + 1.5 * d);
        ctx.lineTo(x, y + 1.5 * d + hgt);
      }
      ctx.stroke();
    }
    const p = this.press;
    if (p && p.dragging) {
      const dx = p.x - p.x0, dy = p.y - p.y0, len = Math.hypot(dx, dy);
      if (len > 0) {
        const ux = dx / len, uy = dy / len, head = Math.min(18 * d, len * 0.5);
        ctx.strokeStyle = COLORS.arrow;
        ctx.fillStyle = COLORS.arrow;
        ctx.lineWidth = 3 * d;
        ctx.lineCap = 'round';
        ctx.beginPath();
        ctx.moveTo(p.x0, p.y0);
        ctx.lineTo(p.x - ux * head * 0.8, p.y - uy * head * 0.8);
        ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(p.x, p.y);
        ctx.lineTo(p.x - ux * head - uy * head * 0.5, p.y - uy * head + ux * head * 0.5);
        ctx.lineTo(p.x - ux * head + uy * head * 0.5, p.y - uy * head - ux * head * 0.5);
        ctx.closePath();
        ctx.fill();
        ctx.beginPath();
        ctx.arc(p.x0, p.y0, 4 * d, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    if (this.drawing) {
      const st = view.stage;
      ctx.fillStyle = 'rgba(246,244,238,0.72)';
      ctx.fillRect(st.x, st.y, st.w, st.h);
      const pts = this.drawing.map(([x, y]) => view.toCanvas(x, y));
      if (this.drawingHover) pts.push(view.toCanvas(this.drawingHover[0], this.drawingHover[1]));
      ctx.strokeStyle = COLORS.arrow;
      ctx.fillStyle = COLORS.arrow;
      ctx.lineWidth = 2 * d;
      ctx.setLineDash([6 * d, 4 * d]);
      ctx.beginPath();
      pts.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(x, y) : ctx.lineTo(x, y)));
      ctx.stroke();
      if (pts.length >= 3) {
        // how it will close
        ctx.globalAlpha = 0.35;
        ctx.beginPath();
        ctx.moveTo(...pts[pts.length - 1]!);
        ctx.lineTo(...pts[0]!);
        ctx.stroke();
        ctx.globalAlpha = 1;
      }
      ctx.setLineDash([]);
      for (const [x, y] of pts.slice(0, this.drawing.length)) {
        ctx.beginPath();
        ctx.arc(x, y, 4 * d, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }

  // ---------------------------------------------------------------- layout

  private stageRect(): Rect {
    const panelOpen = !document.body.classList.contains('panel-closed');
    const wide = window.innerWidth >= 760;
    const cut = panelOpen && wide ? Math.round(PANEL_WIDTH * this.dpr) : 0;
    const strip = Math.round(READOUT_HEIGHT * this.dpr);
    return { x: 0, y: 0, w: Math.max(1, this.width - cut), h: Math.max(1, this.height - strip) };
  }

  private resize(): void {
    const dpr = window.devicePixelRatio || 1;
    const rect = this.canvas.getBoundingClientRect();
    const w = Math.max(1, Math.round(rect.width * dpr));
    const h = Math.max(1, Math.round(rect.height * dpr));
    if (w === this.width && h === this.height && dpr === this.dpr && this.view) return;
    this.dpr = dpr;
    this.width = w;
    this.height = h;
    this.canvas.width = w;
    this.canvas.height = h;
    this.updateView();
  }

  private updateView(): void {
    if (!this.geometry) return;
    // Whether a piece has left the canvas depends on the canvas.
    this.flights.forgetLeaving();
    this.view = new View(this.geometry.bounds, this.stageRect());
    for (const r of Object.values(this.renderers)) r.invalidate();
    this.dirty = true;
  }

  private clientToCanvas(cx: number, cy: number): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    return [(cx - r.left) * this.dpr, (cy - r.top) * this.dpr];
  }

  // ---------------------------------------------------------------- strikes

  private directionVector(): [number, number] {
    const a = (this.settings.dir * Math.PI) / 180;
    return [Math.cos(a), Math.sin(a)];
  }

  /** Strikes at canvas pixel (px, py) with world direction (dx, dy). */
  private strikeAt(px: number, py: number, dx: number, dy: number): void {
    const f = this.fracture, view = this.view;
    if (!f || !view) return;
    let [x, y] = view.toWorld(px, py);
    // A piece in the air is struck where it is drawn: back into the engine's frame.
    if (this.settings.gravity && this.flying.length > 0) {
      let hit: Airborne | null = null;
      for (let i = this.flying.length - 1; i >= 0 && !hit; i--) {
        const a = this.flying[i]!;
        const [bx, by] = invertRigid(rigidOfMotion(this.motion, MOTION * i, a.rigid), x, y);
        if (this.hitCtx.isPointInPath(this.flightPath(a.flight), bx, by)) hit = a;
      }
      if (hit) {
        [x, y] = invertRigid(hit.rigid, x, y);
        const c = hit.rigid.cos, s = hit.rigid.sin;
        [dx, dy] = [c * dx + s * dy, -s * dx + c * dy];
      } else if (this.flying.some((a) => this.hitCtx.isPointInPath(this.flightPath(a.flight), x, y))) {
        this.showMessage('Nothing there any more: that piece has fallen away.');
        return;
      }
    }
    const t = f.time;
    const branching = t < this.maxTime - 1e-9 || this.strikes.some((k) => k.time > t);
    const reach = this.settings.reach;
    try {
      f.setMaterial(this.settings.alpha, this.settings.beta, this.settings.gamma);
      f.strike(x, y, dx, dy, reach);
    } catch (e) {
      const text = errorText(e);
      this.showMessage(text.includes('outside the object') ? 'Missed: click on the object to strike it.' : text, 'info', 2500);
      return;
    }
    if (branching) {
      // A new branch of history: later strikes, fragments and flights are gone.
      this.strikes = this.strikes.filter((k) => k.time <= t);
      this.flights.dropFrom(t);
      const keep = this.log.filter((r) => r.time < t);
      const n = countBefore(this.cracks.times, t);
      if (keep.length !== this.log.length || n !== this.cracks.times.length) {
        this.log = keep;
        this.logged.clear();
        for (const r of keep) this.logged.set(r.body, r.time);
        this.cracks = { times: this.cracks.times.slice(0, n), segs: this.cracks.segs.slice(0, 4 * n) };
        this.crackFilled = Math.min(this.crackFilled, n);
        this.crackEdgeList = this.crackEdgeList.slice(0, n);
        this.crackEdges = new Set(this.crackEdgeList);
        this.marks = this.marks.filter((m) => m.time < t);
        this.logEpoch++;
      }
      this.maxTime = t;
    }
    // As given to the engine, so that a link replays it exactly (the engine normalises).
    const { alpha, beta, gamma } = this.settings;
    this.strikes.push({ x, y, dx, dy, reach, time: t, alpha, beta, gamma });
    this.lastActivity = t;
    this.maxFactor = Math.max(this.maxFactor, this.settings.alpha, this.settings.beta, this.settings.gamma);
    this.afterTimeChange();
    this.hideMessage();
    this.scheduleUrl();
  }

  /** The cells of every body now, grouped by body. */
  private bodies(): BodyIndex {
    const bodies = this.fracture?.bodyCount ?? 1;
    if (!this.bodyIndex) this.bodyIndex = new BodyIndex(this.owner, bodies);
    else if (!this.bodyIndexFresh) this.bodyIndex.update(this.owner, bodies);
    this.bodyIndexFresh = true;
    return this.bodyIndex;
  }

  /** A flight's body as a path in the engine's frame (for hit tests). */
  private flightPath(f: Flight): Path2D {
    return this.geometry ? this.paths.cells(this.geometry, f, this.bodies().cells(f.body)) : new Path2D();
  }

  private bindPointer(): void {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      const [x, y] = this.clientToCanvas(e.clientX, e.clientY);
      if (this.drawing) {
        this.addDrawingPoint(x, y);
        return;
      }
      c.setPointerCapture(e.pointerId);
      this.press = { id: e.pointerId, x0: x, y0: y, x, y, dragging: false };
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      const [x, y] = this.clientToCanvas(e.clientX, e.clientY);
      if (this.drawing && this.view) {
        this.drawingHover = this.view.toWorld(x, y);
        this.dirty = true;
      }
      const p = this.press;
      if (!p || p.id !== e.pointerId) return;
      p.x = x;
      p.y = y;
      if (!p.dragging && Math.hypot(x - p.x0, y - p.y0) > DRAG_THRESHOLD * this.dpr) p.dragging = true;
      if (p.dragging) this.dirty = true;
    });
    c.addEventListener('pointerup', (e) => {
      const p = this.press;
      if (!p || p.id !== e.pointerId) return;
      this.press = null;
      if (p.dragging) {
        // Screen y points down, world y up.
        this.strikeAt(p.x0, p.y0, p.x - p.x0, -(p.y - p.y0));
      } else {
        const [dx, dy] = this.directionVector();
        this.strikeAt(p.x0, p.y0, dx, dy);
      }
      this.dirty = true;
    });
    c.addEventListener('pointercancel', () => {
      this.press = null;
      this.dirty = true;
    });
    c.addEventListener('dblclick', (e) => {
      if (this.drawing) {
        e.preventDefault();
        this.finishDrawing();
      }
    });
  }

  // ---------------------------------------------------------------- drawing an outline

  private startDrawing(): void {
    this.drawing = [];
    this.drawingHover = null;
    this.setPlaying(false);
    document.body.classList.add('drawing');
    this.button('draw').textContent = 'Finish outline';
    this.showMessage('Draw an outline: click to add corners; click the first corner, double-click or press Enter to finish; Esc cancels.', 'info', 0);
    this.dirty = true;
  }

  private addDrawingPoint(px: number, py: number): void {
    if (!this.drawing || !this.view) return;
    const p = this.view.toWorld(px, py);
    const first = this.drawing[0];
    if (first && this.drawing.length >= 3) {
      const [fx, fy] = this.view.toCanvas(first[0], first[1]);
      if (Math.hypot(fx - px, fy - py) < 10 * this.dpr) {
        this.finishDrawing();
        return;
      }
    }
    const last = this.drawing[this.drawing.length - 1];
    if (last && Math.hypot(last[0] - p[0], last[1] - p[1]) * this.view.scale < 2 * this.dpr) return;
    this.drawing.push([Math.round(p[0] * 10) / 10, Math.round(p[1] * 10) / 10]);
    this.dirty = true;
  }

  private finishDrawing(): void {
    const pts = this.drawing;
    this.stopDrawing();
    if (!pts || pts.length < 3) {
      this.showMessage('An outline needs at least three corners.');
      return;
    }
    const s = cloneSettings(this.settings);
    s.shape = 'custom';
    s.custom = counterClockwise(pts);
    if (this.rebuild(s)) {
      this.hideMessage();
      this.setPlaying(true);
    }
    this.syncControls();
  }

  private stopDrawing(): void {
    this.drawing = null;
    this.drawingHover = null;
    document.body.classList.remove('drawing');
    this.button('draw').textContent = 'Draw outline';
    this.hideMessage();
    this.dirty = true;
  }

  // ---------------------------------------------------------------- keys

  private bindKeys(): void {
    window.addEventListener('keydown', (e) => {
      const target = e.target;
      if (target instanceof HTMLElement && target.closest('input[type=text], input[type=number], textarea, select')) return;
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      // The timeline keeps its arrow keys; a focused button or box does not get space.
      if (target instanceof HTMLInputElement && target.type === 'range' && e.key.startsWith('Arrow')) return;
      if (e.key === ' ' && target instanceof HTMLElement && target.closest('button, input')) e.preventDefault();
      if (this.drawing) {
        if (e.key === 'Enter') this.finishDrawing();
        else if (e.key === 'Escape') this.stopDrawing();
        return;
      }
      switch (e.key) {
        case ' ':
          e.preventDefault();
          this.setPlaying(!this.playing);
          break;
        case 's':
        case 'S':
        case 'ArrowRight':
          e.preventDefault();
          this.setPlaying(false);
          this.stepOnce();
          break;
        case 'ArrowLeft':
          e.preventDefault();
          this.setPlaying(false);
          if (this.fracture) this.seek(this.fracture.time - this.fracture.stepSize);
          break;
        case 'r':
        case 'R':
          this.reset();
          break;
        case 'Escape':
          this.press = null;
          this.dirty = true;
          break;
        default:
      }
    });
  }

  // ---------------------------------------------------------------- controls

  private input(id: string): HTMLInputElement {
    return byId(id, HTMLInputElement);
  }

  private select(id: string): HTMLSelectElement {
    return byId(id, HTMLSelectElement);
  }

  private button(id: string): HTMLButtonElement {
    return byId(id, HTMLButtonElement);
  }

  /** Marks a control bad (or good) and says why. */
  private verdict(el: HTMLElement, problem: string | null): void {
    if (problem === null) {
      el.removeAttribute('aria-invalid');
      el.title = '';
    } else {
      el.setAttribute('aria-invalid', 'true');
      el.title = problem;
      this.showMessage(problem);
    }
  }

  private readNumber(el: HTMLInputElement, what: string): number | null {
    const raw = el.value.trim();
    const v = Number(raw);
    if (raw === '' || !Number.isFinite(v)) {
      this.verdict(el, `${what}: "${el.value}" is not a number`);
      return null;
    }
    return v;
  }

  /** Rebuilds with one setting changed; the control shows the outcome. */
  private rebuildWith(el: HTMLElement, change: (s: Settings) => void): void {
    const s = cloneSettings(this.settings);
    change(s);
    const problems: string[] = [];
    if (this.rebuild(s, problems)) {
      this.verdict(el, null);
      this.hideMessage();
    } else {
      this.verdict(el, problems.join(' · ') || 'cannot build that object');
    }
    this.syncControls(el);
  }

  private buildControls(): void {
    const shape = this.select('shape');
    for (const s of SHAPES) shape.add(new Option(s.label, s.name));
    const slow = this.select('slow');
    for (const k of SLOW_FACTORS) slow.add(new Option(k === 1 ? 'off (1×)' : `${k}×`, String(k)));

    const presets = byId('presets', HTMLDivElement);
    for (const p of PRESETS) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `preset-${p.id}`;
      b.textContent = p.label;
      b.title = p.title;
      b.addEventListener('click', () => {
        const s = cloneSettings(this.settings);
        s.model = p.model;
        s.alpha = p.alpha;
        s.beta = p.beta;
        s.gamma = p.gamma;
        s.reach = p.reach;
        s.dir = -90;
        if (this.rebuild(s)) {
          this.hideMessage();
          for (const id of ['alpha', 'beta', 'gamma', 'reach']) this.verdict(this.input(id), null);
        }
        this.syncControls();
      });
      presets.append(b);
    }

    shape.addEventListener('change', () => {
      const name = shape.value as ShapeName;
      if (name === 'custom' && this.settings.custom.length < 3) {
        this.syncControls();
        this.startDrawing();
        return;
      }
      this.rebuildWith(shape, (s) => (s.shape = name));
    });
    this.button('draw').addEventListener('click', () => (this.drawing ? this.finishDrawing() : this.startDrawing()));
    this.select('model').addEventListener('change', (e) => {
      const el = e.currentTarget as HTMLSelectElement;
      this.rebuildWith(el, (s) => (s.model = el.value === 'nodes' ? 'nodes' : 'breakpoints'));
    });

    for (const [id, key, label] of [
      ['alpha', 'alpha', 'α'],
      ['beta', 'beta', 'β'],
      ['gamma', 'gamma', 'γ'],
    ] as const) {
      const el = this.input(id);
      el.addEventListener('change', () => {
        const v = this.readNumber(el, label);
        if (v === null || !this.fracture) return;
        const m = { alpha: this.settings.alpha, beta: this.settings.beta, gamma: this.settings.gamma };
        m[key] = v;
        try {
          this.fracture.setMaterial(m.alpha, m.beta, m.gamma);
        } catch (e) {
          this.verdict(el, errorText(e));
          return;
        }
        this.settings[key] = v;
        this.verdict(el, null);
        this.hideMessage();
        this.scheduleUrl();
      });
    }

    const dd = this.input('dd');
    dd.addEventListener('change', () => {
      const v = this.readNumber(dd, 'Δd');
      if (v === null) return;
      if (this.applyStep(v, this.settings.slow, dd)) this.settings.dd = v;
    });
    slow.addEventListener('change', () => {
      const v = Number(slow.value);
      if (this.applyStep(this.settings.dd, v, slow)) this.settings.slow = v;
    });

    const reach = this.input('reach');
    reach.addEventListener('change', () => {
      const raw = reach.value.trim();
      if (raw === '' || raw === '∞' || raw.toLowerCase() === 'inf') {
        this.settings.reach = null;
        this.verdict(reach, null);
        this.hideMessage();
      } else {
        const v = this.readNumber(reach, 'reach');
        if (v === null) return;
        if (!(v > 0)) {
          this.verdict(reach, `reach must be positive (or empty for unlimited), got ${v}`);
          return;
        }
        this.settings.reach = v;
        this.verdict(reach, null);
        this.hideMessage();
      }
      this.scheduleUrl();
    });

    const cell = this.input('cell');
    cell.addEventListener('change', () => {
      const v = this.readNumber(cell, 'cell size');
      if (v !== null) this.rebuildWith(cell, (s) => (s.cell = v));
    });
    const seed = this.input('seed');
    seed.addEventListener('change', () => {
      const v = this.readNumber(seed, 'seed');
      if (v !== null) this.rebuildWith(seed, (s) => (s.seed = v));
    });
    this.button('reseed').addEventListener('click', () => {
      const v = Math.floor(Math.random() * 100000);
      this.rebuildWith(seed, (s) => (s.seed = v));
    });
    const anchor = this.input('anchor');
    anchor.addEventListener('change', () => this.rebuildWith(anchor, (s) => (s.anchor = anchor.checked)));

    const dir = this.input('dir');
    dir.addEventListener('change', () => {
      const v = this.readNumber(dir, 'direction');
      if (v === null) return;
      this.settings.dir = v;
      this.verdict(dir, null);
      this.drawDial();
      this.scheduleUrl();
    });
    const dial = byId('dial', HTMLCanvasElement);
    const aim = (e: PointerEvent): void => {
      const r = dial.getBoundingClientRect();
      const x = e.clientX - r.left - r.width / 2, y = -(e.clientY - r.top - r.height / 2);
      if (Math.hypot(x, y) < 3) return;
      this.settings.dir = Math.round((Math.atan2(y, x) * 180) / Math.PI / 5) * 5;
      dir.value = String(this.settings.dir);
      this.verdict(dir, null);
      this.drawDial();
      this.scheduleUrl();
    };
    dial.addEventListener('pointerdown', (e) => {
      dial.setPointerCapture(e.pointerId);
      aim(e);
    });
    dial.addEventListener('pointermove', (e) => {
      if (dial.hasPointerCapture(e.pointerId)) aim(e);
    });

    const renderer = this.select('renderer');
    renderer.addEventListener('change', () => {
      this.settings.renderer = renderer.value === 'skia' ? 'skia' : '2d';
      this.dirty = true;
      this.scheduleUrl();
    });
    const gravity = this.input('gravity');
    gravity.addEventListener('change', () => {
      this.settings.gravity = gravity.checked;
      this.dirty = true;
      this.scheduleUrl();
    });

    this.button('play').addEventListener('click', () => this.setPlaying(!this.playing));
    this.button('step').addEventListener('click', () => {
      this.setPlaying(false);
      this.stepOnce();
    });
    this.button('back').addEventListener('click', () => {
      this.setPlaying(false);
      if (this.fracture) this.seek(this.fracture.time - this.fracture.stepSize);
    });
    this.button('reset').addEventListener('click', () => this.reset());
    const timeline = this.input('timeline');
    timeline.addEventListener('input', () => {
      if (this.playing) this.setPlaying(false);
      this.seek(Number(timeline.value));
    });
    this.button('png').addEventListener('click', () => this.exportPng());
    this.button('link').addEventListener('click', () => {
      this.writeUrl();
      const url = location.href;
      navigator.clipboard.writeText(url).then(
        () => this.showMessage('Link copied: it reproduces this scene.', 'info'),
        () => this.showMessage(`Copy this link: ${url}`, 'info', 0),
      );
    });
    this.button('panel-toggle').addEventListener('click', () => {
      document.body.classList.toggle('panel-closed');
      this.updateView();
    });
  }

  private applyStep(dd: number, slow: number, el: HTMLElement): boolean {
    const f = this.fracture;
    if (!f) return false;
    try {
      f.stepSize = dd * slow;
    } catch (e) {
      this.verdict(el, errorText(e));
      return false;
    }
    this.verdict(el, null);
    this.hideMessage();
    this.scheduleUrl();
    return true;
  }

  /** Puts the settings into the controls (all but `except`, which keeps what the user typed). */
  private syncControls(except?: HTMLElement): void {
    const s = this.settings;
    const set = (id: string, v: string): void => {
      const el = document.getElementById(id);
      if (el === except) return;
      if (el instanceof HTMLInputElement || el instanceof HTMLSelectElement) el.value = v;
    };
    set('shape', s.shape);
    set('model', s.model);
    set('alpha', String(s.alpha));
    set('beta', String(s.beta));
    set('gamma', String(s.gamma));
    set('dd', String(s.dd));
    set('slow', String(s.slow));
    set('reach', s.reach === null ? '' : String(s.reach));
    set('cell', String(s.cell));
    set('seed', String(s.seed));
    set('dir', String(s.dir));
    set('renderer', s.renderer);
    this.input('anchor').checked = s.anchor;
    this.input('gravity').checked = s.gravity;
    this.button('draw').textContent = this.drawing ? 'Finish outline' : 'Draw outline';
    this.syncPlayButton();
    this.drawDial();
    this.dirty = true;
  }

  private syncPlayButton(): void {
    const b = this.button('play');
    b.textContent = this.playing ? 'Pause' : 'Play';
    b.setAttribute('aria-pressed', this.playing ? 'true' : 'false');
  }

  private drawDial(): void {
    const dial = byId('dial', HTMLCanvasElement);
    const d = window.devicePixelRatio || 1;
    const size = 56;
    if (dial.width !== size * d) {
      dial.width = size * d;
      dial.height = size * d;
    }
    const ctx = dial.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(d, 0, 0, d, 0, 0);
    ctx.clearRect(0, 0, size, size);
    const c = size / 2, r = size / 2 - 4;
    ctx.strokeStyle = 'rgba(0,0,0,0.25)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(c, c, r, 0, 2 * Math.PI);
    ctx.stroke();
    const [dx, dy] = this.directionVector();
    const ex = c + dx * (r - 2), ey = c - dy * (r - 2);
    ctx.strokeStyle = COLORS.arrow;
    ctx.fillStyle = COLORS.arrow;
    ctx.lineWidth = 2.5;
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(c - dx * (r - 8), c + dy * (r - 8));
    ctx.lineTo(ex - dx * 6, ey + dy * 6);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(ex, ey);
    ctx.lineTo(ex - dx * 9 - dy * 5, ey + dy * 9 - dx * 5);
    ctx.lineTo(ex - dx * 9 + dy * 5, ey + dy * 9 + dx * 5);
    ctx.closePath();
    ctx.fill();
  }

  private updateReadout(): void {
    const f = this.fracture;
    if (!f) return;
    const fragments = Math.max(0, f.bodyCount - 1);
    const rows: [string, string][] = [
      ['cells', f.cellCount.toLocaleString('en')],
      ['active tips', String(this.activeTips())],
      ['fragments', String(fragments)],
      ['t', fmt(f.time, 1)],
      ['step', `${fmt(this.stepMs, 2)} ms`],
      ['render', `${fmt(this.renderMs, 2)} ms`],
      ['fps', fmt(this.fps, 0)],
    ];
    if (!this.playing) rows.push(['', 'paused (space plays)']);
    else if (!this.isActive() && this.strikes.length === 0) rows.push(['', 'click the object to strike']);
    const el = byId('readout', HTMLElement);
    el.replaceChildren(
      ...rows.map(([k, v]) => {
        const row = document.createElement('span');
        const a = document.createElement('span');
        a.textContent = k === '' ? '' : `${k} `;
        const b = document.createElement('b');
        b.textContent = v;
        row.append(a, b);
        return row;
      }),
    );
  }

  /** The timeline's label as last written (so a frame writes it only when it changes). */
  private timelineLabel = '';

  private timelineStale = false;
  private timelineAt = 0;

  private syncTimeline(): void {
    const f = this.fracture;
    this.timelineStale = false;
    this.timelineAt = performance.now();
    if (!f) return;
    const timeline = this.input('timeline');
    const max = Math.max(this.maxTime, f.time);
    const maxText = String(max), valueText = String(f.time), label = `${fmt(f.time, 1)} / ${fmt(max, 1)}`;
    if (timeline.max !== maxText) timeline.max = maxText;
    if (timeline.value !== valueText) timeline.value = valueText;
    if (this.timelineLabel !== label) byId('time-label', HTMLOutputElement).textContent = this.timelineLabel = label;
  }

  /** The crack tips still moving now (asked of the engine once per time and strike). */
  private tipMemo = { fracture: null as Fracture | null, time: NaN, strikes: null as StrikeRecord[] | null, count: -1, active: 0 };

  private activeTips(): number {
    const f = this.fracture, m = this.tipMemo;
    if (!f) return 0;
    // (A strike in the past replaces the list, one now grows it.)
    if (m.fracture !== f || m.time !== f.time || m.strikes !== this.strikes || m.count !== this.strikes.length) {
      m.fracture = f;
      m.time = f.time;
      m.strikes = this.strikes;
      m.count = this.strikes.length;
      m.active = f.activeTipCount;
    }
    return m.active;
  }

  // ---------------------------------------------------------------- messages, URL, export

  showMessage(text: string, kind: 'error' | 'info' = 'error', ms = 7000): void {
    const el = byId('message', HTMLDivElement);
    el.textContent = text;
    el.dataset['kind'] = kind;
    el.hidden = false;
    this.messageText = text;
    window.clearTimeout(this.messageTimer);
    if (ms > 0) this.messageTimer = window.setTimeout(() => this.hideMessage(), ms);
  }

  private hideMessage(): void {
    if (this.drawing) return;
    const el = byId('message', HTMLDivElement);
    el.hidden = true;
    this.messageText = null;
  }

  private scheduleUrl(): void {
    window.clearTimeout(this.urlTimer);
    this.urlTimer = window.setTimeout(() => this.writeUrl(), 250);
  }

  private writeUrl(): void {
    const s = cloneSettings(this.settings);
    s.strikes = this.strikes.map((k) => ({ ...k }));
    s.t = this.playing || !this.fracture || this.strikes.length === 0 ? null : this.fracture.time;
    s.autoplay = this.settings.autoplay;
    const q = toQuery(s);
    if (q !== location.search) history.replaceState(null, '', `${location.pathname}${q}${location.hash}`);
  }

  private exportPng(): void {
    const v = this.view;
    if (!v) return;
    const st = v.stage;
    const out = document.createElement('canvas');
    out.width = st.w;
    out.height = st.h;
    const ctx = out.getContext('2d');
    if (!ctx) return;
    ctx.drawImage(this.canvas, st.x, st.y, st.w, st.h, 0, 0, st.w, st.h);
    out.toBlob((blob) => {
      if (!blob) {
        this.showMessage('Could not make the PNG.');
        return;
      }
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = `kiretsu-${this.settings.shape}-t${Math.round(this.fracture?.time ?? 0)}.png`;
      a.click();
      window.setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    }, 'image/png');
  }

  // ---------------------------------------------------------------- test hook

  private state(): PlaygroundState {
    const f = this.fracture;
    return {
      time: f?.time ?? 0,
      stepSize: f?.stepSize ?? 0,
      playing: this.playing,
      active: this.isActive(),
      cells: f?.cellCount ?? 0,
      bodies: f?.bodyCount ?? 0,
      fragments: Math.max(0, (f?.bodyCount ?? 1) - 1),
      tips: f?.tipCount ?? 0,
      activeTips: this.activeTips(),
      strikes: this.strikes.length,
      maxTime: this.maxTime,
      renderer: this.settings.renderer,
      model: this.settings.model,
      flying: this.flying.length,
      message: this.messageText,
      frames: this.frames,
    };
  }

  private hook(): TestHook {
    return {
      ready: true,
      pause: () => this.setPlaying(false),
      play: () => this.setPlaying(true),
      stepFrame: () => {
        this.stepOnce();
        this.draw();
        this.logSample(true, true, 0);
        this.updateReadout();
        return this.state();
      },
      seek: (t) => {
        this.seek(t);
        this.draw();
        this.updateReadout();
        return this.state();
      },
      state: () => this.state(),
      worldToClient: (x, y) => {
        const v = this.view;
        const r = this.canvas.getBoundingClientRect();
        if (!v) return [0, 0];
        const [px, py] = v.toCanvas(x, y);
        return [r.left + px / this.dpr, r.top + py / this.dpr];
      },
      stage: () => ({ ...(this.view?.stage ?? { x: 0, y: 0, w: 0, h: 0 }), dpr: this.dpr }),
      samples: () => this.sampleLog.splice(0, this.sampleLog.length),
      flushRaster: (on) => {
        this.rasterFlush = on;
      },
      profile: (on) => {
        const out: Record<string, number> = {};
        if (this.profile && this.profileFrames > 0) {
          for (const [k, v] of Object.entries(this.profile)) out[k] = v / this.profileFrames;
          out['frames'] = this.profileFrames;
        }
        this.profile = on ? {} : null;
        this.profileFrames = 0;
        return out;
      },
      onFrame: (cb) => {
        this.frameListeners.add(cb);
        return () => this.frameListeners.delete(cb);
      },
    };
  }
}
