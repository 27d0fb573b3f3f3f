// The object's static cell geometry, copied out of wasm memory once, and what is found
// from it: paths of cells and of a set's boundary, each side's neighbour, the cell at a
// point.

import type { Fracture } from 'kiretsu';
import type { Rigid } from '../view';

/** Identities of geometries, so a drawing kept for one is never mistaken for another's. */
let made = 0;

/** The static cell geometry, copied out of wasm memory once. */
export class Geometry {
  /** Unique among the page's geometries: drawings kept by the renderers are keyed on it. */
  readonly id = ++made;
  readonly coords: Float64Array;
  readonly offsets: Uint32Array;
  readonly cellCount: number;
  /** The outline's rings, flat x,y: the outer one, then the holes. */
  readonly outline: Float64Array[];
  readonly bounds: Float64Array;
  private borders?: Path2D;
  private outlinePath?: Path2D;
  private neighbours?: Int32Array;
  private vertexTable?: { table: Int32Array; vertex: Int32Array; count: number };
  /** Scratch for `rim`: which cells are in the set (all zero between calls). */
  private marked?: Uint8Array;
  /** Per corner point (numbered as in `vertexTable`), the sides there: `link[2i]` the other corner, `link[2i + 1]` the side, for i in `start[u]..start[u + 1]`. */
  private links?: { start: Int32Array; link: Int32Array };
  /** The cell of every polygon point (indexed like the points). */
  private pointCell?: Uint32Array;
  private grid?: { x0: number; y0: number; size: number; nx: number; ny: number; start: Uint32Array; cells: Uint32Array };

  constructor(f: Fracture) {
    this.outline = f.outlineRings();
    this.bounds = f.bounds();
    this.cellCount = f.cellCount;
    this.coords = f.cellCoords().slice();
    this.offsets = f.cellOffsets().slice();
  }

  get size(): number {
    const b = this.bounds;
    return Math.max((b[2] ?? 0) - (b[0] ?? 0), (b[3] ?? 0) - (b[1] ?? 0));
  }

  /** Adds cell `c`'s polygon to `p`, moved by `r` if given. */
  addCell(p: Path2D, c: number, r?: Rigid): void {
    const a = this.offsets[c]!, b = this.offsets[c + 1]!;
    if (b - a < 3) return;
    // Closed by a line back to the start: Path2D.closePath costs time that grows with the
    // path in Chromium, which made big paths quadratic.
    const xy = this.coords;
    if (!r) {
      p.moveTo(xy[2 * a]!, xy[2 * a + 1]!);
      for (let k = a + 1; k < b; k++) p.lineTo(xy[2 * k]!, xy[2 * k + 1]!);
      p.lineTo(xy[2 * a]!, xy[2 * a + 1]!);
    } else {
      const co = r.cos, si = r.sin;
      const x0 = xy[2 * a]!, y0 = xy[2 * a + 1]!;
      const X0 = co * x0 - si * y0 + r.tx, Y0 = si * x0 + co * y0 + r.ty;
      p.moveTo(X0, Y0);
      for (let k = a + 1; k < b; k++) {
        const x = xy[2 * k]!, y = xy[2 * k + 1]!;
        p.lineTo(co * x - si * y + r.tx, si * x + co * y + r.ty);
      }
      p.lineTo(X0, Y0);
    }
  }

  cellsPath(cells: ArrayLike<number>): Path2D {
    const p = new Path2D();
    for (let i = 0; i < cells.length; i++) this.addCell(p, cells[i]!);
    return p;
  }

  /** Every cell's polygon (their borders are the fracture pattern). */
  bordersPath(): Path2D {
    if (!this.borders) {
      const p = new Path2D();
      for (let c = 0; c < this.cellCount; c++) this.addCell(p, c);
      this.borders = p;
    }
    return this.borders;
  }

  /** Every ring of the outline as a closed subpath (fill it with 'evenodd' to leave the holes). */
  outlinePath2D(): Path2D {
    if (!this.outlinePath) {
      const p = new Path2D();
      for (const o of this.outline) {
        for (let i = 0; i + 1 < o.length; i += 2) {
          if (i === 0) p.moveTo(o[0]!, o[1]!);
          else p.lineTo(o[i]!, o[i + 1]!);
        }
        p.closePath();
      }
      this.outlinePath = p;
    }
    return this.outlinePath;
  }

