// Bundles the benchmark page (web/bench/index.html + page.js): the kiretsu wasm package
// from ../../pkg and the JavaScript peer with its npm libraries (the CommonJS
// fast-2d-poisson-disk-sampling included), minified as an app would ship them.
// Used by web/bench/run.mjs; output in target/bench/web.
import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  logLevel: 'warn',
  resolve: {
    alias: {
      kiretsu: fileURLToPath(new URL('../../pkg/kiretsu.js', import.meta.url)),
    },
  },
  build: {
    outDir: fileURLToPath(new URL('../../target/bench/web', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
  },
});
