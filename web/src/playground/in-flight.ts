// The pieces in the air this frame, and their motion rows: refilled every frame from the
// flights, in launch order.

import { grown } from '../arrays';
import { BODY, M_BODY, M_COS, M_CX, M_CY, M_RADIUS, M_SIN, M_TX, M_TY, MOTION, ROW } from '../physics';
import type { Airborne, Flights, Gravity } from '../physics';
import type { BodyIndex } from '../render';
import type { View } from '../view';

export class InFlight {
  /** The pieces in the air and on the canvas (one array, refilled by `refill`). */
  readonly flying: Airborne[] = [];
  /** Pieces that have left the canvas for good (drawn nowhere), where they left. */
  readonly gone: Airborne[] = [];
  /** A row of `MOTION` numbers for each of `flying`, then of `gone` (see `Frame.motion`). */
  motion = new Float64Array(0);
  /** Scratch: the flights' slots that are gone. */
  private goneSlots = new Int32Array(0);

  clear(): void {
    this.flying.length = 0;
    this.gone.length = 0;
  }

  /**
   * Refills `flying` with the pieces in the air at `t` that are still on the canvas (the
   * same array: thousands of entries a frame). Those that have left it for good (below it
   * and falling, or off a side and moving away) go to `gone` with where they left: they are
   * not moved any more. `w` × `h`: the canvas in pixels.
   */
  refill(t: number, fl: Flights, g: Gravity, bodies: BodyIndex, view: View, w: number, h: number): void {
    this.clear();
    const out = this.flying;
    const s = view.scale;
    const rows = fl.rows, goneAt = fl.goneAt, airs = fl.airs, n = fl.size;
    if (MOTION * n > this.motion.length) this.motion = new Float64Array(2 * MOTION * n);
    const motion = this.motion;
    const gone = this.goneSlots.length < n ? (this.goneSlots = new Int32Array(2 * n)) : this.goneSlots;
    let goneCount = 0;
    for (let i = 0; i < n; i++) {
      const o = ROW * i;
      if (!(rows[o]! < t)) continue; // not born yet
      if (t >= goneAt[i]!) {
        gone[goneCount++] = i;
        continue;
      }
      const body = rows[o + BODY]! | 0;
      if (bodies.count(body) === 0) continue; // all split off into pieces of its own
      const m = MOTION * out.length;
      g.motionOf(rows, o, t, motion, m);
      motion[m + M_BODY] = body;
      // Its centre on the canvas: where the motion takes its centre of mass.
      const co = motion[m + M_COS]!, si = motion[m + M_SIN]!, cx = motion[m + M_CX]!, cy = motion[m + M_CY]!;
      const px = view.ox + s * (co * cx - si * cy + motion[m + M_TX]!);
      const py = view.oy - s * (si * cx + co * cy + motion[m + M_TY]!);
      const r = motion[m + M_RADIUS]! * s + 4;
      const below = py - r > h, left = px + r < 0, right = px - r > w;
      if (below || left || right) {
        // Past the top of its arc below the canvas, or moving away beside it: it never comes back.
        const [vx, vy] = g.velocity(fl.at(i), t);
        if ((below && vy <= 0) || (left && vx <= 0) || (right && vx >= 0)) {
          fl.leave(i, t, motion, m);
          gone[goneCount++] = i;
        }
        continue;
      }
      // One entry per piece (its `rigid` is written from the row where it is read).
      out.push(airs[i]!);
    }
    // Then the pieces gone, in the same order, each where it left.
    if (MOTION * (out.length + goneCount) > motion.length) this.motion = grown(motion, 2 * MOTION * (out.length + goneCount));
    for (let k = 0; k < goneCount; k++) {
      const i = gone[k]!;
      this.motion.set(fl.goneRows.subarray(MOTION * i, MOTION * (i + 1)), MOTION * (out.length + k));
      this.gone.push(fl.goneAirs[i]!);
    }
  }
}
