// The README's per-frame order of queries ("The zero-copy rule" under "Drawing"), run as
// written frame after frame: shared by Node and Chromium (frames.test.mjs runs it in both),
// so no Node imports.

/** The wall: about 3500 cells standing on its foot. */
const WALL = { cellSize: 5, seed: 3, anchors: [[[0, 0], [400, 0]]] };

/**
 * Runs the README's frame `block` (its code, with `wall` and the game's `handle`,
 * `drawCells` and `drawCracks` in scope) on a wall that shatters, for `frames` frames.
 * The stand-ins check what they are given when they are called — after every view of the
 * frame was fetched — so a view detached by a later query of the same frame is caught.
 * Returns { failures, frames, events, bodies, segments }.
 */
export function runFrames(Fracture, block, frames = 400, options = WALL) {
  const frame = new Function('wall', 'handle', 'drawCells', 'drawCracks', block);
  const wall = new Fracture([[0, 0], [400, 0], [400, 200], [0, 200]], options);
  const failures = [];
  let events = 0, segments = 0, n = 0;
  const fail = (what) => { if (failures.length < 20) failures.push(`frame ${n}: ${what}`); };
  const attached = (name, v, length) => {
    if (v.buffer.byteLength === 0) fail(`${name} is detached`);
    else if (v.length !== length) fail(`${name} has ${v.length} items, not ${length}`);
  };
  const same = (name, v, fresh) => {
    for (let i = 0; i < v.length; i += 1 + (v.length >> 6)) {
      if (v[i] !== fresh[i] && !(Number.isNaN(v[i]) && Number.isNaN(fresh[i]))) {
        fail(`${name}[${i}] is ${v[i]}, a fresh view says ${fresh[i]}`);
        return;
      }
    }
  };
  const handle = () => { events += 1; };
  const drawCells = (coords, offsets, cellBodies, main) => {
    const cells = wall.cellCount;
    attached('cellOffsets', offsets, cells + 1);
    attached('cellCoords', coords, 2 * offsets[cells]);
    attached('cellBodies', cellBodies, cells);
    attached('bodyMain', main, wall.bodyCount);
    same('cellBodies', cellBodies, wall.cellBodies());
  };
  const drawCracks = (cracks, crackBodies, tips) => {
    attached('crackBodies', crackBodies, cracks.length / 2);
    attached('tips', tips, 3 * wall.tipCount);
    same('crackSegments', cracks, wall.crackSegments());
    same('crackBodies', crackBodies, wall.crackBodies());
    segments = Math.max(segments, cracks.length / 4);
  };
  // Strikes from the top now and then, so the wall keeps shattering through the frames.
  for (n = 0; n < frames; n++) {
    if (n % 80 === 0) wall.strike(40 + (n % 320), 200, 0.2, -1);
    frame(wall, handle, drawCells, drawCracks);
  }
  const bodies = wall.bodyCount;
  wall.free();
  return { failures, frames, events, bodies, segments };
}
