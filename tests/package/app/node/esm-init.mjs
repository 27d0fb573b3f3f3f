// Node, ES module: `await init()` reads the .wasm itself.
import init, { Fracture } from 'kiretsu';
import { report } from './report.mjs';

await init();
await report(Fracture);
