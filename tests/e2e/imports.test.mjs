// The playground's modules import one another without a circle: physics reads without the
// renderer, render may read physics, the playground reads both. Every import counts,
// `import type` included (a type circle is still two concepts that cannot be read apart).
//
//   node --test tests/e2e/imports.test.mjs

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const SRC = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../web/src');

/** Every `.ts` file under `dir`. */
function sources(dir) {
  return readdirSync(dir).flatMap((name) => {
    const p = path.join(dir, name);
    if (statSync(p).isDirectory()) return sources(p);
    return p.endsWith('.ts') ? [p] : [];
  });
}

/** The file a relative specifier names (`./x` is `x.ts` or `x/index.ts`), or null if none. */
function resolve(from, spec) {
  const base = path.resolve(path.dirname(from), spec);
  for (const p of [base, `${base}.ts`, path.join(base, 'index.ts')]) {
    if (existsSync(p) && statSync(p).isFile()) return p;
  }
  return null;
}

/** The relative specifiers of a module's `import … from`, `export … from` and `import '…'` lines. */
function specifiers(text) {
  const out = [];
  const re = /^\s*(?:import|export)\b[^'"]*?(?:\bfrom\s*)?['"](\.{1,2}\/[^'"]+)['"]/gms;
  for (const m of text.matchAll(re)) out.push(m[1]);
  return out;
}

/** The import graph of the files under `dir`: file → files it imports (relative ones only). */
function graph(dir) {
  const g = new Map();
  for (const file of sources(dir)) {
    const deps = [];
    for (const spec of specifiers(readFileSync(file, 'utf8'))) {
      const to = resolve(file, spec);
      assert.ok(to, `${path.relative(dir, file)} imports ${spec}, which is no file`);
      if (to.endsWith('.ts')) deps.push(to);
    }
    g.set(file, deps);
  }
  return g;
}

/** A circle in `g` as the list of its nodes (first repeated last), or null if it has none. */
export function findCycle(g) {
  const state = new Map(); // node → 1 while on the path, 2 once done
  const trail = [];
  const visit = (n) => {
    state.set(n, 1);
    trail.push(n);
    for (const m of g.get(n) ?? []) {
      if (state.get(m) === 1) return [...trail.slice(trail.indexOf(m)), m];
      if (!state.has(m)) {
        const found = visit(m);
        if (found) return found;
      }
    }
    trail.pop();
    state.set(n, 2);
    return null;
  };
  for (const n of g.keys()) {
    if (!state.has(n)) {
      const found = visit(n);
      if (found) return found;
    }
  }
  return null;
}

test('the circle finder finds a circle, and only a circle', () => {
  assert.equal(findCycle(new Map([['a', ['b', 'c']], ['b', ['c']], ['c', []]])), null);
  assert.deepEqual(findCycle(new Map([['a', ['b']], ['b', ['c']], ['c', ['b']]])), ['b', 'c', 'b']);
  assert.deepEqual(findCycle(new Map([['a', ['a']]])), ['a', 'a']);
});

test('the specifier reader sees every kind of relative import', () => {
  const text = [
    "import { a } from './a';",
    "import type { B } from '../b';",
    "export { c } from './c';",
    "export type { D } from './d';",
    "import './e.css';",
    "import init from 'kiretsu';",
    'import {\n  f,\n  g,\n} from "./fg";',
  ].join('\n');
  assert.deepEqual(specifiers(text), ['./a', '../b', './c', './d', './e.css', './fg']);
});

test('web/src has no import circle', () => {
  const g = graph(SRC);
  assert.ok(g.size > 5, `only ${g.size} modules found under ${SRC}`);
  const cycle = findCycle(g);
  assert.equal(cycle, null, `import circle: ${cycle?.map((f) => path.relative(SRC, f)).join(' → ')}`);
});
