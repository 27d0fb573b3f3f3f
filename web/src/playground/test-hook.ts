// What the end-to-end test and the benchmark drive (and a console user may too), as
// `window.__kiretsu`: it reaches into the playground only through `HookTarget` and the
// probe, and nothing in the playground depends on it.

import type { ModelName, RendererName } from '../settings';
import type { Rect } from '../view';
import type { Ground } from './overlay';
import type { FrameSample, Probe } from './probe';

export interface PlaygroundState {
  time: number;
  stepSize: number;
  playing: boolean;
  active: boolean;
  cells: number;
  bodies: number;
  fragments: number;
  tips: number;
  activeTips: number;
  strikes: number;
  maxTime: number;
  renderer: RendererName;
  model: ModelName;
  /** Pieces and balls moving (with gravity on). */
  flying: number;
  /** Pieces with collisions, those asleep, debris still falling, balls. */
  pieces: number;
  resting: number;
  debris: number;
  balls: number;
  message: string | null;
  frames: number;
  /** The sample sprite the object is made from, 'dropped' for a dropped image, or null (a shape). */
  sprite: string | null;
  /** Whether the object is drawn with its sprite's image. */
  textured: boolean;
  /** The object's outline rings: the outer one and its holes. */
  rings: number;
  /** Pieces shattered into objects of their own (since the physics was last built), and the deepest level. */
  refinements: number;
  deepest: number;
}

/** A piece physics moves: its body, cells, where its centroid is, its lowest point and a point inside it (world units). */
export interface PieceState {
  body: number;
  cells: number;
  x: number;
  y: number;
  minY: number;
  /** Where its centroid was in the object when it broke off (world units: the object's frame). */
  home: [number, number];
  /** The centre of its first cell, and that point in the object's frame (where it was before anything broke). */
  inside: [number, number];
  insideHome: [number, number];
  resting: boolean;
  debris: boolean;
  gone: boolean;
  /** Its object's refinement depth: 0 for the object's own pieces, 1 and more for a shattered piece's. */
  depth: number;
}

export interface TestHook {
  ready: true;
  pause(): void;
  play(): void;
  /** One step of Δd and a redraw, now, whatever the play state (logged as a frame sample). */
  stepFrame(): PlaygroundState;
  seek(time: number): PlaygroundState;
  state(): PlaygroundState;
  /** Client (CSS) coordinates of a world point, for clicks. */
  worldToClient(x: number, y: number): [number, number];
  /** The canvas rectangle holding the object, in canvas pixels. */
  stage(): Rect & { dpr: number };
  /**
   * Every piece physics moves (none with gravity off): the object's, in the order they
   * broke off (but those shattered), then the shattered pieces' pieces.
   */
  pieces(): PieceState[];
  /** The floor's height and the walls' x (world units), or null. */
  ground(): Ground | null;
  /** Frame samples since the last call. */
  samples(): FrameSample[];
  /** Whether each drawn frame waits for its rasterisation (so render ms is the full cost). */
  flushRaster(on: boolean): void;
  /** Starts timing each stage of each frame, or stops and returns ms per frame by stage. */
  profile(on: boolean): Record<string, number>;
  /** Calls `cb` after each drawn frame (returns an unsubscribe). */
  onFrame(cb: (s: PlaygroundState) => void): () => void;
}

declare global {
  interface Window {
    __kiretsu?: TestHook;
  }
}

/** What the hook may do to the playground. */
export interface HookTarget {
  setPlaying(on: boolean): void;
  /** One step and a redraw now (a frame sample logged), and the readout. */
  stepFrame(): void;
  /** Seeks to `time` and redraws now, and the readout. */
  seekFrame(time: number): void;
  state(): PlaygroundState;
  worldToClient(x: number, y: number): [number, number];
  stage(): Rect & { dpr: number };
  pieces(): PieceState[];
  ground(): Ground | null;
}

/** Puts the hook on `window.__kiretsu`, over `target` and its `probe`. */
export function installTestHook(target: HookTarget, probe: Probe): void {
  const listeners = new Set<(s: PlaygroundState) => void>();
  probe.onDrawn = () => {
    if (listeners.size === 0) return;
    const s = target.state();
    for (const cb of listeners) cb(s);
  };
  window.__kiretsu = {
    ready: true,
    pause: () => target.setPlaying(false),
    play: () => target.setPlaying(true),
    stepFrame: () => {
      target.stepFrame();
      return target.state();
    },
    seek: (t) => {
      target.seekFrame(t);
      return target.state();
    },
    state: () => target.state(),
    worldToClient: (x, y) => target.worldToClient(x, y),
    stage: () => target.stage(),
    pieces: () => target.pieces(),
    ground: () => target.ground(),
    samples: () => probe.samples.splice(0, probe.samples.length),
    flushRaster: (on) => {
      probe.flushRaster = on;
    },
    profile: (on) => {
      const out: Record<string, number> = {};
      if (probe.profile && probe.profileFrames > 0) {
        for (const [k, v] of Object.entries(probe.profile)) out[k] = v / probe.profileFrames;
        out['frames'] = probe.profileFrames;
      }
      probe.profile = on ? {} : null;
      probe.profileFrames = 0;
      return out;
    },
    onFrame: (cb) => {
      listeners.add(cb);
      return () => listeners.delete(cb);
    },
  };
}
