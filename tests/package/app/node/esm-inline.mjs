// Node, ES module, the inlined entry.
import init, { Fracture } from 'kiretsu/inline';
import { report } from './report.mjs';

await init();
await report(Fracture);
