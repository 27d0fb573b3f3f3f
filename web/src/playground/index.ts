// The playground: one fracture object on a full-window canvas, the controls around it,
// and the frame loop (one `step()` of Δd per frame while something moves). Each part owns
// its state; `Playground` makes them and carries out what one part asks of another.
//
// - `scene`: the fracture object and what happens to it (and the physics that moves its
//   pieces); `history`: the page's logs of strikes, cracks and fragments; `in-flight`:
//   the pieces physics moves, this frame; `refined`: the pieces shattered into objects of
//   their own.
// - `screen`: the canvas, the stage rectangle and the view that fits the object into it.
// - `frame-loop`: stepping and drawing once per animation frame, and their timings.
// - `picture`: the renderers and the `Frame` each draws; `overlay`: what is drawn over it.
// - `controls`: the panel; `readout`: the readout strip and the timeline.
// - `sprite-picker`: the sprite controls and a dropped PNG; `sprite`: a sprite as the
//   object (its traced outline, its image); `sprites`: the samples, drawn at load.
// - `input`: the pointer and the keys; `strike`: a strike from the page (through a
//   piece's motion onto the piece); `drawing`: drawing an outline of one's own.
// - `messages`: the message line; `url`: the address that reproduces the scene; `png`:
//   the PNG export.
// - `probe`, `test-hook`: what the end-to-end test and the benchmark watch and drive.
// - `dom`: small helpers the parts share.

import type { RapierModule } from '../physics';
import { DEFAULTS, cloneSettings, fromQuery } from '../settings';
import type { Settings } from '../settings';
import type { Motion, Piece } from 'kiretsu/rapier';
import type { Geometry } from '../render';
import type { Pt } from '../shapes';
import type { Rect } from '../view';
import { Controls, directionOf } from './controls';
import { errorText } from './dom';
import type { ControlsHost } from './controls';
import { DrawingMode } from './drawing';
import type { DrawingHost } from './drawing';
import { FrameLoop } from './frame-loop';
import type { FrameWork } from './frame-loop';
import { Input } from './input';
import type { InputHost } from './input';
import { Messages } from './messages';
import { drawOverlay } from './overlay';
import type { BallMark, Ground } from './overlay';
import { Picture } from './picture';
import { exportPng } from './png';
import { Probe } from './probe';
import { Readout } from './readout';
import { Scene } from './scene';
import { Screen } from './screen';
import { isSampleName, sampleSprite } from './sprite';
import type { Sprite } from './sprite';
import { SpritePicker } from './sprite-picker';
import type { SpriteHost } from './sprite-picker';
import { Striker } from './strike';
import { installTestHook } from './test-hook';
import type { HookTarget, PieceState, PlaygroundState } from './test-hook';
import { UrlSync } from './url';

/** A ball thrown by a drag flies at this many world units per second per world unit dragged. */
const THROW_PER_SECOND = 8;

/** Piece `p` of an object of `geo` moving with `now` (null once gone), as the test hook reports it; `depth`: its object's. */
function pieceState(p: Piece, now: Motion | null, geo: Geometry, cells: Uint32Array, depth: number): PieceState {
  const t = { x: now?.x ?? NaN, y: now?.y ?? NaN }, a = now?.angle ?? 0;
  const c = Math.cos(a), s = Math.sin(a);
  const world = (x: number, y: number): [number, number] => [t.x + c * (x - p.cx) - s * (y - p.cy), t.y + s * (x - p.cx) + c * (y - p.cy)];
  let minY = Infinity, inside: [number, number] = [NaN, NaN], insideHome: [number, number] = [NaN, NaN];
  for (const cell of cells) {
    const a = geo.offsets[cell]!, b = geo.offsets[cell + 1]!;
    let mx = 0, my = 0;
    for (let k = a; k < b; k++) {
      const [, y] = world(geo.coords[2 * k]!, geo.coords[2 * k + 1]!);
      minY = Math.min(minY, y);
      mx += geo.coords[2 * k]! / (b - a);
      my += geo.coords[2 * k + 1]! / (b - a);
    }
    if (Number.isNaN(inside[0])) {
      inside = world(mx, my);
      insideHome = [mx, my];
    }
  }
  const r = p.rigid;
  return {
    body: p.body, cells: p.cells, x: t.x, y: t.y, home: [p.cx, p.cy], minY, inside, insideHome, debris: p.debris, gone: p.gone,
    resting: r !== null && !p.debris && r.isSleeping(), depth,
  };
}

