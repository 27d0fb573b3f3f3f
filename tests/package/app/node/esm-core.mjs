// Node, ES module, the core: `await init()` reads its .wasm itself.
import init, { Fracture } from 'kiretsu/core';
import { report } from './report.mjs';

await init();
await report(Fracture);
