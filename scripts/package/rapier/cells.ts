// The object's cells as kiretsu/rapier keeps them: their polygons (static, copied out of
// wasm memory once), the body of every cell and which bodies are the main one (copied
// after each change), the cells grouped by body, and the point of a body nearest a
// given point — how a click or a contact just outside a piece lands on its surface.

import type { Fracture } from 'kiretsu';

/** A point of a body: inside cell `cell`, at distance `distance` from the point asked about (0 if inside). */
export interface BodyPoint {
  x: number;
  y: number;
  cell: number;
  distance: number;
}

export class Cells {
  readonly coords: Float64Array;
  readonly offsets: Uint32Array;
  readonly count: number;
  /** A typical cell's width: the square root of the mean cell area. */
  readonly size: number;
  /** The body of every cell (copied by `sync`, kept up to date by the caller in between). */
  owner: Uint32Array;
  /** The main body's id, as of the last `sync`. */
  main = 0;
  /** Per body (as of the last `sync`): its cells are `list[start[b]..start[b + 1]]`, built when first asked. */
  private start: Uint32Array | null = null;
  private list = new Uint32Array(0);

  constructor(f: Fracture) {
    this.coords = f.cellCoords().slice();
    this.offsets = f.cellOffsets().slice();
    this.count = f.cellCount;
    let area = 0;
    for (let c = 0; c < this.count; c++) area += this.area(c);
    this.size = Math.sqrt(area / Math.max(1, this.count));
    this.owner = new Uint32Array(this.count);
    this.sync(f);
  }

  /** Copies the body of every cell and the main body from `f` (each view is copied before the next call). */
  sync(f: Fracture): void {
    this.owner.set(f.cellBodies());
    const main = f.bodyMain();
    this.main = Math.max(0, main.indexOf(1));
    this.start = null;
  }

  /** The bodies of cells were changed in `owner`: the cells by body are found again when next asked. */
  changed(): void {
    this.start = null;
  }

  /** Body `b`'s cells, as of the last `sync` or `changed` (a view, valid until the next). */
  cellsOf(b: number): Uint32Array {
    if (!this.start) this.index();
    const start = this.start!;
    if (!(b + 1 < start.length)) return new Uint32Array(0);
    return this.list.subarray(start[b]!, start[b + 1]!);
  }

  /** How far `cells` reach from (cx, cy). */
  radius(cells: ArrayLike<number>, cx: number, cy: number): number {
    const xy = this.coords;
    let r2 = 0;
    for (let i = 0; i < cells.length; i++) {
      const c = cells[i]!;
      for (let k = this.offsets[c]!; k < this.offsets[c + 1]!; k++) {
        const dx = xy[2 * k]! - cx, dy = xy[2 * k + 1]! - cy;
        r2 = Math.max(r2, dx * dx + dy * dy);
      }
    }
    return Math.sqrt(r2);
  }

  /** Signed area of cell `c` (positive: its polygon is counter-clockwise). */
  area(c: number): number {
    const xy = this.coords, a = this.offsets[c]!, b = this.offsets[c + 1]!;
    let s = 0;
    for (let k = a, j = b - 1; k < b; j = k++) s += xy[2 * j]! * xy[2 * k + 1]! - xy[2 * k]! * xy[2 * j + 1]!;
    return s / 2;
  }

  /**
   * The point of body `b`'s cells nearest (x, y), object coordinates: (x, y) itself if it
   * is inside one, else the nearest boundary point moved a hair's breadth into its cell
   * (kiretsu's strikes take points inside the object). Null if the body has no cells.
   */
  nearest(b: number, x: number, y: number): BodyPoint | null {
    let best: BodyPoint | null = null;
    for (const c of this.cellsOf(b)) {
      const p = this.nearestIn(c, x, y);
      if (p.distance === 0) return p;
      if (!best || p.distance < best.distance) best = p;
    }
    return best;
  }

  /** The point of cell `c` nearest (x, y) (see `nearest`). */
  nearestIn(c: number, x: number, y: number): BodyPoint {
    const xy = this.coords, a = this.offsets[c]!, b = this.offsets[c + 1]!;
    let inside = false, best = Infinity, bx = x, by = y, mx = 0, my = 0;
    for (let k = a, j = b - 1; k < b; j = k++) {
      const x0 = xy[2 * j]!, y0 = xy[2 * j + 1]!, x1 = xy[2 * k]!, y1 = xy[2 * k + 1]!;
      mx += x1;
      my += y1;
      if (y0 > y !== y1 > y && x < x0 + ((y - y0) * (x1 - x0)) / (y1 - y0)) inside = !inside;
      const ex = x1 - x0, ey = y1 - y0, len2 = ex * ex + ey * ey;
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - x0) * ex + (y - y0) * ey) / len2)) : 0;
      const px = x0 + t * ex, py = y0 + t * ey, d = Math.hypot(x - px, y - py);
      if (d < best) {
        best = d;
        bx = px;
        by = py;
      }
    }
    if (inside) return { x, y, cell: c, distance: 0 };
    // Towards the mean of its corners (inside a convex cell; every cell is one unless a
    // concave outline cuts it).
    mx = mx / (b - a) - bx;
    my = my / (b - a) - by;
    const eps = (1e-6 * this.size) / (Math.hypot(mx, my) || 1);
    return { x: bx + eps * mx, y: by + eps * my, cell: c, distance: best };
  }

  /** The cell holding (x, y), or null outside the object. */
  cellAt(x: number, y: number): number | null {
    const xy = this.coords;
    for (let c = 0; c < this.count; c++) {
      const a = this.offsets[c]!, b = this.offsets[c + 1]!;
      let inside = false;
      for (let k = a, j = b - 1; k < b; j = k++) {
        const x0 = xy[2 * j]!, y0 = xy[2 * j + 1]!, x1 = xy[2 * k]!, y1 = xy[2 * k + 1]!;
        if (y0 > y !== y1 > y && x < x0 + ((y - y0) * (x1 - x0)) / (y1 - y0)) inside = !inside;
      }
      if (inside) return c;
    }
    return null;
  }

  private index(): void {
    let bodies = 0;
    for (let c = 0; c < this.count; c++) bodies = Math.max(bodies, this.owner[c]! + 1);
    const start = new Uint32Array(bodies + 1);
    for (let c = 0; c < this.count; c++) start[this.owner[c]! + 1]!++;
    for (let b = 0; b < bodies; b++) start[b + 1]! += start[b]!;
    const at = start.slice(0, bodies);
    if (this.list.length !== this.count) this.list = new Uint32Array(this.count);
    for (let c = 0; c < this.count; c++) this.list[at[this.owner[c]!]!++] = c;
    this.start = start;
  }
}
