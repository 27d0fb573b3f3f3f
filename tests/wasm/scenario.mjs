// Runs a scenario file (the CLI's format, see crate/src/scenario.rs) through the JS API of
// the `kiretsu` package. No Node imports: the same file runs in Node and in the browser.

/** FractureOptions for a scenario. */
export function scenarioOptions(s) {
  const m = s.material ?? { alpha: 1, beta: 1, gamma: 1 };
  return {
    cellSize: s.cell_size,
    seed: s.seed ?? 0,
    ...(s.sampler && { sampler: s.sampler }),
    alpha: m.alpha,
    beta: m.beta,
    gamma: m.gamma,
    model: s.model ?? 'breakpoints',
    stepSize: s.step_size ?? s.step ?? 4,
    anchors: s.anchors ?? [],
    ...(s.refine && {
      refine: {
        factor: s.refine.factor,
        minCellSize: s.refine.min_cell_size,
        maxDepth: s.refine.max_depth,
      },
    }),
  };
}

/**
 * Builds the scenario's object with `Fracture` and applies every action; returns it. A
 * `refine` action puts the refined object in the place of the one it came from (freed).
 */
export function runScenario(Fracture, s) {
  let f = new Fracture(s.outline, scenarioOptions(s));
  for (const [i, action] of (s.actions ?? []).entries()) {
    const [[kind, arg]] = Object.entries(action);
    if (kind === 'strike') {
      f.strike(arg.point[0], arg.point[1], arg.direction[0], arg.direction[1], arg.reach ?? null);
    } else if (kind === 'steps') {
      for (let k = 0; k < arg; k++) f.step();
    } else if (kind === 'propagate') {
      f.propagate(arg);
    } else if (kind === 'seek') {
      f.seek(arg);
    } else if (kind === 'refine') {
      const blow = arg.strike;
      const child = blow
        ? f.refineStruck(arg.body, blow.point[0], blow.point[1], blow.direction[0], blow.direction[1], blow.reach ?? null)
        : f.refine(arg.body);
      f.free();
      f = child;
    } else {
      throw new Error(`action ${i}: unknown kind ${kind}`);
    }
  }
  return f;
}

/** Hex SHA-256 of a string, with WebCrypto (Node ≥ 20 and secure browser contexts). */
export async function sha256(text) {
  const digest = await crypto.subtle.digest('SHA-256', new TextEncoder().encode(text));
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

/** A seeded PRNG (mulberry32): the same numbers in Node and in the browser. */
export function prng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Whether `p` lies inside the polygon `poly` (crossing number). */
function inside(poly, [x, y]) {
  let c = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i], [xj, yj] = poly[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) c = !c;
  }
  return c;
}

/**
 * A long random scenario for the determinism stress test: a notched slab, `count` actions —
 * strikes anywhere on it or just below its foot (whole object or fragments, any direction,
 * some of limited reach, some with huge or tiny direction vectors), steps, propagations,
 * and seeks back and forth (a strike after a seek back starts a new branch of history).
 * Every action is valid, so the CLI runs the whole file.
 */
export function randomScenario(seed, count = 1500) {
  const r = prng(seed);
  const outline = [[0, 0], [300, 0], [300, 200], [190, 200], [150, 120], [110, 200], [0, 200]];
  const model = seed % 2 ? 'nodes' : 'breakpoints';
  const step = 2 + Math.floor(r() * 8);
  const actions = [];
  let t = 0, top = 0;
  for (let i = 0; i < count; i++) {
    const u = r();
    if (u < 0.3) {
      let p;
      // Some land on the bottom edge or just below it (within half the smallest cell size).
      if (r() < 0.15) p = [r() * 300, -r() * 3];
      else do p = [r() * 300, r() * 200]; while (!inside(outline, p));
      const a = r() * 2 * Math.PI;
      const scale = [1, 1, 1, 1e300, 1e-200][Math.floor(r() * 5)];
      const strike = { point: p, direction: [Math.cos(a) * scale, Math.sin(a) * scale] };
      if (r() < 0.6) strike.reach = 5 + r() * 120;
      actions.push({ strike });
    } else if (u < 0.65) {
      const n = 1 + Math.floor(r() * 40);
      actions.push({ steps: n });
      t += n * step;
    } else if (u < 0.8) {
      const d = r() * 60;
      actions.push({ propagate: d });
      t += d;
    } else {
      // Forward or back; a strike after a seek back drops the later strikes.
      const u = r();
      t = u < 0.5 ? t + r() * 50 : u < 0.9 ? Math.max(0, t - r() * 40) : r() * top;
      actions.push({ seek: t });
    }
    top = Math.max(top, t);
  }
  return {
    outline,
    cell_size: 7 + r() * 4,
    seed: Math.floor(r() * 1e9),
    material: { alpha: 0.5 + r() * 2, beta: 0.2 + r() * 2, gamma: 0.5 + r() * 2 },
    model,
    step_size: step,
    // A point anchor, the foot as one polyline anchor, or none.
    anchors: [[], [[150, 2]], [[[0, 0], [300, 0]]]][seed % 3],
    actions,
  };
}
