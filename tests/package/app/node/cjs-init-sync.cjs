// Node, CommonJS: `initSync()` with no argument reads the .wasm itself.
const { Fracture, initSync } = require('kiretsu');

initSync();
import('./report.mjs').then(({ report }) => report(Fracture));
