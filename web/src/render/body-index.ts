// Cells grouped by body, indexed again in place each frame the bodies change.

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
