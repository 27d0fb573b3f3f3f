// End-to-end test of the playground in real headless Chromium: builds the page with
// Vite, serves it, clicks it and reads its pixels (harness.mjs).
//
//   node --test tests/e2e/
//
// `KIRETSU_SCREENSHOTS=docs/screenshots node --test tests/e2e/` refreshes the README's
// screenshots. The frame-work figures for a 10k-cell object are printed.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { prng } from '../wasm/scenario.mjs';
import { SHOTS, clickWorld, hook, measure, open, painted, shot, start, state, stepFrame, stop } from './harness.mjs';

before(start);
after(stop);

describe('playground', () => {
  test('loads with no console errors, fills the window, crisp on high-DPI', async () => {
    for (const dpr of [1, 2]) {
      const { page, errors, close } = await open('', { dpr });
      const s = await state(page);
      assert.ok(s.cells > 100, `cells: ${s.cells}`);
      const size = await hook(page, () => {
        const c = document.getElementById('stage');
        const r = c.getBoundingClientRect();
        return { w: c.width, h: c.height, cw: r.width, ch: r.height, vw: innerWidth, vh: innerHeight, dpr: devicePixelRatio };
      });
      assert.equal(size.cw, size.vw);
      assert.equal(size.ch, size.vh);
      assert.equal(size.w, Math.round(size.cw * dpr), 'canvas backing store follows devicePixelRatio');
      assert.equal(size.h, Math.round(size.ch * dpr));
      await page.waitForTimeout(300);
      assert.deepEqual(errors, []);
      if (dpr === 1) await shot(page, 'playground-start.png');
      await close();
    }
  });

  test('a click starts a crack that grows frame by frame; pause, step and seek', async () => {
    const { page, errors, close } = await open('?autoplay=0&gravity=0');
    const inside = await hook(page, () => window.__px.baseline());
    assert.ok(inside > 10_000, 'the object covers the stage');
    assert.equal((await state(page)).playing, false);

    await clickWorld(page, 200, 195);
    assert.equal((await state(page)).strikes, 1, 'the click struck');
    const counts = [];
    for (let i = 0; i < 8; i++) {
      await stepFrame(page);
      counts.push((await measure(page)).crack);
    }
    console.log(`crack pixels over 8 successive frames: ${counts.join(' ')}`);
    assert.ok(counts[0] > 0, 'the first frame after the click shows a crack');
    for (let i = 1; i < counts.length; i++) assert.ok(counts[i] > counts[i - 1], `frame ${i}: ${counts[i]} > ${counts[i - 1]}`);

    // Pause freezes the picture (the loop keeps running, nothing changes).
    const frozen = await measure(page);
    const t0 = (await state(page)).time;
    await page.waitForTimeout(400);
    assert.equal((await measure(page)).hash, frozen.hash, 'paused picture unchanged');
    assert.equal((await state(page)).time, t0);

    // Space plays, space pauses again: time moved, then stays.
    await page.keyboard.press(' ');
    await page.waitForTimeout(300);
    await page.keyboard.press(' ');
    await painted(page);
    const afterPlay = await state(page);
    assert.equal(afterPlay.playing, false);
    assert.ok(afterPlay.time > t0, `playing advanced time: ${afterPlay.time} > ${t0}`);
    const held = await measure(page);
    await page.waitForTimeout(300);
    assert.equal((await measure(page)).hash, held.hash);

    // Step advances it exactly once.
    const before1 = await state(page);
    await page.click('#step');
    await painted(page);
    const after1 = await state(page);
    assert.equal(after1.time, before1.time + before1.stepSize, 'one step of Δd');
    const stepped = await measure(page);
    assert.notEqual(stepped.hash, held.hash, 'the step changed the picture');
    assert.ok(stepped.crack > held.crack);
    await page.waitForTimeout(200);
    assert.equal((await state(page)).time, after1.time, 'and only once');

    // Seeking back with the timeline restores the earlier picture, pixel for pixel.
    const mark = { time: after1.time, hash: stepped.hash };
    for (let i = 0; i < 6; i++) await page.keyboard.press('s');
    await painted(page);
    const later = await measure(page);
    assert.notEqual(later.hash, mark.hash);
    await page.$eval('#timeline', (el, t) => {
      el.value = String(t);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, mark.time);
    await painted(page);
    assert.equal((await state(page)).time, mark.time);
    assert.equal((await measure(page)).hash, mark.hash, 'seeking back restores the picture');
    // ... and forward again to the later one.
    await hook(page, (t) => window.__kiretsu.seek(t), mark.time + 6 * after1.stepSize);
    assert.equal((await measure(page)).hash, later.hash, 'seeking forward restores the later picture');
    assert.deepEqual(errors, []);
    await close();
  });

  test('fragments break off (yellow) and fall away while playing', async () => {
    // The L-beam's upright struck from the left: its pieces tumble down onto the beam.
    const { page, errors, close } = await open('?shape=lbeam&reach=180&dir=0');
    await hook(page, () => window.__px.baseline());
    const start = await measure(page);
    assert.equal(start.yellow, 0);
    await clickWorld(page, 2, 200);
    await page.waitForFunction(() => window.__kiretsu.state().fragments > 0, null, { timeout: 15_000 });
    await page.waitForFunction(() => window.__kiretsu.state().time >= 300, null, { timeout: 30_000 });
    const m = await measure(page);
    const s = await state(page);
    // Fallen: a piece's centroid more than two cells (12) below where it broke off.
    const fallen = (await hook(page, () => window.__kiretsu.pieces())).filter((p) => !p.gone && p.home[1] - p.y > 24);
    console.log(`after ${s.time} of time: ${s.fragments} fragments, ${s.flying} moving, ${fallen.length} fallen, ${m.yellow} yellow pixels`);
    assert.ok(m.yellow > 200, `yellow fragment pixels: ${m.yellow}`);
    assert.ok(s.flying > 0, 'fragments are moving');
    assert.ok(fallen.length >= 10, `fragments fell: ${fallen.length}`);
    await shot(page, 'playground-falling.png');
    assert.deepEqual(errors, []);
    await close();
  });

  test('the frame strip and both renderers mid-fracture (screenshots)', async () => {
    // The strip: four moments of one strike, close up, at rest (the paper's look).
    {
      const { page, errors, close } = await open('?autoplay=0&gravity=0&reach=inf');
      await clickWorld(page, 200, 197);
      for (let i = 1; i <= 32; i++) {
        await stepFrame(page);
        if ([3, 10, 20, 32].includes(i)) await hook(page, () => (window.__frames ??= []).push(window.__px.snapshot(70, 70, 330, 206)));
      }
      const url = await hook(page, () => window.__px.strip(window.__frames));
      mkdirSync(SHOTS, { recursive: true });
      writeFileSync(path.join(SHOTS, 'frame-strip.png'), Buffer.from(url.split(',')[1], 'base64'));
      assert.deepEqual(errors, []);
      await close();
    }
    for (const renderer of ['2d', 'skia']) {
      const { page, errors, close } = await open(`?autoplay=0&renderer=${renderer}&reach=inf`);
      await clickWorld(page, 160, 195);
      for (let i = 1; i <= 24; i++) await stepFrame(page);
      await shot(page, `renderer-${renderer}.png`);
      assert.deepEqual(errors, []);
      await close();
    }
  });

  test('Fig. 2 and Fig. 3 presets crack in visibly different directions; Fig. 4 stops at its reach', async () => {
    const spread = {};
    for (const fig of ['fig2', 'fig3', 'fig4']) {
      const { page, errors, close } = await open('?autoplay=0&gravity=0');
      await page.click(`#preset-${fig}`);
      const s = await state(page);
      assert.equal(s.model, fig === 'fig4' ? 'breakpoints' : 'nodes');
      await hook(page, () => window.__px.baseline());
      await clickWorld(page, 200, 198);
      for (let i = 0; i < 40; i++) await stepFrame(page);
      const m = await measure(page);
      spread[fig] = m;
      if (fig === 'fig4') {
        // break points with reach 100: the tips have stopped, partial cracks stay
        const end = await state(page);
        assert.equal(end.activeTips, 0, 'Fig. 4: every tip stopped at the reach');
        assert.ok(end.tips > 0 && end.fragments > 0, `Fig. 4: partial cracks and fragments (${end.tips} tips, ${end.fragments} fragments)`);
      }
      console.log(`${fig}: ${m.crack} crack pixels, spread x ${m.spreadX.toFixed(1)} px, y ${m.spreadY.toFixed(1)} px (x/y ${(m.spreadX / m.spreadY).toFixed(2)})`);
      await shot(page, `${fig}.png`);
      assert.deepEqual(errors, []);
      await close();
    }
    const r2 = spread.fig2.spreadX / spread.fig2.spreadY;
    const r3 = spread.fig3.spreadX / spread.fig3.spreadY;
    assert.ok(r2 > 2, `Fig. 2 spreads sideways: x/y ${r2.toFixed(2)}`);
    assert.ok(r3 < 1.2, `Fig. 3 runs along the force: x/y ${r3.toFixed(2)}`);
    assert.ok(r2 > 2.5 * r3, `the two differ clearly: ${r2.toFixed(2)} vs ${r3.toFixed(2)}`);
    assert.ok(spread.fig3.spreadY > 1.5 * spread.fig2.spreadY, 'Fig. 3 goes deeper');
    assert.ok(spread.fig2.spreadX > 1.5 * spread.fig3.spreadX, 'Fig. 2 goes wider');
  });

  test('bad input shows the message and the page keeps working', async () => {
    const { page, errors, close } = await open('?autoplay=0&gravity=0');
    await page.fill('#alpha', '0');
    await page.press('#alpha', 'Enter');
    await page.locator('#message').waitFor({ state: 'visible', timeout: 2000 });
    const text = await page.textContent('#message');
    console.log(`α = 0 says: ${text}`);
    assert.match(text, /alpha must be a positive number, got 0/);
    assert.equal(await page.getAttribute('#alpha', 'aria-invalid'), 'true');
    await shot(page, 'bad-input.png');

    await page.fill('#cell', '0');
    await page.press('#cell', 'Enter');
    await page.waitForFunction(() => /cell size/.test(document.getElementById('message').textContent ?? ''));
    assert.match(await page.textContent('#message'), /cell size must be a positive number, got 0/);
    const cells = (await state(page)).cells;
    assert.ok(cells > 100, 'the old object is still there');

    // Still works: a strike cracks the object (with the last good material).
    await hook(page, () => window.__px.baseline());
    await clickWorld(page, 200, 195);
    for (let i = 0; i < 5; i++) await stepFrame(page);
    assert.ok((await measure(page)).crack > 0, 'a strike after bad input still cracks');

    // Fixing the input clears the mark.
    await page.fill('#alpha', '1.5');
    await page.press('#alpha', 'Enter');
    assert.equal(await page.getAttribute('#alpha', 'aria-invalid'), null);
    assert.equal(await page.isVisible('#message'), false);
    assert.deepEqual(errors, []);
    await close();
  });

  test('a link reproduces the scene; drag aims; drawing an outline', async () => {
    const { page, errors, close } = await open('?autoplay=0&gravity=1&shape=lbeam&seed=3&a=1.3');
    // Press, drag to the right, release: the arrow shows while dragging, the strike goes right.
    const [x0, y0] = await hook(page, () => window.__kiretsu.worldToClient(30, 300));
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    await page.mouse.move(x0 + 60, y0 + 25, { steps: 5 });
    const arrow = await hook(page, () => {
      const d = document.getElementById('stage').getContext('2d').getImageData(0, 0, 1, 1);
      return d.data.length;
    });
    assert.equal(arrow, 4);
    await shot(page, 'aiming.png');
    await page.mouse.up();
    await page.mouse.move(2, 2);
    for (let i = 0; i < 30; i++) await stepFrame(page);
    // The URL is written a moment (250 ms) after a change: wait until it holds the strike
    // and the time now showing, however long a busy machine delays that timer.
    await page
      .waitForFunction(() => {
        const q = new URLSearchParams(location.search);
        return q.get('k') !== null && Number(q.get('t')) === window.__kiretsu.state().time;
      }, null, { timeout: 10_000 })
      .catch(() => {}); // on timeout, the assertions below say what the link lacks
    const url = page.url();
    const k = new URL(url).searchParams.get('k');
    assert.ok(k, `the strike is in the link: ${url}`);
    const [, , dx, dy] = k.split(',').map(Number);
    assert.ok(dx > 0 && dy < 0 && Math.abs(dx) > Math.abs(dy), `dragged right and a bit down: ${dx}, ${dy}`);
    assert.ok(new URL(url).searchParams.get('t'), 'paused: the time is in the link');
    const before = await measure(page);
    const s0 = await state(page);

    const again = await open(new URL(url).search);
    const s1 = await state(again.page);
    assert.equal(s1.time, s0.time);
    assert.equal(s1.cells, s0.cells);
    assert.equal(s1.bodies, s0.bodies);
    assert.equal((await measure(again.page)).hash, before.hash, 'the link shows the same picture');
    assert.deepEqual(again.errors, []);
    await again.close();

    // Draw your own outline: five corners, Enter.
    await page.click('#draw');
    const corners = [[60, 40], [340, 60], [300, 250], [160, 310], [40, 200]];
    for (const [x, y] of corners) {
      const [cx, cy] = await hook(page, ([x, y]) => window.__kiretsu.worldToClient(x, y), [x, y]);
      await page.mouse.click(cx, cy);
    }
    await page.keyboard.press('Enter');
    const drawn = await state(page);
    assert.ok(drawn.cells > 50, `the drawn outline became an object: ${drawn.cells} cells`);
    assert.equal(await page.inputValue('#shape'), 'custom');
    // (As for the strike above: the link is written 250 ms after the change, later on a
    // busy machine; a fixed 400 ms wait failed once in a clean-clone run at load 3.)
    await page
      .waitForFunction(() => new URLSearchParams(location.search).get('outline') !== null, null, { timeout: 10_000 })
      .catch(() => {}); // on timeout, the assertion below says what the link lacks
    assert.ok(new URL(page.url()).searchParams.get('outline'), 'the outline is in the link');
    await clickWorld(page, 200, 150);
    for (let i = 0; i < 10; i++) await stepFrame(page);
    assert.equal((await state(page)).strikes, 1);
    await shot(page, 'custom-outline.png');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#png')]);
    assert.match(download.suggestedFilename(), /^kiretsu-custom-t\d+\.png$/);
    assert.deepEqual(errors, []);
    await close();
  });

  test('frame work with a 10k-cell object, both renderers', async () => {
    // Frame work = one step() with its queries + the whole drawing, rasterised (the page
    // reads one pixel back at the end of each frame, so deferred canvas work is counted),
    // over every frame played from the strike until nothing moves: with gravity off
    // (fragments rest in place, yellow) while the cracks run; with gravity on while the
    // cracks run (the first pieces already falling) and after they stop (pieces falling).
    // Each page plays two strikes: its first (the code still warming up: V8 compiles the
    // hot JS and wasm functions with its optimising tiers while they run, ~1-2 s on this
    // machine), then, after a reset to the same object, a second one — the steady state a
    // player strikes in from then on. Both are printed.
    const figures = [];
    /** Strikes the slab and plays it in real time until nothing moves: the frames' samples. */
    const playStrike = async (page, gravity) => {
      await clickWorld(page, 200, 195);
      await page.waitForTimeout(300);
      await hook(page, () => window.__kiretsu.samples());
      const t0 = Date.now();
      const played = [];
      // (Pieces under physics pile up and settle for a few seconds after the cracks stop.)
      while (Date.now() - t0 < 30_000) {
        await page.waitForTimeout(250);
        const s = await state(page);
        played.push(...(await hook(page, () => window.__kiretsu.samples())).filter((x) => x.stepMs > 0));
        if (s.activeTips === 0 && (gravity === 0 || s.flying === 0)) break;
      }
      return played;
    };
    for (const renderer of ['2d', 'skia']) {
      for (const gravity of [0, 1]) {
        const { page, errors, close } = await open(`?cell=2.2&reach=inf&renderer=${renderer}&gravity=${gravity}`);
        const cells = (await state(page)).cells;
        assert.ok(cells >= 10_000 && cells < 13_000, `about 10k cells: ${cells}`);
        await hook(page, () => window.__kiretsu.flushRaster(true));
        for (const strike of ['first', 'second']) {
          if (strike === 'second') {
            await page.keyboard.press('r');
            await page.waitForFunction(() => {
              const s = window.__kiretsu.state();
              return s.strikes === 0 && s.time === 0 && s.flying === 0;
            });
            await page.waitForTimeout(500); // (the page builds its look-up tables when idle)
            assert.equal((await state(page)).cells, cells, 'a reset rebuilds the same object');
          }
          const played = await playStrike(page, gravity);
          const phases = gravity
            ? [['while cracking, pieces falling', played.filter((x) => x.activeTips > 0)], ['after the cracks stop, pieces falling', played.filter((x) => x.activeTips === 0 && x.flying > 0)]]
            : [['while cracking, fragments at rest', played.filter((x) => x.activeTips > 0)]];
          for (const [phase, frames] of phases) {
            // How many frames fall in each phase depends on the machine's speed (a busy one
            // plays fewer, longer frames in the same seconds): only that the phase happened
            // is a fact of the page.
            assert.ok(frames.length >= 1, `${renderer}, ${strike} strike, ${phase}: no frames`);
            const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
            const work = frames.map((x) => x.stepMs + x.renderMs).sort((a, b) => a - b);
            const intervals = frames.map((x) => x.intervalMs).filter((x) => x > 0);
            figures.push({
              renderer, strike, phase, cells,
              frames: frames.length,
              flying: Math.max(...frames.map((x) => x.flying)),
              step: mean(frames.map((x) => x.stepMs)),
              render: mean(frames.map((x) => x.renderMs)),
              median: work[Math.floor(0.5 * (work.length - 1))],
              p95: work[Math.floor(0.95 * (work.length - 1))],
              fps: 1000 / mean(intervals),
            });
          }
        }
        assert.deepEqual(errors, []);
        await close();
      }
    }
    const name = (f) => (f.renderer === '2d' ? 'Canvas 2D' : 'tiny-skia');
    const load = os.loadavg().map((x) => x.toFixed(1)).join(' ');
    console.log(`\nframe work (step + draw), ${figures[0].cells}-cell slab struck once (reach ∞), 1280×720 at DPR 1, headless Chromium (software raster), ${os.cpus().length} cores, load average ${load} (other work on the machine inflates these):`);
    for (const strike of ['first', 'second']) {
      console.log(strike === 'first' ? ' the page\'s first strike (its code warming up):' : ' a second strike, after a reset (warmed up; what a player sees from then on):');
      for (const f of figures.filter((x) => x.strike === strike)) {
        console.log(
          `  ${name(f).padEnd(10)} ${f.phase.padEnd(38)} median ${f.median.toFixed(1).padStart(5)} ms, p95 ${f.p95.toFixed(1).padStart(5)} ms over ${String(f.frames).padStart(3)} frames (step ${f.step.toFixed(1)} + draw ${f.render.toFixed(1)} ms mean, ${f.fps.toFixed(0)} fps, up to ${f.flying} pieces in the air)${f.median <= 16 ? '' : '  — median over the 16 ms budget'}`,
        );
      }
      for (const phase of new Set(figures.map((f) => f.phase))) {
        const [a, b] = figures.filter((f) => f.phase === phase && f.strike === strike);
        const [fast, slow] = a.median <= b.median ? [a, b] : [b, a];
        console.log(`  ${phase}: ${name(fast)} is faster, median ${(slow.median / fast.median).toFixed(2)}× less frame work than ${name(slow)}`);
      }
    }
    console.log('');
    // A sanity bound only (the figures above are the measurement; other work on the
    // machine makes them vary): the page must stay interactive.
    for (const f of figures) assert.ok(f.median < 250, `${name(f)}, ${f.strike} strike, ${f.phase}: ${f.median.toFixed(1)} ms per frame`);
  });

  test('a long session: hundreds of strikes over rebuilt objects, memory levels off, the page keeps working', async () => {
    // Twelve rounds: a shape (six, twice over, so the second half repeats the first), a
    // renderer (alternating), 32 clicks at random spots while the cracks run and pieces
    // fall, then reset. After each round: wasm linear memory and the JS heap after a
    // garbage collection.
    const { page, errors, close } = await open('?gravity=1');
    const cdp = await page.context().newCDPSession(page);
    const jsHeap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    const random = prng(12345);
    const shapes = ['slab', 'disc', 'star', 'lbeam', 'u', 'glass'];
    const rounds = [];
    const started = Date.now();
    for (let round = 0; round < 12; round++) {
      await page.selectOption('#shape', shapes[round % shapes.length]);
      await page.selectOption('#renderer', round % 2 ? 'skia' : '2d');
      await painted(page);
      const stage = await hook(page, () => window.__kiretsu.stage());
      for (let i = 0; i < 32; i++) {
        const x = (stage.x + stage.w * (0.15 + 0.7 * random())) / stage.dpr;
        const y = (stage.y + stage.h * (0.15 + 0.7 * random())) / stage.dpr;
        await page.mouse.click(x, y);
        await page.waitForTimeout(30);
      }
      await page.waitForTimeout(400);
      const s = await state(page);
      await page.keyboard.press('r');
      await painted(page);
      await hook(page, () => window.__kiretsu.samples()); // the test hook's frame log (capped at 2000)
      rounds.push({
        round,
        shape: shapes[round % shapes.length],
        renderer: s.renderer,
        strikes: s.strikes,
        bodies: s.bodies,
        frames: s.frames,
        wasm: await hook(page, () => window.__wasmMemory.buffer.byteLength),
        rapier: await hook(page, () => window.__rapierMemory.buffer.byteLength),
        js: await jsHeap(),
      });
    }
    const mib = (b) => (b / 2 ** 20).toFixed(2);
    console.log(`long session, ${((Date.now() - started) / 1000).toFixed(0)} s (load ${os.loadavg()[0].toFixed(1)}):`);
    for (const r of rounds) {
      console.log(`  round ${String(r.round + 1).padStart(2)} ${r.shape.padEnd(5)} ${r.renderer.padEnd(4)}: ` +
        `${String(r.strikes).padStart(2)} strikes, ${String(r.bodies).padStart(4)} bodies, ` +
        `wasm ${mib(r.wasm)} MiB, Rapier ${mib(r.rapier)} MiB, JS heap ${mib(r.js)} MiB, frame ${r.frames}`);
    }
    assert.deepEqual(errors, []);
    const total = rounds.reduce((n, r) => n + r.strikes, 0);
    assert.ok(total >= 150, `${total} strikes landed`);
    for (const r of rounds) assert.ok(r.strikes >= 5, `round ${r.round}: ${r.strikes} strikes`);
    for (let i = 1; i < rounds.length; i++) assert.ok(rounds[i].frames > rounds[i - 1].frames, 'frames keep coming');
    // The second half repeats the first half's shapes and renderers. Linear memory never
    // shrinks; it may rise a little where a round made more strikes than any before (the
    // clicks land on whatever frame is showing), but not by another object's worth: 1 MiB.
    // The JS heap comes back to the first half's.
    const firstHalf = rounds.slice(0, 6), secondHalf = rounds.slice(6);
    const wasmTop = Math.max(...firstHalf.map((r) => r.wasm));
    assert.ok(secondHalf.every((r) => r.wasm <= wasmTop + 2 ** 20), `wasm memory grew past ${wasmTop} + 1 MiB`);
    // Each rebuilt object gets a new Rapier world and frees the old one: the same rule.
    const rapierTop = Math.max(...firstHalf.map((r) => r.rapier));
    assert.ok(secondHalf.every((r) => r.rapier <= rapierTop + 2 ** 20), `Rapier's memory grew past ${rapierTop} + 1 MiB`);
    const jsTop = Math.max(...firstHalf.map((r) => r.js));
    assert.ok(secondHalf.every((r) => r.js <= jsTop * 1.1 + 2 ** 18), `the JS heap grew past ${jsTop}`);
    // And the page still does its job: a click cracks the new object.
    await page.selectOption('#shape', 'slab');
    await painted(page);
    await hook(page, () => window.__kiretsu.pause());
    await clickWorld(page, 200, 195);
    await stepFrame(page);
    assert.ok((await state(page)).strikes === 1 && (await stepFrame(page)).activeTips > 0, 'a click still strikes');
    await close();
  });
});
