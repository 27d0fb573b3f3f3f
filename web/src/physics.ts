// Fragments falling away: a rigid body per detached fragment under simple gravity,
// pushed by the strike that broke it off. Motion is a closed-form function of world time
// (a ballistic integrator with no drag), so pausing freezes it, stepping advances it and
// seeking back puts every piece exactly where it was.

import { grown } from './arrays';
import { newRigid } from './view';
import type { Rigid } from './view';
import type { StrikeRecord } from './settings';

/**
 * A piece in flight. Every one has all these fields from the start (see `newFlight`), so
 * that the engine gives them all one shape: thousands are read every frame.
 */
export interface Flight {
  body: number;
  /** The cells it broke off with (it may lose some to pieces splitting off later). */
  cells: Uint32Array;
  /** World time at which it broke away. */
  birth: number;
  /** Its centre of mass where the engine keeps it (world units). */
  cx: number;
  cy: number;
  /** Centre of mass, velocity (units/s), angle and spin (rad/s) at birth. */
  px: number;
  py: number;
  vx: number;
  vy: number;
  angle: number;
  spin: number;
  /** Largest distance of its cells from the centre of mass. */
  radius: number;
}

/**
 * A flight: every flight made by this one function, fields in one order, its numbers NaN
 * first and then written. (V8 gives an object's fields the representation of the first
 * values stored in them, and a flight's numbers can be whole — a birth time of 8, an
 * angle of 0 — where later ones are fractions: changing a field from whole numbers to
 * doubles drops the code optimised for the old shape, in a strike's first frames, where
 * thousands of flights are read a frame.)
 */
function newFlight(
  body: number, cells: Uint32Array, birth: number, cx: number, cy: number,
  px: number, py: number, vx: number, vy: number, angle: number, spin: number, radius: number,
): Flight {
  const f: Flight = {
    body, cells, birth: NaN, cx: NaN, cy: NaN, px: NaN, py: NaN, vx: NaN, vy: NaN, angle: NaN, spin: NaN, radius: NaN,
  };
  f.birth = birth;
  f.cx = cx;
  f.cy = cy;
  f.px = px;
  f.py = py;
  f.vx = vx;
  f.vy = vy;
  f.angle = angle;
  f.spin = spin;
  f.radius = radius;
  return f;
}

/** A fragment in the air this frame. */
export interface Airborne {
  flight: Flight;
  /**
   * Where it is drawn. For one that has left the canvas, where it left; for one in the
   * air, written from its row of the frame's motion table (`rigidOfMotion`) by the code
   * that reads it (the rows are the frame's motions: thousands of pieces, and each object
   * written costs).
   */
  rigid: Rigid;
}

/** A flight's numbers in a row of `Flights.rows` (`ROW` each). */
const BIRTH = 0, PX = 1, PY = 2, VX = 3, VY = 4, ANGLE = 5, SPIN = 6, CX = 7, CY = 8, RADIUS = 9, CELLS = 10;
/** Where a flight's body is in its row of `Flights.rows`, and how many numbers a row has. */
export const BODY = 11, ROW = 12;

/**
 * A piece's row in a frame's motion table (`MOTION` numbers): its body,
 * its motion now (p′ = R·p + t: cos and sin of the angle, the move, the angle), and its
 * flight's constants (radius and centre of mass where the engine keeps it, the cells it
 * broke off with, when).
 */
export const M_BODY = 0, M_COS = 1, M_SIN = 2, M_TX = 3, M_TY = 4, M_ANGLE = 5, M_RADIUS = 6, M_CX = 7, M_CY = 8, M_CELLS = 9, M_BIRTH = 10;
export const MOTION = 11;

/** Writes the motion of the row at `m` in `motion` (see `MOTION`) into `out`. */
export function rigidOfMotion(motion: Float64Array, m: number, out: Rigid): Rigid {
  out.angle = motion[m + M_ANGLE]!;
  out.cos = motion[m + M_COS]!;
  out.sin = motion[m + M_SIN]!;
  out.tx = motion[m + M_TX]!;
  out.ty = motion[m + M_TY]!;
  return out;
}

function writeRow(f: Flight, rows: Float64Array, o: number): void {
  rows[o + BIRTH] = f.birth;
  rows[o + PX] = f.px;
  rows[o + PY] = f.py;
  rows[o + VX] = f.vx;
  rows[o + VY] = f.vy;
  rows[o + ANGLE] = f.angle;
  rows[o + SPIN] = f.spin;
  rows[o + CX] = f.cx;
  rows[o + CY] = f.cy;
  rows[o + RADIUS] = f.radius;
  rows[o + CELLS] = f.cells.length;
  rows[o + BODY] = f.body;
}

