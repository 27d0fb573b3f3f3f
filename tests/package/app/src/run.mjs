// What every bundled page does with the package: init(), the scenario (a pattern built,
// strikes, steps, a seek), a picture drawn into the canvas, and `window.result` for the
// test to read — the state's hash, or the error's message.
import { runScenario, sha256 } from './scenario.mjs';
import scenario from './scenario-data.js';

export async function run(init, Fracture) {
  try {
    await init();
    const f = runScenario(Fracture, scenario);
    const canvas = document.querySelector('canvas');
    const pixels = f.render(canvas.width, canvas.height);
    canvas.getContext('2d').putImageData(new ImageData(pixels, canvas.width, canvas.height), 0, 0);
    const drawn = pixels.length; // read before the next call: it may detach the view
    window.result = { hash: await sha256(f.stateJson()), cells: f.cellCount, bodies: f.bodyCount, pixels: drawn };
    f.free();
  } catch (e) {
    window.result = { error: e instanceof Error ? e.message : String(e) };
  }
}
