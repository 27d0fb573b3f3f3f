// What a renderer is given each frame (`Frame`), the logs it reads, and what both
// renderers do the same way: time their stages when profiling, paint around the stage.

import type { Fracture } from 'kiretsu';
import type { Airborne } from '../physics';
import type { View } from '../view';
import type { BodyIndex } from './body-index';
import type { Geometry } from './geometry';
import { COLORS } from './style';
import type { SpriteTexture } from './texture';
import type { Widths } from './style';

/** A `fragment_detached` event, as the page logs it. */
export interface FragmentRecord {
  time: number;
  body: number;
  cells: Uint32Array;
  centroid: [number, number];
}

/** Cracked edges in the order they cracked: their times and segments (x0,y0,x1,y1 each). */
export interface CrackLog {
  times: number[];
  segs: number[];
}

/** What the marks layer paints, in the order the engine reported it. */
export interface Mark {
  kind: 'crack' | 'fragment';
  time: number;
  /** Index into the crack log or the fragment log. */
  index: number;
}

export interface Frame {
  ctx: CanvasRenderingContext2D;
  width: number;
  height: number;
  dpr: number;
  view: View;
  fracture: Fracture;
  geometry: Geometry;
  /** Fragments in the order they broke off (a suffix may be later than `time`). */
  log: readonly FragmentRecord[];
  cracks: CrackLog;
  /** Cracks and fragments interleaved as the engine reported them. */
  marks: readonly Mark[];
  /** Changes whenever the logs are cut (a new branch of history) or the object rebuilt. */
  logEpoch: number;
  /** The partial cracks now (node to tip, x0,y0,x1,y1 each). */
  front: Float64Array;
  /** The body of every cell now (a copy). */
  owner: Uint32Array;
  /** The cells of every body now, grouped by body (`bodies.cells(b)`: body b's). */
  bodies: BodyIndex;
  /** Whether fragments fall (then they leave holes), else they rest in place, yellow. */
  gravity: boolean;
  /** The pieces drawn moved (in the air or at rest where they fell), on the canvas. */
  flying: readonly Airborne[];
  /** Pieces drawn nowhere: off the canvas, or gone (debris at the end of its life). */
  gone: readonly Airborne[];
  /**
   * A row of `MOTION` numbers (see `M_BODY` … in physics/motion.ts) for each entry of
   * `flying`, then of `gone`, in their order: the body, its motion, its centroid, reach
   * and opacity, read from here rather than off the objects (thousands a frame, scattered
   * over the heap).
   */
  motion: Float64Array;
  time: number;
  /**
   * The object's image, or null for the flat colours: with one, every piece is filled with
   * its part of the image, cell borders are left out and broken edges get a darker rim.
   */
  texture: SpriteTexture | null;
  widths: Widths;
  /** Whether a body is a fragment that physics moves (it is drawn where physics has it). */
  falling: (body: number) => boolean;
  /** When set, each stage of the drawing is finished (rasterised) and timed into it (ms). */
  profile?: Record<string, number>;
}

/** How many of the logged times are before `t` (the logs are in time order). */
export function countBefore(times: ArrayLike<number>, t: number): number {
  let lo = 0, hi = times.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (times[mid]! < t) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

export interface Renderer {
  readonly name: string;
  draw(fr: Frame): void;
  /** Forget cached pictures (the canvas was resized or the object rebuilt). */
  invalidate(): void;
}

let markAt = 0;
/** Ends a stage of the drawing when profiling: waits for its pixels, books its time. */
export function stage(fr: Frame, name: string, ctx: CanvasRenderingContext2D = fr.ctx): void {
  if (!fr.profile) return;
  ctx.getImageData(0, 0, 1, 1);
  const now = performance.now();
  if (name !== '') fr.profile[name] = (fr.profile[name] ?? 0) + now - markAt;
  markAt = now;
}

/**
 * Paints the background around the stage, in canvas pixels (the renderers cover the stage
 * itself with opaque pixels; filling the whole canvas first would paint it twice).
 */
export function fillAroundStage(fr: Frame): void {
  const ctx = fr.ctx, st = fr.view.stage, right = st.x + st.w, bottom = st.y + st.h;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = COLORS.background;
  if (st.y > 0) ctx.fillRect(0, 0, fr.width, st.y);
  if (bottom < fr.height) ctx.fillRect(0, bottom, fr.width, fr.height - bottom);
  if (st.x > 0) ctx.fillRect(0, st.y, st.x, st.h);
  if (right < fr.width) ctx.fillRect(right, st.y, fr.width - right, st.h);
}

