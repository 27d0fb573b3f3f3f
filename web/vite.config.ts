import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The playground imports the npm package as a game would (`import init from 'kiretsu'`,
// `kiretsu/rapier`); the aliases point those names at the package built in ../pkg.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  resolve: {
    alias: [
      { find: /^kiretsu$/, replacement: fileURLToPath(new URL('../pkg/kiretsu.js', import.meta.url)) },
      { find: /^kiretsu\/rapier$/, replacement: fileURLToPath(new URL('../pkg/kiretsu-rapier.js', import.meta.url)) },
    ],
  },
  server: {
    fs: { allow: ['..'] },
  },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Rapier's compat package carries its wasm inline (~3 MB of JavaScript).
    chunkSizeWarningLimit: 4000,
  },
});
