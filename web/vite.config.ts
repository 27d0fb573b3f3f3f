import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The playground imports the npm package as a game would (`import init from 'kiretsu'`);
// the alias points that name at the wasm-pack build in ../pkg.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  resolve: {
    alias: {
      kiretsu: fileURLToPath(new URL('../pkg/kiretsu.js', import.meta.url)),
    },
  },
  server: {
    fs: { allow: ['..'] },
  },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
  },
});
