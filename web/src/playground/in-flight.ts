// The pieces physics moves, this frame, and their motion rows: refilled every frame from
// the pieces of one object (the page's, or a shattered piece's), in the order they were made.

import type { Piece, Place } from 'kiretsu/rapier';
import { M_ALPHA, M_ANGLE, M_BODY, M_COS, M_CX, M_CY, M_RADIUS, M_SIN, M_TX, M_TY, MOTION } from '../physics';
import type { Airborne } from '../physics';
import type { View } from '../view';
import { newRigid } from '../view';

/** One object's pieces as physics moves them (kiretsu/rapier's `FractureBodies` is one). */
export interface PieceSource {
  readonly pieces: readonly Piece[];
  /** Writes where piece `p` is now; false once it is gone. */
  place(p: Piece, out: Place): boolean;
  /** Seconds debris falls before it is gone. */
  readonly debrisLife: number;
  /** The object's size (a gone piece's row is this far below, times 100). */
  readonly size: number;
}

export class InFlight {
  /** The pieces on the canvas (one array, refilled by `refill`). */
  readonly flying: Airborne[] = [];
  /** Pieces drawn nowhere: off the canvas, or gone. */
  readonly gone: Airborne[] = [];
  /** A row of `MOTION` numbers for each of `flying`, then of `gone` (see `Frame.motion`). */
  motion = new Float64Array(0);
  /** Each piece's entry, by its index in the physics' pieces (kept: thousands of pieces a frame). */
  private readonly entries: Airborne[] = [];
  /** Scratch: a piece's place. */
  private readonly place: Place = { x: NaN, y: NaN, angle: NaN };
  /** Scratch: the rows of the pieces drawn nowhere, until they go after the others. */
  private goneRows = new Float64Array(0);

  clear(): void {
    this.flying.length = 0;
    this.gone.length = 0;
  }

  /** Forgets every piece's entry (a new object). */
  forget(): void {
    this.clear();
    this.entries.length = 0;
  }

  /**
   * Refills `flying` with the pieces of `bodies` on a `w` × `h` canvas (the same array:
   * thousands of entries a frame) and `gone` with the others and those `hidden` says are
   * out of play; debris fades over its life.
   */
  refill(bodies: PieceSource, view: View, w: number, h: number, hidden: ((p: Piece) => boolean) | null = null): void {
    this.clear();
    const pieces = bodies.pieces, n = pieces.length, life = bodies.debrisLife;
    if (MOTION * n > this.motion.length) this.motion = new Float64Array(2 * MOTION * n);
    if (MOTION * n > this.goneRows.length) this.goneRows = new Float64Array(2 * MOTION * n);
    const motion = this.motion, goneRows = this.goneRows, s = view.scale, now = this.place;
    for (let i = 0; i < n; i++) {
      const p = pieces[i]!, a = this.entry(i, p);
      const onCanvas = this.flying.length, m = MOTION * onCanvas, g = MOTION * this.gone.length;
      if ((hidden && hidden(p)) || !bodies.place(p, now)) {
        this.row(goneRows, g, p, 0, 0, -100 * bodies.size, 0);
        this.gone.push(a);
        continue;
      }
      // Its centre on the canvas, and whether any of it is there.
      const px = view.ox + s * now.x, py = view.oy - s * now.y, reach = p.radius * s + 4;
      if (py - reach > h || py + reach < 0 || px + reach < 0 || px - reach > w) {
        this.row(goneRows, g, p, now.angle, now.x, now.y, 0);
        this.gone.push(a);
        continue;
      }
      this.row(motion, m, p, now.angle, now.x, now.y, p.debris ? Math.max(0, 1 - p.age / life) : 1);
      a.alpha = motion[m + M_ALPHA]!;
      this.flying.push(a);
    }
    // The rows of the pieces drawn nowhere after the others (flying and gone are all n pieces).
    motion.set(goneRows.subarray(0, MOTION * this.gone.length), MOTION * this.flying.length);
  }

  private entry(i: number, p: Piece): Airborne {
    let a = this.entries[i];
    if (!a || a.piece !== p) a = this.entries[i] = { piece: p, rigid: newRigid(), alpha: 1 };
    return a;
  }

  /** Piece `p` turned by `angle` with its centroid at (x, y), at opacity `alpha`, as the row at `m` in `out`. */
  private row(out: Float64Array, m: number, p: Piece, angle: number, x: number, y: number, alpha: number): void {
    const c = Math.cos(angle), s = Math.sin(angle);
    out[m + M_BODY] = p.body;
    out[m + M_COS] = c;
    out[m + M_SIN] = s;
    // p′ = R·p + t takes the centroid to (x, y).
    out[m + M_TX] = x - (c * p.cx - s * p.cy);
    out[m + M_TY] = y - (s * p.cx + c * p.cy);
    out[m + M_ANGLE] = angle;
    out[m + M_RADIUS] = p.radius;
    out[m + M_CX] = p.cx;
    out[m + M_CY] = p.cy;
    out[m + M_ALPHA] = alpha;
  }
}
