// What the page shows of the run: the readout strip (cells, tips, fragments, pieces
// shattered again, time and the frame timings) and the timeline's position.

import { byId, fmt } from './dom';
import type { FrameLoop } from './frame-loop';
import type { Scene } from './scene';

/** Pieces shattered into objects of their own and the deepest level, as the readout shows them. */
function refinedText(scene: Scene): string {
  const r = scene.refined;
  return r.made === 0 ? '0' : `${r.made} · depth ${r.deepest}`;
}

export class Readout {
  private readoutAt = 0;
  /** The timeline's label as last written (so a frame writes it only when it changes). */
  private timelineLabel = '';
  /** Whether the timeline is behind the time shown, and when it was last written. */
  private timelineStale = false;
  private timelineAt = 0;

  constructor(private readonly scene: Scene, private readonly loop: FrameLoop) {}

  /**
   * After a frame was drawn. While playing the timeline follows at the readout's pace
   * (writing a range input is a style and layout change, ~0.5 ms a frame); otherwise at once.
   */
  drawn(): void {
    if (this.loop.playing) this.timelineStale = true;
    else this.syncTimeline();
  }

  /** After each animation frame: the timeline if it is behind, the readout five times a second. */
  tick(stamp: number): void {
    if (this.timelineStale && stamp - this.timelineAt >= 100) this.syncTimeline();
    if (stamp - this.readoutAt > 200) {
      this.readoutAt = stamp;
      this.update();
    }
  }

  update(): void {
    const f = this.scene.fracture, loop = this.loop;
    if (!f) return;
    const fragments = Math.max(0, f.bodyCount - 1);
    const rows: [string, string][] = [
      ['cells', f.cellCount.toLocaleString('en')],
      ['active tips', String(this.scene.activeTips())],
      ['fragments', String(fragments)],
      ['refined', refinedText(this.scene)],
      ['t', fmt(f.time, 1)],
      ['step', `${fmt(loop.stepMs, 2)} ms`],
      ['render', `${fmt(loop.renderMs, 2)} ms`],
      ['fps', fmt(loop.fps, 0)],
    ];
    if (!loop.playing) rows.push(['', 'paused (space plays)']);
    else if (!this.scene.isActive() && this.scene.history.strikes.length === 0) rows.push(['', 'click the object to strike']);
    const el = byId('readout', HTMLElement);
    el.replaceChildren(
      ...rows.map(([k, v]) => {
        const row = document.createElement('span');
        const a = document.createElement('span');
        a.textContent = k === '' ? '' : `${k} `;
        const b = document.createElement('b');
        b.textContent = v;
        row.append(a, b);
        return row;
      }),
    );
  }

  private syncTimeline(): void {
    const f = this.scene.fracture;
    this.timelineStale = false;
    this.timelineAt = performance.now();
    if (!f) return;
    const timeline = byId('timeline', HTMLInputElement);
    const max = Math.max(this.scene.history.maxTime, f.time);
    const maxText = String(max), valueText = String(f.time), label = `${fmt(f.time, 1)} / ${fmt(max, 1)}`;
    if (timeline.max !== maxText) timeline.max = maxText;
    if (timeline.value !== valueText) timeline.value = valueText;
    if (this.timelineLabel !== label) byId('time-label', HTMLOutputElement).textContent = this.timelineLabel = label;
  }
}
