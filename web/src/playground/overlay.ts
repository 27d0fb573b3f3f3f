// What is drawn over the object, in canvas pixels: the ground and the walls the pieces
// land against, the balls, the arrow of an aimed drag (a ball at its start when it throws
// one), and the outline being drawn.

import { COLORS } from '../render';
import type { Pt } from '../shapes';
import type { View } from '../view';

/** An aimed drag under way, from (x0, y0) to (x, y) (canvas px); `ball`: it throws a ball. */
export interface Aim {
  x0: number;
  y0: number;
  x: number;
  y: number;
  ball: boolean;
}

/** The floor's height and the walls' x, world units. */
export interface Ground {
  floor: number;
  left: number;
  right: number;
}

/** A ball: its centre and radius, world units. */
export interface BallMark {
  x: number;
  y: number;
  r: number;
}

/** An outline being drawn: its corners so far and the pointer's point (world units). */
export interface Draft {
  points: readonly Pt[];
  hover: Pt | null;
}

export interface Overlay {
  /** The floor and walls (with gravity on, or under an anchored object), else null. */
  ground: Ground | null;
  balls: readonly BallMark[];
  /** The radius of a ball thrown (world units). */
  ballRadius: number;
  aim: Aim | null;
  draft: Draft | null;
}

export function drawOverlay(ctx: CanvasRenderingContext2D, view: View, dpr: number, o: Overlay): void {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  if (o.ground) drawGround(ctx, view, dpr, o.ground);
  for (const b of o.balls) drawBall(ctx, ...view.toCanvas(b.x, b.y), b.r * view.scale, dpr);
  if (o.aim) drawAim(ctx, dpr, o.aim, o.ballRadius * view.scale);
  if (o.draft) drawDraft(ctx, view, dpr, o.draft);
}

/** The floor: a hatched strip under it from wall to wall, and the walls as lines up from it. */
function drawGround(ctx: CanvasRenderingContext2D, view: View, d: number, g: Ground): void {
  const [x0, y] = view.toCanvas(g.left, g.floor);
  const [x1] = view.toCanvas(g.right, g.floor);
  const hgt = 9 * d, top = y + 1.5 * d;
  ctx.fillStyle = 'rgba(60,60,60,0.18)';
  ctx.fillRect(x0, top, x1 - x0, hgt);
  ctx.strokeStyle = 'rgba(60,60,60,0.65)';
  ctx.lineWidth = 1.5 * d;
  ctx.beginPath();
  ctx.moveTo(x0, 0);
  ctx.lineTo(x0, top);
  ctx.lineTo(x1, top);
  ctx.lineTo(x1, 0);
  for (let x = x0; x < x1; x += 8 * d) {
    ctx.moveTo(x + 6 * d, top);
    ctx.lineTo(x, top + hgt);
  }
  ctx.stroke();
}

function drawBall(ctx: CanvasRenderingContext2D, x: number, y: number, r: number, d: number): void {
  ctx.fillStyle = COLORS.arrow;
  ctx.strokeStyle = 'rgba(0,0,0,0.55)';
  ctx.lineWidth = d;
  ctx.beginPath();
  ctx.arc(x, y, Math.max(r, 2 * d), 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}

/** The arrow of a drag; a ball of radius `ball` (canvas px) at its start if it throws one. */
function drawAim(ctx: CanvasRenderingContext2D, d: number, p: Aim, ball: number): void {
  const dx = p.x - p.x0, dy = p.y - p.y0, len = Math.hypot(dx, dy);
  if (len === 0) return;
  if (p.ball) drawBall(ctx, p.x0, p.y0, ball, d);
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
