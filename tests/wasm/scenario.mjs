// Runs a scenario file (the CLI's format, see crate/src/scenario.rs) through the JS API of
// the `kiretsu` package. No Node imports: the same file runs in Node and in the browser.

/** FractureOptions for a scenario. */
export function scenarioOptions(s) {
  const m = s.material ?? { alpha: 1, beta: 1, gamma: 1 };
  return {
    cellSize: s.cell_size,
    seed: s.seed ?? 0,
    alpha: m.alpha,
    beta: m.beta,
    gamma: m.gamma,
    model: s.model ?? 'breakpoints',
    step: s.step ?? 4,
    anchors: s.anchors ?? [],
  };
}

/** Builds the scenario's object with `Fracture` and applies every action; returns it. */
export function runScenario(Fracture, s) {
  const f = new Fracture(s.outline, scenarioOptions(s));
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
