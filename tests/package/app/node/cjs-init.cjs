// Node, CommonJS: `await init()` (the module's `default`) reads the .wasm itself.
const kiretsu = require('kiretsu');

kiretsu.default().then(async () => (await import('./report.mjs')).report(kiretsu.Fracture));
