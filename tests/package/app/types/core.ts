// `kiretsu/core` as a bundled game types it: the engine without the renderer, so no
// `render` or `transformBuffer`; the rest as in the default entry.
import init, { Fracture, initSync } from 'kiretsu/core';
import initInline, { Fracture as InlineFracture } from 'kiretsu/core/inline';

export async function start(bytes: Uint8Array): Promise<number> {
  await init();
  initSync({ module: bytes });
  await initInline();
  using wall = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], { cellSize: 12 });
  wall.strike(200, 195, 0, -1);
  // @ts-expect-error: the core has no renderer
  wall.render(320, 160);
  // @ts-expect-error: nor its transforms
  wall.transformBuffer(4);
  using inline = new InlineFracture([[0, 0], [1, 0], [0, 1]]);
  // @ts-expect-error: the inlined core has none either
  inline.render(320, 160);
  return wall.cellCoords().length + inline.cellCount;
}
