// The tiny-skia renderer: the engine's own picture, falling fragments and all, put into
// the canvas as ImageData.

import { grown } from '../arrays';
import { M_ANGLE, M_BIRTH, M_BODY, M_CELLS, M_COS, M_CX, M_CY, M_SIN, M_TX, M_TY, MOTION } from '../physics';
import type { Rect } from '../view';
import { fillAroundStage, stage } from './frame';
import type { Frame, Renderer } from './frame';

/**
 * The engine's own picture: `render(w, h, transforms)` with a row (body, dx, dy, angle)
 * per fragment in the air or gone, so tiny-skia draws the falling pieces, the holes they
 * leave and the pieces' own cracks itself.
 */
export class SkiaRenderer implements Renderer {
  readonly name = 'tiny-skia';
  /**
   * Per body, the point the engine turns it about (the centre of mass of the cells it has
   * now: x, y), and the flight's birth and the cell count it was worked out for.
   */
  private pivots = new Float64Array(0);
  private pivotFor = new Float64Array(0);

  invalidate(): void {
    this.pivotFor.fill(NaN);
  }

  draw(fr: Frame): void {
    const { ctx, view, fracture } = fr;
    const st: Rect = view.stage;
    // Around the stage (the picture covers the stage itself).
    fillAroundStage(fr);
    stage(fr, '');
    let rows: Float64Array | null = null;
    const n = fr.flying.length + fr.gone.length;
    if (fr.gravity && n > 0) {
      const buf = fracture.transformBuffer(n);
      const mo = fr.motion, bodies = fr.bodies;
      for (let i = 0, k = 0; i < n; i++) {
        // The engine turns a piece about the centre of mass of the cells it has now, then
        // moves it by an offset (the page's motion turns about the world origin:
        // p′ = R·p + t, so the offset is R·c + t − c).
        const m = MOTION * i, body = mo[m + M_BODY]! | 0, count = bodies.count(body);
        if (this.pivotFor[2 * body] !== mo[m + M_BIRTH] || this.pivotFor[2 * body + 1] !== count) this.pivot(fr, m, body, count);
        const cx = this.pivots[2 * body]!, cy = this.pivots[2 * body + 1]!;
        const co = mo[m + M_COS]!, si = mo[m + M_SIN]!;
        buf[k++] = body;
        buf[k++] = co * cx - si * cy + mo[m + M_TX]! - cx;
        buf[k++] = si * cx + co * cy + mo[m + M_TY]! - cy;
        buf[k++] = mo[m + M_ANGLE]!;
      }
      rows = buf;
    }
    stage(fr, 'transforms');
    const rgba = fracture.render(st.w, st.h, rows);
    stage(fr, 'render()');
    const buffer = rgba.buffer;
    if (!(buffer instanceof ArrayBuffer)) throw new Error('the picture is in shared memory, which ImageData cannot take');
    const data = new Uint8ClampedArray(buffer, rgba.byteOffset, rgba.length);
    ctx.putImageData(new ImageData(data, st.w, st.h), st.x, st.y);
    stage(fr, 'putImageData');
  }

  /** Works out `body`'s turning point for its `count` cells now (its motion row at `m`). */
  private pivot(fr: Frame, m: number, body: number, count: number): void {
    if (2 * body + 2 > this.pivots.length) {
      const size = Math.max(4 * body + 4, 512), known = this.pivotFor.length;
      this.pivots = grown(this.pivots, size);
      this.pivotFor = grown(this.pivotFor, size).fill(NaN, known);
    }
    const mo = fr.motion;
    const [cx, cy] = count === mo[m + M_CELLS] ? [mo[m + M_CX]!, mo[m + M_CY]!] : fr.geometry.centroid(fr.bodies.cells(body));
    this.pivots[2 * body] = cx;
    this.pivots[2 * body + 1] = cy;
    this.pivotFor[2 * body] = mo[m + M_BIRTH]!;
    this.pivotFor[2 * body + 1] = count;
  }
}

