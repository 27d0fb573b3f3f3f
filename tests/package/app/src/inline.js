// A game importing the entry with the .wasm inlined, as esbuild and Rollup users do.
import init, { Fracture } from 'kiretsu/inline';
import { picture, run } from './run.mjs';

run(init, Fracture, picture);
