// World (y up) ↔ canvas pixels (y down). The same fit as the tiny-skia renderer's
// `View::of`, so both renderers put the object on exactly the same pixels.

export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** A rigid motion of a body: p' = R(angle)·p + (tx, ty), world units. */
export interface Rigid {
  angle: number;
  tx: number;
  ty: number;
  /** cos(angle) and sin(angle), worked out once with it (thousands of pieces read them every frame). */
  cos: number;
  sin: number;
}

/**
 * A motion (NaN until written). Every Rigid is made here, with NaN first: V8 gives an
 * object's fields the representation of the first values stored in them, and changing it
 * later (whole numbers first, then a fraction) drops the code optimised for the old shape
 * — in a strike's first frames, where thousands of motions are read a frame.
 */
export function newRigid(angle = NaN, tx = NaN, ty = NaN, cos = NaN, sin = NaN): Rigid {
  const r = { angle: NaN, tx: NaN, ty: NaN, cos: NaN, sin: NaN };
  r.angle = angle;
  r.tx = tx;
  r.ty = ty;
  r.cos = cos;
  r.sin = sin;
  return r;
}

export const IDENTITY: Rigid = newRigid(0, 0, 0, 1, 0);

export class View {
  /** Canvas pixels per world unit. */
  readonly scale: number;
  /** Where the world origin lands, canvas pixels. */
  readonly ox: number;
  readonly oy: number;

  /** Fits the box [minX, minY, maxX, maxY] into the canvas rectangle `stage`. */
  constructor(bounds: ArrayLike<number>, readonly stage: Rect) {
    const minX = bounds[0] ?? 0, minY = bounds[1] ?? 0, maxX = bounds[2] ?? 1, maxY = bounds[3] ?? 1;
    const margin = Math.max(0.04 * Math.min(stage.w, stage.h), 2);
    const sizeX = maxX - minX, sizeY = maxY - minY;
    const sx = sizeX > 0 ? Math.max(stage.w - 2 * margin, 1) / sizeX : Infinity;
    const sy = sizeY > 0 ? Math.max(stage.h - 2 * margin, 1) / sizeY : Infinity;
    let scale = Math.min(sx, sy);
    if (!Number.isFinite(scale) || scale <= 0) scale = 1;
    this.scale = scale;
    this.ox = stage.x + (stage.w - scale * sizeX) / 2 - scale * minX;
    this.oy = stage.y + (stage.h + scale * sizeY) / 2 + scale * minY;
  }

  toCanvas(x: number, y: number): [number, number] {
    return [this.ox + this.scale * x, this.oy - this.scale * y];
  }

  toWorld(px: number, py: number): [number, number] {
    return [(px - this.ox) / this.scale, (this.oy - py) / this.scale];
  }

  /** Sets `ctx` to draw world coordinates, moved by `rigid`, on a canvas whose (0, 0) is canvas pixel (dx, dy). */
  apply(ctx: CanvasRenderingContext2D, rigid: Rigid = IDENTITY, dx = 0, dy = 0): void {
    const s = this.scale, c = rigid.cos, n = rigid.sin;
    ctx.setTransform(s * c, -s * n, -s * n, -s * c, s * rigid.tx + this.ox - dx, -s * rigid.ty + this.oy - dy);
  }
}

export function invertRigid(r: Rigid, x: number, y: number): [number, number] {
  const c = r.cos, s = r.sin;
  const px = x - r.tx, py = y - r.ty;
  return [c * px + s * py, -s * px + c * py];
}
