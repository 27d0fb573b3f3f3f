// A game importing the package's default entry, as webpack, Vite and Parcel users do.
import init, { Fracture } from 'kiretsu';
import { picture, run } from './run.mjs';

run(init, Fracture, picture);
