// The full-window canvas: its size in device pixels, the stage rectangle left for the
// object (beside the panel, above the readout) and the view that fits the object into it.

import { View } from '../view';
import type { Rect } from '../view';
import { byId } from './dom';

const PANEL_WIDTH = 300;
/** The readout's strip along the bottom edge (CSS px), kept free of the object. */
const READOUT_HEIGHT = 30;

export class Screen {
  readonly canvas: HTMLCanvasElement;
  readonly ctx: CanvasRenderingContext2D;
  width = 1;
  height = 1;
  dpr = 1;
  /** The object fitted into the stage (null until there is an object). */
  view: View | null = null;

  constructor() {
    this.canvas = byId('stage', HTMLCanvasElement);
    const ctx = this.canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('this browser has no 2D canvas');
    this.ctx = ctx;
  }

  /** Sizes the canvas to its box on the page; says whether the view must be made again. */
  resize(): boolean {
    const dpr = window.devicePixelRatio || 1;
    const rect = this.canvas.getBoundingClientRect();
    const w = Math.max(1, Math.round(rect.width * dpr));
    const h = Math.max(1, Math.round(rect.height * dpr));
    if (w === this.width && h === this.height && dpr === this.dpr && this.view) return false;
    this.dpr = dpr;
    this.width = w;
    this.height = h;
    this.canvas.width = w;
    this.canvas.height = h;
    return true;
  }

  /** Fits the box [minX, minY, maxX, maxY] into the stage. */
  fit(bounds: ArrayLike<number>): View {
    return (this.view = new View(bounds, this.stageRect()));
  }

  clientToCanvas(cx: number, cy: number): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    return [(cx - r.left) * this.dpr, (cy - r.top) * this.dpr];
  }

  canvasToClient(px: number, py: number): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    return [r.left + px / this.dpr, r.top + py / this.dpr];
  }

  private stageRect(): Rect {
    const panelOpen = !document.body.classList.contains('panel-closed');
    const wide = window.innerWidth >= 760;
    const cut = panelOpen && wide ? Math.round(PANEL_WIDTH * this.dpr) : 0;
    const strip = Math.round(READOUT_HEIGHT * this.dpr);
    return { x: 0, y: 0, w: Math.max(1, this.width - cut), h: Math.max(1, this.height - strip) };
  }
}
