// The two renderers. Canvas 2D draws from the engine's query buffers and moves falling
// fragments itself; tiny-skia is the engine's own picture, `render(w, h, transforms)`,
// falling fragments and all, put into the canvas as ImageData.
//
// What only grows as time runs forward is painted once into a layer: the object, its cell
// borders and outline, and each fragment (yellow at rest, or the hole it leaves when it
// falls) in the order the engine reported them. Seeking back repaints the layer from the
// log in the same order, so a picture is the same however its time was reached.

import type { Fracture } from 'kiretsu';
import { grown } from './arrays';
import type { Flight } from './physics';
import { M_ANGLE, M_BIRTH, M_BODY, M_CELLS, M_COS, M_CX, M_CY, M_RADIUS, M_SIN, M_TX, M_TY, MOTION, rigidOfMotion } from './physics';
import type { Rect, Rigid } from './view';
import { View } from './view';

/** The paper's colours, as the engine's tiny-skia style has them. */
export const COLORS = {
  background: 'rgb(246,244,238)',
  main: 'rgb(92,178,84)',
  fragment: 'rgb(244,204,52)',
  border: 'rgba(20,40,20,0.275)',
  outline: 'rgb(34,52,34)',
  crack: 'rgb(24,20,18)',
  tip: 'rgb(214,38,38)',
  arrow: 'rgb(225,90,20)',
} as const;

/** A `fragment_detached` event, as the page logs it. */
export interface FragmentRecord {
  time: number;
  body: number;
  cells: Uint32Array;
  centroid: [number, number];
}

/** The static cell geometry, copied out of wasm memory once. */
export class Geometry {
  readonly coords: Float64Array;
  readonly offsets: Uint32Array;
  readonly cellCount: number;
  readonly outline: Float64Array;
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
    this.outline = f.outline();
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