/**
 * The flights by body in launch order (a piece launched again keeps its place), with the
 * numbers each frame reads of every one in typed arrays, a row per flight: thousands are
 * looked at every frame, and reading them off the flight objects (scattered over the heap,
 * their numbers boxed) cost more than the arithmetic done with them.
 */
export class Flights {
  private readonly slotOf = new Map<number, number>();
  private list: Flight[] = [];
  /** Per flight: its numbers (`ROW` each, see `writeRow`). */
  rows = new Float64Array(64 * ROW);
  /** Per flight: its entry in a frame's pieces in the air (its `rigid` written from the frame's motion row where it is read). */
  readonly airs: Airborne[] = [];
  /** Per flight: when it left the canvas for good (+∞ while it has not), and then its entry in a frame's pieces gone and its motion row. */
  goneAt = new Float64Array(64);
  readonly goneAirs: (Airborne | undefined)[] = [];
  goneRows = new Float64Array(64 * MOTION);

  get size(): number {
    return this.list.length;
  }

  /** The flight in slot `i` (launch order). */
  at(i: number): Flight {
    return this.list[i]!;
  }

  get(body: number): Flight | undefined {
    const i = this.slotOf.get(body);
    return i === undefined ? undefined : this.list[i];
  }

  set(body: number, f: Flight): void {
    let i = this.slotOf.get(body);
    if (i === undefined) {
      i = this.list.length;
      this.slotOf.set(body, i);
      this.list.push(f);
      this.airs.push({ flight: f, rigid: newRigid() });
      this.goneAirs.push(undefined);
      if (i >= this.goneAt.length) {
        this.rows = grown(this.rows, 2 * this.rows.length);
        this.goneAt = grown(this.goneAt, 2 * this.goneAt.length);
        this.goneRows = grown(this.goneRows, 2 * this.goneRows.length);
      }
    } else {
      this.list[i] = f;
      this.airs[i] = { flight: f, rigid: newRigid() };
      this.goneAirs[i] = undefined;
    }
    writeRow(f, this.rows, ROW * i);
    this.goneAt[i] = Infinity;
  }

  clear(): void {
    this.slotOf.clear();
    this.list = [];
    this.airs.length = 0;
    this.goneAirs.length = 0;
  }

  /** Drops the flights born at or after `t` (a new branch of history); the others keep their order. */
  dropFrom(t: number): void {
    const kept = this.list
      .map((f, i) => ({ f, air: this.airs[i]!, goneAt: this.goneAt[i]!, goneAir: this.goneAirs[i], row: this.goneRows.slice(MOTION * i, MOTION * (i + 1)) }))
      .filter((k) => k.f.birth < t);
    this.clear();
    for (const k of kept) {
      this.set(k.f.body, k.f);
      const i = this.list.length - 1;
      this.airs[i] = k.air;
      this.goneAt[i] = k.goneAt;
      this.goneAirs[i] = k.goneAir;
      this.goneRows.set(k.row, MOTION * i);
    }
  }

  /** Flight `i` left the canvas for good at `t`, with the motion row at `m` in `motion`: it stays there. */
  leave(i: number, t: number, motion: Float64Array, m: number): Airborne {
    this.goneAt[i] = t;
    this.goneRows.set(motion.subarray(m, m + MOTION), MOTION * i);
    return (this.goneAirs[i] = { flight: this.list[i]!, rigid: rigidOfMotion(motion, m, newRigid()) });
  }

  /** Forgets where every piece left the canvas (it depends on the canvas). */
  forgetLeaving(): void {
    this.goneAt.fill(Infinity);
    this.goneAirs.fill(undefined);
  }
}

function hash01(n: number): number {
  const x = Math.sin(n * 12.9898 + 78.233) * 43758.5453;
  return x - Math.floor(x);
}

export class Gravity {
  /** Seconds of motion per unit of simulated (weighted) distance. */
  readonly secondsPerUnit: number;
  /** Downward acceleration, world units/s². */
  readonly g: number;
  private readonly size: number;
  /** Scratch: one flight's numbers and motion (for `rigidInto`). */
  private readonly row = new Float64Array(ROW);
  private readonly motion = new Float64Array(MOTION);

  /** `size`: the object's extent; 0.6·size units of simulated time pass per second. */
  constructor(size: number) {
    this.size = Math.max(size, 1e-9);
    this.secondsPerUnit = 1 / (0.6 * this.size);
    this.g = 3 * this.size;
  }

