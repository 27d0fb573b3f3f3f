// `kiretsu/inline`: kiretsu with kiretsu_bg.wasm inside the JavaScript, as base64
// (kiretsu-wasm-base64.js), for bundlers that do not copy the .wasm file (esbuild, Rollup).
// init() and initSync() with no argument instantiate those bytes. The rest is the glue
// every entry shares, so an app that imports both `kiretsu` and `kiretsu/inline` has one
// instance, not two.
import wasmBase64 from './kiretsu-wasm-base64.js';
import { selfLoading } from './kiretsu-load.js';

export * from './kiretsu-glue.js';

function wasmBytes() {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(wasmBase64);
  const text = atob(wasmBase64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i += 1) bytes[i] = text.charCodeAt(i);
  return bytes;
}

const { init, initSync } = selfLoading({
  ownSource: (source) => source === undefined,
  wasm: async () => wasmBytes(),
  wasmSync: wasmBytes,
});

export { init as default, initSync };
