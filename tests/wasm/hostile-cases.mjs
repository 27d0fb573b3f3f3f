// The JS API's hostile-input table (issue 7), shared by Node and Chromium
// (hostile.test.mjs runs it in both): data, not assertions, so it runs in a page too.
// docs/hostile-input.md, "JavaScript API", lists these cases; keep the two in step.
//
// A case is [name, call, expect]. `expect` is the exact message of the `Error` the call
// must throw, or { like } for a call that must succeed and leave the object exactly as
// the call `like` would. For a call on an existing object, check() also proves that
// stateJson() is byte-identical before and after the refused call and that the object then
// behaves exactly like a twin that never saw it (the same strike and steps give the same
// stateJson()): a panic would have poisoned it instead.

const SLAB = [[0, 0], [200, 0], [200, 100], [0, 100]];
const OPTIONS = {
  cellSize: 12, seed: 7, alpha: 2, beta: 0.2, gamma: 1, model: 'breakpoints', stepSize: 4, anchors: [[5, 5]],
  refine: { factor: 0.4, minCellSize: 1, maxDepth: 2 },
};
const REFINE = OPTIONS.refine;
const FACTOR = (got) => `the refinement factor must be a number between 0 and 1 (both excluded), got ${got}`;
const FLOOR = (got) => `the refinement's smallest cell size must be a positive number, got ${got}`;
const opts = (extra) => ({ ...OPTIONS, ...extra });
const boom = () => { throw new Error('boom'); };
const revoked = () => { const r = Proxy.revocable({}, {}); r.revoke(); return r.proxy; };
const TOO_SMALL = 'the cell size is too small: the pattern would have about 5600000 cells, more than the limit of 2000000';
const NOT_PAIRS = (got) => `the outline must be a Float64Array, an array of [x, y] pairs or an array of rings, got ${got}`;
const HOLE = [[80, 30], [120, 30], [120, 70], [80, 70]];

