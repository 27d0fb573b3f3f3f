// Prints what the Node scripts computed: the scenario's state hash and counts, as JSON.
import { runScenario, sha256 } from '../src/scenario.mjs';
import scenario from '../src/scenario-data.js';

export async function report(Fracture) {
  const f = runScenario(Fracture, scenario);
  console.log(JSON.stringify({ hash: await sha256(f.stateJson()), cells: f.cellCount, bodies: f.bodyCount }));
  f[Symbol.dispose]();
}
