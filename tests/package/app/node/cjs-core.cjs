// Node, CommonJS, the core: `initSync()` with no argument reads its .wasm itself.
const { Fracture, initSync } = require('kiretsu/core');

initSync();
import('./report.mjs').then(({ report }) => report(Fracture));
