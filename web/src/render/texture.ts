// The object's image on the Canvas 2D renderer's pieces, as the engine's tiny-skia
// renderer lays it (`setTexture`): the image over a world rectangle, its top row along the
// rectangle's top, each piece filled with its part under its own motion; the colour of
// each cell under it, for the pieces too small to fill with the image.

import type { Geometry } from './geometry';

/** The object's image, laid on a rectangle of the world. */
export interface SpriteTexture {
  /** The image drawn (any canvas image source of `pixels`' size). */
  readonly image: CanvasImageSource;
  /** Its pixels: straight RGBA, rows from the top. */
  readonly pixels: ImageData;
  /** The world rectangle `[minX, minY, maxX, maxY]` it covers. */
  readonly rect: readonly [number, number, number, number];
  /** Its identity, for what is kept drawn with it. */
  readonly id: number;
}

let made = 0;

/** A texture of `pixels` (shown as `image`) on `rect`. */
export function spriteTexture(image: CanvasImageSource, pixels: ImageData, rect: readonly [number, number, number, number]): SpriteTexture {
  return { image, pixels, rect: [rect[0], rect[1], rect[2], rect[3]], id: ++made };
}

/**
 * Draws the image where it lies in the world under the context's current (world)
 * transform: the caller clips to what it fills. The transform is put back.
 */
export function paintImage(ctx: CanvasRenderingContext2D, tex: SpriteTexture): void {
  const [x0, y0, x1, y1] = tex.rect, w = tex.pixels.width, h = tex.pixels.height;
  const m = ctx.getTransform();
  // image pixel (i, j) → world (x0 + i·sx, y1 − j·sy): row 0 along the top
  ctx.transform((x1 - x0) / w, 0, 0, -(y1 - y0) / h, x0, y1);
  ctx.drawImage(tex.image, 0, 0);
  ctx.setTransform(m);
}

/** Each cell's colour under a texture, kept for the geometry and the texture it was made for. */
const kept = new WeakMap<SpriteTexture, { geometry: number; colours: Uint32Array }>();

/**
 * The image's colour under each cell — the mean of the pixels under its corners and its
 * centre — as little-endian RGB (alpha byte 0), the pixel format the hand rasteriser
 * writes: a piece a few pixels wide shows its colour rather than a pattern.
 */
export function cellColours(geo: Geometry, tex: SpriteTexture): Uint32Array {
  const k = kept.get(tex);
  if (k && k.geometry === geo.id) return k.colours;
  const [x0, y0, x1, y1] = tex.rect, { width: w, height: h, data } = tex.pixels;
  const sx = w / (x1 - x0), sy = h / (y1 - y0), xy = geo.coords, off = geo.offsets;
  const colours = new Uint32Array(geo.cellCount);
  let r = 0, g = 0, b = 0, n = 0;
  const add = (x: number, y: number): void => {
    const i = Math.min(w - 1, Math.max(0, Math.floor((x - x0) * sx)));
    const j = Math.min(h - 1, Math.max(0, Math.floor((y1 - y) * sy)));
    const p = 4 * (j * w + i);
    r += data[p]!;
    g += data[p + 1]!;
    b += data[p + 2]!;
    n++;
  };
  for (let c = 0; c < geo.cellCount; c++) {
    const a = off[c]!, e = off[c + 1]!;
    r = g = b = n = 0;
    let cx = 0, cy = 0;
    for (let q = a; q < e; q++) {
      cx += xy[2 * q]! / (e - a);
      cy += xy[2 * q + 1]! / (e - a);
    }
    // the corners a tenth of the way in, so a cell on the rim does not take the outside's colour
    for (let q = a; q < e; q++) add(xy[2 * q]! + 0.1 * (cx - xy[2 * q]!), xy[2 * q + 1]! + 0.1 * (cy - xy[2 * q + 1]!));
    add(cx, cy);
    if (n > 0) colours[c] = (Math.round(r / n) | (Math.round(g / n) << 8) | (Math.round(b / n) << 16)) >>> 0;
  }
  kept.set(tex, { geometry: geo.id, colours });
  return colours;
}
