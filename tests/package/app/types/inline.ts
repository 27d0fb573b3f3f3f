// The inlined entry: init() and initSync() need no argument.
import init, { Fracture, initSync } from 'kiretsu/inline';

export async function start(): Promise<number> {
  await init();
  initSync();
  using wall = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
  // @ts-expect-error: the options are checked as precisely as in the default entry
  wall.strike(200, 195, 0, '-1');
  return wall.bodyCount;
}

// buildPattern is the default entry's alone: its worker is a file esbuild and Rollup do
// not ship.
// @ts-expect-error: not exported here
export { buildPattern } from 'kiretsu/inline';
