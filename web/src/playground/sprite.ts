// A sprite as the object: a picture whose alpha, traced by the engine (`outlineFromAlpha`),
// is the outline with its holes, and whose pixels are the object's texture. Made from a
// sample (by name, so a link can hold it) or from a PNG the user dropped on the page.

import { outlineFromAlpha } from 'kiretsu';
import { spriteTexture } from '../render';
import type { SpriteTexture } from '../render';
import { errorText } from './dom';
import { SAMPLES, drawSample } from './sprites';
import type { SampleName } from './sprites';

/** The longest side a dropped image keeps (larger ones are scaled down): a world unit a pixel, so this bounds the cells. */
const MAX_SIDE = 800;

export interface Sprite {
  /** The sample's name, or null for a dropped image (which a URL cannot hold). */
  readonly sample: SampleName | null;
  /** What the page calls it. */
  readonly label: string;
  /** The outline: its rings in world units (a pixel each, y up, the image's lower-left corner at the origin), the outer one first. */
  readonly rings: Float64Array[];
  /** The picture as the object's texture, on the rectangle (0, 0) to (width, height). */
  readonly texture: SpriteTexture;
}

/** The sprite of `canvas`'s picture; throws the engine's words when its alpha has no outline. */
function spriteOf(canvas: HTMLCanvasElement, sample: SampleName | null, label: string): Sprite {
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('no 2D context to read the image');
  const w = canvas.width, h = canvas.height, pixels = ctx.getImageData(0, 0, w, h);
  const rings = outlineFromAlpha(pixels.data, w, h);
  return { sample, label, rings, texture: spriteTexture(canvas, pixels, [0, 0, w, h]) };
}

/** The sample `name`, drawn and traced. */
export function sampleSprite(name: SampleName): Sprite {
  const sample = SAMPLES.find((s) => s.name === name)!;
  return spriteOf(drawSample(name), name, sample.label);
}

/** Whether `name` is a sample's name. */
export function isSampleName(name: string): name is SampleName {
  return SAMPLES.some((s) => s.name === name);
}

/** The first bytes of every PNG file. */
const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/**
 * The sprite of a PNG file, scaled down to `MAX_SIDE` if larger. Rejects with a sentence
 * for the page: not a PNG, a PNG the browser cannot decode, or no outline in its alpha.
 */
export async function fileSprite(file: File): Promise<Sprite> {
  const name = file.name || 'the dropped file';
  const head = new Uint8Array(await file.slice(0, 8).arrayBuffer());
  if (head.length < 8 || PNG_SIGNATURE.some((b, i) => head[i] !== b)) throw new Error(`${name} is not a PNG image`);
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(file);
  } catch (e) {
    throw new Error(`${name} is not a PNG the browser can read (${errorText(e)})`);
  }
  const k = Math.min(1, MAX_SIDE / Math.max(bitmap.width, bitmap.height));
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(1, Math.round(k * bitmap.width));
  canvas.height = Math.max(1, Math.round(k * bitmap.height));
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('no 2D context to read the image');
  ctx.drawImage(bitmap, 0, 0, canvas.width, canvas.height);
  bitmap.close();
  try {
    return spriteOf(canvas, null, name);
  } catch (e) {
    throw new Error(`${name} has no outline to break: ${errorText(e)}`);
  }
}
