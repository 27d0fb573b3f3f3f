// The marks layer: what only grows as time runs forward — the object (flat green with its
// cell borders, or its image), its outline, whole cracks and each fragment (yellow at
// rest, or the hole it leaves when it falls; with an image, a darker rim along the broken
// edges instead of the yellow) — painted once into a sheet in the order the engine reported them. Seeking
// back repaints the sheet from the log in the same order, so a picture is the same
// however its time was reached.

import { stage } from './frame';
import type { Frame, Mark } from './frame';
import type { Geometry } from './geometry';
import { Sheet } from './layers';
import { COLORS, RIM_WIDTH } from './style';
import { paintImage } from './texture';

/** Marks painted into the layer together: whole buckets of this many, counted in log order. */
const BUCKET = 24;

/** A batch of marks as paths: cracks, fragment cells (holes: grown a little), their rims. */
interface Batch {
  cracks: Path2D | null;
  cells: Path2D | null;
  rim: Path2D | null;
}

const EMPTY: Batch = { cracks: null, cells: null, rim: null };

/**
 * Adds cell `c`'s polygon to `p` with each side pushed out by `grow(side)` (world units):
 * the polygon's corners move to where the pushed sides meet.
 */
function addGrown(geo: Geometry, p: Path2D, c: number, grow: (side: number) => number): void {
  const a = geo.offsets[c]!, b = geo.offsets[c + 1]!, n = b - a, xy = geo.coords;
  if (n < 3) return;
  let fx = 0, fy = 0;
  for (let i = 0; i < n; i++) {
    const k = a + i, kp = a + ((i + n - 1) % n), kn = a + ((i + 1) % n);
    const x = xy[2 * k]!, y = xy[2 * k + 1]!;
    // outward normals (cells are counter-clockwise, y up) of the sides before and after
    let ux = xy[2 * k + 1]! - xy[2 * kp + 1]!, uy = -(xy[2 * k]! - xy[2 * kp]!);
    let vx = xy[2 * kn + 1]! - y, vy = -(xy[2 * kn]! - x);
    const ul = Math.hypot(ux, uy) || 1, vl = Math.hypot(vx, vy) || 1;
    ux /= ul; uy /= ul; vx /= vl; vy /= vl;
    const du = grow(kp), dv = grow(k);
    const det = ux * vy - uy * vx;
    let X: number, Y: number;
    if (Math.abs(det) > 0.25) {
      X = x + (du * vy - dv * uy) / det;
      Y = y + (dv * ux - du * vx) / det;
    } else {
      X = x + du * ux + dv * vx;
      Y = y + du * uy + dv * vy;
    }
    if (i === 0) {
      p.moveTo(X, Y);
      fx = X;
      fy = Y;
    } else p.lineTo(X, Y);
  }
  // Only filled, so a line back to the start closes it as well (closePath grows with the path).
  p.lineTo(fx, fy);
}

/**
 * Builds the paths of marks `from..to` (in log order); `painted` says which cells are
 * fragments already and is updated. Painted in order — cells, rims, cracks — over what
 * is there:
 * - at rest, fragments are yellow and their rims (every side towards another cell:
 *   all cracked) are drawn as cracks, so that cracks a fill covered come back;
 * - with gravity, a fragment leaves a hole: its cells grown by a pixel on the sides it
 *   shares with earlier holes (so holes painted apart leave no seam, and earlier rims go)
 *   and on the outline (which goes with the material), not towards what remains, where
 *   its rim — the broken edge — is drawn as a crack. Cracks with holes on both sides
 *   went with the pieces: left out.
 */
