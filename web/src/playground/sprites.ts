// The sample sprites, drawn by this page at load (no image files): a glass pane with a
// round window, a brick wall, a stone tablet with a hole. Each is a picture whose alpha is
// its outline — the window and the hole are transparent — traced like a dropped PNG.

/** A sample's name, as the URL holds it. */
export type SampleName = 'glass' | 'bricks' | 'tablet';

export const SAMPLES: readonly { name: SampleName; label: string; width: number; height: number }[] = [
  { name: 'glass', label: 'Glass pane with a round window', width: 300, height: 400 },
  { name: 'bricks', label: 'Brick wall', width: 400, height: 240 },
  { name: 'tablet', label: 'Stone tablet with a hole', width: 260, height: 340 },
];

/** A sample's picture on a canvas of its size. */
export function drawSample(name: SampleName): HTMLCanvasElement {
  const sample = SAMPLES.find((s) => s.name === name)!;
  const canvas = document.createElement('canvas');
  canvas.width = sample.width;
  canvas.height = sample.height;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D context to draw a sample sprite');
  ({ glass, bricks, tablet })[name](ctx, sample.width, sample.height);
  return canvas;
}

/** A repeatable pseudo-random number in [0, 1) for integer `i` (the same picture every load). */
function hash(i: number): number {
  let x = Math.imul(i ^ 0x9e3779b9, 0x85ebca6b);
  x = Math.imul(x ^ (x >>> 13), 0xc2b2ae35);
  return ((x ^ (x >>> 16)) >>> 0) / 4294967296;
}

/** Punches a transparent disc into what is drawn. */
function punch(ctx: CanvasRenderingContext2D, x: number, y: number, r: number): void {
  ctx.save();
  ctx.globalCompositeOperation = 'destination-out';
  ctx.fillStyle = 'black'; // (what it removes is its alpha: all of it)
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.restore();
}

/** Pale blue glass (see-through, but solid enough to trace) in a lead frame, with streaks of light and a round window. */
function glass(ctx: CanvasRenderingContext2D, w: number, h: number): void {
  const g = ctx.createLinearGradient(0, 0, w, h);
  g.addColorStop(0, 'rgba(196,228,240,0.86)');
  g.addColorStop(1, 'rgba(120,170,200,0.86)');
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, w, h);
  // streaks of light across the pane
  ctx.fillStyle = 'rgba(255,255,255,0.35)';
  for (const [x, width] of [[40, 26], [84, 8], [190, 18], [230, 6]] as const) {
    ctx.beginPath();
    ctx.moveTo(x, h);
    ctx.lineTo(x + width, h);
    ctx.lineTo(x + width + 0.6 * h, 0);
    ctx.lineTo(x + 0.6 * h, 0);
    ctx.fill();
  }
  // the lead frame, and its ring round the window
  const cx = w / 2, cy = 0.36 * h, r = 0.25 * w;
  ctx.strokeStyle = 'rgb(64,70,78)';
  ctx.lineWidth = 12;
  ctx.strokeRect(6, 6, w - 12, h - 12);
  ctx.lineWidth = 8;
  ctx.beginPath();
  ctx.moveTo(6, 0.7 * h);
  ctx.lineTo(w - 6, 0.7 * h);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(cx, cy, r + 4, 0, 2 * Math.PI);
  ctx.stroke();
  punch(ctx, cx, cy, r);
}

/** Rows of red bricks, each its own shade and darker towards its lower edge, in pale mortar. */
function bricks(ctx: CanvasRenderingContext2D, w: number, h: number): void {
  ctx.fillStyle = 'rgb(206,200,188)';
  ctx.fillRect(0, 0, w, h);
  const bw = 50, bh = 24, mortar = 3;
  for (let row = 0; row * bh < h; row++) {
    const shift = row % 2 === 1 ? -bw / 2 : 0;
    for (let col = 0; shift + col * bw < w; col++) {
      const x = shift + col * bw + mortar, y = row * bh + mortar, k = hash(row * 97 + col);
      const g = ctx.createLinearGradient(0, y, 0, y + bh - mortar);
      const [r, gr, b] = [150 + 60 * k, 60 + 25 * k, 44 + 14 * k].map(Math.round) as [number, number, number];
      g.addColorStop(0, `rgb(${r},${gr},${b})`);
      g.addColorStop(1, `rgb(${r - 40},${gr - 20},${b - 16})`);
      ctx.fillStyle = g;
      ctx.fillRect(x, y, bw - mortar, bh - mortar);
    }
  }
}

/** Grey stone with a round top, speckled, three engraved lines, and a hole to hang it by. */
function tablet(ctx: CanvasRenderingContext2D, w: number, h: number): void {
  const r = w / 2;
  ctx.beginPath();
  ctx.moveTo(0, h);
  ctx.lineTo(0, r);
  ctx.arc(r, r, r, Math.PI, 0);
  ctx.lineTo(w, h);
  ctx.closePath();
  const g = ctx.createLinearGradient(0, 0, w, h);
  g.addColorStop(0, 'rgb(168,164,156)');
  g.addColorStop(1, 'rgb(112,108,102)');
  ctx.fillStyle = g;
  ctx.fill();
  ctx.save();
  ctx.clip();
  for (let i = 0; i < 900; i++) {
    const x = hash(2 * i) * w, y = hash(2 * i + 1) * h, light = hash(i + 7919) > 0.5;
    ctx.fillStyle = light ? 'rgba(230,226,216,0.5)' : 'rgba(50,46,42,0.45)';
    ctx.fillRect(x, y, 2, 2);
  }
  ctx.strokeStyle = 'rgba(40,36,32,0.8)';
  ctx.lineWidth = 4;
  for (const y of [0.55, 0.67, 0.79]) {
    ctx.beginPath();
    ctx.moveTo(0.2 * w, y * h);
    ctx.lineTo(0.8 * w, y * h);
    ctx.stroke();
  }
  ctx.restore();
  punch(ctx, r, 0.22 * h, 0.09 * w);
}
