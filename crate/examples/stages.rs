//! The native side of `npm run bench` (scripts/bench.sh): kiretsu's stages timed one by
//! one at several sizes, printed as one JSON document on stdout (progress on stderr).
//!
//! ```text
//! cargo run --release --example stages -- --sizes 1000,4000,16000,64000,256000 --repeat 7
//! ```
//!
//! The job is the one the browser page (web/bench/page.js) gives the wasm package and the
//! JavaScript peer: a square of side `sqrt(N / 0.6495) · cell_size` (≈ N cells of
//! kiretsu's Bridson sampler), cell size 10, seed 1, model A (node separation, as the
//! peer), α = β = γ = 1, a strike at the top centre pointing down with unlimited reach,
//! Δd = cell size. Stages (times in ms, median and min–max over the repeats):
//!
//! - `pattern`: `Fracture::new` — sampling, Delaunay, clipped Voronoi cells, crack graph
//!   and the empty timeline (the core has no public sampler, so sampling is not split off);
//! - `propagate_all`: strike + `step()` until every reachable node has separated (the
//!   number of steps is found once beforehand from the nodes' reach times);
//! - `one_step`: strike + the first `step()` (what a click pays);
//! - `render`: one 1280×720 frame mid-propagation through a kept `render::Renderer` and
//!   pixmap (as `Fracture.render` does in wasm), after a step;
//! - `end_to_end`: `Fracture::new` + strike + the steps of `propagate_all`.
//!
//! Options: `--sizes a,b,…`, `--repeat N` (default 7), `--large-repeat M` (repeats for
//! sizes ≥ 200,000; default min(N, 3)), `--warmup W` (default 1). Or `--serve`: commands
//! on stdin, one JSON line each on stdout (see [`serve`]); web/bench/run.mjs uses it to
//! interleave native repetitions with the browser's.

use std::time::Instant;

use kiretsu::render::{Pixmap, Renderer, Style, View};
use kiretsu::{Fracture, Model, Options};
use serde_json::{json, Value};

const CELL: f64 = 10.0;
/// Sites per cell_size² of kiretsu's Bridson sampler (k = 30) in a large square.
const DENSITY: f64 = 0.6495;
const LARGE: usize = 200_000;
const RENDER: (u32, u32) = (1280, 720);

fn side(cells: f64) -> f64 {
    (cells / DENSITY).sqrt() * CELL
}

fn options() -> Options {
    Options {
        cell_size: CELL,
        seed: 1,
        step_size: CELL,
        model: Model::Nodes,
        ..Options::default()
    }
}

