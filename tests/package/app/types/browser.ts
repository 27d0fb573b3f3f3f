// The default entry as a bundled game types it: init() fetches, initSync() needs bytes.
import init, { Fracture, initSync } from 'kiretsu';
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