/** `new Fracture(outline, options)`: [name, () => [outline, options], expect]. */
export const BUILD = [
  // The outline.
  ['outline: a NaN coordinate', () => [[[0, 0], [200, 0], [NaN, 100], [0, 100]]], 'outline point 2 x is not a finite number'],
  ['outline: an ∞ coordinate', () => [[[0, 0], [200, Infinity], [200, 100], [0, 100]]], 'outline point 1 y is not a finite number'],
  ['outline: −∞ in a Float64Array', () => [new Float64Array([0, 0, 200, 0, 200, 100, -Infinity, 100])], 'outline point 3 x is not a finite number'],
  ['outline: no points', () => [[]], 'the outline needs at least 3 points, it has 0'],
  ['outline: an empty Float64Array', () => [new Float64Array(0)], 'the outline needs at least 3 points, it has 0'],
  ['outline: two points', () => [[[0, 0], [200, 0]]], 'the outline needs at least 3 points, it has 2'],
  ['outline: zero area (collinear)', () => [[[0, 0], [50, 50], [100, 100]]], 'the outline encloses no area'],
  ['outline: self-intersecting (bow tie)', () => [[[0, 0], [100, 100], [100, 0], [0, 100]]], 'the outline intersects itself: edge 0 crosses edge 2'],
  ['outline: a repeated point', () => [[[0, 0], [100, 0], [100, 100], [100, 0], [0, 100]]], 'outline points 1 and 3 are the same point'],
  ['outline: the first point repeated at the end closes it', () => [[...SLAB, [0, 0]]], { like: () => [SLAB] }],
  ['outline: a Float64Array of odd length', () => [new Float64Array([0, 0, 200, 0, 200, 100, 0])], 'the outline must hold x,y pairs, but its Float64Array has an odd length 7'],
  ['outline: missing', () => [], NOT_PAIRS('undefined')],
  ['outline: null', () => [null], NOT_PAIRS('null')],
  ['outline: a string', () => ['square'], NOT_PAIRS('"square"')],
  ['outline: an object', () => [{ 0: [0, 0], length: 1 }], NOT_PAIRS('an object')],
  ['outline: a Float32Array', () => [new Float32Array([0, 0, 200, 0, 200, 100])], NOT_PAIRS('a typed array')],
  ['outline: a flat plain array', () => [[0, 0, 200, 0, 200, 100]], 'outline point 0 must be an [x, y] pair of numbers, got 0'],
  ['outline: a point of three numbers', () => [[[0, 0], [200, 0, 5], [200, 100]]], 'outline point 1 must be an [x, y] pair of numbers, got an array of 3'],
  ['outline: a null point', () => [[[0, 0], [200, 0], null]], 'outline point 2 must be an [x, y] pair of numbers, got null'],
  ['outline: a string coordinate', () => [[[0, 0], [200, '0'], [200, 100]]], 'outline point 1 y must be a number, got "0"'],
  ['outline: an undefined coordinate', () => [[[0, 0], [200, 0], [, 100]]], 'outline point 2 x must be a number, got undefined'],
  ['outline: a Proxy whose trap throws', () => [new Proxy(SLAB, { get: (t, k) => (k === '1' ? boom() : t[k]) })], 'cannot read outline point 1: boom'],
  ['outline: a point with a throwing getter', () => [[[0, 0], Object.defineProperty([0, 0], 1, { get: boom }), [200, 100]]], 'cannot read outline point 1: boom'],
  ['outline: a point whose getter throws a string', () => [[[0, 0], Object.defineProperty([0, 0], 0, { get() { throw 'nope'; } }), [200, 100]]], 'cannot read outline point 1: "nope"'],
  ['outline: a sparse array of length 2³² − 1', () => [new Array(2 ** 32 - 1)], 'the outline must have at most 16777216 points, got 4294967295'],
  ['outline: a Proxy claiming 2³¹ points', () => [new Proxy([], { get: (t, k) => (k === 'length' ? 2 ** 31 : [0, 0]) })], 'the outline must have at most 16777216 points, got 2147483648'],
  ['outline: a revoked Proxy', () => [revoked()], "cannot read the outline: Cannot perform 'IsArray' on a proxy that has been revoked"],
  ['outline: a Proxy of a Float64Array', () => [new Proxy(new Float64Array(SLAB.flat()), {})], 'cannot read the outline: this is not a typed array.'],
  // Outlines with holes: a list of rings, the outer one first.
  ['outline: one ring in a list is that ring', () => [[SLAB], OPTIONS], { like: () => [SLAB, OPTIONS] }],
  ['outline: rings as Float64Arrays are the rings as pairs', () => [[new Float64Array(SLAB.flat()), new Float64Array(HOLE.flat())], OPTIONS], { like: () => [[SLAB, HOLE], OPTIONS] }],
  ['outline: a hole clockwise and closed is the hole', () => [[SLAB, [...HOLE].reverse().concat([HOLE.at(-1)])], OPTIONS], { like: () => [[SLAB, HOLE], OPTIONS] }],
  ['outline: a hole crossing the outer ring', () => [[SLAB, [[180, 40], [220, 40], [220, 60], [180, 60]]]], 'hole 1 crosses or touches the outer ring'],
  ['outline: holes that touch', () => [[SLAB, HOLE, [[120, 50], [150, 40], [150, 60]]]], 'holes 1 and 2 cross or touch'],
  ['outline: a hole that crosses itself', () => [[SLAB, [[130, 20], [170, 60], [170, 20], [130, 60]]]], 'hole 1 intersects itself: edge 0 crosses edge 2'],
  ['outline: a hole outside the outer ring', () => [[SLAB, [[300, 20], [340, 20], [320, 60]]]], 'hole 1 is not inside the outer ring'],
  ['outline: a hole inside a hole', () => [[SLAB, HOLE, [[90, 40], [100, 40], [95, 50]]]], 'hole 2 lies inside hole 1'],
  ['outline: a hole of two points', () => [[SLAB, [[130, 20], [170, 60]]]], 'hole 1 needs at least 3 points, it has 2'],
  ['outline: a NaN in a hole', () => [[SLAB, [[130, 20], [NaN, 20], [170, 60]]]], 'hole 1 point 1 x is not a finite number'],
  ['outline: a null hole', () => [[SLAB, null]], 'hole 1 must be a Float64Array or an array of [x, y] pairs, got null'],
  ['outline: an outer ring Float64Array of odd length', () => [[new Float64Array(3), HOLE]], 'the outer ring must hold x,y pairs, but its Float64Array has an odd length 3'],
  ['outline: a hole point with a throwing getter', () => [[SLAB, Object.defineProperty([[130, 20], [170, 20], [150, 60]], 1, { get: boom })]], 'cannot read hole 1 point 1: boom'],
  ['outline: a Proxy claiming 2³¹ rings', () => [new Proxy([SLAB], { get: (t, k) => (k === 'length' ? 2 ** 31 : t[k]) })], 'the outline must have at most 16777216 rings, got 2147483648'],
  // The cell size.
  ['cellSize 0', () => [SLAB, opts({ cellSize: 0 })], 'the cell size must be a positive number, got 0'],
  ['cellSize negative', () => [SLAB, opts({ cellSize: -5 })], 'the cell size must be a positive number, got -5'],
  ['cellSize NaN', () => [SLAB, opts({ cellSize: NaN })], 'the cell size must be a positive number, got NaN'],
  ['cellSize ∞', () => [SLAB, opts({ cellSize: Infinity })], 'the cell size must be a positive number, got ∞'],
  ['cellSize too small: says how many cells', () => [SLAB, opts({ cellSize: 0.05 })], TOO_SMALL],
  ['cellSize a string', () => [SLAB, opts({ cellSize: '12' })], 'option cellSize must be a number, got "12"'],
  ['cellSize null', () => [SLAB, opts({ cellSize: null })], 'option cellSize must be a number, got null'],
  // The options object.
  ['options: a string', () => [SLAB, 'fast'], 'the options must be an object, got "fast"'],
  ['options: a number', () => [SLAB, 5], 'the options must be an object, got 5'],
  ['options: an array', () => [SLAB, [12]], 'the options must be an object, got an array'],
  ['options: a function', () => [SLAB, () => 12], 'the options must be an object, got a function'],
  ['options: true', () => [SLAB, true], 'the options must be an object, got true'],
  ['options: an unknown field', () => [SLAB, { cellsize: 12 }], 'unknown option "cellsize" (known: cellSize, seed, sampler, alpha, beta, gamma, model, stepSize, step, anchors, refine)'],
  ['options: a getter that throws', () => [SLAB, { get cellSize() { return boom(); } }], 'cannot read option cellSize: boom'],
  ['options: a Proxy whose ownKeys throws', () => [SLAB, new Proxy({}, { ownKeys: boom })], 'cannot read the options: boom'],
  ['options: a revoked Proxy', () => [SLAB, revoked()], "cannot read the options: Cannot perform 'IsArray' on a proxy that has been revoked"],
  ['options: null means the defaults', () => [SLAB, null], { like: () => [SLAB] }],
  ['options: missing fields are the defaults', () => [SLAB, { seed: 0, anchors: undefined }], { like: () => [SLAB, {}] }],
  // The seed.
  ['seed negative', () => [SLAB, opts({ seed: -1 })], 'option seed must be an integer from 0 to 2^53, got -1'],
  ['seed fractional', () => [SLAB, opts({ seed: 1.5 })], 'option seed must be an integer from 0 to 2^53, got 1.5'],
  ['seed above 2^53', () => [SLAB, opts({ seed: 2 ** 60 })], 'option seed must be an integer from 0 to 2^53, got 1152921504606847000'],
  ['seed NaN', () => [SLAB, opts({ seed: NaN })], 'option seed must be an integer from 0 to 2^53, got NaN'],
  ['seed a string', () => [SLAB, opts({ seed: '7' })], 'option seed must be a number, got "7"'],
  // The material.
  ['alpha 0', () => [SLAB, opts({ alpha: 0 })], 'alpha must be a positive number, got 0'],
  ['beta negative', () => [SLAB, opts({ beta: -1 })], 'beta must be a positive number, got -1'],
  ['gamma NaN', () => [SLAB, opts({ gamma: NaN })], 'gamma must be a positive number, got NaN'],
  ['alpha ∞', () => [SLAB, opts({ alpha: Infinity })], 'alpha must be a positive number, got ∞'],
  ['alpha a string', () => [SLAB, opts({ alpha: '2' })], 'option alpha must be a number, got "2"'],
  ['gamma an object', () => [SLAB, opts({ gamma: {} })], 'option gamma must be a number, got an object'],
  // The sampler.
  ['sampler unknown', () => [SLAB, opts({ sampler: 'roberts' })], "option sampler must be 'bridson' or 'darts', got \"roberts\""],
  ['sampler a number', () => [SLAB, opts({ sampler: 0 })], "option sampler must be 'bridson' or 'darts', got 0"],
  ['sampler null', () => [SLAB, opts({ sampler: null })], "option sampler must be 'bridson' or 'darts', got null"],
  // The model.
  ['model unknown', () => [SLAB, opts({ model: 'A' })], "option model must be 'nodes' or 'breakpoints', got \"A\""],
  ['model a number', () => [SLAB, opts({ model: 1 })], "option model must be 'nodes' or 'breakpoints', got 1"],
  ['model null', () => [SLAB, opts({ model: null })], "option model must be 'nodes' or 'breakpoints', got null"],
  // The step size Δd (`step` is its deprecated name).
  ['stepSize 0', () => [SLAB, opts({ stepSize: 0 })], 'the step size Δd must be a positive number, got 0'],
  ['stepSize negative', () => [SLAB, opts({ stepSize: -4 })], 'the step size Δd must be a positive number, got -4'],
  ['stepSize NaN', () => [SLAB, opts({ stepSize: NaN })], 'the step size Δd must be a positive number, got NaN'],
  ['stepSize ∞', () => [SLAB, opts({ stepSize: Infinity })], 'the step size Δd must be a positive number, got ∞'],
  ['stepSize a string', () => [SLAB, opts({ stepSize: '4' })], 'option stepSize must be a number, got "4"'],
  ['step, the old name, 0', () => [SLAB, opts({ stepSize: undefined, step: 0 })], 'the step size Δd must be a positive number, got 0'],
  ['step, the old name, a string', () => [SLAB, opts({ stepSize: undefined, step: '4' })], 'option step must be a number, got "4"'],
  ['step, the old name, is stepSize', () => [SLAB, opts({ stepSize: undefined, step: 2.5 })], { like: () => [SLAB, opts({ stepSize: 2.5 })] }],
  ['stepSize and step both', () => [SLAB, opts({ step: 4 })], 'give option stepSize or its old name step, not both'],
  // The refinement.
  ['refine: factor 0', () => [SLAB, opts({ refine: { ...REFINE, factor: 0 } })], FACTOR('0')],
  ['refine: factor 1', () => [SLAB, opts({ refine: { ...REFINE, factor: 1 } })], FACTOR('1')],
  ['refine: factor NaN', () => [SLAB, opts({ refine: { ...REFINE, factor: NaN } })], FACTOR('NaN')],
  ['refine: minCellSize negative', () => [SLAB, opts({ refine: { ...REFINE, minCellSize: -1 } })], FLOOR('-1')],
  ['refine: minCellSize NaN', () => [SLAB, opts({ refine: { ...REFINE, minCellSize: NaN } })], FLOOR('NaN')],
  ['refine: maxDepth over the limit', () => [SLAB, opts({ refine: { ...REFINE, maxDepth: 9 } })], "the refinement's depth must be at most 8, got 9"],
  ['refine: maxDepth fractional', () => [SLAB, opts({ refine: { ...REFINE, maxDepth: 1.5 } })], "option refine's maxDepth must be a whole number from 0, got 1.5"],
  ['refine: a string maxDepth', () => [SLAB, opts({ refine: { ...REFINE, maxDepth: '3' } })], `option refine's maxDepth must be a number, got "3"`],
  ['refine: a missing field', () => [SLAB, opts({ refine: { factor: 0.4, maxDepth: 2 } })], "option refine's minCellSize must be a number, got undefined"],
  ['refine: an unknown field', () => [SLAB, opts({ refine: { ...REFINE, depth: 2 } })], 'unknown field "depth" of option refine (known: factor, minCellSize, maxDepth)'],
  ['refine: a number', () => [SLAB, opts({ refine: 0.4 })], 'option refine must be an object { factor, minCellSize, maxDepth } or null, got 0.4'],
  ['refine: a getter that throws', () => [SLAB, opts({ refine: { ...REFINE, get factor() { return boom(); } } })], "cannot read option refine's factor: boom"],
  ['refine: null is none', () => [SLAB, opts({ refine: null })], { like: () => [SLAB, opts({ refine: undefined })] }],
  // The anchors.
  ['anchors: outside the object', () => [SLAB, opts({ anchors: [[999, 999]] })], 'the anchor 0 point (999, 999) is outside the object'],
  ['anchors: a NaN coordinate', () => [SLAB, opts({ anchors: [[5, 5], [NaN, 5]] })], 'anchor 1 x is not a finite number'],
  ['anchors: a string', () => [SLAB, opts({ anchors: 'x' })], 'the anchors must be a Float64Array or an array of points [x, y] and polylines, got "x"'],
  ['anchors: a Float64Array of odd length', () => [SLAB, opts({ anchors: new Float64Array(3) })], 'the anchors must hold x,y pairs, but its Float64Array has an odd length 3'],
  ['anchors: a point of one number', () => [SLAB, opts({ anchors: [[5]] })], 'anchor 0 must be an [x, y] pair of numbers, got an array of 1'],
  ['anchors: a flat plain array', () => [SLAB, opts({ anchors: [5, 5] })], 'anchor 0 must be a point [x, y] or a polyline (an array of [x, y] points or a Float64Array), got 5'],
  ['anchors: a sparse array of length 2³¹', () => [SLAB, opts({ anchors: new Array(2 ** 31) })], 'the anchors must have at most 16777216 points, got 2147483648'],
  ['anchors: a string coordinate', () => [SLAB, opts({ anchors: [[5, '5']] })], 'anchor 0 y must be a number, got "5"'],
  ['anchors: just outside, the cell at the surface', () => [SLAB, opts({ anchors: [[-5, 50]] })], { like: () => [SLAB, opts({ anchors: [[0, 50]] })] }],
  ['anchors: a polyline along the foot', () => [SLAB, opts({ anchors: [[[0, 0], [200, 0]]] })], { like: () => [SLAB, opts({ anchors: [new Float64Array([0, 0, 200, 0])] })] }],
  ['anchors: a polyline of one point', () => [SLAB, opts({ anchors: [[[5, 5]]] })], 'anchor 0 must be a point or a polyline of at least 2 points, got 1 point'],
  ['anchors: an empty polyline', () => [SLAB, opts({ anchors: [[5, 5], []] })], 'anchor 1 must be a point or a polyline of at least 2 points, got 0 points'],
  ['anchors: a polyline with a NaN', () => [SLAB, opts({ anchors: [[[0, 0], [200, 0], [NaN, 5]]] })], 'anchor 0 point 2 x is not a finite number'],
  ['anchors: a polyline with a string', () => [SLAB, opts({ anchors: [[[0, 0], [200, 'x']]] })], 'anchor 0 point 1 y must be a number, got "x"'],
  ['anchors: a polyline with a bad point', () => [SLAB, opts({ anchors: [[[0, 0], 5]] })], 'anchor 0 point 1 must be an [x, y] pair of numbers, got 5'],
  ['anchors: a polyline Float64Array of odd length', () => [SLAB, opts({ anchors: [new Float64Array(3)] })], 'anchor 0 must hold x,y pairs, but its Float64Array has an odd length 3'],
  ['anchors: a polyline that misses the object', () => [SLAB, opts({ anchors: [[[0, -1], [200, -1]]] })], 'anchor 0 touches no cell of the object'],
  ['anchors: a polyline of length 2³¹', () => [SLAB, opts({ anchors: [new Array(2 ** 31)] })], 'anchor 0 must have at most 16777216 points, got 2147483648'],
];

