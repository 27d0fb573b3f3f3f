// The crack front: what changes every frame, the partial cracks (node to tip) and their
// tips.

import { grown } from '../arrays';
import type { Frame } from './frame';
import { COLORS } from './style';

/** Points (x, y each, world units), as many as `count`. */
export class Points {
  xy = new Float64Array(512);
  count = 0;

  push(x: number, y: number): void {
    if (2 * this.count + 2 > this.xy.length) {
      this.xy = grown(this.xy, 2 * this.xy.length);
    }
    this.xy[2 * this.count] = x;
    this.xy[2 * this.count + 1] = y;
    this.count++;
  }
}

/**
 * The parts that change every frame: partial cracks, node to tip, and the tips (each
 * partial crack ends at one). With gravity, those in pieces that have fallen away are
 * left out: they went with the piece. With `tipsOut` the tips are listed there (to be
 * drawn by hand with the small pieces) instead of filled as paths.
 */
export function drawFront(fr: Frame, falling: (body: number) => boolean, tipsOut: Points | null): void {
  const { ctx, view, geometry, owner } = fr;
  const s = view.scale;
  const seg = fr.front;
  if (tipsOut) tipsOut.count = 0;
  if (seg.length === 0) return;
  const cracks = new Path2D(), tips = tipsOut ? null : new Path2D();
  const r = fr.widths.tip / s;
  for (let i = 0; i + 3 < seg.length; i += 4) {
    const x0 = seg[i]!, y0 = seg[i + 1]!, x1 = seg[i + 2]!, y1 = seg[i + 3]!;
    if (fr.gravity) {
      // Which body: a cell beside the crack's edge (its cells share the uncracked edge, so
      // they are in one body), found from the node it starts at, else the one just beside
      // the crack's middle.
      let c = geometry.cellAlong(x0, y0, x1, y1);
      if (c < 0) {
        const dx = x1 - x0, dy = y1 - y0, len = Math.hypot(dx, dy) || 1, e = 1e-4 * geometry.size;
        c = geometry.cellAt((x0 + x1) / 2 - (dy / len) * e, (y0 + y1) / 2 + (dx / len) * e);
      }
      if (c >= 0 && falling(owner[c]!)) continue;
    }
    cracks.moveTo(x0, y0);
    cracks.lineTo(x1, y1);
    if (tips) {
      tips.moveTo(x1 + r, y1);
      tips.arc(x1, y1, r, 0, 2 * Math.PI);
    } else tipsOut?.push(x1, y1);
  }
  view.apply(ctx);
  ctx.strokeStyle = COLORS.crack;
  ctx.lineWidth = fr.widths.crack / s;
  ctx.lineCap = 'square';
  ctx.stroke(cracks);
  if (tips) {
    ctx.fillStyle = COLORS.tip;
    ctx.fill(tips);
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
}