  /**
   * The boundary of a set of cells (the sides no two of them share) as closed loops, each
   * side in its cell's direction: counter-clockwise round the outside, clockwise round any
   * hole. Filled (non-zero) it covers what the cells' own polygons cover, with a fraction of
   * their edges (a software rasteriser's cost is in the edges: a 1,200-cell piece has some
   * 7,000 edges inside it, 300 on its rim).
   */
  boundaryPath(cells: ArrayLike<number>): Path2D {
    const sides = this.sides(), vertex = this.vertexTable!.vertex, xy = this.coords, off = this.offsets;
    const mine = (this.marked ??= new Uint8Array(this.cellCount));
    for (let i = 0; i < cells.length; i++) mine[cells[i]!] = 1;
    // the boundary sides (first and last point each), listed by the corner they start at
    const ends: number[] = [], at = new Map<number, number[]>();
    for (let i = 0; i < cells.length; i++) {
      const c = cells[i]!, a = off[c]!, b = off[c + 1]!;
      for (let k = a; k < b; k++) {
        const other = sides[k]!;
        if (other >= 0 && mine[other]) continue; // shared by two of the cells: inside
        const side = ends.length >> 1;
        ends.push(k, k + 1 < b ? k + 1 : a);
        const list = at.get(vertex[k]!);
        if (list) list.push(side);
        else at.set(vertex[k]!, [side]);
      }
    }
    for (let i = 0; i < cells.length; i++) mine[cells[i]!] = 0;
    // walk them into loops (at a corner where the set touches itself, any way on closes)
    const p = new Path2D(), used = new Uint8Array(ends.length >> 1);
    for (let first = 0; first < used.length; first++) {
      if (used[first]) continue;
      const start = ends[2 * first]!;
      p.moveTo(xy[2 * start]!, xy[2 * start + 1]!);
      for (let side = first; side >= 0; ) {
        used[side] = 1;
        const end = ends[2 * side + 1]!;
        p.lineTo(xy[2 * end]!, xy[2 * end + 1]!);
        side = -1;
        if (vertex[end] === vertex[start]) break;
        for (const s of at.get(vertex[end]!) ?? []) {
          if (!used[s]) {
            side = s;
            break;
          }
        }
      }
    }
    return p;
  }

  /**
   * The sides of a set of cells towards cells not in it — the edges it broke off along,
   * not the outline — as separate segments (a textured piece's rim is drawn along them).
   */
  brokenPath(cells: ArrayLike<number>): Path2D {
    const sides = this.sides(), xy = this.coords, off = this.offsets;
    const mine = (this.marked ??= new Uint8Array(this.cellCount));
    for (let i = 0; i < cells.length; i++) mine[cells[i]!] = 1;
    const p = new Path2D();
    for (let i = 0; i < cells.length; i++) {
      const c = cells[i]!, a = off[c]!, b = off[c + 1]!;
      for (let k = a; k < b; k++) {
        const other = sides[k]!;
        if (other < 0 || mine[other]) continue;
        const n = k + 1 < b ? k + 1 : a;
        p.moveTo(xy[2 * k]!, xy[2 * k + 1]!);
        p.lineTo(xy[2 * n]!, xy[2 * n + 1]!);
      }
    }
    for (let i = 0; i < cells.length; i++) mine[cells[i]!] = 0;
    return p;
  }

