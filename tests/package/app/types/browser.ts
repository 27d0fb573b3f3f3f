// The default entry as a bundled game types it: init() fetches, initSync() needs bytes.
import init, { Fracture, buildPattern, initSync } from 'kiretsu';
import type { InitOutput } from 'kiretsu';

export async function start(bytes: Uint8Array): Promise<InitOutput> {
  const output: InitOutput = await init();
  initSync({ module: bytes });
  // @ts-expect-error: in a browser initSync() has nothing to read, so it takes the bytes
  initSync();
  using wall = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
  wall.strike(200, 195, 0, -1);
  return wall.cellCount > 0 ? output : initSync({ module: bytes });
}

// buildPattern, the default entry's: bytes for Fracture.fromPattern.
export async function built(): Promise<number> {
  await init();
  const bytes: Uint8Array = await buildPattern([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
  using wall = Fracture.fromPattern(bytes, { cellSize: 12, alpha: 2 });
  const again: Uint8Array = wall.patternBytes();
  // @ts-expect-error: the bytes are a Uint8Array, not the outline
  Fracture.fromPattern([[0, 0], [1, 0], [0, 1]]);
  return again.length + Fracture.bakePattern(new Float64Array([0, 0, 4, 0, 0, 4])).length;
}
