// What is drawn over the object, in canvas pixels: the ground under an anchored wall, the
// arrow of an aimed drag, and the outline being drawn.

import { COLORS } from '../render';
import type { Pt } from '../shapes';
import type { View } from '../view';

/** An aimed drag under way, from (x0, y0) to (x, y) (canvas px). */
export interface Aim {
  x0: number;
  y0: number;
  x: number;
  y: number;
}

/** An outline being drawn: its corners so far and the pointer's point (world units). */
export interface Draft {
  points: readonly Pt[];
  hover: Pt | null;
}

export interface Overlay {
  /** The object's bounds when its bottom edge is anchored, else null. */
  ground: ArrayLike<number> | null;
  aim: Aim | null;
  draft: Draft | null;
}

export function drawOverlay(ctx: CanvasRenderingContext2D, view: View, dpr: number, o: Overlay): void {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  if (o.ground) drawGround(ctx, view, dpr, o.ground);
  if (o.aim) drawAim(ctx, dpr, o.aim);
  if (o.draft) drawDraft(ctx, view, dpr, o.draft);
}

/** The wall's foot: a hatched ground strip under the bottom edge. */
function drawGround(ctx: CanvasRenderingContext2D, view: View, d: number, b: ArrayLike<number>): void {
  const [x0, y] = view.toCanvas(b[0] ?? 0, b[1] ?? 0);
  const [x1] = view.toCanvas(b[2] ?? 0, b[1] ?? 0);
  const pad = 10 * d, hgt = 9 * d;
  ctx.fillStyle = 'rgba(60,60,60,0.18)';
  ctx.fillRect(x0 - pad, y + 1.5 * d, x1 - x0 + 2 * pad, hgt);
  ctx.strokeStyle = 'rgba(60,60,60,0.65)';
  ctx.lineWidth = 1.5 * d;
  ctx.beginPath();
  ctx.moveTo(x0 - pad, y + 1.5 * d);
  ctx.lineTo(x1 + pad, y + 1.5 * d);
  for (let x = x0 - pad; x < x1 + pad; x += 8 * d) {
    ctx.moveTo(x + 6 * d, y + 1.5 * d);
    ctx.lineTo(x, y + 1.5 * d + hgt);
  }
  ctx.stroke();
}

function drawAim(ctx: CanvasRenderingContext2D, d: number, p: Aim): void {
  const dx = p.x - p.x0, dy = p.y - p.y0, len = Math.hypot(dx, dy);
  if (len === 0) return;
  const ux = dx / len, uy = dy / len, head = Math.min(18 * d, len * 0.5);
  ctx.strokeStyle = COLORS.arrow;
  ctx.fillStyle = COLORS.arrow;
  ctx.lineWidth = 3 * d;
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.moveTo(p.x0, p.y0);
  ctx.lineTo(p.x - ux * head * 0.8, p.y - uy * head * 0.8);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(p.x, p.y);
  ctx.lineTo(p.x - ux * head - uy * head * 0.5, p.y - uy * head + ux * head * 0.5);
  ctx.lineTo(p.x - ux * head + uy * head * 0.5, p.y - uy * head - ux * head * 0.5);
  ctx.closePath();
  ctx.fill();
  ctx.beginPath();
  ctx.arc(p.x0, p.y0, 4 * d, 0, 2 * Math.PI);
  ctx.fill();
}

/** The stage veiled, the corners so far dashed, and how the outline will close. */
function drawDraft(ctx: CanvasRenderingContext2D, view: View, d: number, draft: Draft): void {
  const st = view.stage;
  ctx.fillStyle = 'rgba(246,244,238,0.72)';
  ctx.fillRect(st.x, st.y, st.w, st.h);
  const pts = draft.points.map(([x, y]) => view.toCanvas(x, y));
  if (draft.hover) pts.push(view.toCanvas(draft.hover[0], draft.hover[1]));
  ctx.strokeStyle = COLORS.arrow;
  ctx.fillStyle = COLORS.arrow;
  ctx.lineWidth = 2 * d;
  ctx.setLineDash([6 * d, 4 * d]);
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(x, y) : ctx.lineTo(x, y)));
  ctx.stroke();
  if (pts.length >= 3) {
    ctx.globalAlpha = 0.35;
    ctx.beginPath();
    ctx.moveTo(...pts[pts.length - 1]!);
    ctx.lineTo(...pts[0]!);
    ctx.stroke();
    ctx.globalAlpha = 1;
  }
  ctx.setLineDash([]);
  for (const [x, y] of pts.slice(0, draft.points.length)) {
    ctx.beginPath();
    ctx.arc(x, y, 4 * d, 0, 2 * Math.PI);
    ctx.fill();
  }
}