const DIRECTION = 'the strike direction must be a non-zero, finite vector';
const REACH = (got) => `the reach must be a positive number (or none), got ${got}`;
const REACH_TYPE = (got) => `the reach must be a number, or undefined or null for none, got ${got}`;
const SEEK = (got) => `the seek time must be a finite number ≥ 0, got ${got}`;
const PROPAGATE = (got) => `the propagation distance must be a finite number ≥ 0, got ${got}`;
const STEP = (got) => `the step size Δd must be a positive number, got ${got}`;
const MOVED = [0, 10, 0, 0.5];
const PIXELS = (got) => `the picture must be 1 to 33554432 pixels, got ${got}`;
const AWAY = ' (a method taken off its object?)';
const ROWS = (n) => `transforms must be rows of 4 numbers (body, dx, dy, angle), but the array has ${n} numbers`;
const NOT_ROWS = (got) => `the transforms must be a Float64Array of rows (body, dx, dy, angle), got ${got}`;
const NO_BODY = (body) => `body ${body} does not exist: there is 1 body now (id 0)`;
const BODY_ID = (got) => `the body id must be an integer from 0 to 2^32 − 1, got ${got}`;
const MAX_VERTICES = (got) => `maxVertices must be an integer ≥ 3, got ${got}`;
const UV_RECT = (got) => `the UV rectangle must be finite with a positive width and height, got ${got}`;
const TRACE_TYPE = (got) => `the RGBA pixels must be a Uint8Array or a Uint8ClampedArray (4 bytes a pixel), got ${got}`;
const TEXTURE_SIZE = (got) => `the texture's image is ${got} pixels: each side must be 1 to 8192 pixels`;
const TEXTURE_RECT = (got) => `the texture rectangle must be finite with a positive width and height, got ${got}`;
const NOT_RECT = (got) => `the UV rectangle must be [minX, minY, maxX, maxY], got ${got}`;