  outlinePath2D(): Path2D {
    if (!this.outlinePath) {
      const p = new Path2D();
      const o = this.outline;
      for (let i = 0; i + 1 < o.length; i += 2) {
        if (i === 0) p.moveTo(o[0]!, o[1]!);
        else p.lineTo(o[i]!, o[i + 1]!);
      }
      p.closePath();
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

  /** The centre of mass of a set of cells (as the engine has it: area-weighted). */
  centroid(cells: ArrayLike<number>): [number, number] {
    const xy = this.coords;
    let area = 0, mx = 0, my = 0;
    for (let i = 0; i < cells.length; i++) {
      const c = cells[i]!, a = this.offsets[c]!, b = this.offsets[c + 1]!;
      for (let k = a; k < b; k++) {
        const n = k + 1 < b ? k + 1 : a;
        const x0 = xy[2 * k]!, y0 = xy[2 * k + 1]!, x1 = xy[2 * n]!, y1 = xy[2 * n + 1]!;
        const cross = x0 * y1 - x1 * y0;
        area += cross;
        mx += (x0 + x1) * cross;
        my += (y0 + y1) * cross;
      }
    }
    return area !== 0 ? [mx / (3 * area), my / (3 * area)] : [0, 0];
  }

  radius(cells: ArrayLike<number>, cx: number, cy: number): number {
    let r = 0;
    for (let i = 0; i < cells.length; i++) {
      const c = cells[i]!;
      for (let k = this.offsets[c]!; k < this.offsets[c + 1]!; k++) {
        r = Math.max(r, Math.hypot(this.coords[2 * k]! - cx, this.coords[2 * k + 1]! - cy));
      }
    }
    return r;
  }
}

/** A fragment in the air this frame. */
export interface Airborne {
  flight: Flight;
  /**
   * Where it is drawn. For one that has left the canvas, where it left; for one in the
   * air, written from its row of `Frame.motion` (`rigidOfMotion`) by the code that reads it
   * (the rows are the frame's motions: thousands of pieces, and each object written costs).
   */
  rigid: Rigid;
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
  flying: readonly Airborne[];
  /** Fragments that have left the canvas for good, where they left it. */
  gone: readonly Airborne[];
  /**
   * A row of `MOTION` numbers (see `M_BODY` … in physics.ts) for each entry of `flying`, then
   * of `gone`, in their order: the body, its motion and its flight's constants, read from
   * here rather than off the objects (thousands a frame, scattered over the heap).
   */
  motion: Float64Array;
  time: number;
  /** Line widths in canvas pixels. */
  widths: Widths;
  /** Whether a body is a fragment that has fallen away (it is drawn where it flew). */
  falling: (body: number) => boolean;
  /** When set, each stage of the drawing is finished (rasterised) and timed into it (ms). */
  profile?: Record<string, number>;
}

export interface Widths {
  crack: number;
  tip: number;
}

/**
 * Crack lines as the paper draws them, 1.8 px, but no wider than a fifth of a cell on
 * screen (at least 1 px): small cells stay readable, and thin lines are the cheap ones
 * for a software rasteriser.
 */
export function widthsFor(cellPx: number, dpr: number): Widths {
  const crack = Math.min(1.8, Math.max(1, 0.18 * cellPx)) * dpr;
  return { crack, tip: Math.min(2.4, Math.max(1.4, 0.3 * cellPx)) * dpr };
}

let markAt = 0;
/** Ends a stage of the drawing when profiling: waits for its pixels, books its time. */
function stage(fr: Frame, name: string, ctx: CanvasRenderingContext2D = fr.ctx): void {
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
function fillAroundStage(fr: Frame): void {
  const ctx = fr.ctx, st = fr.view.stage, right = st.x + st.w, bottom = st.y + st.h;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = COLORS.background;
  if (st.y > 0) ctx.fillRect(0, 0, fr.width, st.y);
  if (bottom < fr.height) ctx.fillRect(0, bottom, fr.width, fr.height - bottom);
  if (st.x > 0) ctx.fillRect(0, st.y, st.x, st.h);
  if (right < fr.width) ctx.fillRect(right, st.y, fr.width - right, st.h);
}

/** Cells grouped by body (a counting sort of `owner`): `cells(b)` are body b's cells. */
export class BodyIndex {
  /** Body b's cells are `list[start[b]..start[b + 1]]`, for b ≤ `bodies`. */
  start = new Uint32Array(0);
  list = new Uint32Array(0);
  private at = new Uint32Array(0);
  private bodies = 0;

  constructor(owner: Uint32Array, bodies: number) {
    this.update(owner, bodies);
  }

  /** Indexes `owner` again, in the arrays it has while they are large enough (every frame at most once). */
  update(owner: Uint32Array, bodies: number): this {
    if (this.start.length < bodies + 2) {
      this.start = new Uint32Array(bodies + 2);
      this.at = new Uint32Array(bodies + 1);
    }
    if (this.list.length !== owner.length) this.list = new Uint32Array(owner.length);
    // Views of exactly the bodies' length: a body id out of range is ignored, as before.
    const start = this.start.subarray(0, bodies + 2), at = this.at.subarray(0, bodies + 1), list = this.list;
    start.fill(0);
    for (let c = 0; c < owner.length; c++) start[owner[c]! + 1]!++;
    for (let b = 0; b <= bodies; b++) start[b + 1]! += start[b]!;
    at.set(start.subarray(0, bodies + 1));
    for (let c = 0; c < owner.length; c++) list[at[owner[c]!]!++] = c;
    this.bodies = bodies;
    return this;
  }

  cells(b: number): Uint32Array {
    if (!(b <= this.bodies)) return new Uint32Array(0);
    return this.list.subarray(this.start[b]!, this.start[b + 1]!);
  }

  /** How many cells body `b` has (no view made). */
  count(b: number): number {
    return b <= this.bodies ? this.start[b + 1]! - this.start[b]! : 0;
  }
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

/** A canvas the size of the stage, kept between frames. */
abstract class Layer {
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
    const key = `${st.w}x${st.h}:${v.scale}:${v.ox}:${v.oy}:${fr.geometry.cellCount}:${extra}`;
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

/** Paints a batch: fragment cells (yellow with borders, or holes), rims, cracks. */
function paintBatch(ctx: CanvasRenderingContext2D, fr: Frame, b: Batch): void {
  const s = fr.view.scale;
  if (b.cells) {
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

/** A canvas the size of the stage. */
class Sheet {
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

/**
 * The object with its whole cracks and fragments (yellow at rest, or with gravity the
 * holes they leave) on one sheet. Marks are painted into it in whole buckets of the log,
 * and the rest (the last frame or two) is drawn over it fresh each frame: so the picture
 * at time t is the same whether it grew frame by frame or was repainted after seeking
 * back, and a frame costs a few batched paths however many marks it adds.
 */
class Marks {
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
    ctx.fillStyle = COLORS.main;
    ctx.fill(fr.geometry.outlinePath2D());
    ctx.strokeStyle = COLORS.border;
    ctx.lineWidth = (0.8 * fr.dpr) / s;
    ctx.lineJoin = 'round';
    ctx.stroke(fr.geometry.bordersPath());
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
    const key = `${st.w}x${st.h}:${v.scale}:${v.ox}:${v.oy}:${fr.geometry.cellCount}:${fr.logEpoch}:${fr.gravity ? 1 : 0}:${fr.widths.crack}`;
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

/** Points (x, y each, world units), as many as `count`. */
class Points {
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
function drawFront(fr: Frame, falling: (body: number) => boolean, tipsOut: Points | null): void {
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

/** With many pieces in the air, one smaller than this (radius, CSS px) is rasterised by hand. */
const SMALL_PIECE = 30;
/** Beyond this many pieces in the air, the small ones are rasterised by hand. */
const MANY_PIECES = 80;

/** Tiles of the hand-rasterised layer that are cleared and uploaded as a unit (px). */
const TILE = 32;
const YELLOW32 = 0xff34ccf4; // RGBA 244,204,52,255 as little-endian u32
const DARK32 = 0xff121418; // 24,20,18
const TIP24 = 0x2626d6; // COLORS.tip, RGB 214,38,38 as little-endian u32 (alpha in the top byte)

/**
 * The rows of pixels a polygon covers, as the hand rasterisers fill it: a pixel is inside if
 * its centre lies between the leftmost and the rightmost crossing of its row's centre line
 * with the polygon's sides (exactly the inside for convex polygons, as the cells are).
 */
class Spans {
  /** Rows `rowFrom..rowTo`; row `rowFrom + at` covers columns `left[at]..right[at]` (none if left > right). */
  rowFrom = 0;
  rowTo = -1;
  /** The columns it may cover (one to spare on each side: a crossing may round past a corner). */
  colFrom = 0;
  colTo = -1;
  left = new Int32Array(64);
  right = new Int32Array(64);

  /** Finds the spans of polygon `xs` (`n` points, x, y each, in pixels) clipped to a w×h raster; false if it covers no row. */
  of(xs: Float64Array, n: number, w: number, h: number): boolean {
    let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
    for (let k = 0; k < 2 * n; k += 2) {
      const x = xs[k]!, y = xs[k + 1]!;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
    // Pixel rows whose centre the polygon spans, clipped to the raster.
    const rowFrom = Math.max(0, Math.ceil(minY - 0.5)) | 0, rowTo = Math.min(h - 1, Math.ceil(maxY - 0.5) - 1) | 0;
    if (rowFrom > rowTo) return false;
    this.rowFrom = rowFrom;
    this.rowTo = rowTo;
    this.colFrom = Math.max(0, Math.ceil(minX - 0.5) - 1) | 0;
    this.colTo = Math.min(w - 1, Math.ceil(maxX - 0.5)) | 0;
    const rows = rowTo - rowFrom + 1;
    if (rows > this.left.length) {
      this.left = new Int32Array(2 * rows);
      this.right = new Int32Array(2 * rows);
    }
    const left = this.left, right = this.right;
    // Each side, at the centres of the rows it crosses (exactly the rows where one end is at
    // or above the centre, one below): the first column right of the crossing. Every row
    // meets at least one side going down and one going up; in a convex polygon (the cells,
    // but a few on a concave outline) exactly one each. So first the sides going down write
    // their columns straight into `left` and those going up into `right` (swapped below if
    // need be), counting the rows each way: if a row met more than one, the polygon is done
    // again keeping each row's least and greatest crossing.
    let oneEach = true;
    for (;;) {
      if (!oneEach) {
        left.fill(0x3fffffff, 0, rows);
        right.fill(-0x3fffffff, 0, rows);
      }
      let downRows = 0, upRows = 0;
      for (let k = 0; k < n; k++) {
        const kb = k + 1 < n ? k + 1 : 0;
        const pxa = xs[2 * k]!, pya = xs[2 * k + 1]!, pyb = xs[2 * kb + 1]!;
        if (pya === pyb) continue;
        const slope = (xs[2 * kb]! - pxa) / (pyb - pya), down = pya < pyb;
        const r0 = Math.max(rowFrom, Math.ceil((down ? pya : pyb) - 0.5)) | 0, r1 = Math.min(rowTo, Math.ceil((down ? pyb : pya) - 0.5) - 1) | 0;
        if (r0 > r1) continue;
        if (oneEach) {
          const to = down ? left : right;
          for (let row = r0; row <= r1; row++) to[row - rowFrom] = Math.ceil(pxa + (row + 0.5 - pya) * slope - 0.5) | 0;
          if (down) downRows += r1 - r0 + 1;
          else upRows += r1 - r0 + 1;
          continue;
        }
        for (let row = r0; row <= r1; row++) {
          const col = Math.ceil(pxa + (row + 0.5 - pya) * slope - 0.5) | 0, at = row - rowFrom;
          if (col < left[at]!) left[at] = col;
          if (col > right[at]!) right[at] = col;
        }
      }
      if (!oneEach || (downRows === rows && upRows === rows)) break;
      oneEach = false;
    }
    // Each row's span of pixels whose centre is inside, clipped.
    for (let at = 0; at < rows; at++) {
      const a = left[at]!, b = right[at]!, swap = oneEach && b < a, l = swap ? b : a, r = (swap ? a : b) - 1;
      left[at] = l > 0 ? l : 0;
      right[at] = r < w - 1 ? r : w - 1;
    }
    return true;
  }
}

/** A box of pixels, x0..x1 by y0..y1 (empty: x1 < x0). */
class Box {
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
class PieceRaster {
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
  paint(fr: Pick<Frame, 'view' | 'geometry' | 'bodies' | 'dpr' | 'motion'>, pieces: readonly Airborne[], limit: number, large: Airborne[]): void {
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
  private small(fr: Pick<Frame, 'view' | 'geometry' | 'bodies' | 'dpr' | 'motion'>, count: number, limit: number): void {
    const st = fr.view.stage, w = this.width, h = this.height;
    const px = this.pixels, v = fr.view;
    const coords = fr.geometry.coords, offsets = fr.geometry.offsets;
    const start = fr.bodies.start, list = fr.bodies.list;
    const mo = fr.motion, sc = v.scale, rimFrom = 5 * fr.dpr, sp = this.spans;
    for (let p = 0; p < count; p++) {
      // The piece's body, motion and flight constants from its row (the objects lie
      // scattered over the heap, their numbers boxed: reading them cost more than
      // rasterising the piece).
      const m = MOTION * p, body = mo[m + M_BODY]! | 0;
      const radius = mo[m + M_RADIUS]!, fcx = mo[m + M_CX]!, fcy = mo[m + M_CY]!;
      if (!(radius * sc < limit)) continue; // (a large piece: see `large`)
      const co = mo[m + M_COS]!, si = mo[m + M_SIN]!;
      // world → stage pixels: (ox + s·x', oy − s·y') − stage origin
      const ax = sc * co, bx = -sc * si, cx = sc * mo[m + M_TX]! + v.ox - st.x;
      const ay = -sc * si, by = -sc * co, cy = -sc * mo[m + M_TY]! + v.oy - st.y;
      const reach = radius * sc + 1;
      // Wholly off the stage (its cells are all within `radius` of where it broke off's centre): nothing to write.
      const mx = ax * fcx + bx * fcy + cx, my = ay * fcx + by * fcy + cy;
      if (my - reach > h || my + reach < 0 || mx - reach > w || mx + reach < 0) continue;
      const from = start[body]!, to = start[body + 1]!;
      // A piece a few pixels wide is a yellow speck; larger ones get a dark rim, worked out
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
            if (hi < lo) for (let col = base + first, end = base + last; col <= end; col++) px[col] = DARK32;
            else {
              for (let col = base + first, end = base + lo; col < end; col++) px[col] = DARK32;
              for (let col = base + lo, end = base + hi; col <= end; col++) px[col] = YELLOW32;
              for (let col = base + hi + 1, end = base + last; col <= end; col++) px[col] = DARK32;
            }
            continue;
          }
          for (let col = base + first, end = base + last; col <= end; col++) px[col] = YELLOW32;
          if (keepRuns) {
            if (runCount + 2 > this.runs.length) this.runs = grown(this.runs, 2 * this.runs.length);
            this.runs[runCount++] = base + first;
            this.runs[runCount++] = base + last;
          }
        }
      }
      if (x1 < x0 || y1 < y0) continue;
      if (keepRuns) this.rim(runCount, x0, y0, x1, y1);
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
  private rim(count: number, x0: number, y0: number, x1: number, y1: number): void {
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
        if (edgeRow || i === base || i === base + w - 1 || mask[j - 1] === 0 || mask[j + 1] === 0 || mask[j - mw] === 0 || mask[j + mw] === 0) px[i] = DARK32;
      }
    }
    mask.fill(0, 0, size);
  }
}

/**
 * Small pieces in the air, rasterised in JS (`PieceRaster`) into one ImageData: Chromium's
 * software canvas spends microseconds on each small path it fills, and a shattered 10k-cell
 * object has thousands of pieces in the air at once. No anti-aliasing (they are a few
 * pixels wide and moving); each piece larger than a speck gets a one-pixel dark rim. Pieces
 * are painted one after the other, rim and all, later ones over earlier ones.
 */
class SmallPieces extends Layer {
  private image: ImageData | null = null;
  private raster: PieceRaster | null = null;

  /**
   * Rasterises the crack tips in `tips` (if any) and then the pieces in `pieces` smaller
   * than `limit` (radius, canvas px), puts the tiles written into the layer and draws it;
   * the other pieces go into `large`.
   */
  drawPieces(fr: Frame, pieces: readonly Airborne[], limit: number, large: Airborne[], tips: Points | null): void {
    const st = fr.view.stage, w = st.w, h = st.h;
    if (this.fresh(fr, '') || !this.image || !this.raster || this.image.width !== w || this.image.height !== h) {
      this.image = new ImageData(w, h);
      this.raster = new PieceRaster(new Uint32Array(this.image.data.buffer), w, h);
    }
    const raster = this.raster;
    raster.clear();
    stage(fr, 'small: clear');
    if (tips) raster.paintTips(fr.view, tips, fr.widths.tip);
    raster.paint(fr, pieces, limit, large);
    stage(fr, 'small: raster');
    // Only the tiles this frame or the last one wrote, in runs along each row of tiles.
    const now = raster.tilesNow, last = raster.tilesLast, tw = raster.tilesX;
    for (let ty = 0; ty < raster.tilesY; ty++) {
      for (let tx = 0; tx < tw; ) {
        const t = ty * tw + tx;
        if (!now[t] && !last[t]) {
          tx++;
          continue;
        }
        let end = tx + 1;
        while (end < tw && (now[ty * tw + end] || last[ty * tw + end])) end++;
        const x0 = tx * TILE, y0 = ty * TILE;
        this.ctx.putImageData(this.image, 0, 0, x0, y0, Math.min(w, end * TILE) - x0, Math.min(h, y0 + TILE) - y0);
        tx = end;
      }
    }
    // The pieces' box and the tips' (along the front, often far above the pieces), as one
    // box where they meet (a pixel drawn twice would be blended twice).
    const box = raster.box, tipBox = raster.tipBox;
    if (!box.empty() && !tipBox.empty() && box.meets(tipBox)) {
      box.add(tipBox.x0, tipBox.y0, tipBox.x1, tipBox.y1);
      this.drawBox(fr, box);
    } else {
      if (!box.empty()) this.drawBox(fr, box);
      if (!tipBox.empty()) this.drawBox(fr, tipBox);
    }
    stage(fr, 'small: put+draw');
  }

  /** Draws the layer's pixels in `box` onto the frame. */
  private drawBox(fr: Frame, box: Box): void {
    const st = fr.view.stage, { x0, y0 } = box, cw = box.x1 - x0 + 1, ch = box.y1 - y0 + 1;
    fr.ctx.drawImage(this.canvas, x0, y0, cw, ch, st.x + x0, st.y + y0, cw, ch);
  }
}

/** Pieces in the air: small ones by hand, large ones as canvas paths with borders and rims. */
class Airborne2D {
  private readonly small = new SmallPieces();
  /** This frame's pieces drawn as paths (kept between frames). */
  private readonly largeList: Airborne[] = [];

  invalidate(): void {
    this.small.invalidate();
  }

  /** Whether the small pieces are rasterised by hand this frame (and the crack tips with them). */
  static byHand(fr: Frame): boolean {
    return fr.flying.length > MANY_PIECES;
  }

  /** Draws the pieces in the air; `tips`: the crack tips, drawn with the small pieces by hand (see `byHand`). */
  draw(fr: Frame, tips: Points | null): void {
    if (fr.flying.length === 0) return;
    const { ctx, view, geometry, dpr } = fr;
    // A few pieces: all as anti-aliased paths. Many: the small ones by hand.
    let large = fr.flying;
    if (Airborne2D.byHand(fr)) {
      large = this.largeList;
      this.largeList.length = 0;
      this.small.drawPieces(fr, fr.flying, SMALL_PIECE * dpr, this.largeList, tips);
    } else fr.flying.forEach((a, i) => rigidOfMotion(fr.motion, MOTION * i, a.rigid));
    if (large.length === 0) return;
    // Each piece's paths are kept in the engine's frame and drawn moved: rebuilt only when
    // the piece loses cells.
    const s = view.scale;
    for (const a of large) {
      const f = a.flight;
      const cells = fr.bodies.cells(f.body);
      if (!f.path || f.pathCells !== cells.length) {
        f.path = geometry.cellsPath(cells);
        f.pathCells = cells.length;
      }
      if (!f.rimPath || f.rimCells !== cells.length) {
        f.rimPath = geometry.boundaryPath(cells);
        f.rimCells = cells.length;
      }
      view.apply(ctx, a.rigid);
      ctx.fillStyle = COLORS.fragment;
      ctx.fill(f.rimPath); // the same area as its cells' polygons, with far fewer edges
      if (cells.length > 1) {
        ctx.strokeStyle = COLORS.border;
        ctx.lineWidth = (0.8 * dpr) / s;
        ctx.stroke(f.path);
      }
      ctx.strokeStyle = COLORS.crack;
      ctx.lineWidth = Math.min(1.5 * dpr, fr.widths.crack) / s;
      ctx.lineCap = 'square';
      ctx.stroke(f.rimPath);
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }
}

export interface Renderer {
  readonly name: string;
  draw(fr: Frame): void;
  /** Forget cached pictures (the canvas was resized or the object rebuilt). */
  invalidate(): void;
}

export class Canvas2DRenderer implements Renderer {
  readonly name = 'Canvas 2D';
  private readonly marks = new Marks();
  private readonly airborne = new Airborne2D();
  private readonly tips = new Points();

  invalidate(): void {
    this.marks.invalidate();
    this.airborne.invalidate();
  }

  draw(fr: Frame): void {
    stage(fr, '');
    // Around the stage (the marks sheet, opaque, covers the stage itself).
    fillAroundStage(fr);
    this.marks.update(fr);
    stage(fr, 'marks: update');
    this.marks.compose(fr);
    stage(fr, 'marks: compose');
    // With many pieces in the air the tips are drawn by hand with the small ones (300 small
    // discs as paths cost Chromium's software rasteriser ~0.5 ms).
    const tips = Airborne2D.byHand(fr) ? this.tips : null;
    drawFront(fr, fr.falling, tips);
    stage(fr, 'front');
    this.airborne.draw(fr, tips);
    stage(fr, 'airborne');
  }
}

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

