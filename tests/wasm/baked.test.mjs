// Baked patterns through the JS API (issue 20, item 3): `Fracture.bakePattern`, the
// object's `patternBytes()` and `Fracture.fromPattern` in Node. Wasm bakes the same bytes
// as the native CLI (`kiretsu bake`); an object over baked bytes — wasm's or the CLI's —
// gives the state JSON of one built from the outline, byte for byte; bad bytes and
// options throw an `Error` with exactly the text below (docs/hostile-input.md, "Baked
// patterns"), and nothing is left broken.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { loadPkg, root } from './harness.mjs';
import { runScenario, scenarioOptions } from './scenario.mjs';

const { Fracture } = await loadPkg();
const dir = join(root, 'tests/determinism');
const scenarios = readdirSync(dir).filter((f) => f.endsWith('.json')).sort()
  .map((f) => [f, JSON.parse(readFileSync(join(dir, f), 'utf8'))]);
const cli = process.env.KIRETSU_CLI ?? join(root, 'target/release/kiretsu');
const scratch = mkdtempSync(join(tmpdir(), 'kiretsu-baked-'));

before(() => {
  if (!process.env.KIRETSU_CLI) {
    execFileSync('cargo', ['build', '--quiet', '--release', '--bin', 'kiretsu'], { cwd: root, stdio: 'inherit' });
  }
});

after(() => rmSync(scratch, { recursive: true, force: true }));

/** `runScenario` with every object made by `make(outline, options)` instead of `new`. */
function runOver(make, s) {
  return runScenario(class { constructor(outline, options) { return make(outline, options); } }, s);
}

const SLAB = [[0, 0], [200, 0], [200, 100], [0, 100]];
const OPTIONS = { cellSize: 12, seed: 7, alpha: 2, beta: 0.2, gamma: 1, step: 4, anchors: [[5, 5]] };
const slabBytes = () => Fracture.bakePattern(SLAB, OPTIONS);

for (const [name, s] of scenarios) {
  test(`${name}: wasm bakes the CLI's bytes, and objects over either end as one built from the outline`, () => {
    const file = join(scratch, `${name}.kpat`);
    writeFileSync(join(scratch, name), JSON.stringify(s));
    execFileSync(cli, ['bake', join(scratch, name), '--out', file]);
    const native = new Uint8Array(readFileSync(file));
    const options = scenarioOptions(s);
    const baked = Fracture.bakePattern(s.outline, options);
    assert.ok(Buffer.from(baked).equals(Buffer.from(native)), 'wasm and native bake other bytes');

    const first = new Fracture(s.outline, options);
    assert.ok(Buffer.from(first.patternBytes()).equals(Buffer.from(native)));
    first.free();
    // (A scenario's refine action puts the refined object in its place: its pattern is
    // that object's, the state is compared below.)
    const built = runScenario(Fracture, s);
    const state = built.stateJson();
    built.free();
    for (const bytes of [baked, native]) {
      const f = runOver((_, o) => Fracture.fromPattern(bytes, o), s);
      assert.equal(f.stateJson(), state);
      f.free();
    }
  });
}

test('fromPattern takes a view into a larger buffer, and the options without the pattern\'s', () => {
  const bytes = slabBytes();
  const padded = new Uint8Array(bytes.length + 16);
  padded.set(bytes, 8);
  const view = padded.subarray(8, 8 + bytes.length);
  const { cellSize, seed, ...rest } = OPTIONS;
  const want = new Fracture(SLAB, OPTIONS);
  for (const f of [Fracture.fromPattern(view, OPTIONS), Fracture.fromPattern(bytes, rest), Fracture.fromPattern(bytes)]) {
    assert.equal(f.cellCount, want.cellCount);
    f.free();
  }
  const f = Fracture.fromPattern(view, rest);
  for (const g of [want, f]) {
    g.strike(100, 99, 0, -1);
    for (let i = 0; i < 30; i++) g.step();
  }
  assert.equal(f.stateJson(), want.stateJson());
  assert.equal(cellSize + seed, 19);
});

