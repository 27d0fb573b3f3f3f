// Prints what the Node scripts computed: the scenario's state hash and counts, and whether
// the build has the renderer, as JSON.
import { runScenario, sha256 } from '../src/scenario.mjs';
import scenario from '../src/scenario-data.js';

export async function report(Fracture) {
  const f = runScenario(Fracture, scenario);
  console.log(JSON.stringify({
    hash: await sha256(f.stateJson()), cells: f.cellCount, bodies: f.bodyCount, renders: typeof f.render === 'function',
  }));
  f[Symbol.dispose]();
}