fn strike(f: &mut Fracture, side: f64) {
    f.strike([side / 2.0, side - 1.0], [0.0, -1.0], None)
        .expect("the top centre is inside");
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

fn stats(xs: &[f64]) -> Value {
    let mut s = xs.to_vec();
    s.sort_by(f64::total_cmp);
    let m = s.len() / 2;
    let median = if s.len() % 2 == 1 {
        s[m]
    } else {
        (s[m - 1] + s[m]) / 2.0
    };
    let r = |x: f64| (x * 1e4).round() / 1e4;
    json!({"median_ms": r(median), "min_ms": r(s[0]), "max_ms": r(s[s.len() - 1]), "runs": s.len(), "samples_ms": s.iter().map(|&x| r(x)).collect::<Vec<_>>()})
}

struct Args {
    sizes: Vec<usize>,
    repeat: usize,
    large_repeat: Option<usize>,
    warmup: usize,
}

fn args() -> Args {
    let mut a = Args {
        sizes: vec![1_000, 4_000, 16_000, 64_000, 256_000],
        repeat: 7,
        large_repeat: None,
        warmup: 1,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || {
            it.next().unwrap_or_else(|| {
                eprintln!("stages: {flag} needs a value");
                std::process::exit(2)
            })
        };
        let num = |v: &str| -> usize {
            v.trim().parse().unwrap_or_else(|_| {
                eprintln!("stages: bad number {v:?}");
                std::process::exit(2)
            })
        };
        match flag.as_str() {
            "--sizes" => a.sizes = value().split(',').map(num).collect(),
            "--repeat" => a.repeat = num(&value()),
            "--large-repeat" => a.large_repeat = Some(num(&value())),
            "--warmup" => a.warmup = num(&value()),
            _ => {
                eprintln!("usage: stages [--sizes 1000,4000] [--repeat 7] [--large-repeat 3] [--warmup 1]");
                std::process::exit(2)
            }
        }
    }
    if a.repeat == 0 || a.sizes.contains(&0) {
        eprintln!("stages: repeats and sizes must be positive");
        std::process::exit(2)
    }
    a
}

/// What the full propagation comes to, found once per size (untimed): the steps it
/// takes, and the counts every contender reports.
struct Outcome {
    steps: u64,
    reached: usize,
    bodies: usize,
    cracked: usize,
    last_reach: f64,
}

fn outcome(base: &Fracture, side: f64) -> Outcome {
    let mut f = base.clone();
    strike(&mut f, side);
    f.propagate(1e15).expect("a finite distance");
    let p = f.pattern();
    let times: Vec<f64> = (0..p.node_count() as u32)
        .filter_map(|n| f.node_reached_at(n))
        .collect();
    let last_reach = times.iter().copied().fold(0.0, f64::max);
    // n steps land on n·Δd exactly; a node is reached once its time is < the world time.
    let steps = (last_reach / CELL).floor() as u64 + 1;
    let mut g = base.clone();
    strike(&mut g, side);
    for _ in 0..steps {
        g.step();
    }
    let reached = (0..p.node_count() as u32)
        .filter(|&n| g.node_reached_at(n).is_some_and(|t| t < g.time()))
        .count();
    assert_eq!(
        reached,
        times.len(),
        "stepping reaches every reachable node"
    );
    Outcome {
        steps,
        reached,
        bodies: g.body_count(),
        cracked: g.cracked_edges().len(),
        last_reach,
    }
}

const STAGES: [&str; 5] = [
    "pattern",
    "propagate_all",
    "one_step",
    "render",
    "end_to_end",
];

/// One size: the square, its counts and what the full propagation comes to.
struct Job {
    target: usize,
    side: f64,
    square: [[f64; 2]; 4],
    cells: usize,
    nodes: usize,
    edges: usize,
    o: Outcome,
    pixmap: Pixmap,
}

impl Job {
    fn new(target: usize) -> Job {
        let side = side(target as f64);
        let square = [[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]];
        let base = Fracture::new(&square, &options()).expect("the square builds");
        let p = base.pattern();
        let (cells, nodes, edges) = (p.cells().len(), p.node_count(), p.edges().len());
        let o = outcome(&base, side);
        Job {
            target,
            side,
            square,
            cells,
            nodes,
            edges,
            o,
            pixmap: Pixmap::new(RENDER.0, RENDER.1).expect("a pixmap"),
        }
    }

    fn info(&self) -> Value {
        let o = &self.o;
        json!({
            "target": self.target, "side": self.side, "cells": self.cells, "nodes": self.nodes,
            "edges": self.edges, "steps": o.steps, "reached": o.reached, "bodies": o.bodies,
            "cracked": o.cracked, "last_reach": o.last_reach,
        })
    }

    /// One repetition of every stage, in the order of [`STAGES`]; times in ms.
    fn rep(&mut self) -> [f64; 5] {
        let (side, steps, mut t) = (self.side, self.o.steps, [0.0; 5]);
        // pattern, then propagate_all on the object just built (as the page does)
        let t0 = Instant::now();
        let mut f = Fracture::new(&self.square, &options()).expect("the square builds");
        t[0] = ms(t0);
        assert_eq!(f.pattern().cells().len(), self.cells, "deterministic");
        let t0 = Instant::now();
        strike(&mut f, side);
        for _ in 0..steps {
            f.step();
        }
        t[1] = ms(t0);
        assert_eq!(f.body_count(), self.o.bodies);
        drop(f);
        // one_step, then render mid-propagation on the same object, its renderer warmed
        // on the frame before (`Fracture.render` in wasm keeps one renderer per object)
        let mut renderer = Renderer::new();
        let style = Style::default();
        let mut f = Fracture::new(&self.square, &options()).expect("the square builds");
        let t0 = Instant::now();
        strike(&mut f, side);
        f.step();
        t[2] = ms(t0);
        for _ in 1..steps / 2 {
            f.step();
        }
        let view = View::of(&f, RENDER.0, RENDER.1);
        renderer.render_into(&mut self.pixmap, &f, &style, &view, &[]);
        f.step();
        let t0 = Instant::now();
        renderer.render_into(&mut self.pixmap, &f, &style, &view, &[]);
        t[3] = ms(t0);
        drop(f);
        // end_to_end
        let t0 = Instant::now();
        let mut f = Fracture::new(&self.square, &options()).expect("the square builds");
        strike(&mut f, side);
        for _ in 0..steps {
            f.step();
        }
        t[4] = ms(t0);
        assert_eq!(f.body_count(), self.o.bodies);
        t
    }
}

/// `--serve`: one command a line on stdin, one JSON line back on stdout, so a driver can
/// interleave native repetitions with the browser's: `prepare N` (the size's counts),
/// `rep N` (one repetition of every stage, `{stage: ms}`).
fn serve() {
    use std::io::{BufRead, Write};
    let mut jobs: Vec<Job> = Vec::new();
    let stdout = std::io::stdout();
    for line in std::io::stdin().lock().lines() {
        let line = line.expect("stdin");
        let mut words = line.split_whitespace();
        let (Some(cmd), Some(n)) = (words.next(), words.next().and_then(|w| w.parse().ok())) else {
            eprintln!("stages: bad command {line:?}");
            std::process::exit(2)
        };
        let i = match jobs.iter().position(|j| j.target == n) {
            Some(i) => i,
            None => {
                jobs.push(Job::new(n));
                jobs.len() - 1
            }
        };
        let out = match cmd {
            "prepare" => jobs[i].info(),
            "rep" => {
                let t = jobs[i].rep();
                Value::Object(
                    STAGES
                        .iter()
                        .zip(t)
                        .map(|(s, x)| (s.to_string(), json!(x)))
                        .collect(),
                )
            }
            _ => {
                eprintln!("stages: unknown command {cmd:?}");
                std::process::exit(2)
            }
        };
        let mut w = stdout.lock();
        writeln!(w, "{out}").expect("stdout");
        w.flush().expect("stdout");
    }
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("--serve") {
        return serve();
    }
    let a = args();
    let mut results = Vec::new();
    for &n in &a.sizes {
        let repeat = if n >= LARGE {
            a.large_repeat.unwrap_or(a.repeat.min(3))
        } else {
            a.repeat
        };
        let mut job = Job::new(n);
        let mut t: Vec<Vec<f64>> = vec![Vec::new(); STAGES.len()];
        for rep in 0..a.warmup + repeat {
            let times = job.rep();
            if rep >= a.warmup {
                for (xs, x) in t.iter_mut().zip(times) {
                    xs.push(x);
                }
            }
        }
        let med = |i: usize| stats(&t[i])["median_ms"].clone();
        eprintln!(
            "native {} cells (target {n}), {} nodes, {} edges, {} steps: pattern {} ms, propagate_all {} ms, one_step {} ms, render {} ms, end_to_end {} ms ({repeat} runs)",
            job.cells,
            job.nodes,
            job.edges,
            job.o.steps,
            med(0),
            med(1),
            med(2),
            med(3),
            med(4)
        );
        let mut r = job.info();
        r["repeat"] = json!(repeat);
        r["stages"] = Value::Object(
            STAGES
                .iter()
                .zip(&t)
                .map(|(s, xs)| (s.to_string(), stats(xs)))
                .collect(),
        );
        results.push(r);
    }
    let doc = json!({
        "contender": "kiretsu-native",
        "config": {
            "cell_size": CELL, "seed": 1, "model": "nodes", "material": [1.0, 1.0, 1.0],
            "step": CELL, "density": DENSITY, "warmup": a.warmup, "repeat": a.repeat,
            "render": [RENDER.0, RENDER.1],
            "strike": "top centre (side/2, side-1), direction (0,-1), y up, unlimited reach",
            "profile": if cfg!(debug_assertions) { "debug" } else { "release" },
        },
        "results": results,
    });
    println!("{doc}");
}
