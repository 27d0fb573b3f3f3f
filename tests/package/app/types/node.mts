// Node, ES module (module node16): the `node` condition's types, where initSync() reads the file.
import init, { Fracture, initSync } from 'kiretsu';

await init();
initSync();
using wall = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
// @ts-expect-error: a model the package does not have
const bad = new Fracture([[0, 0], [1, 0], [0, 1]], { model: 'fast' });
export const cells: number = wall.cellCount + bad.cellCount;
