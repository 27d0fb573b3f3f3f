// What has happened to the object, as the page keeps it: the strikes, the fragments and
// whole cracks in the order the engine reported them (what the marks layer paints), the
// partial cracks now, and how far time has been computed. A strike made while looking at
// the past cuts everything after it: a new branch.

import { countBefore } from '../render';
import type { CrackLog, FragmentRecord, Mark } from '../render';
import type { StrikeRecord } from '../settings';

export class History {
  /** Fragments in the order they broke off, up to `maxTime`; replays do not repeat them. */
  log: FragmentRecord[] = [];
  /** Body → when the fragment logged for it broke off (a body breaks off once in a history). */
  private readonly logged = new Map<number, number>();
  /** Cracked edges in the order they cracked, up to `maxTime`, and which edges they are. */
  cracks: CrackLog = { times: [], segs: [] };
  private crackEdges = new Set<number>();
  private crackEdgeList: number[] = [];
  /** How many of `cracks` have their segment copied. */
  private crackFilled = 0;
  marks: Mark[] = [];
  /** The partial cracks now (node to tip, x0,y0,x1,y1 each). */
  front = new Float64Array(0);
  /** Changes whenever the logs are cut (a new branch of history) or the object rebuilt. */
  logEpoch = 0;
  strikes: StrikeRecord[] = [];
  /** The furthest time reached in this branch. */
  maxTime = 0;
  /** The last time something happened (an event, a moving tip, a strike). */
  lastActivity = -Infinity;
  /** The largest material factor any strike was made with (cracks run slower by it). */
  maxFactor = 1;

  /** Empties it for a new object whose material's largest factor is `maxFactor`. */
  reset(maxFactor: number): void {
    this.strikes = [];
    this.log = [];
    this.logged.clear();
    this.cracks = { times: [], segs: [] };
    this.crackEdges = new Set();
    this.crackEdgeList = [];
    this.crackFilled = 0;
    this.marks = [];
    this.front = new Float64Array(0);
    this.logEpoch++;
    this.maxTime = 0;
    this.lastActivity = -Infinity;
    this.maxFactor = maxFactor;
  }

  /** An `edge_cracked` event (its segment comes with `takeSegments`). */
  crack(edge: number, time: number): void {
    if (this.crackEdges.has(edge)) return;
    this.crackEdges.add(edge);
    this.crackEdgeList.push(edge);
    this.marks.push({ kind: 'crack', time, index: this.cracks.times.length });
    this.cracks.times.push(time);
  }

  /** A `fragment_detached` event. */
  fragment(rec: FragmentRecord): void {
    if (this.logged.get(rec.body) === rec.time) return;
    this.logged.set(rec.body, rec.time);
    this.marks.push({ kind: 'fragment', time: rec.time, index: this.log.length });
    this.log.push(rec);
  }

  /**
   * Reads the engine's `crackSegments()` at time `t`: the k-th whole segment is the k-th
   * cracked edge (new ones are copied for the marks layer); after the whole ones come the
   * partial ones, drawn every frame.
   */
  takeSegments(seg: Float64Array, t: number): void {
    const whole = Math.min(countBefore(this.cracks.times, t), seg.length >> 2);
    for (let k = this.crackFilled; k < whole; k++) this.cracks.segs.push(seg[4 * k]!, seg[4 * k + 1]!, seg[4 * k + 2]!, seg[4 * k + 3]!);
    this.crackFilled = Math.max(this.crackFilled, whole);
    this.front = seg.slice(4 * whole);
    this.maxTime = Math.max(this.maxTime, t);
  }

  /** Whether a strike at `t` starts a new branch (time has been further, or strikes wait). */
  branchesAt(t: number): boolean {
    return t < this.maxTime - 1e-9 || this.strikes.some((k) => k.time > t);
  }

  /** Forgets everything from `t` on: later strikes, fragments and cracks. */
  cutAt(t: number): void {
    this.strikes = this.strikes.filter((k) => k.time <= t);
    const keep = this.log.filter((r) => r.time < t);
    const n = countBefore(this.cracks.times, t);
    if (keep.length !== this.log.length || n !== this.cracks.times.length) {
      this.log = keep;
      this.logged.clear();
      for (const r of keep) this.logged.set(r.body, r.time);
      this.cracks = { times: this.cracks.times.slice(0, n), segs: this.cracks.segs.slice(0, 4 * n) };
      this.crackFilled = Math.min(this.crackFilled, n);
      this.crackEdgeList = this.crackEdgeList.slice(0, n);
      this.crackEdges = new Set(this.crackEdgeList);
      this.marks = this.marks.filter((m) => m.time < t);
      this.logEpoch++;
    }
    this.maxTime = t;
  }

  /** Records a strike as given to the engine (so that a link replays it exactly). */
  strike(k: StrikeRecord): void {
    this.strikes.push(k);
    this.lastActivity = k.time;
    this.maxFactor = Math.max(this.maxFactor, k.alpha, k.beta, k.gamma);
  }
}
