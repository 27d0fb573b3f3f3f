// kiretsu in Node (the package's `node` export condition; kiretsu-node.cjs is this file
// bundled as CommonJS). Node's fetch has no file: URLs, so init() reads
// kiretsu_bg.wasm from next to this file, as initSync() does, when given nothing or a
// file: URL; anything else goes to the glue's init() as it is.
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { selfLoading } from './kiretsu-load.js';

export * from './kiretsu-glue.js';

const wasmFile = new URL('kiretsu_bg.wasm', import.meta.url);

const isFileUrl = (source) =>
  source instanceof URL ? source.protocol === 'file:' : typeof source === 'string' && source.startsWith('file:');

/** A missing file means the package's files were moved apart, most likely by a bundler. */
function notFound(e) {
  if (e?.code !== 'ENOENT') return e;
  return new Error(`kiretsu: ${e.message}. Something (a bundler?) moved kiretsu's module away from ` +
    'kiretsu_bg.wasm; see "Bundlers" in the kiretsu README.', { cause: e });
}

const { init, initSync } = selfLoading({
  ownSource: (source) => source === undefined || isFileUrl(source),
  wasm: (source = wasmFile) => readFile(new URL(source)).catch((e) => { throw notFound(e); }),
  wasmSync: () => {
    try {
      return readFileSync(wasmFile);
    } catch (e) {
      throw notFound(e);
    }
  },
});

export { init as default, initSync };
