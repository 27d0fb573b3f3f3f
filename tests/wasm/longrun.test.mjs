// Long runs in wasm (issue 7, item 3), with assertions on wasm's linear memory:
// - 3000 strikes and ~1M steps on one ~8k-cell object: after warm-up (the object lies in
//   pieces after a few hundred strikes), memory grows only by the history each strike
//   leaves (its record, kept for seeking back and replaying) — bounded per strike;
// - a million idle steps after that: memory does not change by a byte;
// - 100 objects built, struck 30 times and freed: memory stops growing after the first
//   few (the allocator reuses what `free()` returned).
// The step times are printed (speed is the benchmark's business: `npm run bench:long`).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { longRun, report } from './longrun.mjs';

/** Linear-memory growth allowed per strike after warm-up (the kept history). */
const HISTORY_BYTES_PER_STRIKE = 1024;

test('long runs in wasm: memory stops growing after warm-up, idle steps allocate nothing', async () => {
  const run = await longRun({ strikes: 3000, between: 333, idle: 1_000_000, rebuilds: 100 });
  console.log(report(run));

  // The run did what it is for: the object ended in pieces, a million steps were taken.
  const last = run.one.at(-1);
  assert.equal(last.strikes, 3000);
  assert.ok(last.steps >= 999_000, `${last.steps} steps`);
  assert.ok(last.bodies > run.cells / 2, `${last.bodies} bodies of ${run.cells} cells`);

  // One object, after warm-up (the first tenth): growth bounded by the history per strike.
  const warm = run.one[0];
  const grown = last.memory - warm.memory;
  const strikes = last.strikes - warm.strikes;
  assert.ok(
    grown <= strikes * HISTORY_BYTES_PER_STRIKE,
    `linear memory grew ${grown} bytes over ${strikes} strikes after warm-up ` +
      `(${(grown / strikes).toFixed(0)} B a strike, allowed ${HISTORY_BYTES_PER_STRIKE})`,
  );

  // A million idle steps: not a byte.
  assert.equal(run.idle.after, run.idle.before, 'idle steps grew linear memory');

  // Rebuilt objects: flat after the first tenth.
  const plateau = run.rebuilt[0].memory;
  for (const s of run.rebuilt) {
    assert.equal(s.memory, plateau, `memory after ${s.objects} rebuilt objects`);
  }
});
