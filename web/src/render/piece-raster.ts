// The hand rasteriser of the small pieces in the air and of the crack tips drawn with
// them: plain pixels, no canvas.

import { grown } from '../arrays';
import { M_ALPHA, M_BODY, M_COS, M_CX, M_CY, M_RADIUS, M_SIN, M_TX, M_TY, MOTION, rigidOfMotion } from '../physics';
import type { Airborne } from '../physics';
import type { View } from '../view';
import type { Frame } from './frame';
import type { Points } from './front';
import { Spans } from './spans';
import { cellColours } from './texture';

/** Tiles of the hand-rasterised layer that are cleared and uploaded as a unit (px). */
export const TILE = 32;
const YELLOW24 = 0x34ccf4; // RGB 244,204,52 as little-endian u32 (alpha in the top byte)
const DARK24 = 0x121418; // 24,20,18
const TIP24 = 0x2626d6; // COLORS.tip, RGB 214,38,38 as little-endian u32 (alpha in the top byte)

/** A box of pixels, x0..x1 by y0..y1 (empty: x1 < x0). */
export class Box {
  x0 = 0;
  y0 = 0;
  x1 = -1;
  y1 = -1;

  empty(): boolean {
    return this.x1 < this.x0 || this.y1 < this.y0;
  }

  clear(): void {
    this.x0 = this.y0 = 0x3fffffff;
    this.x1 = this.y1 = -1;
  }

  /** Grows it to hold x0..x1 by y0..y1. */
  add(x0: number, y0: number, x1: number, y1: number): void {
    if (x0 < this.x0) this.x0 = x0;
    if (y0 < this.y0) this.y0 = y0;
    if (x1 > this.x1) this.x1 = x1;
    if (y1 > this.y1) this.y1 = y1;
  }

  meets(b: Box): boolean {
    return this.x0 <= b.x1 && b.x0 <= this.x1 && this.y0 <= b.y1 && b.y0 <= this.y1;
  }
}

/**
 * The hand rasteriser of the small pieces: pixels of the stage, RGBA as little-endian
 * words, painted piece by piece and cleared tile by tile (apart from the layer they are put
 * into, it needs no canvas).
 */
export class PieceRaster {
  readonly width: number;
  readonly height: number;
  readonly pixels: Uint32Array;
  /** Tiles across and down; tiles (TILE px square) written this frame and the last one. */
  readonly tilesX: number;
  readonly tilesY: number;
  tilesNow: Uint8Array;
  tilesLast: Uint8Array;
  /** The boxes of the pieces' and of the tips' pixels written this frame. */
  readonly box = new Box();
  readonly tipBox = new Box();
  /** Scratch: a cell's points on the stage (x, y each). */
  private xs = new Float64Array(64);
  /** Scratch: a cell's rows of pixels. */
  private readonly spans = new Spans();
  /** Scratch: a rimmed piece of several cells, its pixels over its box and a one-pixel margin (all zero between pieces). */
  private mask = new Uint8Array(1024);
  /** Scratch: the same piece's runs of pixels (first, last index each). */
  private runs = new Int32Array(1024);

  constructor(pixels: Uint32Array, width: number, height: number) {
    if (pixels.length !== width * height) throw new Error(`${pixels.length} pixels for a ${width}×${height} raster`);
    this.pixels = pixels;
    this.width = width;
    this.height = height;
    this.tilesX = Math.ceil(width / TILE);
    this.tilesY = Math.ceil(height / TILE);
    this.tilesNow = new Uint8Array(this.tilesX * this.tilesY);
    this.tilesLast = new Uint8Array(this.tilesX * this.tilesY);
  }

  /**
   * Clears what the last frame wrote, tile by tile (each row of pixels across a run of
   * written tiles in one fill), and starts a frame: the last frame's tiles become
   * `tilesLast`, `tilesNow` is empty.
   */
  clear(): void {
    const px = this.pixels, w = this.width, h = this.height, tw = this.tilesX, written = this.tilesNow;
    for (let ty = 0; ty < this.tilesY; ty++) {
      for (let tx = 0; tx < tw; ) {
        if (!written[ty * tw + tx]) {
          tx++;
          continue;
        }
        let end = tx + 1;
        while (end < tw && written[ty * tw + end]) end++;
        const from = tx * TILE, to = Math.min(w, end * TILE);
        for (let row = ty * TILE, last = Math.min(h, row + TILE); row < last; row++) px.fill(0, row * w + from, row * w + to);
        tx = end;
      }
    }
    this.tilesNow = this.tilesLast;
    this.tilesLast = written;
    this.tilesNow.fill(0);
    this.box.clear();
    this.tipBox.clear();
  }