/** Calls on the object of object(): [name, (f, Fracture) => call, expect]. */
export const CALLS = [
  // strike: the point.
  ['strike at a NaN x', (f) => f.strike(NaN, 50, 0, -1), 'strike x is not a finite number'],
  ['strike at an ∞ y', (f) => f.strike(100, Infinity, 0, -1), 'strike y is not a finite number'],
  ['strike at a −∞ x', (f) => f.strike(-Infinity, 50, 0, -1), 'strike x is not a finite number'],
  ['strike outside the object', (f) => f.strike(-7, 50, 0, -1), 'the strike point (-7, 50) is outside the object'],
  ['strike just outside lands on the surface', (f) => f.strike(-1, 50, 1, 0), { like: (f) => f.strike(0, 50, 1, 0) }],
  ['strike far outside the object', (f) => f.strike(1e9, -1e9, 0, -1), 'the strike point (1000000000, -1000000000) is outside the object'],
  // strike: the direction.
  ['strike with a zero direction', (f) => f.strike(100, 50, 0, 0), DIRECTION],
  ['strike with a NaN dx', (f) => f.strike(100, 50, NaN, -1), DIRECTION],
  ['strike with an ∞ dy', (f) => f.strike(100, 50, 0, Infinity), DIRECTION],
  ['strike with a huge direction is normalised', (f) => f.strike(100, 50, 1e300, 1e300), { like: (f) => f.strike(100, 50, 1, 1) }],
  // strike: the reach.
  ['strike with a NaN reach', (f) => f.strike(100, 50, 0, -1, NaN), REACH('NaN')],
  ['strike with a zero reach', (f) => f.strike(100, 50, 0, -1, 0), REACH('0')],
  ['strike with a negative reach', (f) => f.strike(100, 50, 0, -1, -10), REACH('-10')],
  ['strike with reach null is unlimited', (f) => f.strike(100, 50, 0, -1, null), { like: (f) => f.strike(100, 50, 0, -1) }],
  ['strike with reach ∞ is unlimited', (f) => f.strike(100, 50, 0, -1, Infinity), { like: (f) => f.strike(100, 50, 0, -1, undefined) }],
  // strike: argument types JS would convert silently.
  ['strike with no arguments', (f) => f.strike(), 'strike x must be a number, got undefined'],
  ['strike at a string x', (f) => f.strike('100', 50, 0, -1), 'strike x must be a number, got "100"'],
  ['strike at a null y (JS: 0)', (f) => f.strike(100, null, 0, -1), 'strike y must be a number, got null'],
  ['strike with dx missing', (f) => f.strike(100, 50), 'strike dx must be a number, got undefined'],
  ['strike with an object dy', (f) => f.strike(100, 50, 0, {}), 'strike dy must be a number, got an object'],
  ['strike at a bigint x', (f) => f.strike(100n, 50, 0, -1), 'strike x must be a number, got a bigint'],
  ['strike at a boolean x (JS: 1)', (f) => f.strike(true, 50, 0, -1), 'strike x must be a number, got true'],
  ['strike at a Symbol x', (f) => f.strike(Symbol('x'), 50, 0, -1), 'strike x must be a number, got a symbol'],
  ['strike at a revoked Proxy x', (f) => f.strike(revoked(), 50, 0, -1), 'strike x must be a number, got an object'],
  ['strike with a string reach', (f) => f.strike(100, 50, 0, -1, '10'), REACH_TYPE('"10"')],
  ['strike with an array reach', (f) => f.strike(100, 50, 0, -1, [10]), REACH_TYPE('an array')],
  // strikeMoved: a transform row, then strike's arguments (the object has one body, 0).
  ['strikeMoved on a body that does not exist', (f) => f.strikeMoved([1, 0, 0, 0], 50, 50, 0, -1), 'body 1 does not exist: there is 1 body now (id 0)'],
  ['strikeMoved on body −1', (f) => f.strikeMoved([-1, 0, 0, 0], 50, 50, 0, -1), "the transform's body must be a body id (a whole number from 0), got -1"],
  ['strikeMoved on body 0.5', (f) => f.strikeMoved(new Float64Array([0.5, 0, 0, 0]), 50, 50, 0, -1), "the transform's body must be a body id (a whole number from 0), got 0.5"],
  ['strikeMoved with a NaN dx', (f) => f.strikeMoved([0, NaN, 0, 0], 50, 50, 0, -1), 'transform dx is not a finite number'],
  ['strikeMoved with an ∞ angle', (f) => f.strikeMoved(new Float64Array([0, 0, 0, Infinity]), 50, 50, 0, -1), 'transform angle is not a finite number'],
  ['strikeMoved with a transform of 3 numbers', (f) => f.strikeMoved([0, 0, 0], 50, 50, 0, -1), 'the transform must be 4 numbers (body, dx, dy, angle), got an array of 3'],
  ['strikeMoved with a Float64Array of 8', (f) => f.strikeMoved(new Float64Array(8), 50, 50, 0, -1), 'the transform must be 4 numbers (body, dx, dy, angle), got a Float64Array of 8'],
  ['strikeMoved with a string in the transform', (f) => f.strikeMoved([0, '1', 0, 0], 50, 50, 0, -1), "the transform's dx must be a number, got \"1\""],
  ['strikeMoved with no transform', (f) => f.strikeMoved(), 'the transform must be a Float64Array or an array of 4 numbers (body, dx, dy, angle), got undefined'],
  ['strikeMoved with a transform Proxy that throws', (f) => f.strikeMoved(new Proxy([0, 0, 0, 0], { get: boom }), 50, 50, 0, -1), 'cannot read the transform: boom'],
  ['strikeMoved off the moved body', (f) => f.strikeMoved(MOVED, 250, 50, 0, -1), 'the strike point (250, 50) is not on body 0 where its transform puts it'],
  ['strikeMoved at a string x', (f) => f.strikeMoved(MOVED, '50', 50, 0, -1), 'strike x must be a number, got "50"'],
  ['strikeMoved with a zero direction', (f) => f.strikeMoved(MOVED, 50, 50, 0, 0), DIRECTION],
  ['strikeMoved with a negative reach', (f) => f.strikeMoved(MOVED, 50, 50, 0, -1, -10), REACH('-10')],
  ['strikeMoved unmoved is strike', (f) => f.strikeMoved([0, 0, 0, 0], 100, 50, 0, -1), { like: (f) => f.strike(100, 50, 0, -1) }],
  // cellAt, bodyAt, body: numbers only.
  ['cellAt a string x', (f) => f.cellAt('5', 5), 'x must be a number, got "5"'],
  ['bodyAt a null y', (f) => f.bodyAt(5, null), 'y must be a number, got null'],
  ['body of a string id', (f) => f.body('0'), 'the body id must be a number, got "0"'],
  ['body of id −1', (f) => f.body(-1), 'the body id must be a whole number from 0, got -1'],
  ['body of id 0.5', (f) => f.body(0.5), 'the body id must be a whole number from 0, got 0.5'],
  // seek.
  ['seek to a negative time', (f) => f.seek(-1), SEEK('-1')],
  ['seek to NaN', (f) => f.seek(NaN), SEEK('NaN')],
  ['seek to ∞', (f) => f.seek(Infinity), SEEK('∞')],
  ['seek to −0 is time 0', (f) => f.seek(-0), { like: (f) => f.seek(0) }],
  ['seek with no argument', (f) => f.seek(), 'the seek time must be a number, got undefined'],
  ['seek to null (JS: 0)', (f) => f.seek(null), 'the seek time must be a number, got null'],
  ['seek to a string', (f) => f.seek('30'), 'the seek time must be a number, got "30"'],
  // propagate.
  ['propagate a negative distance', (f) => f.propagate(-3), PROPAGATE('-3')],
  ['propagate NaN', (f) => f.propagate(NaN), PROPAGATE('NaN')],
  ['propagate ∞', (f) => f.propagate(Infinity), PROPAGATE('∞')],
  ['propagate with no argument', (f) => f.propagate(), 'the propagation distance must be a number, got undefined'],
  ['propagate a string', (f) => f.propagate('5'), 'the propagation distance must be a number, got "5"'],
  ['propagate a bigint', (f) => f.propagate(5n), 'the propagation distance must be a number, got a bigint'],
  // stepSize.
  ['stepSize = 0', (f) => { f.stepSize = 0; }, STEP('0')],
  ['stepSize = −0.5', (f) => { f.stepSize = -0.5; }, STEP('-0.5')],
  ['stepSize = NaN', (f) => { f.stepSize = NaN; }, STEP('NaN')],
  ['stepSize = ∞', (f) => { f.stepSize = Infinity; }, STEP('∞')],
  ['stepSize = a string', (f) => { f.stepSize = '2'; }, 'the step size Δd must be a number, got "2"'],
  ['stepSize = null', (f) => { f.stepSize = null; }, 'the step size Δd must be a number, got null'],
  ['stepSize = undefined', (f) => { f.stepSize = undefined; }, 'the step size Δd must be a number, got undefined'],
  // setMaterial.
  ['setMaterial α = 0', (f) => f.setMaterial(0, 1, 1), 'alpha must be a positive number, got 0'],
  ['setMaterial β = NaN', (f) => f.setMaterial(1, NaN, 1), 'beta must be a positive number, got NaN'],
  ['setMaterial γ = −∞', (f) => f.setMaterial(1, 1, -Infinity), 'gamma must be a positive number, got -∞'],
  ['setMaterial γ negative', (f) => f.setMaterial(1, 1, -1), 'gamma must be a positive number, got -1'],
  ['setMaterial with no arguments', (f) => f.setMaterial(), 'alpha must be a number, got undefined'],
  ['setMaterial with a string β', (f) => f.setMaterial(1, '1', 1), 'beta must be a number, got "1"'],
  ['setMaterial with a null γ', (f) => f.setMaterial(1, 1, null), 'gamma must be a number, got null'],
  // render (sizes are u32: JS converts them with ToUint32 before Rust sees them).
  ['render 0 × h', (f) => f.render(0, 10), PIXELS('0×10')],
  ['render w × 0', (f) => f.render(10, 0), PIXELS('10×0')],
  ['render too large', (f) => f.render(65536, 65536), PIXELS('65536×65536')],
  ['render a negative width (JS: 2³² − 1)', (f) => f.render(-1, 10), PIXELS('4294967295×10')],
  ['render a string width (JS: 0)', (f) => f.render('wide', 10), PIXELS('0×10')],
  // render's transforms: rows of body, dx, dy, angle (the object has one body, 0).
  ['render transforms of 3 numbers', (f) => f.render(40, 20, new Float64Array([0, 1, 2])), ROWS(3)],
  ['render transforms of 9 numbers', (f) => f.render(40, 20, new Float64Array([0, 0, 0, 0, 0, 1, 2, 3, 4])), ROWS(9)],
  ['render transforms: an unknown body', (f) => f.render(40, 20, new Float64Array([1, 0, 0, 0])), 'transform 0: body must be a body id from 0 to 0, got 1'],
  ['render transforms: body −1', (f) => f.render(40, 20, new Float64Array([-1, 0, 0, 0])), 'transform 0: body must be a body id from 0 to 0, got -1'],
  ['render transforms: body 0.5', (f) => f.render(40, 20, new Float64Array([0.5, 0, 0, 0])), 'transform 0: body must be a body id from 0 to 0, got 0.5'],
  ['render transforms: body NaN', (f) => f.render(40, 20, new Float64Array([NaN, 0, 0, 0])), 'transform 0: body must be a body id from 0 to 0, got NaN'],
  ['render transforms: dx NaN', (f) => f.render(40, 20, new Float64Array([0, NaN, 0, 0])), 'transform 0 (body 0): dx must be a finite number, got NaN'],
  ['render transforms: dy −∞', (f) => f.render(40, 20, new Float64Array([0, 0, -Infinity, 0])), 'transform 0 (body 0): dy must be a finite number, got -∞'],
  ['render transforms: angle ∞ in the second row', (f) => f.render(40, 20, new Float64Array([0, 0, 0, 0, 0, 0, 0, Infinity])), 'transform 1 (body 0): angle must be a finite number, got ∞'],
  ['render transforms: a bad row in transformBuffer', (f) => { f.transformBuffer(1)[0] = 3; return f.render(40, 20, f.transformBuffer(1)); }, 'transform 0: body must be a body id from 0 to 0, got 3'],
  ['render transforms: a plain array', (f) => f.render(40, 20, [0, 0, 0, 0]), NOT_ROWS('an array')],
  ['render transforms: an Int32Array', (f) => f.render(40, 20, new Int32Array(4)), NOT_ROWS('a typed array')],
  ['render transforms: a string', (f) => f.render(40, 20, 'rows'), NOT_ROWS('"rows"')],
  ['render transforms: a Proxy whose traps throw', (f) => f.render(40, 20, new Proxy(new Float64Array(4), { get: boom })), 'cannot read the transforms: boom'],
  ['render transforms: null draws nothing moved', (f) => f.render(40, 20, null), { like: (g) => g.render(40, 20) }],
  ['render transforms: an empty Float64Array draws nothing moved', (f) => f.render(40, 20, new Float64Array(0)), { like: (g) => g.render(40, 20) }],
  // setTexture(rgba, width, height, rect?): the image as ImageData gives it, or null.
  ['setTexture with a length that is not 4 × w × h', (f) => f.setTexture(new Uint8Array(12), 2, 2), 'the RGBA buffer has 12 bytes, a 2×2 image needs 4 × 2 × 2 = 16'],
  ['setTexture of 0 × 0 pixels', (f) => f.setTexture(new Uint8Array(0), 0, 0), TEXTURE_SIZE('0×0')],
  ['setTexture wider than 8192 pixels', (f) => f.setTexture(new Uint8Array(4 * 8193), 8193, 1), TEXTURE_SIZE('8193×1')],
  ['setTexture with bytes in a plain array', (f) => f.setTexture([0, 0, 0, 255], 1, 1), TRACE_TYPE('an array')],
  ['setTexture with bytes in a Float32Array', (f) => f.setTexture(new Float32Array(4), 1, 1), TRACE_TYPE('a typed array')],
  ['setTexture with no arguments', (f) => f.setTexture(), TRACE_TYPE('undefined')],
  ['setTexture with a Proxy of a Uint8Array', (f) => f.setTexture(new Proxy(new Uint8Array(4), {}), 1, 1), 'cannot read the RGBA pixels: this is not a typed array.'],
  ['setTexture with no sizes', (f) => f.setTexture(new Uint8Array(4)), 'the width must be a number, got undefined'],
  ['setTexture with a width of 1.5', (f) => f.setTexture(new Uint8Array(4), 1.5, 1), 'the width must be a whole number of pixels from 0 to 4294967295, got 1.5'],
  ['setTexture with a string height', (f) => f.setTexture(new Uint8Array(4), 1, '1'), 'the height must be a number, got "1"'],
  ['setTexture with an empty rectangle', (f) => f.setTexture(new Uint8Array(4), 1, 1, [0, 0, 0, 10]), TEXTURE_RECT('(0, 0) to (0, 10)')],
  ['setTexture with an upside-down rectangle', (f) => f.setTexture(new Uint8Array(4), 1, 1, [0, 5, 10, 1]), TEXTURE_RECT('(0, 5) to (10, 1)')],
  ['setTexture with a NaN in the rectangle', (f) => f.setTexture(new Uint8Array(4), 1, 1, new Float64Array([0, NaN, 10, 10])), TEXTURE_RECT('(0, NaN) to (10, 10)')],
  ['setTexture with a rectangle of 3 numbers', (f) => f.setTexture(new Uint8Array(4), 1, 1, [0, 0, 10]), 'the texture rectangle must be [minX, minY, maxX, maxY], got an array of 3'],
  ['setTexture with a string rectangle', (f) => f.setTexture(new Uint8Array(4), 1, 1, 'all'), 'the texture rectangle must be [minX, minY, maxX, maxY], got "all"'],
  ['setTexture with a rectangle whose getter throws', (f) => f.setTexture(new Uint8Array(4), 1, 1, Object.defineProperty([0, 0, 1, 1], 2, { get: boom })), "cannot read the texture rectangle's maxX: boom"],
  ['setTexture(null) goes back to the flat colours', (f) => { f.setTexture(new Uint8Array(4), 1, 1); f.setTexture(null); }, { like: () => {} }],
  ['setTexture with a null rectangle is the bounds', (f) => f.setTexture(new Uint8Array(4), 1, 1, null), { like: (g) => g.setTexture(new Uint8Array(4), 1, 1) }],
  ['transformBuffer of 2³¹ rows', (f) => f.transformBuffer(2 ** 31), 'a transform buffer holds at most 2000000 rows, asked for 2147483648'],
  ['transformBuffer of −1 rows (JS: 2³² − 1)', (f) => f.transformBuffer(-1), 'a transform buffer holds at most 2000000 rows, asked for 4294967295'],
  // Body geometry: the body id.
  ['bodyOutline of a body that does not exist', (f) => f.bodyOutline(1), NO_BODY(1)],
  ['bodyOutline of body −1', (f) => f.bodyOutline(-1), BODY_ID('-1')],
  ['bodyOutline of body 0.5', (f) => f.bodyOutline(0.5), BODY_ID('0.5')],
  ['bodyOutline of body NaN', (f) => f.bodyOutline(NaN), BODY_ID('NaN')],
  ['bodyOutline of body 2³²', (f) => f.bodyOutline(2 ** 32), BODY_ID('4294967296')],
  ['bodyOutline with no body', (f) => f.bodyOutline(), 'the body id must be a number, got undefined'],
  ['massProperties of a body that does not exist', (f) => f.massProperties(2 ** 32 - 1), NO_BODY(4294967295)],
  ['massProperties of a string body', (f) => f.massProperties('0'), 'the body id must be a number, got "0"'],
  ['massProperties of body null (JS: 0)', (f) => f.massProperties(null), 'the body id must be a number, got null'],
  // Body geometry: convex parts.
  ['convexParts of a body that does not exist', (f) => f.convexParts(3, 8, 'centroid'), NO_BODY(3)],
  ['convexParts with maxVertices 2', (f) => f.convexParts(0, 2), MAX_VERTICES('2')],
  ['convexParts with maxVertices 0', (f) => f.convexParts(0, 0), MAX_VERTICES('0')],
  ['convexParts with maxVertices 3.5', (f) => f.convexParts(0, 3.5), MAX_VERTICES('3.5')],
  ['convexParts with maxVertices NaN', (f) => f.convexParts(0, NaN), MAX_VERTICES('NaN')],
  ['convexParts with maxVertices ∞', (f) => f.convexParts(0, Infinity), MAX_VERTICES('∞')],
  ['convexParts with a string maxVertices', (f) => f.convexParts(0, '8'), 'maxVertices must be a number, got "8"'],
  ['convexParts: maxVertices is checked before the body', (f) => f.convexParts(9, 1), MAX_VERTICES('1')],
  ['convexParts with an unknown frame', (f) => f.convexParts(0, 8, 'local'), `the frame must be 'world' or 'centroid', got "local"`],
  ['convexParts with a frame that is a number', (f) => f.convexParts(0, 8, 1), `the frame must be 'world' or 'centroid', got 1`],
  // Body geometry: many bodies at once.
  ['bodiesGeometry of a body that does not exist', (f) => f.bodiesGeometry([0, 1]), NO_BODY(1)],
  ['bodiesGeometry of a Uint32Array with a body that does not exist', (f) => f.bodiesGeometry(new Uint32Array([5])), NO_BODY(5)],
  ['bodiesGeometry of body −1', (f) => f.bodiesGeometry([-1]), BODY_ID('-1')],
  ['bodiesGeometry of a string body', (f) => f.bodiesGeometry(['0']), 'the body id must be a number, got "0"'],
  ['bodiesGeometry of a string', (f) => f.bodiesGeometry('all'), 'the bodies must be a Uint32Array or an array of body ids, got "all"'],
  ['bodiesGeometry of an Int32Array', (f) => f.bodiesGeometry(new Int32Array(1)), 'the bodies must be a Uint32Array or an array of body ids, got a typed array'],
  ['bodiesGeometry of a list whose getter throws', (f) => f.bodiesGeometry(Object.defineProperty([0, 0], 1, { get: boom })), 'cannot read body 1 of the list: boom'],
  ['bodiesGeometry of a revoked Proxy', (f) => f.bodiesGeometry(revoked()), "cannot read the bodies: Cannot perform 'IsArray' on a proxy that has been revoked"],
  ['bodiesGeometry of a list of length 2³¹', (f) => f.bodiesGeometry(new Array(2 ** 31)), 'the bodies must be at most 16777216 ids, got 2147483648'],
  ['bodiesGeometry with maxVertices 2', (f) => f.bodiesGeometry(null, 2), MAX_VERTICES('2')],
  ['bodiesGeometry: maxVertices is checked before the bodies exist', (f) => f.bodiesGeometry([9], 1), MAX_VERTICES('1')],
  ['bodiesGeometry with an unknown frame', (f) => f.bodiesGeometry(undefined, 8, 'local'), `the frame must be 'world' or 'centroid', got "local"`],
  // Body geometry: meshes.
  ['mesh of a body that does not exist', (f) => f.mesh(1), NO_BODY(1)],
  ['mesh of body −1', (f) => f.mesh(-1), BODY_ID('-1')],
  ['mesh of a string body', (f) => f.mesh('all'), 'the body id must be a number, got "all"'],
  ['mesh with an empty UV rectangle', (f) => f.mesh(0, [0, 0, 0, 10]), UV_RECT('(0, 0) to (0, 10)')],
  ['mesh with an upside-down UV rectangle', (f) => f.mesh(undefined, [0, 5, 10, 1]), UV_RECT('(0, 5) to (10, 1)')],
  ['mesh with a NaN in the UV rectangle', (f) => f.mesh(0, [0, NaN, 10, 10]), UV_RECT('(0, NaN) to (10, 10)')],
  ['mesh with an ∞ UV rectangle', (f) => f.mesh(0, new Float64Array([-Infinity, 0, 10, 10])), UV_RECT('(-∞, 0) to (10, 10)')],
  ['mesh with a UV rectangle of 3 numbers', (f) => f.mesh(0, [0, 0, 10]), NOT_RECT('an array of 3')],
  ['mesh with a Float64Array UV rectangle of 5', (f) => f.mesh(0, new Float64Array(5)), NOT_RECT('a Float64Array of 5')],
  ['mesh with a string UV rectangle', (f) => f.mesh(0, 'all'), NOT_RECT('"all"')],
  ['mesh with an object UV rectangle', (f) => f.mesh(0, { minX: 0, minY: 0, maxX: 1, maxY: 1 }), NOT_RECT('an object')],
  ['mesh with a string in the UV rectangle', (f) => f.mesh(0, [0, 0, '10', 10]), `the UV rectangle's maxX must be a number, got "10"`],
  ['mesh with a UV rectangle whose getter throws', (f) => f.mesh(0, Object.defineProperty([0, 0, 1, 1], 1, { get: boom })), `cannot read the UV rectangle's minY: boom`],
  ['mesh with a revoked Proxy UV rectangle', (f) => f.mesh(0, revoked()), "cannot read the UV rectangle: Cannot perform 'IsArray' on a proxy that has been revoked"],
  // refine, refineStruck, refineDebris: the object is left as it was.
  ['refine a body that does not exist', (f) => f.refine(1), NO_BODY(1)],
  ['refine body −1', (f) => f.refine(-1), BODY_ID('-1')],
  ['refine a string body', (f) => f.refine('0'), 'the body id must be a number, got "0"'],
  ['refine leaves the object as it was', (f) => f.refine(0).free(), { like: () => {} }],
  ['refineStruck with a zero direction', (f) => f.refineStruck(0, 50, 50, 0, 0), 'the strike direction must be a non-zero, finite vector'],
  ['refineStruck at a string x', (f) => f.refineStruck(0, '50', 50, 0, -1), 'strike x must be a number, got "50"'],
  ['refineStruck with a negative reach', (f) => f.refineStruck(0, 50, 50, 0, -1, -10), REACH('-10')],
  ['refineStruck of a body that does not exist', (f) => f.refineStruck(4, 50, 50, 0, -1), NO_BODY(4)],
  ['refineDebris of a strike that does not exist', (f) => f.refineDebris(0, 7), 'strike 7 does not exist: there are 2 strikes (ids 0 to 1)'],
  ['refineDebris of strike 0.5', (f) => f.refineDebris(0, 0.5), 'the strike id must be an integer from 0 to 2^32 − 1, got 0.5'],
  ['refineDebris of the main body is undefined', (f) => { if (f.refineDebris(0, 0) !== undefined) throw new Error('refined the main body'); }, { like: () => {} }],
  // Members used without their object.
  ['a method taken off its object', (f) => { const { step } = f; step(); }, `kiretsu: Fracture.step() called on undefined${AWAY}`],
  ['a method called on another object', (f, Fracture) => Fracture.prototype.seek.call({}, 1), `kiretsu: Fracture.seek() called on something that is not a Fracture${AWAY}`],
  ['a getter read on another object', (f, Fracture) => Reflect.get(Fracture.prototype, 'time', {}), `kiretsu: Fracture.time read on something that is not a Fracture${AWAY}`],
];

