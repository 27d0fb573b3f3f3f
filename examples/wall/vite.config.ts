// Vite's defaults, but for the size warning: Rapier's compat package carries its
// WebAssembly inline (~3 MB of JavaScript in one chunk).
export default {
  build: { chunkSizeWarningLimit: 4000 },
};
