// Hostile input through the JS API (issue 7): the table in hostile-cases.mjs, in Node
// (one test per case) and in headless Chromium (every case in a page). Each bad call
// throws an `Error` with the exact message, leaves stateJson() byte-identical and the
// object working exactly like a twin that never saw the call; every member of a freed
// object says so by name; refused calls leak nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadPkg, openPage, pkgDir, root, serve } from './harness.mjs';
import { BUILD, CALLS, TRACE, barrage, checkBuild, checkCall, checkFreed, checkTrace, members, object, useIt } from './hostile-cases.mjs';

const kiretsu = await loadPkg();
const { Fracture } = kiretsu;
const memory = kiretsu.initSync({ module: readFileSync(join(pkgDir, 'kiretsu_bg.wasm')) }).memory;
const twin = useIt(object(Fracture));

test('the table covers every JS entry point that takes input', () => {
  assert.ok(BUILD.length >= 60 && CALLS.length >= 55);
  const called = CALLS.map(([name]) => name.split(' ')[0]);
  for (const m of ['strike', 'seek', 'propagate', 'stepSize', 'setMaterial', 'render', 'bodyOutline', 'convexParts',
    'massProperties', 'mesh']) {
    assert.ok(called.includes(m), m);
  }
  assert.equal(new Set([...BUILD, ...CALLS, ...TRACE].map(([name]) => name)).size, BUILD.length + CALLS.length + TRACE.length, 'unique names');
  assert.ok(TRACE.length >= 20);
});

test('docs/hostile-input.md lists every case, and names only cases and tests that exist', () => {
  const doc = readFileSync(join(root, 'docs/hostile-input.md'), 'utf8');
  const section = doc.slice(doc.indexOf('## JavaScript API'), doc.indexOf('\n## ', doc.indexOf('## JavaScript API') + 1));
  const named = new Set();
  for (const row of section.split('\n').filter((l) => l.startsWith('| ') && !l.startsWith('| case') && !l.startsWith('| ---'))) {
    const test = row.split(' | ').at(-1);
    for (const [, name] of test.matchAll(/`([^`]+)`/g)) named.add(name);
  }
  const cases = [...BUILD, ...CALLS, ...TRACE].map(([name]) => name);
  const tests = readFileSync(new URL(import.meta.url), 'utf8').matchAll(/^test\('([^']+)'/gm);
  const known = new Set([...cases, ...[...tests].map(([, t]) => t)]);
  assert.deepEqual(cases.filter((c) => !named.has(c)), [], 'cases missing from the doc');
  assert.deepEqual([...named].filter((n) => !known.has(n)), [], 'names in the doc that are no case or test');
});

for (const c of BUILD) {
  test(`new Fracture: ${c[0]}`, () => assert.equal(checkBuild(kiretsu, c), null));
}

for (const c of CALLS) {
  test(`on an object: ${c[0]}`, () => assert.equal(checkCall(kiretsu, c, twin), null));
}

for (const c of TRACE) {
  test(`tracing: ${c[0]}`, () => assert.equal(checkTrace(kiretsu, c), null));
}

test('every member of a freed object throws an Error naming it; free() twice is harmless', () => {
  const { failures, tried } = checkFreed(kiretsu);
  assert.deepEqual(failures, []);
  // Enumerated from the prototype: a new member is tried without being listed here.
  for (const m of ['step:method', 'strike:method', 'cellCoords:method', 'render:method', 'time:get',
    'stepSize:get', 'stepSize:set', 'free:method', `${Symbol.dispose.description}:method`]) {
    assert.ok(tried.includes(m), `${m} in ${tried}`);
  }
  assert.equal(tried.length, members(Fracture).length);
  assert.ok(tried.length >= 25, `${tried.length} members`);
});

test('the guard keeps the members as they were: names, kinds, results', () => {
  // Getters stay getters, methods stay methods, and a live object answers as before.
  const d = Object.getOwnPropertyDescriptor(Fracture.prototype, 'stepSize');
  assert.equal(typeof d.get, 'function');
  assert.equal(typeof d.set, 'function');
  assert.equal(Fracture.prototype.step.name, 'step');
  assert.equal(Fracture.prototype[Symbol.dispose], Fracture.prototype.free);
  const f = object(Fracture);
  // Strike 1 (at t = 40) lies after t = 20: striking now starts a new branch without it.
  assert.equal(f.strike(150, 50, -1, 0), 1);
  f.stepSize = 2;
  assert.equal(f.stepSize, 2);
  f.free();
});

test('20000 refused calls leak nothing and the module keeps working', () => {
  const r = barrage(kiretsu, memory, 20000);
  assert.ok(r.calls >= 20000 && r.refused === r.calls, JSON.stringify(r));
  assert.equal(r.grown, 0, 'wasm memory grew');
  assert.ok(r.same, 'the object behaves as before');
});

let server, browser;
before(async () => {
  server = await serve(root);
  browser = await openPage(`${server.url}/tests/wasm/blank.html`);
});
after(async () => {
  await browser?.close();
  await server?.close();
});

test('Chromium: the same table, the freed members and the barrage', async () => {
  const result = await browser.page.evaluate(async () => {
    const kiretsu = await import('/pkg/kiretsu.js');
    const { memory } = await kiretsu.default();
    const h = await import('/tests/wasm/hostile-cases.mjs');
    const twin = h.useIt(h.object(kiretsu.Fracture));
    const failures = [];
    for (const c of h.BUILD) {
      const f = h.checkBuild(kiretsu, c);
      if (f) failures.push(`new Fracture: ${c[0]}: ${f}`);
    }
    for (const c of h.CALLS) {
      const f = h.checkCall(kiretsu, c, twin);
      if (f) failures.push(`on an object: ${c[0]}: ${f}`);
    }
    for (const c of h.TRACE) {
      const f = h.checkTrace(kiretsu, c);
      if (f) failures.push(`tracing: ${c[0]}: ${f}`);
    }
    const freed = h.checkFreed(kiretsu);
    failures.push(...freed.failures);
    const leak = h.barrage(kiretsu, memory, 3000);
    return { failures, tried: freed.tried.length, leak, cases: h.BUILD.length + h.CALLS.length + h.TRACE.length, agent: navigator.userAgent };
  });
  assert.match(result.agent, /Chrome\//);
  assert.deepEqual(result.failures, []);
  assert.equal(result.tried, members(Fracture).length);
  assert.equal(result.leak.grown, 0);
  assert.ok(result.leak.same);
  assert.deepEqual(browser.errors, []);
});
