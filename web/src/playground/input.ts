// The pointer and the keys: a click strikes in the set direction, a press-drag-release on
// the object aims, one on empty space throws a ball (with gravity on), clicks in drawing
// mode add corners; keys play, step, seek back and reset.

import type { DrawingMode } from './drawing';
import type { Aim } from './overlay';
import type { Screen } from './screen';

/** Pointer travel (CSS px) that turns a click into an aimed drag. */
const DRAG_THRESHOLD = 6;

/** What the pointer and the keys ask of the page. */
export interface InputHost {
  /** Strikes at canvas pixel (px, py) towards world direction (dx, dy). */
  strikeAt(px: number, py: number, dx: number, dy: number): void;
  /** The direction of a plain click (world). */
  clickDirection(): [number, number];
  /** Whether canvas pixel (px, py) is on the object or a piece. */
  onObject(px: number, py: number): boolean;
  /** Whether balls can be thrown (gravity is on). */
  canThrow(): boolean;
  /** Throws a ball from canvas pixel (px, py) with the velocity of a drag of (dx, dy) canvas pixels. */
  throwBall(px: number, py: number, dx: number, dy: number): void;
  redraw(): void;
  togglePlay(): void;
  stepForward(): void;
  stepBack(): void;
  reset(): void;
}

interface PointerPress extends Aim {
  id: number;
  dragging: boolean;
}

export class Input {
  private press: PointerPress | null = null;

  constructor(private readonly screen: Screen, private readonly drawing: DrawingMode, private readonly host: InputHost) {}

  /** The aimed drag under way, if any (for the overlay). */
  aim(): Aim | null {
    return this.press && this.press.dragging ? this.press : null;
  }

  bind(): void {
    this.bindPointer();
    this.bindKeys();
  }

  private bindPointer(): void {
    const c = this.screen.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      const [x, y] = this.screen.clientToCanvas(e.clientX, e.clientY);
      if (this.drawing.active) {
        this.drawing.addPoint(x, y);
        return;
      }
      c.setPointerCapture(e.pointerId);
      const ball = this.host.canThrow() && !this.host.onObject(x, y);
      this.press = { id: e.pointerId, x0: x, y0: y, x, y, ball, dragging: false };
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      const [x, y] = this.screen.clientToCanvas(e.clientX, e.clientY);
      this.drawing.hoverAt(x, y);
      const p = this.press;
      if (!p || p.id !== e.pointerId) return;
      p.x = x;
      p.y = y;
      if (!p.dragging && Math.hypot(x - p.x0, y - p.y0) > DRAG_THRESHOLD * this.screen.dpr) p.dragging = true;
      if (p.dragging) this.host.redraw();
    });
    c.addEventListener('pointerup', (e) => {
      const p = this.press;
      if (!p || p.id !== e.pointerId) return;
      this.press = null;
      if (p.dragging && p.ball) this.host.throwBall(p.x0, p.y0, p.x - p.x0, p.y - p.y0);
      else if (p.dragging) {
        // Screen y points down, world y up.
        this.host.strikeAt(p.x0, p.y0, p.x - p.x0, -(p.y - p.y0));
      } else {
        const [dx, dy] = this.host.clickDirection();
        this.host.strikeAt(p.x0, p.y0, dx, dy);
      }
      this.host.redraw();
    });
    c.addEventListener('pointercancel', () => {
      this.press = null;
      this.host.redraw();
    });
    c.addEventListener('dblclick', (e) => {
      if (this.drawing.active) {
        e.preventDefault();
        this.drawing.finish();
      }
    });
  }

  private bindKeys(): void {
    window.addEventListener('keydown', (e) => {
      const target = e.target;
      if (target instanceof HTMLElement && target.closest('input[type=text], input[type=number], textarea, select')) return;
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      // The timeline keeps its arrow keys; a focused button or box does not get space.
      if (target instanceof HTMLInputElement && target.type === 'range' && e.key.startsWith('Arrow')) return;
      if (e.key === ' ' && target instanceof HTMLElement && target.closest('button, input')) e.preventDefault();
      if (this.drawing.active) {
        if (e.key === 'Enter') this.drawing.finish();
        else if (e.key === 'Escape') this.drawing.stop();
        return;
      }
      switch (e.key) {
        case ' ':
          e.preventDefault();
          this.host.togglePlay();
          break;
        case 's':
        case 'S':
        case 'ArrowRight':
          e.preventDefault();
          this.host.stepForward();
          break;
        case 'ArrowLeft':
          e.preventDefault();
          this.host.stepBack();
          break;
        case 'r':
        case 'R':
          this.host.reset();
          break;
        case 'Escape':
          this.press = null;
          this.host.redraw();
          break;
        default:
      }
    });
  }
}
