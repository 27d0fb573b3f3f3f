// What every bundled page does with the package: init(), the scenario (a pattern built,
// strikes, steps, a seek), the state drawn into the canvas, and `window.result` for the
// test to read — the state's hash, or the error's message.
import { runScenario, sha256 } from './scenario.mjs';
import scenario from './scenario-data.js';

/** Draws with kiretsu's renderer (`render`, the full build); returns the bytes drawn. */
export function picture(f, canvas) {
  const pixels = f.render(canvas.width, canvas.height);
  canvas.getContext('2d').putImageData(new ImageData(pixels, canvas.width, canvas.height), 0, 0);
  return pixels.length; // read before the next call: it may detach the view
}

/**
 * Draws the cells with Canvas 2D from `cellCoords`/`cellOffsets`, as a game with its own
 * renderer does (what `kiretsu/core` is for); returns the bytes of the canvas drawn.
 */
export function paths(f, canvas) {
  const [coords, offsets] = [f.cellCoords().slice(), f.cellOffsets().slice()];
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < coords.length; i += 2) {
    [x0, x1, y0, y1] = [Math.min(x0, coords[i]), Math.max(x1, coords[i]), Math.min(y0, coords[i + 1]), Math.max(y1, coords[i + 1])];
  }
  const scale = Math.min(canvas.width / (x1 - x0), canvas.height / (y1 - y0));
  const ctx = canvas.getContext('2d');
  ctx.strokeStyle = '#333';
  for (let c = 0; c + 1 < offsets.length; c += 1) {
    ctx.beginPath();
    for (let p = offsets[c]; p < offsets[c + 1]; p += 1) {
      ctx.lineTo((coords[2 * p] - x0) * scale, canvas.height - (coords[2 * p + 1] - y0) * scale);
    }
    ctx.closePath();
    ctx.stroke();
  }
  return ctx.getImageData(0, 0, canvas.width, canvas.height).data.length;
}

export async function run(init, Fracture, draw) {
  try {
    await init();
    const f = runScenario(Fracture, scenario);
    const drawn = draw(f, document.querySelector('canvas'));
    window.result = {
      hash: await sha256(f.stateJson()), cells: f.cellCount, bodies: f.bodyCount, pixels: drawn,
      renders: typeof f.render === 'function',
    };
    f.free();
  } catch (e) {
    window.result = { error: e instanceof Error ? e.message : String(e) };
  }
}
