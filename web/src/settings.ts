// Everything that makes a scene, and its round trip through the page's query string,
// so a link reproduces the scene: the object, the material, the speed and the strikes.

import type { RefineOptions } from 'kiretsu';
import type { Pt, ShapeName } from './shapes';
import { SHAPES } from './shapes';

export type ModelName = 'nodes' | 'breakpoints';
export type RendererName = '2d' | 'skia';

/** A strike as the page records it (world coordinates, y up). */
export interface StrikeRecord {
  x: number;
  y: number;
  dx: number;
  dy: number;
  reach: number | null;
  time: number;
  /** The material it was made with (later strikes may have another). */
  alpha: number;
  beta: number;
  gamma: number;
}

export interface Settings {
  shape: ShapeName;
  /** The user's outline, for shape 'custom'. */
  custom: Pt[];
  model: ModelName;
  alpha: number;
  beta: number;
  gamma: number;
  /** Δd at normal speed. */
  dd: number;
  /** Slow-motion factor: each frame advances Δd × slow. */
  slow: number;
  /** Reach of later strikes; null = unlimited. */
  reach: number | null;
  cell: number;
  seed: number;
  anchor: boolean;
  renderer: RendererName;
  gravity: boolean;
  /** The debris budget: the most pieces with collisions (beyond it the smallest become debris that falls and fades). */
  budget: number;
  /**
   * Refinement near the impact: every fragment that breaks off near a strike is refined by
   * the debris rule (`refineDebris`), finer towards the blow.
   */
  refineDebris: boolean;
  /** Direction of a plain click, degrees counter-clockwise from +x (−90 = down). */
  dir: number;
  autoplay: boolean;
  strikes: StrikeRecord[];
  /** The time shown, when the link was made while paused. */
  t: number | null;
}

export const DEFAULTS: Readonly<Settings> = {
  shape: 'slab',
  custom: [],
  model: 'breakpoints',
  alpha: 1,
  beta: 1,
  gamma: 1,
  dd: 4,
  slow: 1,
  reach: 150,
  cell: 12,
  seed: 7,
  anchor: false,
  renderer: '2d',
  gravity: true,
  budget: 100,
  refineDebris: false,
  dir: -90,
  autoplay: true,
  strikes: [],
  t: null,
};

/**
 * The playground's refinement: a piece's own cells 0.4 of its object's, three levels deep,
 * none below half a world unit (the 400-unit slab's 12-unit cells reach 0.77 at level 3).
 */
export const REFINE: Readonly<RefineOptions> = { factor: 0.4, minCellSize: 0.5, maxDepth: 3 };

export const SLOW_FACTORS: readonly number[] = [1, 0.5, 0.25, 0.1];

export interface Preset {
  id: string;
  label: string;
  title: string;
  model: ModelName;
  alpha: number;
  beta: number;
  gamma: number;
  reach: number | null;
  /** The cell size it builds with (else the scene's), and whether it refines near the impact. */
  cell?: number;
  refineDebris: boolean;
}

/** The paper's figures (downward strike from the top of a slab), and coarse cells refined near the impact. */
export const PRESETS: readonly Preset[] = [
  { id: 'fig2', label: 'Fig. 2', title: 'α 2.0, β 0.2, γ 1.0, node separation: cracks spread across the force', model: 'nodes', alpha: 2.0, beta: 0.2, gamma: 1.0, reach: null, refineDebris: false },
  { id: 'fig3', label: 'Fig. 3', title: 'α 0.7, β 2.5, γ 1.0, node separation: cracks run along the force', model: 'nodes', alpha: 0.7, beta: 2.5, gamma: 1.0, reach: null, refineDebris: false },
  { id: 'fig4', label: 'Fig. 4', title: 'break points, isotropic, reach 100: tips race along edges and stop', model: 'breakpoints', alpha: 1, beta: 1, gamma: 1, reach: 100, refineDebris: false },
  { id: 'iso', label: 'Isotropic', title: 'α = β = γ = 1, break points, unlimited reach', model: 'breakpoints', alpha: 1, beta: 1, gamma: 1, reach: null, refineDebris: false },
  {
    id: 'coarse', label: 'Coarse + refine', title: 'cells of 40, reach 120: fragments near the blow break again, finer towards it (up to 3 levels); chunks farther off stay whole',
    model: 'breakpoints', alpha: 1, beta: 1, gamma: 1, reach: 120, cell: 40, refineDebris: true,
  },
];

