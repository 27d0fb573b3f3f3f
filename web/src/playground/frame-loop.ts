// The frame loop: one `step()` of Δd per animation frame while playing and something
// moves, a redraw when anything drawn changed, and the timings the readout shows.

import type { Probe } from './probe';

/** What the loop drives. */
export interface FrameWork {
  /** Whether playing should advance time. */
  isActive(): boolean;
  /** One step of Δd. */
  step(): void;
  /** Draws the frame; false if there is nothing to draw yet. */
  draw(): boolean;
  /** After each animation frame (`stamp`: its time, ms). */
  after(stamp: number): void;
  /** Crack tips still moving and pieces in the air now (for the frame samples). */
  activeTips(): number;
  flying(): number;
  /** World time now. */
  time(): number;
}

export class FrameLoop {
  playing: boolean;
  /** Whether something drawn changed since the last frame was drawn. */
  dirty = true;
  /** Frames drawn. */
  frames = 0;
  /** Frames per second, and the ms of a step and of a drawing (moving averages). */
  fps = 0;
  stepMs = 0;
  renderMs = 0;
  private lastStamp = 0;
  private lastStepMs = 0;
  private lastRenderMs = 0;

  constructor(private readonly work: FrameWork, private readonly probe: Probe, playing: boolean) {
    this.playing = playing;
  }

  start(): void {
    requestAnimationFrame((t) => this.frame(t));
  }

  /** One step now, timed. */
  step(): void {
    const t0 = performance.now();
    this.work.step();
    this.probe.book('step total', t0);
    this.lastStepMs = performance.now() - t0;
    this.stepMs = this.stepMs === 0 ? this.lastStepMs : 0.9 * this.stepMs + 0.1 * this.lastStepMs;
  }

  /** Draws now, timed. */
  draw(): void {
    const t0 = performance.now();
    if (!this.work.draw()) return;
    this.dirty = false;
    this.frames++;
    this.lastRenderMs = performance.now() - t0;
    this.renderMs = this.renderMs === 0 ? this.lastRenderMs : 0.9 * this.renderMs + 0.1 * this.lastRenderMs;
  }

  /** Logs a frame sample: what this frame did, `intervalMs` after the last one. */
  sample(stepped: boolean, drawn: boolean, intervalMs: number): void {
    this.probe.sample({
      stepMs: stepped ? this.lastStepMs : 0,
      renderMs: drawn ? this.lastRenderMs : 0,
      intervalMs,
      time: this.work.time(),
      activeTips: this.work.activeTips(),
      flying: this.work.flying(),
    });
  }

  private frame(stamp: number): void {
    const interval = this.lastStamp > 0 ? stamp - this.lastStamp : 0;
    this.lastStamp = stamp;
    if (interval > 0) this.fps = this.fps === 0 ? 1000 / interval : 0.92 * this.fps + 0.08 * (1000 / interval);
    let stepped = false;
    if (this.playing && this.work.isActive()) {
      this.step();
      stepped = true;
    }
    let drawn = false;
    if (this.dirty) {
      this.draw();
      drawn = true;
    }
    if (stepped || drawn) this.sample(stepped, drawn, interval);
    this.work.after(stamp);
    if (drawn) this.probe.onDrawn?.();
    requestAnimationFrame((t) => this.frame(t));
  }
}