function batch(fr: Frame, marks: readonly Mark[], from: number, to: number, painted: Uint8Array): Batch {
  const geo = fr.geometry, g = fr.cracks.segs;
  const fresh: number[] = [];
  const recordOf = new Map<number, number>(); // fresh cell → its fragment record
  const cracks: number[] = [];
  for (let i = from; i < to; i++) {
    const m = marks[i]!;
    if (m.kind === 'crack') {
      cracks.push(m.index);
      continue;
    }
    const rec = fr.log[m.index]!;
    for (let k = 0; k < rec.cells.length; k++) {
      const c = rec.cells[k]!;
      if (painted[c]) continue;
      painted[c] = 1;
      fresh.push(c);
      recordOf.set(c, m.index);
    }
  }
  const out: Batch = { cracks: null, cells: null, rim: null };
  if (fresh.length > 0) {
    const sides = geo.sides(), xy = geo.coords, off = geo.offsets;
    out.cells = new Path2D();
    out.rim = new Path2D();
    if (fr.gravity) {
      const px = 1 / fr.view.scale;
      const seam = 1.0 * fr.dpr * px + 0.5 * fr.widths.crack * px, edge = 1.4 * fr.dpr * px + 0.5 * fr.widths.crack * px;
      const grow = (q: number): number => {
        const other = sides[q]!;
        return other < 0 ? edge : painted[other] ? seam : 0;
      };
      for (const c of fresh) addGrown(geo, out.cells, c, grow);
    } else {
      for (const c of fresh) geo.addCell(out.cells, c);
    }
    if (out.rim) {
      for (const c of fresh) {
        const a = off[c]!, b = off[c + 1]!;
        for (let q = a; q < b; q++) {
          const other = sides[q]!;
          // with gravity: sides on what remains; at rest: sides on any other body
          if (other < 0 || (fr.gravity ? painted[other] : recordOf.get(other) === recordOf.get(c))) continue;
          const n = q + 1 < b ? q + 1 : a;
          out.rim.moveTo(xy[2 * q]!, xy[2 * q + 1]!);
          out.rim.lineTo(xy[2 * n]!, xy[2 * n + 1]!);
        }
      }
    }
  }
  for (const k of cracks) {
    const x0 = g[4 * k]!, y0 = g[4 * k + 1]!, x1 = g[4 * k + 2]!, y1 = g[4 * k + 3]!;
    if (fr.gravity) {
      const beside = geo.cellsBeside(x0, y0, x1, y1);
      if (beside && beside[0] >= 0 && beside[1] >= 0 && painted[beside[0]] && painted[beside[1]]) continue;
    }
    out.cracks ??= new Path2D();
    out.cracks.moveTo(x0, y0);
    out.cracks.lineTo(x1, y1);
  }
  return out;
}

/**
 * Paints a batch: fragment cells (yellow with borders, or holes), rims, cracks. With an
 * image the fragments keep it, and the rims are shaded first, twice the rim's width: at
 * rest both pieces' rims; with gravity the holes, filled after, cover the half on their
 * side, leaving the rim of what remains.
 */
function paintBatch(ctx: CanvasRenderingContext2D, fr: Frame, b: Batch): void {
  const s = fr.view.scale;
  if (fr.texture && b.rim) {
    ctx.strokeStyle = COLORS.rim;
    ctx.lineWidth = (2 * RIM_WIDTH * fr.dpr) / s;
    ctx.lineCap = 'butt';
    ctx.stroke(b.rim);
  }
  // (At rest with an image, fragments keep it: their cells are not filled.)
  if (b.cells && (fr.gravity || !fr.texture)) {
    if (fr.gravity) {
      ctx.fillStyle = COLORS.background;
      ctx.fill(b.cells);
    } else {
      ctx.fillStyle = COLORS.fragment;
      ctx.fill(b.cells);
      ctx.strokeStyle = COLORS.border;
      ctx.lineWidth = (0.8 * fr.dpr) / s;
      ctx.lineJoin = 'round';
      ctx.stroke(b.cells);
    }
  }
  ctx.strokeStyle = COLORS.crack;
  ctx.lineWidth = fr.widths.crack / s;
  if (b.rim) {
    ctx.lineCap = 'butt'; // (square or round caps would poke out past the outline)
    ctx.stroke(b.rim);
  }
  if (b.cracks) {
    // Square caps close the joints like round ones at a third of the cost (software raster).
    ctx.lineCap = 'square';
    ctx.stroke(b.cracks);
  }
}