/** A `w × h` RGBA image whose pixels inside `solid(x, y)` (from the top-left) are opaque. */
function image(w, h, solid, Bytes = Uint8ClampedArray) {
  const rgba = new Bytes(4 * w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) rgba[4 * (y * w + x) + 3] = solid(x, y) ? 255 : 0;
  }
  return rgba;
}
const RING = (x, y) => Math.hypot(x - 16, y - 12) < 10 && Math.hypot(x - 16, y - 12) > 4;

/**
 * `outlineFromAlpha(rgba, width, height, threshold, tolerance)`, and `islandsFromAlpha` with
 * the same arguments: [name, () => arguments, expect] (`like` compares the rings traced).
 */
export const TRACE = [
  ['trace: a Uint8Array traces like a Uint8ClampedArray', () => [image(32, 24, RING, Uint8Array), 32, 24], { like: () => [image(32, 24, RING), 32, 24] }],
  ['trace: the defaults are threshold 128 and tolerance 1', () => [image(32, 24, RING), 32, 24], { like: () => [image(32, 24, RING), 32, 24, 128, 1] }],
  ['trace: bytes in a plain array', () => [[0, 0, 0, 255], 1, 1], TRACE_TYPE('an array')],
  ['trace: bytes in a Float32Array', () => [new Float32Array(4), 1, 1], TRACE_TYPE('a typed array')],
  ['trace: no bytes', () => [], TRACE_TYPE('undefined')],
  ['trace: a Proxy of a Uint8Array', () => [new Proxy(image(2, 2, () => true), {}), 2, 2], 'cannot read the RGBA pixels: this is not a typed array.'],
  ['trace: a length that is not 4 × w × h', () => [new Uint8Array(12), 2, 2], 'the RGBA buffer has 12 bytes, a 2×2 image needs 4 × 2 × 2 = 16'],
  ['trace: a width of 1.5', () => [new Uint8Array(12), 1.5, 2], 'the width must be a whole number of pixels from 0 to 4294967295, got 1.5'],
  ['trace: a negative height', () => [new Uint8Array(12), 3, -1], 'the height must be a whole number of pixels from 0 to 4294967295, got -1'],
  ['trace: a string width', () => [new Uint8Array(16), '2', 2], 'the width must be a number, got "2"'],
  ['trace: a missing height', () => [new Uint8Array(16), 2], 'the height must be a number, got undefined'],
  ['trace: an image of no pixel', () => [new Uint8Array(0), 0, 0], 'the image is 0×0 pixels: it has no pixel'],
  ['trace: an image over 4096 × 4096', () => [new Uint8Array(4), 4097, 4096], 'the image is 4097×4096 = 16781312 pixels, more than the limit of 16777216'],
  ['trace: threshold 256', () => [image(32, 24, RING), 32, 24, 256], 'the alpha threshold must be a whole number from 0 to 255, got 256'],
  ['trace: threshold 0.5', () => [image(32, 24, RING), 32, 24, 0.5], 'the alpha threshold must be a whole number from 0 to 255, got 0.5'],
  ['trace: threshold a string', () => [image(32, 24, RING), 32, 24, '128'], 'the alpha threshold must be a number, got "128"'],
  ['trace: tolerance NaN', () => [image(32, 24, RING), 32, 24, 128, NaN], 'the tolerance must be a number of pixels ≥ 0, got NaN'],
  ['trace: tolerance negative', () => [image(32, 24, RING), 32, 24, 128, -1], 'the tolerance must be a number of pixels ≥ 0, got -1'],
  ['trace: threshold and tolerance null are the defaults', () => [image(32, 24, RING), 32, 24, null, null], { like: () => [image(32, 24, RING), 32, 24] }],
  ['trace: no opaque pixel', () => [image(32, 24, () => false), 32, 24], 'no pixel of the image has alpha ≥ 128: there is nothing to trace'],
  ['trace: only specks', () => [image(32, 24, (x, y) => x % 8 === 0 && y % 8 === 0), 32, 24], 'the pixels with alpha ≥ 128 form only specks of under 4 pixels², which tracing drops: there is nothing to trace'],
];