  /**
   * For every polygon side (indexed like the points: side k runs from point k to the
   * next point of its cell) the cell on its other side, or −1 on the outline. Neighbouring
   * cells share their corner points exactly; corners are matched by a hash of their bits.
   */
  sides(): Int32Array {
    if (this.neighbours) return this.neighbours;
    const xy = this.coords, count = xy.length >> 1;
    // 1. number the distinct corner points (open addressing on a hash of their bits)
    const size = 1 << Math.ceil(Math.log2(Math.max(16, 2 * count)));
    const table = new Int32Array(size).fill(-1); // a point index per slot
    const vertex = new Int32Array(count);
    let vertices = 0;
    for (let k = 0; k < count; k++) {
      const slot = this.slot(table, xy[2 * k]!, xy[2 * k + 1]!), at = table[slot]!;
      if (at < 0) {
        table[slot] = k;
        vertex[k] = vertices++;
      } else vertex[k] = vertex[at]!;
    }
    this.vertexTable = { table, vertex, count: vertices };
    // 2. every side listed at both its corners, as (other corner, side) (a counting sort)
    const start = new Int32Array(vertices + 1);
    for (let c = 0; c < this.cellCount; c++) {
      const a = this.offsets[c]!, b = this.offsets[c + 1]!;
      for (let k = a; k < b; k++) {
        start[vertex[k]! + 1]!++;
        start[vertex[k + 1 < b ? k + 1 : a]! + 1]!++;
      }
    }
    for (let u = 0; u < vertices; u++) start[u + 1]! += start[u]!;
    const fill = start.slice(0, vertices), link = new Int32Array(2 * start[vertices]!);
    for (let c = 0; c < this.cellCount; c++) {
      const a = this.offsets[c]!, b = this.offsets[c + 1]!;
      for (let k = a; k < b; k++) {
        const u = vertex[k]!, v = vertex[k + 1 < b ? k + 1 : a]!;
        let at = 2 * fill[u]!++;
        link[at] = v;
        link[at + 1] = k;
        at = 2 * fill[v]!++;
        link[at] = u;
        link[at + 1] = k;
      }
    }
    this.links = { start, link };
    const cellOf = new Uint32Array(count);
    for (let c = 0; c < this.cellCount; c++) cellOf.fill(c, this.offsets[c]!, this.offsets[c + 1]!);
    this.pointCell = cellOf;
    // 3. a side's twin: the other side with the same two corners
    const out = new Int32Array(count).fill(-1);
    for (let c = 0; c < this.cellCount; c++) {
      const a = this.offsets[c]!, b = this.offsets[c + 1]!;
      for (let k = a; k < b; k++) {
        const u = vertex[k]!, v = vertex[k + 1 < b ? k + 1 : a]!;
        for (let i = 2 * start[u]!, end = 2 * start[u + 1]!; i < end; i += 2) {
          if (link[i] === v && link[i + 1] !== k) {
            out[k] = cellOf[link[i + 1]!]!;
            break;
          }
        }
      }
    }
    this.neighbours = out;
    return out;
  }

  private static readonly bits = new Float64Array(2);
  private static readonly words = new Uint32Array(Geometry.bits.buffer);

  /** The slot of the vertex table where point (x, y) is (its point index there) or would go (−1 there). */
  private slot(table: Int32Array, x: number, y: number): number {
    const b = Geometry.bits, u = Geometry.words, xy = this.coords, mask = table.length - 1;
    b[0] = x;
    b[1] = y;
    let h = Math.imul(u[0]! ^ 0x9e3779b9, 0x85ebca6b) ^ Math.imul(u[1]!, 0xc2b2ae35);
    h ^= Math.imul(u[2]! ^ 0x27d4eb2f, 0x165667b1) ^ Math.imul(u[3]!, 0xd3a2646c);
    h = (h ^ (h >>> 15)) & mask;
    for (;;) {
      const at = table[h]!;
      if (at < 0 || (xy[2 * at] === x && xy[2 * at + 1] === y)) return h;
      h = (h + 1) & mask;
    }
  }

  /**
   * Builds now what is otherwise built when first needed: the sides' tables (the first
   * frame a strike cracks) and the cells' grid (the first click). The page calls it when
   * idle after a rebuild, so a strike's first frame does not pay tens of milliseconds.
   */
  warm(): void {
    this.sides();
    this.grid ??= this.buildGrid();
  }

  /** The two cells on either side of the pattern edge from (x0, y0) to (x1, y1) (−1 for the outside), or null. */
  cellsBeside(x0: number, y0: number, x1: number, y1: number): [number, number] | null {
    const sides = this.sides(), vt = this.vertexTable!, { start, link } = this.links!, cellOf = this.pointCell!;
    const p = vt.table[this.slot(vt.table, x0, y0)]!, q = vt.table[this.slot(vt.table, x1, y1)]!;
    if (p < 0 || q < 0) return null;
    const u = vt.vertex[p]!, v = vt.vertex[q]!;
    for (let i = 2 * start[u]!, end = 2 * start[u + 1]!; i < end; i += 2) {
      if (link[i] === v) {
        const k = link[i + 1]!;
        return [cellOf[k]!, sides[k]!];
      }
    }
    return null;
  }

