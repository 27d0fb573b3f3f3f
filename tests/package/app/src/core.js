// A game that draws with its own renderer, importing the core (no renderer) as webpack,
// Vite and Parcel users do.
import init, { Fracture } from 'kiretsu/core';
import { paths, run } from './run.mjs';

run(init, Fracture, paths);
