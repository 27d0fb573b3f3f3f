// What the test hook and the benchmark watch the frames with: frame samples, stage
// timings and whether a drawn frame waits for its pixels. The playground's parts report to
// the one probe it holds; the test hook (test-hook.ts) reads it and turns it on and off.

export interface FrameSample {
  stepMs: number;
  renderMs: number;
  intervalMs: number;
  time: number;
  /** Crack tips still moving, and pieces in the air, when the frame was drawn. */
  activeTips: number;
  flying: number;
}

export class Probe {
  /** ms by stage summed over the frames since profiling began, or null when not profiling. */
  profile: Record<string, number> | null = null;
  /** Frames drawn since profiling began. */
  profileFrames = 0;
  /** Whether each drawn frame waits for its rasterisation (so render ms is the full cost). */
  flushRaster = false;
  /** Frame samples not read yet (the oldest dropped past 2000). */
  readonly samples: FrameSample[] = [];
  /** Called after each drawn frame. */
  onDrawn: (() => void) | null = null;

  /** The time now if profiling (to hand to `book`), else 0. */
  start(): number {
    return this.profile ? performance.now() : 0;
  }

  /** Books the ms since `since` under `name`, if profiling. */
  book(name: string, since: number): void {
    if (this.profile) this.profile[name] = (this.profile[name] ?? 0) + performance.now() - since;
  }

  sample(s: FrameSample): void {
    this.samples.push(s);
    if (this.samples.length > 2000) this.samples.splice(0, 1000);
  }
}