  /**
   * A cell with the pattern edge that starts at corner (x0, y0) and runs towards (x1, y1)
   * (a point on it, such as a crack's tip) on its boundary, or −1 if (x0, y0) is no corner
   * or no side leaves it that way.
   */
  cellAlong(x0: number, y0: number, x1: number, y1: number): number {
    const vt = this.vertexTable, links = this.links, cellOf = this.pointCell;
    if (!vt || !links || !cellOf) return -1;
    const p = vt.table[this.slot(vt.table, x0, y0)]!;
    if (p < 0) return -1;
    const { start, link } = links, xy = this.coords, u = vt.vertex[p]!, dx = x1 - x0, dy = y1 - y0;
    let best = -1, bestCos = 0.999;
    for (let i = 2 * start[u]!, end = 2 * start[u + 1]!; i < end; i += 2) {
      // side k runs from point k to the next point of its cell; (x0, y0) is one of its ends
      const k = link[i + 1]!, c = cellOf[k]!, n = k + 1 < this.offsets[c + 1]! ? k + 1 : this.offsets[c]!;
      const far = vt.vertex[k] === u ? n : k;
      const ex = xy[2 * far]! - x0, ey = xy[2 * far + 1]! - y0;
      const cos = (ex * dx + ey * dy) / (Math.hypot(ex, ey) * Math.hypot(dx, dy) || 1);
      if (cos > bestCos) {
        bestCos = cos;
        best = c;
      }
    }
    return best;
  }

  /** The cell containing world point (x, y), or −1 (a uniform grid of cell boxes). */
  cellAt(x: number, y: number): number {
    const g = (this.grid ??= this.buildGrid());
    const i = Math.floor((x - g.x0) / g.size), j = Math.floor((y - g.y0) / g.size);
    if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) return -1;
    const bucket = j * g.nx + i;
    for (let k = g.start[bucket]!; k < g.start[bucket + 1]!; k++) {
      const c = g.cells[k]!;
      if (this.inside(c, x, y)) return c;
    }
    return -1;
  }

  private inside(c: number, x: number, y: number): boolean {
    const a = this.offsets[c]!, b = this.offsets[c + 1]!, xy = this.coords;
    let inside = false;
    for (let i = a, j = b - 1; i < b; j = i++) {
      const xi = xy[2 * i]!, yi = xy[2 * i + 1]!, xj = xy[2 * j]!, yj = xy[2 * j + 1]!;
      if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
    }
    return inside;
  }

  private buildGrid(): { x0: number; y0: number; size: number; nx: number; ny: number; start: Uint32Array; cells: Uint32Array } {
    const b = this.bounds;
    const x0 = b[0] ?? 0, y0 = b[1] ?? 0, w = Math.max((b[2] ?? 1) - x0, 1e-9), h = Math.max((b[3] ?? 1) - y0, 1e-9);
    const size = Math.sqrt((w * h) / Math.max(1, this.cellCount)) * 1.5;
    const nx = Math.max(1, Math.ceil(w / size)), ny = Math.max(1, Math.ceil(h / size));
    const boxes: number[][] = Array.from({ length: nx * ny }, () => []);
    const xy = this.coords;
    for (let c = 0; c < this.cellCount; c++) {
      let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
      for (let k = this.offsets[c]!; k < this.offsets[c + 1]!; k++) {
        minX = Math.min(minX, xy[2 * k]!);
        maxX = Math.max(maxX, xy[2 * k]!);
        minY = Math.min(minY, xy[2 * k + 1]!);
        maxY = Math.max(maxY, xy[2 * k + 1]!);
      }
      const i0 = Math.max(0, Math.floor((minX - x0) / size)), i1 = Math.min(nx - 1, Math.floor((maxX - x0) / size));
      const j0 = Math.max(0, Math.floor((minY - y0) / size)), j1 = Math.min(ny - 1, Math.floor((maxY - y0) / size));
      for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) boxes[j * nx + i]!.push(c);
    }
    const start = new Uint32Array(nx * ny + 1);
    for (let k = 0; k < boxes.length; k++) start[k + 1] = start[k]! + boxes[k]!.length;
    const cells = new Uint32Array(start[nx * ny]!);
    boxes.forEach((list, k) => cells.set(list, start[k]!));
    return { x0, y0, size, nx, ny, start, cells };
  }
}

