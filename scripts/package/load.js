// What the package's entry points share (shipped as kiretsu-load.js): the glue's init()
// and initSync(), made to find the .wasm themselves when given nothing. The glue
// (kiretsu-glue.js) knows no place to load it from, so that each entry brings its own
// (a URL, a file, inlined bytes) and none sees another's: `kiretsu/inline` would
// otherwise carry `import.meta.url`, which esbuild warns about outside ES modules.
import glueInit, { initSync as glueInitSync } from './kiretsu-glue.js';

/** What an init argument names: the glue takes `{ [key]: source }` or, deprecated, the bare source. */
const sourceOf = (arg, key) => (arg !== undefined && Object.getPrototypeOf(arg) === Object.prototype ? arg[key] : arg);

/**
 * init() and initSync() as in the glue, except that a source `ownSource(source)` accepts
 * (no source at all, at least) is replaced by `await wasm(source)`, and no source given to
 * initSync() by `wasmSync()` where the entry has one. Once instantiated, both return the
 * same output without loading again.
 */
export function selfLoading({ ownSource, wasm, wasmSync }) {
  let output;
  return {
    async init(arg) {
      if (output !== undefined) return output;
      const source = sourceOf(arg, 'module_or_path');
      output = await glueInit(ownSource(source) ? { module_or_path: await wasm(source) } : arg);
      return output;
    },
    initSync(arg) {
      if (output !== undefined) return output;
      const own = wasmSync !== undefined && sourceOf(arg, 'module') === undefined;
      output = glueInitSync(own ? { module: wasmSync() } : arg);
      return output;
    },
  };
}
