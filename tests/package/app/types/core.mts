// Node, ES module (module node16): `kiretsu/core`'s `node` condition, where initSync() reads the file.
import init, { Fracture, initSync } from 'kiretsu/core';

await init();
initSync();
using wall = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
// @ts-expect-error: the core has no renderer
wall.render(320, 160);
export const cells: number = wall.cellCount;