/** [name, () => fromPattern's arguments, the exact message (or what makes it)]. */
const REFUSED = [
  ['bytes: missing', () => [], 'the pattern bytes must be a Uint8Array, got undefined'],
  ['bytes: an ArrayBuffer', () => [slabBytes().buffer], 'the pattern bytes must be a Uint8Array, got an object'],
  ['bytes: a plain array', () => [[...slabBytes()]], 'the pattern bytes must be a Uint8Array, got an array'],
  ['bytes: a Uint8ClampedArray', () => [new Uint8ClampedArray(slabBytes())], 'the pattern bytes must be a Uint8Array, got a typed array'],
  ['bytes: a string', () => ['KPAT'], 'the pattern bytes must be a Uint8Array, got "KPAT"'],
  ['bytes: a subclass whose buffer getter throws', () => {
    class Evil extends Uint8Array { get buffer() { throw new Error('boom'); } }
    return [new Evil(slabBytes())];
  }, 'cannot read the pattern bytes: boom'],
  ['bytes: empty', () => [new Uint8Array(0)],
    'not a baked pattern this build can load: at byte 0, the bytes end in the magic: 4 bytes are needed, 0 remain'],
  ['bytes: a PNG', () => [new Uint8Array([0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10])],
    'not a baked pattern this build can load: at byte 0, not a baked kiretsu pattern: it starts with 89 50 4e 47, not "KPAT"'],
  ['bytes: another version', () => { const b = slabBytes(); b[4] = 3; return [b]; },
    'not a baked pattern this build can load: at byte 4, format version 3; this build of kiretsu reads versions 1 and 2'],
  ['bytes: an unknown sampler', () => { const b = slabBytes(); b[24] = 2; return [b]; },
    'not a baked pattern this build can load: at byte 24, the sampler must be 0 (Bridson\'s) or 1 (darts), got 2'],
  ['bytes: one byte short', () => [slabBytes().subarray(0, -1)], () => {
    const [n, edges] = [slabBytes().length, edgeCount()];
    return `not a baked pattern this build can load: at byte ${n - 16 * edges - 4}, ${edges} edges need at least ${16 * edges} bytes, ${16 * edges - 1} remain`;
  }],
  ['options: another cellSize', () => [slabBytes(), { ...OPTIONS, cellSize: 10 }],
    "option cellSize is 10, but the pattern was baked with 12: leave it out, or give the pattern's"],
  ['options: another seed', () => [slabBytes(), { seed: 8 }],
    "option seed is 8, but the pattern was baked with 7: leave it out, or give the pattern's"],
  ['options: another sampler', () => [slabBytes(), { sampler: 'bridson' }],
    "option sampler is 'bridson', but the pattern was baked with 'darts': leave it out, or give the pattern's"],
  ['options: an unknown field', () => [slabBytes(), { cellsize: 12 }],
    'unknown option "cellsize" (known: cellSize, seed, sampler, alpha, beta, gamma, model, stepSize, step, anchors, refine)'],
  ['options: a bad material', () => [slabBytes(), { alpha: -1 }], 'alpha must be a positive number, got -1'],
  ['options: an anchor outside', () => [slabBytes(), { anchors: [[500, 5]] }], 'the anchor 0 point (500, 5) is outside the object'],
];

function edgeCount() {
  const f = new Fracture(SLAB, OPTIONS);
  const n = f.edgeCount;
  f.free();
  return n;
}

/** The message of what `fn` throws (it must be a plain `Error`), or null if it returns. */
function thrown(fn) {
  try {
    fn();
    return null;
  } catch (e) {
    assert.equal(Object.getPrototypeOf(e), Error.prototype, `not a plain Error: ${e}`);
    return e.message;
  }
}

for (const [name, args, expect] of REFUSED) {
  test(`fromPattern refuses ${name}`, () => {
    assert.equal(thrown(() => Fracture.fromPattern(...args())), typeof expect === 'function' ? expect() : expect);
  });
}

test('bakePattern refuses what new Fracture refuses, with the same words', () => {
  for (const [outline, options] of [
    [[[0, 0], [100, 100], [100, 0], [0, 100]], {}],
    [SLAB, { cellSize: 0.05 }],
    [SLAB, { seed: -1 }],
    ['square', {}],
  ]) {
    assert.equal(thrown(() => Fracture.bakePattern(outline, options)), thrown(() => new Fracture(outline, options)));
  }
});

test('every prefix and many flips of a baked pattern are refused or load, and the module keeps working', () => {
  const bytes = Fracture.bakePattern(SLAB, { cellSize: 40, seed: 3 });
  let loaded = 0;
  for (let n = 0; n < bytes.length; n++) {
    assert.match(thrown(() => Fracture.fromPattern(bytes.subarray(0, n))), /^not a baked pattern this build can load: at byte \d+, /);
  }
  for (let at = 0; at < bytes.length; at += 3) {
    const b = bytes.slice();
    b[at] ^= 0x81;
    try {
      const f = Fracture.fromPattern(b);
      f.strike(100, 50, 0, -1);
      f.propagate(300);
      f.stateJson();
      f.free();
      loaded += 1;
    } catch (e) {
      assert.equal(Object.getPrototypeOf(e), Error.prototype, String(e));
    }
  }
  assert.ok(loaded < bytes.length / 3);
  const f = Fracture.fromPattern(slabBytes(), OPTIONS);
  assert.ok(f.cellCount > 50);
  f.free();
});
