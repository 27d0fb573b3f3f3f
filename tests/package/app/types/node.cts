// Node, CommonJS (module node16): require('kiretsu') has its own declarations, kiretsu-node.d.cts.
import kiretsu = require('kiretsu');

kiretsu.initSync();
const wall = new kiretsu.Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
// @ts-expect-error: cellCount is read-only
wall.cellCount = 3;
export const pending: Promise<kiretsu.InitOutput> = kiretsu.default();