export function cloneSettings(s: Readonly<Settings>): Settings {
  return {
    ...s,
    custom: s.custom.map((p): Pt => [p[0], p[1]]),
    strikes: s.strikes.map((k) => ({ ...k })),
  };
}

function num(v: number): string {
  // Short, exact enough for a link: up to 4 decimals, no trailing zeros.
  return String(Math.round(v * 1e4) / 1e4);
}

/** The query string of a scene: only what differs from the defaults. */
export function toQuery(s: Readonly<Settings>): string {
  const q = new URLSearchParams();
  const d = DEFAULTS;
  if (s.shape !== d.shape) q.set('shape', s.shape);
  if (s.shape === 'custom' && s.custom.length > 0) q.set('outline', s.custom.map((p) => `${num(p[0])},${num(p[1])}`).join(';'));
  if (s.model !== d.model) q.set('model', s.model);
  if (s.alpha !== d.alpha) q.set('a', num(s.alpha));
  if (s.beta !== d.beta) q.set('b', num(s.beta));
  if (s.gamma !== d.gamma) q.set('g', num(s.gamma));
  if (s.dd !== d.dd) q.set('dd', num(s.dd));
  if (s.slow !== d.slow) q.set('slow', num(s.slow));
  if (s.reach !== d.reach) q.set('reach', s.reach === null ? 'inf' : num(s.reach));
  if (s.cell !== d.cell) q.set('cell', num(s.cell));
  if (s.seed !== d.seed) q.set('seed', String(s.seed));
  if (s.anchor !== d.anchor) q.set('anchor', s.anchor ? '1' : '0');
  if (s.renderer !== d.renderer) q.set('renderer', s.renderer);
  if (s.gravity !== d.gravity) q.set('gravity', s.gravity ? '1' : '0');
  if (s.budget !== d.budget) q.set('budget', String(s.budget));
  if (s.refineDebris !== d.refineDebris) q.set('refineDebris', s.refineDebris ? '1' : '0');
  if (s.dir !== d.dir) q.set('dir', num(s.dir));
  if (s.autoplay !== d.autoplay) q.set('autoplay', s.autoplay ? '1' : '0');
  if (s.strikes.length > 0) {
    q.set(
      'k',
      s.strikes
        // exact (shortest round-trip) numbers: a replayed strike must land exactly;
        // the material only where it is not the scene's
        .map((k) => {
          const own = k.alpha !== s.alpha || k.beta !== s.beta || k.gamma !== s.gamma;
          const reach = k.reach === null ? (own ? 'inf' : '') : String(k.reach);
          const fields = [k.x, k.y, k.dx, k.dy, k.time].map(String);
          if (reach !== '') fields.push(reach);
          if (own) fields.push(String(k.alpha), String(k.beta), String(k.gamma));
          return fields.join(',');
        })
        .join(';'),
    );
  }
  if (s.t !== null) q.set('t', String(s.t));
  const text = q.toString();
  return text.length > 0 ? `?${text.replace(/%2C/g, ',').replace(/%3B/g, ';')}` : '';
}

export interface Parsed {
  settings: Settings;
  /** Parameters that could not be read, as messages. */
  problems: string[];
}

