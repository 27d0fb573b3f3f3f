// A frame's motion table: a row of numbers per piece drawn moved (thousands a frame, read
// from typed rows rather than off objects scattered over the heap), and the entry each
// piece has in a frame's list of pieces.

import type { Piece } from 'kiretsu/rapier';
import type { Rigid } from '../view';

/** A piece in the air or at rest this frame, drawn where physics has it. */
export interface Airborne {
  piece: Piece;
  /**
   * Where it is drawn: written from its row of the frame's motion table (`rigidOfMotion`)
   * by the code that reads it (thousands of pieces, and each object written costs).
   */
  rigid: Rigid;
  /** Its opacity (debris fades as it falls). */
  alpha: number;
}

/**
 * A piece's row in a frame's motion table (`MOTION` numbers): its body, its motion now
 * (p′ = R·p + t: cos and sin of the angle, the move, the angle), how far its cells reach
 * from their centroid, that centroid in the object (x, y), and its opacity (debris fades).
 */
export const M_BODY = 0, M_COS = 1, M_SIN = 2, M_TX = 3, M_TY = 4, M_ANGLE = 5, M_RADIUS = 6, M_CX = 7, M_CY = 8, M_ALPHA = 9;
export const MOTION = 10;

/** Writes the motion of the row at `m` in `motion` (see `MOTION`) into `out`. */
export function rigidOfMotion(motion: Float64Array, m: number, out: Rigid): Rigid {
  out.angle = motion[m + M_ANGLE]!;
  out.cos = motion[m + M_COS]!;
  out.sin = motion[m + M_SIN]!;
  out.tx = motion[m + M_TX]!;
  out.ty = motion[m + M_TY]!;
  return out;
}