  /** Seconds in the air at world time `t`. */
  tau(f: Flight, t: number): number {
    return Math.max(0, t - f.birth) * this.secondsPerUnit;
  }

  centre(f: Flight, t: number): [number, number] {
    const tau = this.tau(f, t);
    return [f.px + f.vx * tau, f.py + f.vy * tau - 0.5 * this.g * tau * tau];
  }

  velocity(f: Flight, t: number): [number, number] {
    return [f.vx, f.vy - this.g * this.tau(f, t)];
  }

  /** Where the body is drawn at world time `t`. */
  rigid(f: Flight, t: number): Rigid {
    return this.rigidInto(f, t, newRigid());
  }

  /** `rigid(f, t)` written into `out`. */
  rigidInto(f: Flight, t: number, out: Rigid): Rigid {
    writeRow(f, this.row, 0);
    this.motionOf(this.row, 0, t, this.motion, 0);
    return rigidOfMotion(this.motion, 0, out);
  }

  /**
   * The motion row (see `MOTION`) at world time `t` of the flight whose numbers are at `o`
   * in `rows` (a `Flights` table), written at `m` in `out`; its body is left to the caller
   * (this runs for every piece in the air every frame).
   */
  motionOf(rows: Float64Array, o: number, t: number, out: Float64Array, m: number): void {
    const tau = Math.max(0, t - rows[o + BIRTH]!) * this.secondsPerUnit;
    const x = rows[o + PX]! + rows[o + VX]! * tau, y = rows[o + PY]! + rows[o + VY]! * tau - 0.5 * this.g * tau * tau;
    const angle = rows[o + ANGLE]! + rows[o + SPIN]! * tau;
    const c = Math.cos(angle), s = Math.sin(angle), fcx = rows[o + CX]!, fcy = rows[o + CY]!;
    out[m + M_COS] = c;
    out[m + M_SIN] = s;
    out[m + M_TX] = x - (c * fcx - s * fcy);
    out[m + M_TY] = y - (s * fcx + c * fcy);
    out[m + M_ANGLE] = angle;
    out[m + M_RADIUS] = rows[o + RADIUS]!;
    out[m + M_CX] = fcx;
    out[m + M_CY] = fcy;
    out[m + M_CELLS] = rows[o + CELLS]!;
    out[m + M_BIRTH] = rows[o + BIRTH]!;
  }

  /** A fragment breaking off a resting body, kicked by `strike`. */
  fromRest(body: number, cells: Uint32Array, birth: number, cx: number, cy: number, radius: number, strike: StrikeRecord | null): Flight {
    let fx = 0, fy = -1, rx = 0, ry = 0;
    if (strike) {
      const fl = Math.hypot(strike.dx, strike.dy) || 1;
      fx = strike.dx / fl;
      fy = strike.dy / fl;
      const ddx = cx - strike.x, ddy = cy - strike.y, dl = Math.hypot(ddx, ddy);
      if (dl > 1e-9) {
        rx = ddx / dl;
        ry = ddy / dl;
      }
    }
    const h = hash01(body + 1);
    const push = 0.35 * this.size, spread = (0.2 + 0.15 * h) * this.size;
    const turn = rx * fy - ry * fx;
    return newFlight(
      body, cells, birth, cx, cy, cx, cy,
      push * fx + spread * rx,
      push * fy + spread * ry + 0.25 * this.size,
      0,
      (turn >= 0 ? 1 : -1) * (0.6 + 1.8 * hash01(body + 7)),
      radius,
    );
  }

  /** A piece splitting off a fragment already in flight: it carries on with the parent's motion. */
  fromParent(parent: Flight, body: number, cells: Uint32Array, birth: number, cx: number, cy: number, radius: number): Flight {
    const r = this.rigid(parent, birth);
    const c = r.cos, s = r.sin;
    const wx = c * cx - s * cy + r.tx, wy = s * cx + c * cy + r.ty;
    const [pcx, pcy] = this.centre(parent, birth);
    const [pvx, pvy] = this.velocity(parent, birth);
    const ox = wx - pcx, oy = wy - pcy, ol = Math.hypot(ox, oy) || 1;
    const kick = 0.06 * this.size;
    return newFlight(
      body, cells, birth, cx, cy, wx, wy,
      pvx - parent.spin * oy + (kick * ox) / ol,
      pvy + parent.spin * ox + (kick * oy) / ol,
      r.angle,
      parent.spin + (hash01(body + 3) - 0.5) * 1.6,
      radius,
    );
  }
}
