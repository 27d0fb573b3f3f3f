// Cross-platform determinism: every scenario in tests/determinism/ gives the same state
// JSON, byte for byte, from the native CLI (`kiretsu simulate`), from wasm in Node and from
// wasm in headless Chromium. The hashes compared are SHA-256 of the state JSON text.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { loadPkg, openPage, root, serve } from './harness.mjs';
import { randomScenario, runScenario, sha256 } from './scenario.mjs';

const dir = join(root, 'tests/determinism');
const files = readdirSync(dir).filter((f) => f.endsWith('.json')).sort();
const cli = process.env.KIRETSU_CLI ?? join(root, 'target/release/kiretsu');
const scratch = mkdtempSync(join(tmpdir(), 'kiretsu-det-'));

let server, browser;
const native = {}, node = {}, chromium = {};

before(async () => {
  if (!process.env.KIRETSU_CLI) {
    execFileSync('cargo', ['build', '--quiet', '--release', '--bin', 'kiretsu'], { cwd: root, stdio: 'inherit' });
  }
  server = await serve(root);
  browser = await openPage(`${server.url}/tests/wasm/blank.html`);
});

after(async () => {
  await browser?.close();
  await server?.close();
  rmSync(scratch, { recursive: true, force: true });
});

test('there are scenarios covering both models, concave outlines, holes, several strikes, seek back', () => {
  const all = files.map((f) => JSON.parse(readFileSync(join(dir, f), 'utf8')));
  assert.ok(all.length >= 4);
  assert.ok(all.some((s) => Array.isArray(s.outline[0][0])), 'an outline with holes (a list of rings)');
  assert.ok(all.some((s) => s.model === 'nodes') && all.some((s) => s.model === 'breakpoints'));
  assert.ok(all.some((s) => s.actions.filter((a) => a.strike).length >= 3));
  assert.ok(all.some((s) => s.anchors?.length));
  const seeksBack = (s) => {
    // A seek to a time below the largest time reached so far (steps counted with Δd).
    let t = 0, top = 0;
    for (const a of s.actions) {
      if (a.steps) t += a.steps * (s.step_size ?? s.step ?? 4);
      if (a.propagate) t += a.propagate;
      if (a.seek !== undefined) { if (a.seek < top) return true; t = a.seek; }
      top = Math.max(top, t);
    }
    return false;
  };
  assert.ok(all.filter(seeksBack).length >= 2);
});

for (const file of files) {
  test(`${file}: native CLI, wasm in Node and wasm in Chromium agree byte for byte`, async () => {
    const out = join(scratch, file);
    execFileSync(cli, ['simulate', join(dir, file), '--out', out]);
    const nativeJson = readFileSync(out, 'utf8');
    native[file] = await sha256(nativeJson);

    const { Fracture } = await loadPkg();
    const f = runScenario(Fracture, JSON.parse(readFileSync(join(dir, file), 'utf8')));
    const nodeJson = f.stateJson();
    f.free();
    node[file] = await sha256(nodeJson);

    chromium[file] = await browser.page.evaluate(async (name) => {
      const kiretsu = await import('/pkg/kiretsu.js');
      await kiretsu.default();
      const { runScenario, sha256 } = await import('/tests/wasm/scenario.mjs');
      const scenario = await (await fetch(`/tests/determinism/${name}`)).json();
      const f = runScenario(kiretsu.Fracture, scenario);
      const json = f.stateJson();
      f.free();
      return { hash: await sha256(json), bytes: json.length, agent: navigator.userAgent };
    }, file);
    assert.deepEqual(browser.errors, []);
    assert.match(chromium[file].agent, /Chrome\//);

    assert.ok(nativeJson.length > 1000);
    if (nodeJson !== nativeJson) {
      let i = 0;
      while (nodeJson[i] === nativeJson[i]) i++;
      assert.fail(`wasm (Node) differs from native at byte ${i}: ` +
        `${JSON.stringify(nodeJson.slice(i - 40, i + 40))} vs ${JSON.stringify(nativeJson.slice(i - 40, i + 40))}`);
    }
    assert.equal(chromium[file].hash, native[file], 'Chromium vs native');
    console.log(`# ${file}: ${native[file].slice(0, 16)}… ${nativeJson.length} bytes, same in Node and Chromium`);
  });
}

// Determinism under stress: long random action sequences (strikes anywhere, on fragments
// too, steps, propagations, seeks back and forth, branches of history), generated from a
// seed, native CLI vs wasm in Node and in Chromium, byte for byte.
for (const seed of [1, 2, 3]) {
  test(`random scenario ${seed} (1500 actions): native CLI, wasm in Node and in Chromium agree`, async () => {
    const scenario = randomScenario(seed);
    const file = join(scratch, `random-${seed}.json`);
    writeFileSync(file, JSON.stringify(scenario));
    execFileSync(cli, ['simulate', file, '--out', `${file}.state`]);
    const nativeJson = readFileSync(`${file}.state`, 'utf8');
    const { Fracture } = await loadPkg();
    const f = runScenario(Fracture, scenario);
    const nodeJson = f.stateJson();
    f.free();
    // The scenario itself is handed over: Chromium's Math.cos and Math.sin may differ from
    // Node's in the last bit, which would make a different scenario, not a different engine.
    const inBrowser = await browser.page.evaluate(async (scenario) => {
      const kiretsu = await import('/pkg/kiretsu.js');
      await kiretsu.default();
      const { runScenario, sha256 } = await import('/tests/wasm/scenario.mjs');
      const f = runScenario(kiretsu.Fracture, scenario);
      const json = f.stateJson();
      f.free();
      return await sha256(json);
    }, scenario);
    assert.deepEqual(browser.errors, []);
    const state = JSON.parse(nativeJson);
    // The sequence did what it is for: many strikes kept, pieces broken off.
    assert.ok(state.strikes.length >= 20, `${state.strikes.length} strikes kept`);
    assert.ok(state.bodies.length >= 10, `${state.bodies.length} bodies`);
    if (nodeJson !== nativeJson) {
      let i = 0;
      while (nodeJson[i] === nativeJson[i]) i++;
      assert.fail(`wasm (Node) differs from native at byte ${i}: ` +
        `${JSON.stringify(nodeJson.slice(i - 40, i + 40))} vs ${JSON.stringify(nativeJson.slice(i - 40, i + 40))}`);
    }
    assert.equal(inBrowser, await sha256(nativeJson), 'Chromium vs native');
    console.log(`# random ${seed}: ${state.strikes.length} strikes kept, ${state.bodies.length} bodies, ` +
      `${state.events.length} events, ${nativeJson.length} bytes, the same in Node and Chromium`);
  });
}
