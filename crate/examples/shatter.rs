//! One full shattering, timed, for profiling the timeline on its own:
//!
//! ```text
//! cargo run --release --example shatter [CELLS] [a|b] [REPS]
//! valgrind --tool=callgrind --toggle-collect='shatter::shatter' \
//!     target/release/examples/shatter 100000 a 1
//! ```
//!
//! Builds the square of `benches/core.rs` with about CELLS cells (default 100,000), then
//! REPS times (default 5) clones it, strikes it at the top centre with unlimited reach and
//! steps by Δd = cell size until every crack has run (the benchmark's "full shattering"),
//! printing the fastest and median time, the page faults of each shattering (from
//! /proc, where there is one), and after one more (untimed) the object's heap per cell
//! and a digest of its state JSON, so two builds can be shown to compute the same thing.
//! `--toggle-collect` counts only the shattering.

use std::time::Instant;

use kiretsu::scenario::State;
use kiretsu::{Fracture, Model, Options};

const CELL: f64 = 10.0;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let cells: f64 = args.get(1).map_or(100_000.0, |s| s.parse().expect("CELLS"));
    let model = match args.get(2).map_or("a", |s| s.as_str()) {
        "b" => Model::BreakPoints,
        _ => Model::Nodes,
    };
    let reps: usize = args.get(3).map_or(5, |s| s.parse().expect("REPS"));
    let side = (cells / 0.6495).sqrt() * CELL;
    let options = Options {
        cell_size: CELL,
        seed: 1,
        model,
        step_size: CELL,
        ..Options::default()
    };
    let square = [[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]];
    let f = Fracture::new(&square, &options).expect("a square");
    let mut times = Vec::new();
    let mut faults = Vec::new();
    for _ in 0..reps.max(1) {
        let mut g = f.clone();
        let before = minor_faults();
        let start = Instant::now();
        shatter(&mut g, [side / 2.0, side - 1.0], side * 2.0);
        times.push(start.elapsed().as_secs_f64() * 1e3);
        faults.push(match (before, minor_faults()) {
            (Some(a), Some(b)) => (b - a).to_string(),
            _ => "?".into(),
        });
    }
    // Once more, untimed, for the digest: its allocations would change the timed runs'
    // page faults (the allocator keeps what it freed).
    let mut g = f.clone();
    shatter(&mut g, [side / 2.0, side - 1.0], side * 2.0);
    let events = g.events().len();
    let digest = fnv1a(
        serde_json::to_string(&State::of(&g))
            .expect("a state")
            .as_bytes(),
    );
    times.sort_by(f64::total_cmp);
    println!(
        "{} cells, model {model:?}, {events} events: fastest {:.1} ms, median {:.1} ms of {}",
        f.pattern().cells().len(),
        times[0],
        times[times.len() / 2],
        times.len()
    );
    println!("page faults per shattering: {}", faults.join(" "));
    println!(
        "heap after it: {:.0} B/cell",
        g.heap_bytes() as f64 / f.pattern().cells().len() as f64
    );
    println!("state digest: {digest:016x}");
}

/// FNV-1a over `bytes`: enough to tell two states apart.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

#[inline(never)]
fn shatter(f: &mut Fracture, point: [f64; 2], until: f64) {
    f.strike(point, [0.0, -1.0], None).expect("a strike inside");
    while f.time() < until {
        f.step();
    }
}

/// The process's minor page faults so far, where /proc has them.
fn minor_faults() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = &stat[stat.rfind(')')? + 2..];
    rest.split(' ').nth(7)?.parse().ok()
}