/** The sprite a query string names (`sprite=`, and `texture=0` for the flat colours), or null. */
function spriteFromQuery(search: string, problems: string[]): { sprite: Sprite | null; textured: boolean } {
  const q = new URLSearchParams(search), name = q.get('sprite'), textured = q.get('texture') !== '0';
  if (name === null) return { sprite: null, textured };
  if (!isSampleName(name)) {
    problems.push(`unknown sprite "${name}" (glass, bricks or tablet; a dropped image cannot be in a URL)`);
    return { sprite: null, textured };
  }
  try {
    return { sprite: sampleSprite(name), textured };
  } catch (e) {
    problems.push(`sprite "${name}": ${errorText(e)}`);
    return { sprite: null, textured };
  }
}

export class Playground implements FrameWork, ControlsHost, InputHost, DrawingHost, SpriteHost, HookTarget {
  private readonly screen = new Screen();
  private readonly probe = new Probe();
  private readonly messages = new Messages(() => this.drawing.active);
  private readonly scene: Scene;
  private readonly loop: FrameLoop;
  private readonly picture = new Picture(this.probe);
  private readonly drawing: DrawingMode;
  private readonly input: Input;
  private readonly striker: Striker;
  private readonly controls: Controls;
  private readonly picker: SpritePicker;
  private readonly readout: Readout;
  private readonly url: UrlSync;

  /** `rapier`: Rapier's module, initialised. */
  constructor(rapier: RapierModule) {
    if (window.innerWidth < 760) document.body.classList.add('panel-closed');
    const parsed = fromQuery(location.search);
    this.scene = new Scene(parsed.settings, rapier, { changed: () => this.redraw(), report: (text) => this.messages.show(text) }, this.probe);
    this.loop = new FrameLoop(this, this.probe, parsed.settings.autoplay && parsed.settings.t === null);
    this.drawing = new DrawingMode(this.screen, this.messages, this);
    this.input = new Input(this.screen, this.drawing, this);
    this.url = new UrlSync(this.scene, () => this.loop.playing);
    this.striker = new Striker(this.scene, this.screen, this.messages, () => this.url.schedule());
    this.controls = new Controls(this.scene, this.messages, this.drawing, this);
    this.picker = new SpritePicker(this.scene, this.messages, this);
    this.readout = new Readout(this.scene, this.loop);

    this.controls.build();
    this.picker.build();
    this.resize();
    new ResizeObserver(() => this.resize()).observe(this.screen.canvas);
    window.addEventListener('resize', () => this.resize());

    const problems = [...parsed.problems];
    const linked = spriteFromQuery(location.search, problems);
    this.scene.textured = linked.textured;
    if (!this.rebuild(this.scene.settings, problems, linked.sprite)) {
      const fallback = cloneSettings(DEFAULTS);
      fallback.renderer = this.scene.settings.renderer;
      fallback.autoplay = this.scene.settings.autoplay;
      this.scene.settings = fallback;
      this.rebuild(fallback, problems, null);
    } else {
      this.scene.restoreStrikes(parsed.settings.strikes, parsed.settings.t, problems);
    }
    this.controls.sync();
    if (problems.length > 0) this.messages.show(problems.join(' · '));

    this.input.bind();
    installTestHook(this, this.probe);
    this.loop.start();
  }

  // ---------------------------------------------------------------- the object and time

  rebuild(s: Settings, problems?: string[], sprite: Sprite | null = this.scene.sprite): boolean {
    const problem = this.scene.build(s, sprite);
    if (problem !== null) {
      if (problems) problems.push(problem);
      else this.messages.show(problem);
      return false;
    }
    this.picture.newObject();
    this.updateView();
    this.scene.afterTimeChange('seek');
    this.url.schedule();
    this.picker.sync();
    return true;
  }

  useSprite(sprite: Sprite | null): boolean {
    return this.rebuild(this.scene.settings, undefined, sprite);
  }

  useOutline(outline: Pt[]): boolean {
    const s = cloneSettings(this.scene.settings);
    s.shape = 'custom';
    s.custom = outline;
    return this.rebuild(s, undefined, null);
  }