/** The object every call is tried on: two strikes, the second at t = 40, the view sought
 * back to t = 20 — so a refused call that wrongly branched history or moved time shows. */
export function object(Fracture) {
  const f = new Fracture(SLAB, OPTIONS);
  f.strike(100, 99, 0, -1);
  for (let i = 0; i < 10; i++) f.step();
  f.strike(30, 10, 1, 0.3, 60);
  f.propagate(25);
  f.seek(20);
  return f;
}

/** What a caller does next with an object: strike, step, seek; returns its stateJson(). */
export function useIt(f) {
  f.strike(150, 50, -1, 0);
  for (let i = 0; i < 8; i++) f.step();
  f.seek(f.time + 30);
  return f.stateJson();
}

/** What `fn` threw, or a description of why it is not a plain `Error`. */
function thrown(fn) {
  try {
    fn();
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError) return { fail: `a wasm trap (a panic?): ${e}` };
    if (!(e instanceof Error) || e.constructor !== Error) return { fail: `threw ${e?.constructor?.name}: ${e}` };
    return { message: e.message };
  }
  return { fail: 'returned instead of throwing' };
}

/** Why `result` (of thrown) is not the expected message, or null. */
const mismatch = (result, expect) =>
  result.fail ?? (result.message === expect ? null : `threw ${JSON.stringify(result.message)}, expected ${JSON.stringify(expect)}`);

