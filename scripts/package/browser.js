// kiretsu for browsers and for bundlers that copy the file a module names with
// `new URL(..., import.meta.url)` (webpack, Vite, Parcel): the package's default entry,
// shipped as kiretsu.js. init() with no argument fetches kiretsu_bg.wasm from next to
// this file; initSync() needs the bytes or a compiled module. buildPattern() builds a
// pattern in a Web Worker those bundlers ship too.
import { selfLoading } from './kiretsu-load.js';

export * from './kiretsu-glue.js';
export { buildPattern } from './kiretsu-build-pattern.js';

const { init, initSync } = selfLoading({
  ownSource: (source) => source === undefined,
  wasm: async () => {
    // A bundle that is not an ES module (esbuild's default, iife) has no import.meta.
    if (typeof import.meta.url !== 'string') {
      throw new Error('kiretsu: bundled without its own URL (import.meta.url), so it cannot find kiretsu_bg.wasm; ' +
        "use `import init from 'kiretsu/inline'`, or see \"Bundlers\" in the kiretsu README.");
    }
    return new URL('kiretsu_bg.wasm', import.meta.url);
  },
});

export { init as default, initSync };
