//! The TypeScript types of the plain JS objects the bindings take and return, added to
//! the generated `.d.ts` as they are written here.

use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** One ring of an outline: flat x,y pairs, or `[x, y]` pairs (y up, either orientation). */
export type OutlineRing = Float64Array | [number, number][];

/** An outline: one ring, or a list of rings — the outer one first, then its holes. */
export type OutlineInput = OutlineRing | OutlineRing[];

/** How a `Fracture` is made; every field is optional. Unknown fields are an error. */
export interface FractureOptions {
  /** Poisson-disk minimum distance between sites (world units), default 20. */
  cellSize?: number;
  /** Seed of the site sampler: an integer from 0 to 2^53, default 0. */
  seed?: number;
  /**
   * The site sampler: `'darts'` (dart throwing per grid cell, the default) or `'bridson'`
   * (Bridson's, as in the paper: several times slower, with the same statistics).
   */
  sampler?: 'darts' | 'bridson';
  /** Weight factor along the force, default 1. */
  alpha?: number;
  /** Weight factor across the force, default 1. */
  beta?: number;
  /** Weight factor against the force, default 1. */
  gamma?: number;
  /** Model A (`'nodes'`, node separation) or model B (`'breakpoints'`, the default). */
  model?: 'nodes' | 'breakpoints';
  /** Δd, the step size: the weighted distance one `step()` advances, default 4. */
  stepSize?: number;
  /** @deprecated The old name of `stepSize` (give one of the two). */
  step?: number;
  /**
   * What holds the main body: every cell an anchor touches is anchored. An anchor is a
   * point `[x, y]` (the cell a strike there would hit) or a polyline — an array of
   * `[x, y]` points or a `Float64Array` of flat x,y, two points for a segment — which
   * anchors every cell one of its segments touches, so a wall's foot is one anchor:
   * `[[0, 0], [400, 0]]` inside the list. A `Float64Array` as the whole option is flat x,y
   * point anchors.
   */
  anchors?: Float64Array | ([number, number] | [number, number][] | Float64Array)[];
  /**
   * Whether and how far a body may become a `Fracture` of its own with finer cells
   * (`refine`, `refineStruck`, `refineDebris`); absent or `null`: never.
   */
  refine?: RefineOptions | null;
}

/** How a body is refined into a `Fracture` of its own; every field is required. */
export interface RefineOptions {
  /** The new object's cell size over its parent's: a number in (0, 1), for example 0.4. */
  factor: number;
  /** The smallest cell size a refinement may make (world units, positive). */
  minCellSize: number;
  /** How many refinements deep an object may go: a whole number from 0 to 8. */
  maxDepth: number;
}

/** Something that happened, at world time `time`. */
export type KiretsuEvent =
  | { kind: 'node_reached'; time: number; node: number; strike: number; pos: [number, number] }
  | { kind: 'edge_cracked'; time: number; edge: number; point: [number, number] }
  | {
      kind: 'fragment_detached'; time: number;
      /** The body that is now a fragment. */
      body: number;
      /**
       * The body it broke away from, which holds the rest of their cells: `body(parent)`
       * after the frame's events is its new area and centroid.
       */
      parent: number;
      /** The strike whose crack split it off (an index into the strikes, as `strike()` returned). */
      strike: number;
      cells: Uint32Array; area: number; centroid: [number, number];
    };

/** A body of cells joined across uncracked edges. */
export interface BodyInfo {
  /** Its cells, in increasing order. */
  cells: Uint32Array;
  area: number;
  centroid: [number, number];
  /** Whether it is the main body (the paper's green object). */
  main: boolean;
  /** When it broke away; `null` while it is the main body. */
  detachedAt: number | null;
}
"#;
