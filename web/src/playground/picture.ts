// The picture of a frame: the scene's state now handed to the chosen renderer as one
// `Frame`, then the pieces of shattered pieces over it (each object's pieces as Canvas 2D
// draws pieces in the air, as paths: a shattered piece has few of them), whichever
// renderer drew the object.

import { Airborne2D, Canvas2DRenderer, PiecePaths, SkiaRenderer, widthsFor } from '../render';
import type { Frame, Renderer } from '../render';
import type { RendererName } from '../settings';
import { errorText } from './dom';
import type { Probe } from './probe';
import type { Shattered } from './refined';
import type { Scene } from './scene';
import type { Screen } from './screen';

/** A frame drawn: `error` says why its renderer failed, or is null. */
export interface Drawn {
  error: string | null;
}

export class Picture {
  /** The pieces' paths in the engine's frame (drawn by Canvas 2D, hit-tested by clicks). */
  readonly paths = new PiecePaths();
  private readonly renderers: Record<RendererName, Renderer> = {
    '2d': new Canvas2DRenderer(this.paths),
    skia: new SkiaRenderer(),
  };
  /** The shattered pieces' pieces, and each object's paths (gone with the object). */
  private readonly shards = new Airborne2D(new PiecePaths());
  private readonly shardPaths = new WeakMap<Shattered, PiecePaths>();

  constructor(private readonly probe: Probe) {}

  /** Forgets the renderers' cached pictures (the canvas was resized or the object rebuilt). */
  invalidate(): void {
    for (const r of Object.values(this.renderers)) r.invalidate();
  }

  /** Forgets everything drawn of the old object. */
  newObject(): void {
    this.paths.clear();
    this.invalidate();
  }

  /** Draws the scene now with its renderer; null if there is no object or view yet. */
  draw(scene: Scene, screen: Screen): Drawn | null {
    const f = scene.fracture, geo = scene.geometry, view = screen.view;
    if (!f || !geo || !view) return null;
    const probe = this.probe, t0 = probe.start();
    scene.refreshAir(view, screen.width, screen.height);
    probe.book('page: airborne()', t0);
    // Every frame from the same drawing state: what a frame shows depends on its time only.
    // That is the pristine state saved under it (nothing else saves one), not `reset()`:
    // both renderers paint every pixel, and clearing them first took ~0.8 ms a frame.
    const ctx = screen.ctx;
    ctx.restore();
    ctx.save();
    ctx.beginPath();
    const h = scene.history, air = scene.air, s = scene.settings;
    const fr: Frame = {
      ctx,
      width: screen.width,
      height: screen.height,
      dpr: screen.dpr,
      view,
      fracture: f,
      geometry: geo,
      log: h.log,
      cracks: h.cracks,
      marks: h.marks,
      front: h.front,
      logEpoch: h.logEpoch,
      owner: scene.owner,
      bodies: scene.bodies(),
      gravity: s.gravity,
      flying: air.flying,
      gone: air.gone,
      motion: air.motion,
      time: f.time,
      texture: scene.texture(),
      widths: widthsFor((s.cell * view.scale) / screen.dpr, screen.dpr),
      falling: (body) => scene.falling(body),
      ...(probe.profile ? { profile: probe.profile } : {}),
    };
    if (probe.profile) probe.profileFrames++;
    const renderer = this.renderers[s.renderer];
    try {
      renderer.draw(fr);
    } catch (e) {
      return { error: `${renderer.name}: ${errorText(e)}` };
    }
    const t1 = probe.start();
    if (s.gravity) this.drawShards(fr, scene);
    probe.book('page: shattered pieces', t1);
    return { error: null };
  }

  /** Each shattered piece's pieces, drawn moved over the frame `fr` of the object. */
  private drawShards(fr: Frame, scene: Scene): void {
    for (const sh of scene.refined.list) {
      if (sh.air.flying.length === 0) continue;
      let paths = this.shardPaths.get(sh);
      if (!paths) this.shardPaths.set(sh, (paths = new PiecePaths()));
      const own: Frame = {
        ...fr,
        fracture: sh.fracture,
        geometry: sh.geometry,
        owner: sh.owner,
        bodies: sh.index,
        flying: sh.air.flying,
        gone: sh.air.gone,
        motion: sh.air.motion,
        widths: widthsFor((sh.cellSize * fr.view.scale) / fr.dpr, fr.dpr),
      };
      this.shards.draw(own, null, paths, false);
    }
  }
}