  /**
   * Paints crack tips: discs of radius `r` (canvas px) round `tips` (world units) in the
   * tip colour, anti-aliased (a pixel's coverage is how far its centre is inside the
   * disc's edge, up to a pixel), one over the other. Before the pieces, which cover them.
   */
  paintTips(view: View, tips: Points, r: number): void {
    const w = this.width, h = this.height, px = this.pixels, xy = tips.xy;
    const s = view.scale, dx = view.ox - view.stage.x, dy = view.oy - view.stage.y;
    for (let i = 0; i < tips.count; i++) {
      const X = dx + s * xy[2 * i]!, Y = dy - s * xy[2 * i + 1]!;
      const c0 = Math.max(0, Math.floor(X - r - 0.5)) | 0, c1 = Math.min(w - 1, Math.ceil(X + r + 0.5)) | 0;
      const r0 = Math.max(0, Math.floor(Y - r - 0.5)) | 0, r1 = Math.min(h - 1, Math.ceil(Y + r + 0.5)) | 0;
      if (c0 > c1 || r0 > r1) continue;
      for (let row = r0; row <= r1; row++) {
        for (let col = c0; col <= c1; col++) {
          const cover = r + 0.5 - Math.hypot(col + 0.5 - X, row + 0.5 - Y);
          if (!(cover > 0)) continue;
          // over what is there (another tip, or nothing): alpha a + b·(1 − a)
          const a = cover < 1 ? cover : 1, b = (px[row * w + col]! >>> 24) / 255;
          px[row * w + col] = ((Math.round(255 * (a + b * (1 - a))) << 24) | TIP24) >>> 0;
        }
      }
      this.written(this.tipBox, c0, r0, c1, r1);
    }
  }

  /**
   * Rasterises the pieces in `pieces` smaller than `limit` (radius, canvas px) and puts the
   * others into `large`. A pixel is a piece's if its centre is between the leftmost and
   * rightmost crossing of its row's centre line with the cell's sides.
   */
  paint(fr: Pick<Frame, 'view' | 'geometry' | 'bodies' | 'dpr' | 'motion' | 'texture'>, pieces: readonly Airborne[], limit: number, large: Airborne[]): void {
    PieceRaster.large(fr.motion, pieces, fr.view.scale, limit, large);
    this.small(fr, pieces.length, limit);
  }

  /**
   * The pieces not smaller than `limit` (radius · `scale`, canvas px), with their motion
   * written from their rows: apart from the rasteriser's loop, because the first large piece
   * often comes late (a shattering's last chunk), and V8 drops the code it optimised for a
   * loop when a branch it never took is taken — here that costs a small loop, not the
   * rasteriser.
   */
  private static large(mo: Float64Array, pieces: readonly Airborne[], scale: number, limit: number, large: Airborne[]): void {
    for (let p = 0; p < pieces.length; p++) {
      if (mo[MOTION * p + M_RADIUS]! * scale < limit) continue;
      const a = pieces[p]!;
      rigidOfMotion(mo, MOTION * p, a.rigid);
      large.push(a);
    }
  }

