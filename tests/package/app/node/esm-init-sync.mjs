// Node, ES module: `initSync()` with no argument reads the .wasm itself.
import { Fracture, initSync } from 'kiretsu';
import { report } from './report.mjs';

initSync();
await report(Fracture);
