// The core with the .wasm inlined, as esbuild and Rollup users import it.
import init, { Fracture } from 'kiretsu/core/inline';
import { paths, run } from './run.mjs';

run(init, Fracture, paths);
