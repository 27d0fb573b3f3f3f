// Node, CommonJS (module node16): require('kiretsu/core') has its own declarations.
import kiretsu = require('kiretsu/core');

kiretsu.initSync();
const wall = new kiretsu.Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
// @ts-expect-error: the core has no renderer
wall.render(320, 160);
export const pending: Promise<kiretsu.InitOutput> = kiretsu.default();