  reset(): void {
    this.rebuild(this.scene.settings);
    this.controls.sync();
  }

  isPlaying(): boolean {
    return this.loop.playing;
  }

  setPlaying(on: boolean): void {
    this.loop.playing = on;
    this.redraw();
    this.controls.syncPlayButton();
    this.url.schedule();
  }

  togglePlay(): void {
    this.setPlaying(!this.loop.playing);
  }

  stepForward(): void {
    this.setPlaying(false);
    this.loop.step();
  }

  stepBack(): void {
    this.setPlaying(false);
    const f = this.scene.fracture;
    if (f) this.seek(f.time - f.stepSize);
  }

  seek(time: number): void {
    if (this.scene.seek(time)) this.url.schedule();
  }

  strikeAt(px: number, py: number, dx: number, dy: number): void {
    this.striker.strikeAt(px, py, dx, dy);
  }

  clickDirection(): [number, number] {
    return directionOf(this.scene.settings.dir);
  }

  onObject(px: number, py: number): boolean {
    return this.striker.onObject(px, py);
  }

  canThrow(): boolean {
    return this.scene.settings.gravity && this.scene.physics !== null;
  }

  throwBall(px: number, py: number, dx: number, dy: number): void {
    const view = this.screen.view, physics = this.scene.physics;
    if (!view || !physics) return;
    const [x, y] = view.toWorld(px, py), k = THROW_PER_SECOND / view.scale;
    physics.throwBall(x, y, k * dx, -k * dy);
    // Time runs while the ball flies.
    if (!this.loop.playing) this.setPlaying(true);
    this.redraw();
  }

  // ---------------------------------------------------------------- the frame (FrameWork)

  isActive(): boolean {
    return this.scene.isActive();
  }

  step(): void {
    const strikes = this.scene.history.strikes.length;
    this.scene.step();
    // A paused link holds its time; a ball's strike is in the link.
    if (!this.loop.playing || this.scene.history.strikes.length !== strikes) this.url.schedule();
  }

  draw(): boolean {
    const view = this.screen.view;
    if (!view) return false;
    const drawn = this.picture.draw(this.scene, this.screen);
    if (!drawn) return false;
    const s = this.scene.settings;
    if (drawn.error !== null) {
      this.messages.show(drawn.error);
      if (s.renderer !== '2d') {
        s.renderer = '2d';
        this.controls.sync();
      }
    }
    const physics = this.scene.physics;
    drawOverlay(this.screen.ctx, view, this.screen.dpr, {
      ground: this.ground(),
      balls: s.gravity && physics ? [...physics.balls].map((b): BallMark => ({ ...b.rigid.translation(), r: b.radius })) : [],
      ballRadius: physics ? physics.bodies.size / 40 : 0,
      aim: this.input.aim(),
      draft: this.drawing.draft(),
    });
    // Canvas 2D records now and rasterises later; a one-pixel read makes it finish here,
    // so the measured time is the whole drawing (the test hook turns this on).
    if (this.probe.flushRaster) this.screen.ctx.getImageData(0, 0, 1, 1);
    this.readout.drawn();
    return true;
  }

  after(stamp: number): void {
    this.readout.tick(stamp);
  }

  activeTips(): number {
    return this.scene.activeTips();
  }

  /** Pieces and balls moving, and fragments waiting for the debris rule (with gravity on). */
  flying(): number {
    return this.scene.settings.gravity ? (this.scene.physics?.moving() ?? 0) + this.scene.refined.waiting() : 0;
  }

  /** The floor and walls with gravity on, the ground under an anchored object without. */
  ground(): Ground | null {
    const physics = this.scene.physics, s = this.scene.settings, b = this.scene.geometry?.bounds;
    if (s.gravity && physics) return { floor: physics.floor, left: physics.left, right: physics.right };
    if (s.anchor && b) return { floor: b[1]!, left: b[0]! - 0.03 * (b[2]! - b[0]!), right: b[2]! + 0.03 * (b[2]! - b[0]!) };
    return null;
  }

  time(): number {
    return this.scene.fracture?.time ?? 0;
  }

  redraw(): void {
    this.loop.dirty = true;
  }

  // ---------------------------------------------------------------- layout

  private resize(): void {
    if (this.screen.resize()) this.updateView();
  }

