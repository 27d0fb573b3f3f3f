// The playground's objects: outlines in world units (y up, counter-clockwise).

export type ShapeName = 'slab' | 'lbeam' | 'disc' | 'star' | 'u' | 'glass' | 'custom';

export const SHAPES: readonly { name: ShapeName; label: string }[] = [
  { name: 'slab', label: 'Slab' },
  { name: 'lbeam', label: 'L-beam' },
  { name: 'disc', label: 'Disc' },
  { name: 'star', label: 'Star' },
  { name: 'u', label: 'U' },
  { name: 'glass', label: 'Glass pane' },
  { name: 'custom', label: 'Your own outline' },
];

export type Pt = [number, number];

function regular(n: number, radius: (i: number) => number, phase: number, cx: number, cy: number): Pt[] {
  const out: Pt[] = [];
  for (let i = 0; i < n; i++) {
    const a = phase + (2 * Math.PI * i) / n;
    const r = radius(i);
    out.push([round(cx + r * Math.cos(a)), round(cy + r * Math.sin(a))]);
  }
  return out;
}

function round(v: number): number {
  return Math.round(v * 1000) / 1000;
}

/** The outline of a built-in shape (custom outlines come from the user). */
export function shapeOutline(name: Exclude<ShapeName, 'custom'>): Pt[] {
  switch (name) {
    case 'slab':
      return [[0, 0], [400, 0], [400, 200], [0, 200]];
    case 'lbeam':
      return [[0, 0], [400, 0], [400, 90], [110, 90], [110, 320], [0, 320]];
    case 'disc':
      return regular(96, () => 160, Math.PI / 2, 160, 160);
    case 'star':
      return regular(10, (i) => (i % 2 === 0 ? 180 : 74), Math.PI / 2, 180, 180);
    case 'u':
      return [[0, 0], [360, 0], [360, 280], [260, 280], [260, 100], [100, 100], [100, 280], [0, 280]];
    case 'glass':
      return [[0, 0], [300, 0], [300, 420], [0, 420]];
  }
}

/** Twice the signed area (positive when counter-clockwise in a y-up world). */
export function signedArea2(pts: readonly Pt[]): number {
  let s = 0;
  for (let i = 0; i < pts.length; i++) {
    const [x0, y0] = pts[i]!;
    const [x1, y1] = pts[(i + 1) % pts.length]!;
    s += x0 * y1 - x1 * y0;
  }
  return s;
}

/** The points counter-clockwise. */
export function counterClockwise(pts: readonly Pt[]): Pt[] {
  const copy = pts.map((p): Pt => [p[0], p[1]]);
  return signedArea2(copy) < 0 ? copy.reverse() : copy;
}

/** Whether (x, y) is inside the polygon (even-odd). */
export function insidePolygon(pts: readonly Pt[], x: number, y: number): boolean {
  let inside = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const [xi, yi] = pts[i]!;
    const [xj, yj] = pts[j]!;
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Anchor points along the bottom of an outline: a wall's foot. */
export function bottomAnchors(pts: readonly Pt[], cellSize: number): Pt[] {
  let minX = Infinity, maxX = -Infinity, minY = Infinity;
  for (const [x, y] of pts) {
    minX = Math.min(minX, x);
    maxX = Math.max(maxX, x);
    minY = Math.min(minY, y);
  }
  const y = minY + Math.max(0.3 * cellSize, 1e-3 * (maxX - minX));
  const n = Math.max(2, Math.min(400, Math.ceil((maxX - minX) / Math.max(cellSize / 2, 1e-9))));
  const out: Pt[] = [];
  for (let i = 0; i <= n; i++) {
    const x = minX + ((maxX - minX) * i) / n;
    if (insidePolygon(pts, x, y)) out.push([x, y]);
  }
  return out;
}