/**
 * The object with its whole cracks and fragments (yellow at rest, or with gravity the
 * holes they leave) on one sheet. Marks are painted into it in whole buckets of the log,
 * and the rest (the last frame or two) is drawn over it fresh each frame: so the picture
 * at time t is the same whether it grew frame by frame or was repainted after seeking
 * back, and a frame costs a few batched paths however many marks it adds.
 */
export class Marks {
  private readonly sheet: Sheet;
  private key = '';
  private painted = new Uint8Array(0);
  private upTo = 0;
  private overlay: Batch = EMPTY;

  constructor() {
    this.sheet = new Sheet(true);
  }

  invalidate(): void {
    this.key = '';
  }

  private reset(fr: Frame): void {
    const st = fr.view.stage;
    this.sheet.size(st);
    this.painted = new Uint8Array(fr.geometry.cellCount);
    this.upTo = 0;
    const ctx = this.sheet.ctx;
    ctx.fillStyle = COLORS.background;
    ctx.fillRect(0, 0, st.w, st.h);
    this.sheet.world(fr);
    const s = fr.view.scale;
    if (fr.texture) {
      // The image, and no cell borders: the pattern is not seen until it cracks.
      ctx.save();
      ctx.clip(fr.geometry.outlinePath2D(), 'evenodd');
      paintImage(ctx, fr.texture);
      ctx.restore();
    } else {
      ctx.fillStyle = COLORS.main;
      ctx.fill(fr.geometry.outlinePath2D(), 'evenodd');
      ctx.strokeStyle = COLORS.border;
      ctx.lineWidth = (0.8 * fr.dpr) / s;
      ctx.lineJoin = 'round';
      ctx.stroke(fr.geometry.bordersPath());
    }
    ctx.strokeStyle = COLORS.outline;
    ctx.lineWidth = (1.5 * fr.dpr) / s;
    ctx.stroke(fr.geometry.outlinePath2D());
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }

  update(fr: Frame): this {
    const marks = fr.marks;
    let n = 0;
    for (let lo = 0, hi = marks.length; lo < hi; ) {
      const mid = (lo + hi) >> 1;
      if (marks[mid]!.time < fr.time) lo = n = mid + 1;
      else hi = mid;
    }
    const v = fr.view, st = v.stage;
    const key = `${st.w}x${st.h}:${v.scale}:${v.ox}:${v.oy}:${fr.geometry.id}:${fr.logEpoch}:${fr.gravity ? 1 : 0}:${fr.widths.crack}:${fr.texture?.id ?? 0}`;
    if (key !== this.key || this.upTo > n) {
      this.reset(fr);
      this.key = key;
    }
    if (this.upTo + BUCKET <= n) {
      const ctx = this.sheet.ctx;
      this.sheet.world(fr);
      while (this.upTo + BUCKET <= n) {
        paintBatch(ctx, fr, batch(fr, marks, this.upTo, this.upTo + BUCKET, this.painted));
        this.upTo += BUCKET;
      }
      ctx.setTransform(1, 0, 0, 1, 0, 0);
    }
    stage(fr, 'marks: buckets', this.sheet.ctx);
    this.overlay = this.upTo < n ? batch(fr, marks, this.upTo, n, this.painted.slice()) : EMPTY;
    return this;
  }

  /** Draws the sheet, then the recent marks over it. */
  compose(fr: Frame): void {
    this.sheet.draw(fr);
    if (this.overlay === EMPTY) return;
    fr.view.apply(fr.ctx);
    paintBatch(fr.ctx, fr, this.overlay);
    fr.ctx.setTransform(1, 0, 0, 1, 0, 0);
  }
}