  private updateView(): void {
    const geometry = this.scene.geometry;
    if (!geometry) return;
    this.screen.fit(geometry.bounds);
    this.picture.invalidate();
    this.redraw();
  }

  panelToggled(): void {
    this.updateView();
  }

  // ---------------------------------------------------------------- link and export

  scheduleUrl(): void {
    this.url.schedule();
  }

  copyLink(): void {
    this.url.write();
    const url = location.href;
    const dropped = this.scene.sprite !== null && this.scene.sprite.sample === null;
    navigator.clipboard.writeText(url).then(
      () => this.messages.show(dropped ? 'Link copied, without the dropped image: an image cannot be in a URL.' : 'Link copied: it reproduces this scene.', 'info'),
      () => this.messages.show(`Copy this link: ${url}`, 'info', 0),
    );
  }

  exportPng(): void {
    const view = this.screen.view;
    if (!view) return;
    const name = `kiretsu-${this.scene.sprite?.sample ?? (this.scene.sprite ? 'sprite' : this.scene.settings.shape)}-t${Math.round(this.scene.fracture?.time ?? 0)}.png`;
    exportPng(this.screen.canvas, view.stage, name, () => this.messages.show('Could not make the PNG.'));
  }

  syncControls(): void {
    this.controls.sync();
  }

  // ---------------------------------------------------------------- the test hook (HookTarget)

  stepFrame(): void {
    this.loop.step();
    this.loop.draw();
    this.loop.sample(true, true, 0);
    this.readout.update();
  }

  seekFrame(time: number): void {
    this.seek(time);
    this.loop.draw();
    this.readout.update();
  }

  state(): PlaygroundState {
    const f = this.scene.fracture, h = this.scene.history, s = this.scene.settings, physics = this.scene.physics;
    const pieces = s.gravity && physics ? physics.pieces.filter((p) => !physics.retired(p)) : [];
    const shards = s.gravity ? this.scene.refined.counts() : { rigid: 0, resting: 0, debris: 0 };
    return {
      time: f?.time ?? 0,
      stepSize: f?.stepSize ?? 0,
      playing: this.loop.playing,
      active: this.scene.isActive(),
      cells: f?.cellCount ?? 0,
      bodies: f?.bodyCount ?? 0,
      fragments: Math.max(0, (f?.bodyCount ?? 1) - 1),
      tips: f?.tipCount ?? 0,
      activeTips: this.scene.activeTips(),
      strikes: h.strikes.length,
      maxTime: h.maxTime,
      renderer: s.renderer,
      model: s.model,
      flying: this.flying(),
      pieces: pieces.filter((p) => p.rigid !== null).length + shards.rigid,
      resting: pieces.filter((p) => p.rigid?.isSleeping()).length + shards.resting,
      debris: pieces.filter((p) => p.debris && !p.gone).length + shards.debris,
      balls: physics ? [...physics.balls].length : 0,
      message: this.messages.text,
      frames: this.loop.frames,
      sprite: this.scene.sprite ? (this.scene.sprite.sample ?? 'dropped') : null,
      textured: this.scene.texture() !== null,
      rings: this.scene.geometry?.outline.length ?? 0,
      refinements: this.scene.refined.made,
      deepest: this.scene.refined.deepest,
    };
  }

  pieces(): PieceState[] {
    const physics = this.scene.physics, geo = this.scene.geometry;
    if (!physics || !geo || !this.scene.settings.gravity) return [];
    const bodies = this.scene.bodies();
    const out = physics.pieces.filter((p) => !physics.retired(p)).map((p) => pieceState(p, physics.bodies.motionOf(p), geo, bodies.cells(p.body), 0));
    for (const sh of this.scene.refined.list) {
      for (const p of sh.bodies.pieces) if (!p.gone) out.push(pieceState(p, sh.bodies.motionOf(p), sh.geometry, sh.index.cells(p.body), sh.fracture.depth));
    }
    return out;
  }

  worldToClient(x: number, y: number): [number, number] {
    const view = this.screen.view;
    if (!view) return [0, 0];
    const [px, py] = view.toCanvas(x, y);
    return this.screen.canvasToClient(px, py);
  }

  stage(): Rect & { dpr: number } {
    return { ...(this.screen.view?.stage ?? { x: 0, y: 0, w: 0, h: 0 }), dpr: this.screen.dpr };
  }
}
