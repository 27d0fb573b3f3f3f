// Node, ES module, the core with the .wasm inlined.
import { Fracture, initSync } from 'kiretsu/core/inline';
import { report } from './report.mjs';

initSync();
await report(Fracture);
