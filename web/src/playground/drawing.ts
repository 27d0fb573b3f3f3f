// Drawing mode: the user clicks the corners of an outline of their own; the first
// corner, a double click or Enter finishes it, Esc cancels.

import { counterClockwise } from '../shapes';
import type { Pt } from '../shapes';
import { byId } from './dom';
import type { Messages } from './messages';
import type { Draft } from './overlay';
import type { Screen } from './screen';

/** What drawing mode asks of the page. */
export interface DrawingHost {
  setPlaying(on: boolean): void;
  redraw(): void;
  /** Builds the object from this outline (counter-clockwise); says whether it could. */
  useOutline(outline: Pt[]): boolean;
  /** Puts the settings into the controls. */
  syncControls(): void;
}

export class DrawingMode {
  /** The corners so far (world units), while drawing. */
  private points: Pt[] | null = null;
  private hover: Pt | null = null;

  constructor(private readonly screen: Screen, private readonly messages: Messages, private readonly host: DrawingHost) {}

  get active(): boolean {
    return this.points !== null;
  }

  /** What the overlay shows of it (null when not drawing). */
  draft(): Draft | null {
    return this.points ? { points: this.points, hover: this.hover } : null;
  }

  start(): void {
    this.points = [];
    this.hover = null;
    this.host.setPlaying(false);
    document.body.classList.add('drawing');
    byId('draw', HTMLButtonElement).textContent = 'Finish outline';
    this.messages.show('Draw an outline: click to add corners; click the first corner, double-click or press Enter to finish; Esc cancels.', 'info', 0);
    this.host.redraw();
  }

  /** A click at canvas pixel (px, py): a corner, or the end if it is on the first corner. */
  addPoint(px: number, py: number): void {
    const view = this.screen.view, points = this.points, dpr = this.screen.dpr;
    if (!points || !view) return;
    const p = view.toWorld(px, py);
    const first = points[0];
    if (first && points.length >= 3) {
      const [fx, fy] = view.toCanvas(first[0], first[1]);
      if (Math.hypot(fx - px, fy - py) < 10 * dpr) {
        this.finish();
        return;
      }
    }
    const last = points[points.length - 1];
    if (last && Math.hypot(last[0] - p[0], last[1] - p[1]) * view.scale < 2 * dpr) return;
    points.push([Math.round(p[0] * 10) / 10, Math.round(p[1] * 10) / 10]);
    this.host.redraw();
  }

  /** The pointer moved to canvas pixel (px, py). */
  hoverAt(px: number, py: number): void {
    const view = this.screen.view;
    if (!this.points || !view) return;
    this.hover = view.toWorld(px, py);
    this.host.redraw();
  }

  finish(): void {
    const pts = this.points;
    this.stop();
    if (!pts || pts.length < 3) {
      this.messages.show('An outline needs at least three corners.');
      return;
    }
    if (this.host.useOutline(counterClockwise(pts))) {
      this.messages.hide();
      this.host.setPlaying(true);
    }
    this.host.syncControls();
  }

  stop(): void {
    this.points = null;
    this.hover = null;
    document.body.classList.remove('drawing');
    byId('draw', HTMLButtonElement).textContent = 'Draw outline';
    this.messages.hide();
    this.host.redraw();
  }
}
