// The tiny-skia renderer: the engine's own picture, moved fragments and all, put into the
// canvas as ImageData.

import { M_ANGLE, M_BODY, M_COS, M_CX, M_CY, M_SIN, M_TX, M_TY, MOTION } from '../physics';
import type { Rect } from '../view';
import { fillAroundStage, stage } from './frame';
import type { Frame, Renderer } from './frame';

/**
 * The engine's own picture: `render(w, h, transforms)` with a row (body, dx, dy, angle)
 * per piece drawn moved or gone, so tiny-skia draws the moved pieces, the holes they
 * leave and the pieces' own cracks itself.
 */
export class SkiaRenderer implements Renderer {
  readonly name = 'tiny-skia';

  invalidate(): void {}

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
      const mo = fr.motion;
      for (let i = 0, k = 0; i < n; i++) {
        // The engine turns a piece about the centroid of its cells (the row's), then moves
        // it by an offset (the page's motion turns about the world origin: p′ = R·p + t, so
        // the offset is R·c + t − c).
        const m = MOTION * i, cx = mo[m + M_CX]!, cy = mo[m + M_CY]!;
        const co = mo[m + M_COS]!, si = mo[m + M_SIN]!;
        buf[k++] = mo[m + M_BODY]!;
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
}