  /** Rasterises the first `count` pieces of the frame's motion rows smaller than `limit` (radius, canvas px). */
  private small(fr: Pick<Frame, 'view' | 'geometry' | 'bodies' | 'dpr' | 'motion' | 'texture'>, count: number, limit: number): void {
    const st = fr.view.stage, w = this.width, h = this.height;
    const px = this.pixels, v = fr.view;
    const coords = fr.geometry.coords, offsets = fr.geometry.offsets;
    const start = fr.bodies.start, list = fr.bodies.list;
    const mo = fr.motion, sc = v.scale, rimFrom = 5 * fr.dpr, sp = this.spans;
    // With an image, a piece takes the colour of the image under its first cell.
    const colours = fr.texture ? cellColours(fr.geometry, fr.texture) : null;
    for (let p = 0; p < count; p++) {
      // The piece's body, motion and flight constants from its row (the objects lie
      // scattered over the heap, their numbers boxed: reading them cost more than
      // rasterising the piece).
      const m = MOTION * p, body = mo[m + M_BODY]! | 0;
      const radius = mo[m + M_RADIUS]!, fcx = mo[m + M_CX]!, fcy = mo[m + M_CY]!;
      if (!(radius * sc < limit)) continue; // (a large piece: see `large`)
      const co = mo[m + M_COS]!, si = mo[m + M_SIN]!;
      // Its colours at its opacity (debris fades; the layer's pixels are not premultiplied).
      const from = start[body]!, to = start[body + 1]!;
      const opacity = Math.round(255 * mo[m + M_ALPHA]!) << 24;
      const fill = (opacity | (colours ? colours[list[from]!]! : YELLOW24)) >>> 0, dark = (opacity | DARK24) >>> 0;
      // world → stage pixels: (ox + s·x', oy − s·y') − stage origin
      const ax = sc * co, bx = -sc * si, cx = sc * mo[m + M_TX]! + v.ox - st.x;
      const ay = -sc * si, by = -sc * co, cy = -sc * mo[m + M_TY]! + v.oy - st.y;
      const reach = radius * sc + 1;
      // Wholly off the stage (its cells are all within `radius` of where it broke off's centre): nothing to write.
      const mx = ax * fcx + bx * fcy + cx, my = ay * fcx + by * fcy + cy;
      if (my - reach > h || my + reach < 0 || mx - reach > w || mx + reach < 0) continue;
      // A piece a few pixels wide is a speck of its colour; larger ones get a dark rim, worked out
      // from the spans of its rows if it is one cell, else in a mask of its box.
      const rimmed = radius * sc >= rimFrom, oneCell = to - from === 1, rimRows = rimmed && oneCell;
      const keepRuns = rimmed && !oneCell;
      // The piece's box (of the columns and rows its cells may write), and its runs if kept.
      let x0 = w, y0 = h, x1 = -1, y1 = -1, runCount = 0;
      for (let i = from; i < to; i++) {
        const c = list[i]!;
        const p0 = offsets[c]!, n = offsets[c + 1]! - p0;
        if (n < 3) continue;
        if (2 * n > this.xs.length) this.xs = new Float64Array(4 * n);
        const xs = this.xs;
        for (let k = 0; k < n; k++) {
          const x = coords[2 * (p0 + k)]!, y = coords[2 * (p0 + k) + 1]!;
          xs[2 * k] = ax * x + bx * y + cx;
          xs[2 * k + 1] = ay * x + by * y + cy;
        }
        if (!sp.of(xs, n, w, h)) continue;
        const rowFrom = sp.rowFrom, rows = sp.rowTo - rowFrom + 1, left = sp.left, right = sp.right;
        if (sp.colFrom < x0) x0 = sp.colFrom;
        if (sp.colTo > x1) x1 = sp.colTo;
        if (rowFrom < y0) y0 = rowFrom;
        if (sp.rowTo > y1) y1 = sp.rowTo;
        for (let at = 0, base = rowFrom * w; at < rows; at++, base += w) {
          const first = left[at]!, last = right[at]!;
          if (first > last) continue;
          if (rimRows) {
            // Inside the rim: not first or last in the row, and within the rows above and
            // below (a row off the stage or outside the cell has none).
            let lo = first + 1, hi = last - 1;
            if (at > 0 && at + 1 < rows) {
              lo = Math.max(lo, left[at - 1]!, left[at + 1]!);
              hi = Math.min(hi, right[at - 1]!, right[at + 1]!);
            } else hi = lo - 1;
            if (hi < lo) for (let col = base + first, end = base + last; col <= end; col++) px[col] = dark;
            else {
              for (let col = base + first, end = base + lo; col < end; col++) px[col] = dark;
              for (let col = base + lo, end = base + hi; col <= end; col++) px[col] = fill;
              for (let col = base + hi + 1, end = base + last; col <= end; col++) px[col] = dark;
            }
            continue;
          }
          for (let col = base + first, end = base + last; col <= end; col++) px[col] = fill;
          if (keepRuns) {
            if (runCount + 2 > this.runs.length) this.runs = grown(this.runs, 2 * this.runs.length);
            this.runs[runCount++] = base + first;
            this.runs[runCount++] = base + last;
          }
        }
      }
      if (x1 < x0 || y1 < y0) continue;
      if (keepRuns) this.rim(runCount, x0, y0, x1, y1, dark);
      this.written(this.box, x0, y0, x1, y1);
    }
  }

  /** Pixels x0..x1, y0..y1 were written this frame: grows `box` to hold them and marks their tiles. */
  private written(box: Box, x0: number, y0: number, x1: number, y1: number): void {
    box.add(x0, y0, x1, y1);
    const tiles = this.tilesNow, tw = this.tilesX;
    for (let ty = (y0 / TILE) | 0, ty1 = (y1 / TILE) | 0; ty <= ty1; ty++)
      for (let tx = (x0 / TILE) | 0, tx1 = (x1 / TILE) | 0; tx <= tx1; tx++) tiles[ty * tw + tx] = 1;
  }

  /**
   * Darkens the rim of the piece just written (runs `0..count`, inside the box x0..x1,
   * y0..y1): its pixels with a neighbour outside it or off the stage. Found in a mask of
   * the piece's own box, so the test stays in a few cache lines.
   */
  private rim(count: number, x0: number, y0: number, x1: number, y1: number, dark: number): void {
    const w = this.width, h = this.height, mw = x1 - x0 + 3, size = mw * (y1 - y0 + 3);
    if (size > this.mask.length) this.mask = new Uint8Array(2 * size);
    const mask = this.mask, runs = this.runs, px = this.pixels;
    // mask index of pixel index i: (row − y0 + 1)·mw + (col − x0 + 1)
    for (let k = 0; k < count; k += 2) {
      const from = runs[k]!, row = (from / w) | 0, m = (row - y0 + 1) * mw + (from - row * w - x0 + 1);
      mask.fill(1, m, m + runs[k + 1]! - from + 1);
    }
    for (let k = 0; k < count; k += 2) {
      const from = runs[k]!, to = runs[k + 1]!, row = (from / w) | 0, base = row * w;
      const m = (row - y0 + 1) * mw + (from - base - x0 + 1);
      const edgeRow = row === 0 || row === h - 1;
      for (let i = from, j = m; i <= to; i++, j++) {
        if (edgeRow || i === base || i === base + w - 1 || mask[j - 1] === 0 || mask[j + 1] === 0 || mask[j - mw] === 0 || mask[j + mw] === 0) px[i] = dark;
      }
    }
    mask.fill(0, 0, size);
  }
}
