// `buildPattern(outline, options)` (shipped as kiretsu-build-pattern.js, exported by the
// browsers' entry): builds a pattern in a Web Worker, off the page's thread, and resolves
// to its bytes for `Fracture.fromPattern`. The worker is created as
// `new Worker(new URL('./kiretsu-worker.js', import.meta.url), { type: 'module' })`, the
// form webpack 5 and Vite find and bundle on their own. It is given the module init()
// compiled, so the .wasm is neither fetched nor compiled twice.
import glueInit from './kiretsu-glue.js';

export function buildPattern(outline, options) {
  // The module init() compiled (kept by the glue, see scripts/package/entries.mjs).
  const module = glueInit.kiretsuModule();
  if (!(module instanceof WebAssembly.Module)) {
    return Promise.reject(new Error('kiretsu: buildPattern() needs the module instantiated first: await init()'));
  }
  return new Promise((resolve, reject) => {
    let worker;
    try {
      worker = new Worker(new URL('./kiretsu-worker.js', import.meta.url), { type: 'module' });
      worker.onmessage = ({ data }) => {
        worker.terminate();
        if (data.error !== undefined) reject(new Error(data.error));
        else resolve(data.bytes);
      };
      worker.onerror = (e) => {
        worker.terminate();
        reject(new Error(`kiretsu: the pattern worker (kiretsu-worker.js) failed: ${e.message ?? 'it could not be loaded'}`));
      };
      worker.postMessage({ module, outline, options });
    } catch (e) {
      worker?.terminate();
      reject(e);
    }
  });
}