/** Checks one BUILD case; null if it holds, else what went wrong. */
export function checkBuild({ Fracture }, [, args, expect]) {
  if (typeof expect === 'object') {
    const a = new Fracture(...args()), b = new Fracture(...expect.like());
    const same = useIt(a) === useIt(b);
    a.free();
    b.free();
    return same ? null : 'differs from the equivalent build';
  }
  const failure = mismatch(thrown(() => new Fracture(...args()).free()), expect);
  if (failure) return failure;
  // Nothing is half-built, and the module still builds.
  const f = new Fracture(SLAB, OPTIONS);
  const ok = f.cellCount > 50;
  f.free();
  return ok ? null : 'a later build failed';
}

/** Checks one TRACE case on both tracers; null if it holds, else what went wrong. */
export function checkTrace(kiretsu, [, args, expect]) {
  for (const name of ['outlineFromAlpha', 'islandsFromAlpha']) {
    const trace = kiretsu[name];
    if (typeof expect === 'object') {
      const same = JSON.stringify(trace(...args()), rings) === JSON.stringify(trace(...expect.like()), rings);
      if (!same) return `${name}: differs from the equivalent trace`;
      continue;
    }
    const failure = mismatch(thrown(() => trace(...args())), expect);
    if (failure) return `${name}: ${failure}`;
  }
  // What it traces builds an object, holes and all.
  const traced = kiretsu.outlineFromAlpha(image(32, 24, RING), 32, 24);
  const f = new kiretsu.Fracture(traced, { cellSize: 3 });
  const ok = traced.length === 2 && f.cellCount > 10;
  f.free();
  return ok ? null : 'a later trace failed';
}

