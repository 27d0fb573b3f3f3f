// A game that builds its pattern off the main thread: init(), buildPattern() in the
// package's Web Worker (bundled by the bundler with no configuration), then every object
// of the scenario made over those bytes with Fracture.fromPattern — which must end where
// the default page ends.
import init, { Fracture, buildPattern } from 'kiretsu';
import { picture, run } from './run.mjs';
import { scenarioOptions } from './scenario.mjs';
import scenario from './scenario-data.js';

let bytes;
run(async () => {
  await init();
  bytes = await buildPattern(scenario.outline, scenarioOptions(scenario));
}, class {
  constructor(_outline, options) {
    return Fracture.fromPattern(bytes, options);
  }
}, picture);
