// A game's use of every exported member of `kiretsu`, type-checked by types.test.mjs with
// `tsc --noEmit --strict`. The `@ts-expect-error` lines prove the types are precise: each
// must be rejected (tsc fails if one is accepted, as it would be with `any`).
import init, { Fracture, initSync, islandsFromAlpha, outlineFromAlpha } from 'kiretsu';
import type { BodyInfo, BodyMesh, FractureOptions, KiretsuEvent, InitOutput, MassProperties, OutlineInput, OutlineRing, Polygons, RefineOptions } from 'kiretsu';

declare const canvas: { width: number; height: number };
declare function draw(image: { data: Uint8ClampedArray; width: number; height: number }): void;
declare const sprite: { data: Uint8ClampedArray; width: number; height: number };

export async function main(bytes: Uint8Array): Promise<void> {
  await init();
  await init(new URL('kiretsu_bg.wasm', 'https://example.org/'));
  const out: InitOutput = initSync({ module: bytes });
  const memory: WebAssembly.Memory = out.memory;

  const options: FractureOptions = {
    cellSize: 12, seed: 7, alpha: 2, beta: 0.2, gamma: 1,
    model: 'breakpoints', stepSize: 4, anchors: [[200, 5], [[0, 0], [400, 0]], new Float64Array([0, 200, 400, 200])],
  };
  const old: FractureOptions = { step: 4 };
  const f = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], options);
  const g = new Fracture(new Float64Array([0, 0, 10, 0, 0, 10]));
  const h = new Fracture(new Float64Array(6), { model: 'nodes', anchors: new Float64Array([1, 1]) });
  // Outlines with holes: rings, outer first; traced from a sprite's alpha.
  const window: OutlineRing = [[150, 60], [250, 60], [250, 140], [150, 140]];
  const framed: OutlineInput = [[[0, 0], [400, 0], [400, 200], [0, 200]], window];
  const w = new Fracture(framed);
  const rings: Float64Array[] = w.outlineRings();
  const traced: Float64Array[] = outlineFromAlpha(sprite.data, sprite.width, sprite.height);
  const islands: Float64Array[][] = islandsFromAlpha(sprite.data, sprite.width, sprite.height, 64, 0.5);
  const t2 = new Fracture(traced, { cellSize: 8 });
  outlineFromAlpha(new Uint8Array(16), 2, 2, null, null);
  w.free();
  t2.free();
  void [rings, islands];

  const id: number = f.strike(200, 195, 0, -1);
  const onPiece: number = f.strikeMoved([0, 10, -5, 0.3], 200, 195, 0, -1);
  f.strikeMoved(new Float64Array([0, 10, -5, 0.3]), 200, 195, 0, -1, 40);
  const cell: number | null = f.cellAt(200, 100);
  const under: number | null = f.bodyAt(200, 100);
  const one: BodyInfo | null = f.body(0);
  f.strike(10, 10, 1, 0, 50);
  f.strike(10, 10, 1, 0, null);
  f.step();
  f.propagate(10);
  f.seek(5);
  const t: number = f.time;
  f.stepSize = 2;
  const step: number = f.stepSize;
  f.setMaterial(0.7, 2.5, 1);
  const counts: number[] = [f.cellCount, f.nodeCount, f.edgeCount, f.bodyCount, f.tipCount, f.activeTipCount];
  const bounds: Float64Array = f.bounds();
  const outline: Float64Array = f.outline();
  const coords: Float64Array = f.cellCoords();
  const offsets: Uint32Array = f.cellOffsets();
  const cellBodies: Uint32Array = f.cellBodies();
  const bodyMain: Uint8Array = f.bodyMain();
  const segments: Float64Array = f.crackSegments();
  const crackEdges: Uint32Array = f.crackEdges();
  const crackBodies: Uint32Array = f.crackBodies();
  const tips: Float64Array = f.tips();
  const bodies: BodyInfo[] = f.bodies();
  for (const b of bodies) {
    const cells: Uint32Array = b.cells;
    const area: number = b.area;
    const [cx, cy]: [number, number] = b.centroid;
    const main: boolean = b.main;
    const at: number | null = b.detachedAt;
    void [cells, area, cx, cy, main, at];
  }
  const events: KiretsuEvent[] = f.drainEvents();
  for (const ev of events) {
    switch (ev.kind) {
      case 'node_reached': { const n: number = ev.node + ev.strike; const p: [number, number] = ev.pos; void [n, p]; break; }
      case 'edge_cracked': { const e: number = ev.edge; const p: [number, number] = ev.point; void [e, p]; break; }
      case 'fragment_detached': {
        const c: Uint32Array = ev.cells; const a: number = ev.area + ev.body + ev.parent + ev.strike;
        const p: [number, number] = ev.centroid; void [c, a, p]; break;
      }
      default: { const never: never = ev; void never; }
    }
    const time: number = ev.time;
    void time;
  }
  // Body geometry for a physics engine and a renderer: fresh typed arrays.
  const ring: Polygons = f.bodyOutline(0);
  const ringArrays: [Float64Array, Uint32Array] = [ring.coords, ring.offsets];
  const parts: Polygons = f.convexParts(0, 8, 'centroid');
  f.convexParts(0);
  f.convexParts(0, 4);
  f.convexParts(0, undefined, 'world');
  const mass: MassProperties = f.massProperties(0);
  const [mx, my]: [number, number] = mass.centroid;
  const inertia: number = mass.inertia + mass.area;
  const mesh: BodyMesh = f.mesh();
  f.mesh(0);
  f.mesh(undefined, [0, 0, 400, 200]);
  f.mesh(0, f.bounds());
  const meshArrays: [Float64Array, Float32Array, Uint32Array, Uint32Array, Uint32Array] =
    [mesh.positions, mesh.uvs, mesh.indices, mesh.ranges, mesh.bodies];
  void [ringArrays, parts, mx, my, inertia, meshArrays];
  const json: string = f.stateJson();
  const pixels: Uint8ClampedArray = f.render(canvas.width, canvas.height);
  draw({ data: pixels, width: canvas.width, height: canvas.height });
  // Fragments moved: rows of body, dx, dy, angle, copied or filled in place.
  const moved: Uint8ClampedArray = f.render(canvas.width, canvas.height, new Float64Array([1, 10, -5, 0.3]));
  const rows: Float64Array = f.transformBuffer(1);
  rows.set([1, 10, -5, 0.3]);
  f.render(canvas.width, canvas.height, rows);
  f.render(canvas.width, canvas.height, null);
  // The object's own image as its texture (ImageData's bytes), on a rectangle or its bounds; null: flat again.
  const pixel4 = new Uint8ClampedArray(4 * 2 * 2);
  f.setTexture(sprite.data, sprite.width, sprite.height);
  f.setTexture(new Uint8Array(pixel4), 2, 2, [0, 0, 400, 200]);
  f.setTexture(pixel4, 2, 2, f.bounds());
  f.setTexture(null);
  {
    using scoped = new Fracture([[0, 0], [1, 0], [0, 1]]);
    scoped.step();
  }
  // Baked patterns: the bytes of a pattern, and an object over them.
  const baked: Uint8Array = Fracture.bakePattern([[0, 0], [400, 0], [400, 200], [0, 200]], options);
  const again: Uint8Array = f.patternBytes();
  const over: Fracture = Fracture.fromPattern(baked, { alpha: 2 });
  over.free();
  Fracture.fromPattern(again).free();
  f[Symbol.dispose]();
  g.free();
  h.free();
  void [memory, id, t, step, counts, bounds, outline, coords, offsets, cellBodies, bodyMain, segments, tips, json, moved];
  void [old, onPiece, cell, under, one, crackEdges, crackBodies];

  // @ts-expect-error: unknown option
  new Fracture([[0, 0], [1, 0], [0, 1]], { cellsize: 3 });
  // @ts-expect-error: the model is one of two names
  new Fracture([[0, 0], [1, 0], [0, 1]], { model: 'fast' });
  // @ts-expect-error: an outline is pairs or a Float64Array
  new Fracture([0, 0, 1, 0, 0, 1]);
  // @ts-expect-error: a ring of rings is no outline
  new Fracture([[[[0, 0], [1, 0], [0, 1]]]]);
  // @ts-expect-error: the pixels are bytes
  outlineFromAlpha(new Float32Array(4), 1, 1);
  // @ts-expect-error: time is read-only
  f.time = 3;
  // @ts-expect-error: strike needs a direction
  f.strike(1, 2);
  // @ts-expect-error: views are typed arrays, not arrays
  const wrong: number[] = f.tips();
  // @ts-expect-error: events are a closed union
  if (events[0]?.kind === 'edge_crack') void wrong;
  // @ts-expect-error: transforms are flat rows in a Float64Array, not objects
  f.render(10, 10, [{ body: 1, dx: 0, dy: 0, angle: 0 }]);
  // @ts-expect-error: the frame is one of two names
  f.convexParts(0, 8, 'local');
  // @ts-expect-error: a body id is a number
  f.massProperties('0');
  // @ts-expect-error: a UV rectangle is 4 numbers
  f.mesh(0, [0, 0, 1]);
  // @ts-expect-error: a texture needs its size
  f.setTexture(pixel4);
  // @ts-expect-error: a texture's pixels are bytes
  f.setTexture(new Float32Array(16), 2, 2);
  // @ts-expect-error: a texture rectangle is 4 numbers
  f.setTexture(pixel4, 2, 2, [0, 0, 1]);
  // @ts-expect-error: UVs are 32-bit floats
  const wideUvs: Float64Array = mesh.uvs;
  void wideUvs;
  // @ts-expect-error: a transform row is 4 numbers
  f.strikeMoved([0, 10, -5], 1, 2, 0, -1);
  // @ts-expect-error: cellAt may be null
  const c: number = f.cellAt(1, 2);
  void c;
  // @ts-expect-error: an anchor is a point or a polyline of points, not a bare number
  new Fracture([[0, 0], [1, 0], [0, 1]], { anchors: [[[0, 0], 5]] });
  // @ts-expect-error: fromPattern takes the bytes, not an ArrayBuffer
  Fracture.fromPattern(new ArrayBuffer(8));
  // @ts-expect-error: detachedAt may be null
  const d: number = bodies[0].detachedAt;
  void d;

  // A body as a finer object of its own: refined, refined and struck, debris near a strike.
  const refine: RefineOptions = { factor: 0.4, minCellSize: 2, maxDepth: 3 };
  const coarse = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 40, refine });
  const none = new Fracture([[0, 0], [1, 0], [0, 1]], { refine: null });
  const piece: Fracture = coarse.refine(0);
  const struck: Fracture = coarse.refineStruck(0, 200, 195, 0, -1, 60);
  const debris: Fracture | undefined = struck.refineDebris(0, 0);
  const depth: number = piece.depth;
  void [none, debris, depth];
  // @ts-expect-error: a refine option has every field
  new Fracture([[0, 0], [1, 0], [0, 1]], { refine: { factor: 0.4 } });
  // @ts-expect-error: refineDebris may make nothing
  const always: Fracture = struck.refineDebris(0, 0);
  void always;
  // @ts-expect-error: the depth is read-only
  piece.depth = 2;
}
