//! The 1M-cell object of issue 7 (too slow for `cargo test`; run by `scripts/fuzz.sh scale`):
//!
//! ```text
//! cargo run --release --example scale [CELLS]
//! ```
//!
//! Builds a square of about CELLS cells (default 1,000,000), strikes it in the middle with
//! unlimited reach and runs the cracks until nothing is left to crack, reporting times,
//! `Fracture::heap_bytes()` and the process's peak resident memory at each stage. It exits
//! non-zero when the object is over the memory bounds (`BUILT_BYTES_PER_CELL`,
//! `SHATTERED_BYTES_PER_CELL`), and
//! checks that the cell limit refuses a pattern of `MAX_CELLS` + 1% with the estimate.

use std::time::Instant;

use kiretsu::{Error, Fracture, Model, Options, MAX_CELLS};

/// The stated memory bounds, in heap bytes per cell: a freshly built object, and one
/// shattered into single cells by a strike of unlimited reach (its distances, crack
/// state, bodies and the whole event log included). Also checked, on a smaller object,
/// by `crate/tests/scale.rs`.
const BUILT_BYTES_PER_CELL: usize = 512;
/// See [`BUILT_BYTES_PER_CELL`].
const SHATTERED_BYTES_PER_CELL: usize = 2048;

/// The process's peak resident set (VmHWM) in MiB, where /proc has it.
fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

fn mib(bytes: usize) -> f64 {
    bytes as f64 / (1024.0 * 1024.0)
}

fn report(stage: &str, f: &Fracture, secs: f64) {
    let cells = f.pattern().cells().len();
    println!(
        "{stage:<28} {secs:>8.2} s   heap {:>8.1} MiB  ({:>4} B/cell)   peak RSS {:>8.1} MiB",
        mib(f.heap_bytes()),
        f.heap_bytes() / cells,
        peak_rss_mib().unwrap_or(f64::NAN),
    );
}

fn main() {
    let cells: f64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("CELLS is a number"))
        .unwrap_or(1_000_000.0);
    let cell_size = 10.0;
    // Bridson at k = 30 packs about 0.62 sites per r² in a square this size (measured;
    // the core's estimate assumes 0.70).
    let side = (cells / 0.62).sqrt() * cell_size;
    let square = [[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]];
    let options = Options {
        cell_size,
        seed: 1,
        model: Model::BreakPoints,
        step_size: 10.0,
        ..Options::default()
    };

    // The limit: a cell size giving MAX_CELLS + 1% is refused before any work.
    let r = cell_size * (cells * 0.70 / 0.62 / (MAX_CELLS as f64 * 1.01)).sqrt();
    let t = Instant::now();
    match Fracture::new(
        &square,
        &Options {
            cell_size: r,
            ..options.clone()
        },
    ) {
        Err(Error::TooManyCells { estimated, limit }) => println!(
            "cell limit: refused in {:.1} µs, about {estimated} cells > {limit}",
            t.elapsed().as_secs_f64() * 1e6
        ),
        other => {
            eprintln!("scale: the cell limit did not refuse MAX_CELLS + 1%: {other:?}");
            std::process::exit(1);
        }
    }

    let t = Instant::now();
    let mut f = Fracture::new(&square, &options).expect("the object builds");
    let p = f.pattern();
    println!(
        "object: {} cells, {} nodes, {} edges, side {side:.0}",
        p.cells().len(),
        p.node_count(),
        p.edges().len()
    );
    report("built", &f, t.elapsed().as_secs_f64());
    let built = f.heap_bytes() / f.pattern().cells().len();

    let t = Instant::now();
    f.strike([side / 2.0, side / 2.0], [0.0, -1.0], None)
        .unwrap();
    f.step();
    report("struck, first step", &f, t.elapsed().as_secs_f64());

    let t = Instant::now();
    let mut steps = 0u64;
    let mut slowest = 0.0f64;
    let horizon = 2.0 * side;
    while f.time() < horizon {
        let s = Instant::now();
        f.step();
        let _ = f.drain_events().len();
        slowest = slowest.max(s.elapsed().as_secs_f64());
        steps += 1;
    }
    report("shattered", &f, t.elapsed().as_secs_f64());
    println!(
        "  {steps} steps, slowest {:.2} ms; {} edges cracked, {} bodies",
        slowest * 1e3,
        f.cracked_edges().len(),
        f.body_count()
    );

    let shattered = f.heap_bytes() / f.pattern().cells().len();
    if built > BUILT_BYTES_PER_CELL || shattered > SHATTERED_BYTES_PER_CELL {
        eprintln!(
            "scale: {built} B/cell built, {shattered} B/cell shattered: over the bounds of \
             {BUILT_BYTES_PER_CELL} and {SHATTERED_BYTES_PER_CELL}"
        );
        std::process::exit(1);
    }
    println!(
        "within the bounds: {built} ≤ {BUILT_BYTES_PER_CELL} B/cell built, \
         {shattered} ≤ {SHATTERED_BYTES_PER_CELL} B/cell shattered"
    );
}