/** Reads a scene from a query string; what cannot be read keeps its default and is reported. */
export function fromQuery(search: string): Parsed {
  const q = new URLSearchParams(search);
  const s = cloneSettings(DEFAULTS);
  const problems: string[] = [];
  const number = (key: string, set: (v: number) => void): void => {
    const raw = q.get(key);
    if (raw === null) return;
    const v = Number(raw);
    if (raw.trim() === '' || !Number.isFinite(v)) problems.push(`URL parameter ${key}=${raw} is not a number`);
    else set(v);
  };
  const flag = (key: string, set: (v: boolean) => void): void => {
    const raw = q.get(key);
    if (raw === null) return;
    if (raw === '1' || raw === 'true' || raw === 'on') set(true);
    else if (raw === '0' || raw === 'false' || raw === 'off') set(false);
    else problems.push(`URL parameter ${key}=${raw} is not 0 or 1`);
  };
  const shape = q.get('shape');
  if (shape !== null) {
    const known = SHAPES.find((x) => x.name === shape);
    if (known) s.shape = known.name;
    else problems.push(`unknown shape "${shape}"`);
  }
  const outline = q.get('outline');
  if (outline !== null) {
    const pts = outline.split(';').map((pair) => pair.split(',').map(Number));
    if (pts.length >= 3 && pts.every((p) => p.length === 2 && p.every(Number.isFinite))) {
      s.custom = pts.map((p): Pt => [p[0]!, p[1]!]);
    } else problems.push('URL parameter outline is not a list of x,y points');
  }
  if (s.shape === 'custom' && s.custom.length < 3) {
    problems.push('shape "custom" needs an outline; showing the slab');
    s.shape = 'slab';
  }
  const model = q.get('model');
  if (model !== null) {
    if (model === 'nodes' || model === 'breakpoints') s.model = model;
    else problems.push(`unknown model "${model}" (nodes or breakpoints)`);
  }
  number('a', (v) => (s.alpha = v));
  number('b', (v) => (s.beta = v));
  number('g', (v) => (s.gamma = v));
  number('dd', (v) => (s.dd = v));
  number('slow', (v) => (s.slow = v));
  const reach = q.get('reach');
  if (reach !== null) {
    if (reach === 'inf' || reach === '') s.reach = null;
    else number('reach', (v) => (s.reach = v));
  }
  number('cell', (v) => (s.cell = v));
  number('seed', (v) => (s.seed = v));
  flag('anchor', (v) => (s.anchor = v));
  const renderer = q.get('renderer');
  if (renderer !== null) {
    if (renderer === '2d' || renderer === 'skia') s.renderer = renderer;
    else problems.push(`unknown renderer "${renderer}" (2d or skia)`);
  }
  flag('gravity', (v) => (s.gravity = v));
  number('budget', (v) => {
    if (Number.isInteger(v) && v >= 0) s.budget = v;
    else problems.push(`URL parameter budget=${v} is not a whole number of pieces`);
  });
  flag('refineDebris', (v) => (s.refineDebris = v));
  number('dir', (v) => (s.dir = v));
  flag('autoplay', (v) => (s.autoplay = v));
  const k = q.get('k');
  if (k !== null && k !== '') {
    const material: [number, number, number][] = [];
    for (const item of k.split(';')) {
      const raw = item.split(',');
      const v = raw.map((x) => (x === 'inf' ? Infinity : Number(x)));
      const finite = (i: number): boolean => Number.isFinite(v[i]);
      if ((v.length === 5 || v.length === 6 || v.length === 9) && [0, 1, 2, 3, 4, 6, 7, 8].every((i) => i >= v.length || finite(i))) {
        const reach = v.length >= 6 && Number.isFinite(v[5]) ? v[5]! : null;
        s.strikes.push({ x: v[0]!, y: v[1]!, dx: v[2]!, dy: v[3]!, time: v[4]!, reach, alpha: NaN, beta: NaN, gamma: NaN });
        material.push(v.length === 9 ? [v[6]!, v[7]!, v[8]!] : [NaN, NaN, NaN]);
      } else problems.push(`URL strike "${item}" is not x,y,dx,dy,time[,reach[,α,β,γ]]`);
    }
    // strikes without their own material have the scene's (read below)
    s.strikes.forEach((st, i) => ([st.alpha, st.beta, st.gamma] = material[i]!));
    s.strikes.sort((a, b) => a.time - b.time);
  }
  number('t', (v) => (s.t = v));
  for (const st of s.strikes) {
    if (Number.isNaN(st.alpha)) [st.alpha, st.beta, st.gamma] = [s.alpha, s.beta, s.gamma];
  }
  return { settings: s, problems };
}
