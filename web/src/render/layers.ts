// Canvases the size of the stage, kept between frames: a `Layer` emptied when the view
// changes, a `Sheet` sized and reset by its owner.

import type { Rect } from '../view';
import type { Frame } from './frame';

/** A canvas the size of the stage, kept between frames. */
export abstract class Layer {
  protected readonly canvas = document.createElement('canvas');
  protected readonly ctx: CanvasRenderingContext2D;
  private key = '';

  constructor() {
    const ctx = this.canvas.getContext('2d');
    if (!ctx) throw new Error('no 2D context for a layer');
    this.ctx = ctx;
  }

  invalidate(): void {
    this.key = '';
  }

  /** Empties the layer when `extra` or the view changed; says whether it did. */
  protected fresh(fr: Frame, extra: string): boolean {
    const v = fr.view, st = v.stage;
    const key = `${st.w}x${st.h}:${v.scale}:${v.ox}:${v.oy}:${fr.geometry.id}:${extra}`;
    if (key === this.key) return false;
    if (this.canvas.width !== st.w || this.canvas.height !== st.h) {
      this.canvas.width = st.w;
      this.canvas.height = st.h;
    }
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, st.w, st.h);
    this.key = key;
    return true;
  }

  protected clear(): void {
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
  }

  protected world(fr: Frame): void {
    fr.view.apply(this.ctx, undefined, fr.view.stage.x, fr.view.stage.y);
  }

  draw(fr: Frame): void {
    fr.ctx.drawImage(this.canvas, fr.view.stage.x, fr.view.stage.y);
  }
}

/** A canvas the size of the stage. */
export class Sheet {
  readonly canvas = document.createElement('canvas');
  readonly ctx: CanvasRenderingContext2D;
  constructor(opaque: boolean) {
    const ctx = this.canvas.getContext('2d', { alpha: !opaque });
    if (!ctx) throw new Error('no 2D context for a layer');
    this.ctx = ctx;
  }
  /** Sizes, clears and resets the drawing state (so that repainting gives the same pixels). */
  size(st: Rect): void {
    if (this.canvas.width !== st.w || this.canvas.height !== st.h) {
      this.canvas.width = st.w;
      this.canvas.height = st.h;
    }
    this.ctx.reset();
  }
  world(fr: Frame): void {
    fr.view.apply(this.ctx, undefined, fr.view.stage.x, fr.view.stage.y);
  }
  draw(fr: Frame): void {
    fr.ctx.drawImage(this.canvas, fr.view.stage.x, fr.view.stage.y);
  }
}
