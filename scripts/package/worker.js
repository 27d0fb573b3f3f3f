// The Web Worker `buildPattern` runs (shipped as kiretsu-worker.js): it takes the page's
// compiled kiretsu module, so nothing is fetched again, instantiates it here, builds one
// pattern and posts its bytes back (transferred, not copied). One pattern per worker: the
// page ends the worker when the answer comes.
import { initSync, Fracture } from './kiretsu-glue.js';

self.onmessage = ({ data: { module, outline, options } }) => {
  try {
    initSync({ module });
    const bytes = Fracture.bakePattern(outline, options);
    self.postMessage({ bytes }, [bytes.buffer]);
  } catch (e) {
    self.postMessage({ error: e instanceof Error ? e.message : String(e) });
  }
};