/** JSON of rings: typed arrays as plain arrays. */
const rings = (key, value) => (ArrayBuffer.isView(value) ? [...value] : value);

/** Checks one CALLS case against `twin` (useIt of an untouched object); null if it holds. */
export function checkCall({ Fracture }, [, call, expect], twin) {
  const f = object(Fracture);
  try {
    const before = f.stateJson(), step = f.stepSize;
    if (typeof expect === 'object') {
      const g = object(Fracture);
      try {
        call(f, Fracture);
        expect.like(g, Fracture);
        return f.stateJson() === g.stateJson() && useIt(f) === useIt(g) ? null : 'differs from the equivalent call';
      } finally {
        g.free();
      }
    }
    const failure = mismatch(thrown(() => call(f, Fracture)), expect);
    if (failure) return failure;
    if (f.stateJson() !== before) return 'the refused call changed stateJson()';
    if (f.stepSize !== step) return 'the refused call changed stepSize';
    return useIt(f) === twin ? null : 'afterwards it behaves differently from a twin that never saw the call';
  } finally {
    f.free();
  }
}

/** Every member of `cls.prototype` (methods, getters, setters) as [key, kind] pairs. */
export function members(cls) {
  const out = [];
  for (const key of Reflect.ownKeys(cls.prototype)) {
    if (key === 'constructor' || key === '__destroy_into_raw') continue;
    const d = Object.getOwnPropertyDescriptor(cls.prototype, key);
    if (typeof d.value === 'function') out.push([key, 'method']);
    if (d.get) out.push([key, 'get']);
    if (d.set) out.push([key, 'set']);
  }
  return out;
}

/**
 * Uses every member of a freed Fracture; returns the failures (empty when every member
 * throws `Error("kiretsu: Fracture.<member> … after free()")` and free()/dispose are
 * harmless), and the number of members tried.
 */
export function checkFreed({ Fracture }) {
  const failures = [];
  const f = object(Fracture), other = object(Fracture), untouched = object(Fracture);
  const twin = useIt(untouched);
  untouched.free();
  f.free();
  const list = members(Fracture);
  for (const [key, kind] of list) {
    const label = typeof key === 'symbol' ? `[${key.description}]` : key;
    if (key === 'free' || key === Symbol.dispose) {
      const r = thrown(() => f[key]());
      if (r.fail !== 'returned instead of throwing') failures.push(`${label}() after free(): ${r.message ?? r.fail}`);
      continue;
    }
    const [use, text] = {
      method: [() => f[key](1, 1, 0, -1), `${label}() called`],
      get: [() => f[key], `${label} read`],
      set: [() => { f[key] = 1; }, `${label} set`],
    }[kind];
    const failure = mismatch(thrown(use), `kiretsu: Fracture.${text} after free()`);
    if (failure) failures.push(`${label} (${kind}): ${failure}`);
  }
  // free() twice, dispose after free, free after dispose: all harmless.
  const g = object(Fracture);
  g[Symbol.dispose]();
  for (const fn of [() => g.free(), () => g[Symbol.dispose](), () => f.free()]) {
    const r = thrown(fn);
    if (r.fail !== 'returned instead of throwing') failures.push(`freeing twice threw ${r.message ?? r.fail}`);
  }
  // Another object is untouched by all of it.
  if (useIt(other) !== twin) failures.push('another object changed');
  other.free();
  return { failures, tried: list.map(([key, kind]) => `${String(key.description ?? key)}:${kind}`) };
}

/**
 * Leaks: at least `atLeast` refused calls, in rounds, of every kind that reads a caller's value (Proxies,
 * throwing getters, wrong types). A JS exception unwinding through wasm would leak an
 * externref slot and shadow-stack space per call until the module traps; returns the
 * growth of wasm memory over the rounds after the first (0 when nothing leaks) and
 * whether the module still gives the same state as before.
 */
export function barrage({ Fracture, outlineFromAlpha }, memory, atLeast) {
  const leaky = [...BUILD.filter(([, , e]) => typeof e === 'string').map(([, args]) => () => new Fracture(...args())),
    ...CALLS.filter(([, , e]) => typeof e === 'string').map(([, call]) => call),
    ...TRACE.filter(([, , e]) => typeof e === 'string').map(([, args]) => () => outlineFromAlpha(...args()))];
  const f = object(Fracture), untouched = object(Fracture);
  const twin = useIt(untouched);
  untouched.free();
  const rounds = Math.ceil(atLeast / leaky.length);
  let size = 0, refused = 0;
  for (let r = 0; r < rounds; r++) {
    if (r === 1) size = memory.buffer.byteLength;
    for (const call of leaky) {
      try { call(f, Fracture); } catch { refused++; }
    }
  }
  const grown = memory.buffer.byteLength - size;
  const same = useIt(f) === twin;
  f.free();
  return { grown, same, refused, calls: rounds * leaky.length };
}
