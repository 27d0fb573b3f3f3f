//! The native side of `npm run bench:wasm` (tests/wasm/bench-run.mjs): the same
//! measurements as the wasm benchmark, made with the core directly, printed as one JSON
//! line, so one run shows wasm beside native. `cargo run --release --example wasm_peer`.
//!
//! The per-frame queries do what `src/wasm/` does for JS: fill reused buffers with the
//! body of each cell, the main flags, the crack segments and the tips, and drain the events.
//! The body geometry of every fragment is what `src/wasm/geometry.rs` computes for
//! `massProperties`, `bodyOutline` and `convexParts` (without the copies into JS).

use std::time::Instant;

use kiretsu::{
    BodiesGeometry, EventKind, Fracture, Frame, Geometry, Model, Options, Pattern, Polygons,
};

const CELL: f64 = 10.0;

/// One run's frame times and query times, in milliseconds.
type Run = (Vec<f64>, Vec<f64>);

fn side(cells: f64) -> f64 {
    (cells / 0.6495).sqrt() * CELL
}

fn square(cells: f64) -> Vec<[f64; 2]> {
    let s = side(cells);
    vec![[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]]
}

fn options() -> Options {
    Options {
        cell_size: CELL,
        seed: 1,
        step_size: CELL,
        model: Model::BreakPoints,
        ..Options::default()
    }
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

fn stats(xs: &[f64]) -> String {
    let mut s = xs.to_vec();
    s.sort_by(f64::total_cmp);
    let q = |p: f64| s[((p * s.len() as f64) as usize).min(s.len() - 1)];
    let mean = s.iter().sum::<f64>() / s.len() as f64;
    format!(
        r#""n":{},"mean":{mean},"p50":{},"p95":{},"max":{},"min":{}"#,
        s.len(),
        q(0.5),
        q(0.95),
        s[s.len() - 1],
        s[0]
    )
}

fn main() {
    let mut builds = Vec::new();
    let mut cells100k = 0;
    let mut baked = Vec::new();
    for _ in 0..5 {
        let t = Instant::now();
        let f = Fracture::new(&square(100_000.0), &options()).expect("the square builds");
        builds.push(ms(t));
        cells100k = f.pattern().cells().len();
        baked = f.pattern().to_bytes();
    }
    // The same object over its baked pattern, as Fracture.fromPattern makes it; and the
    // pattern's load alone.
    let (mut loads, mut patterns) = (Vec::new(), Vec::new());
    for _ in 0..9 {
        let t = Instant::now();
        let pattern = Pattern::from_bytes(&baked).expect("the baked pattern loads");
        patterns.push(ms(t));
        let f = Fracture::from_pattern(pattern, &options()).expect("the object over it");
        loads.push(ms(t));
        assert_eq!(f.pattern().cells().len(), cells100k);
    }
    let pattern_min = patterns.iter().copied().fold(f64::INFINITY, f64::min);

    // The same deterministic run five times; the per-frame minimum filters out the noise
    // of a busy machine (as tests/wasm/bench-run.mjs does).
    let mut runs: Vec<Run> = Vec::new();
    let (mut cells, mut segment_count, mut events, mut body_count) = (0, 0, 0, 0);
    let mut shattered = None;
    for _ in 0..5 {
        let (frames, queries, f, n_segments, n_events) = frames();
        cells = f.pattern().cells().len();
        body_count = f.body_count();
        segment_count = n_segments;
        events = n_events;
        runs.push((frames, queries));
        shattered = Some(f);
    }
    let geometry = shattered.map_or_else(String::new, |f| geometry(&f));
    let min_over = |pick: fn(&Run) -> &Vec<f64>| -> Vec<f64> {
        (0..pick(&runs[0]).len())
            .map(|i| {
                runs.iter()
                    .map(|r| pick(r)[i])
                    .fold(f64::INFINITY, f64::min)
            })
            .collect()
    };
    let frames = min_over(|r| &r.0);
    let queries = min_over(|r| &r.1);
    println!(
        r#"{{"build100k":{{"cells":{cells100k},{}}},"load100k":{{"cells":{cells100k},"pattern":{pattern_min},{}}},"frame10k":{{"cells":{},"crackSegments":{},"events":{events},"bodies":{},"runs":5,{}}},"queries10k":{{{}}},"geometry10k":{{{geometry}}}}}"#,
        stats(&builds),
        stats(&loads),
        cells,
        segment_count,
        body_count,
        stats(&frames),
        stats(&queries),
    )
}

/// The body geometry of every fragment of `f`, as the wasm benchmark asks it, with one kept
/// workspace: the fastest of 7 rounds, as JSON fields.
fn geometry(f: &Fracture) -> String {
    let fragments: Vec<u32> = (0..f.body_count() as u32)
        .filter(|&b| !f.is_main(b))
        .collect();
    let mut g = Geometry::new();
    let (mut ring, mut parts) = (Polygons::new(), Polygons::new());
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let t = Instant::now();
        for &b in &fragments {
            g.body_mass_properties(f, b).expect("a body");
            g.body_outline(f, b, &mut ring).expect("a body");
            g.body_convex_parts(f, b, 8, Frame::Centroid, &mut parts)
                .expect("a body");
        }
        best = best.min(ms(t));
    }
    let mut all = BodiesGeometry::new();
    let mut batch = f64::INFINITY;
    for _ in 0..7 {
        let t = Instant::now();
        g.bodies_geometry(f, Some(&fragments), 8, Frame::Centroid, &mut all)
            .expect("bodies");
        batch = batch.min(ms(t));
    }
    format!(
        r#""fragments":{},"runs":7,"total":{best},"batch":{batch}"#,
        fragments.len()
    )
}

/// One run of frames at 10k cells: the strike, then step + queries until the tips stop.
/// Returns the frame and query times, the object, the segments and events counted.
fn frames() -> (Vec<f64>, Vec<f64>, Fracture, usize, usize) {
    let mut f = Fracture::new(&square(10_000.0), &options()).expect("the square builds");
    let s = side(10_000.0);
    f.strike([s / 2.0, s - 1.0], [0.0, -1.0], None)
        .expect("inside");
    let (mut whole_len, mut whole_events) = (0, 0);
    let (mut bodies, mut main, mut segments, mut tips) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut frames, mut queries) = (Vec::new(), Vec::new());
    let mut events = 0;
    for _ in 0..10_000 {
        let t0 = Instant::now();
        f.step();
        let t1 = Instant::now();
        let p = f.pattern();
        bodies.clear();
        bodies.extend((0..p.cells().len() as u32).map(|c| f.cell_body(c)));
        main.clear();
        main.extend((0..f.body_count() as u32).map(|b| u8::from(f.is_main(b))));
        // Whole cracks accumulate: append those of the new events (as src/wasm/cracks.rs does).
        segments.truncate(whole_len);
        for ev in f.events().since(whole_events) {
            if let EventKind::EdgeCracked { edge, .. } = ev.kind {
                let [a, b] = p.edges()[edge as usize].nodes.map(|n| p.node(n));
                segments.extend([a.x, a.y, b.x, b.y]);
            }
        }
        whole_events = f.events().len();
        whole_len = segments.len();
        for (e, front) in f.partial_edges() {
            let nodes = p.edges()[e as usize].nodes;
            for i in 0..2 {
                if front[i] > 0.0 {
                    let a = p.node(nodes[i]);
                    let b = a + (p.node(nodes[1 - i]) - a) * front[i];
                    segments.extend([a.x, a.y, b.x, b.y]);
                }
            }
        }
        tips.clear();
        for t in f.tips() {
            tips.extend([t.pos.x, t.pos.y, if t.moving { 1.0 } else { 0.0 }]);
        }
        let n = f.drain_events().len();
        let t2 = Instant::now();
        frames.push((t2 - t0).as_secs_f64() * 1e3);
        queries.push((t2 - t1).as_secs_f64() * 1e3);
        events += n;
        if tips.is_empty() && f.time() > 2.0 * CELL {
            break;
        }
    }
    let n = segments.len() / 4;
    (frames, queries, f, n, events)
}
