//! Scale (issue 7): the cell limit refuses oversized patterns up front with the estimated
//! count, the estimate is honest, and an object's memory stays within a stated bound per
//! cell — built, and shattered into single cells with the whole event log kept.
//!
//! `cargo test` (debug) checks the bound on a 10k-cell object; `cargo test --release
//! --test scale` checks it on ~1M cells. `scripts/fuzz.sh scale` (the `scale` example)
//! prints the 1M-cell figures: time, `heap_bytes()` and peak RSS per stage.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

use kiretsu::{Error, Fracture, Options, MAX_CELLS};

/// Heap bytes per cell of a freshly built object (pattern and empty world).
const BUILT_BYTES_PER_CELL: usize = 512;
/// Heap bytes per cell once a strike of unlimited reach has cracked every edge (one
/// strike's distances, crack state, a body per cell, and every event kept).
const SHATTERED_BYTES_PER_CELL: usize = 2048;

fn square(side: f64) -> Vec<[f64; 2]> {
    vec![[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]]
}

fn estimate_refused(outline: &[[f64; 2]], cell_size: f64) -> u64 {
    let options = Options {
        cell_size,
        ..Options::default()
    };
    match Fracture::new(outline, &options) {
        Err(Error::TooManyCells { estimated, limit }) => {
            assert_eq!(limit, MAX_CELLS);
            estimated
        }
        other => panic!("cell size {cell_size}: expected TooManyCells, got {other:?}"),
    }
}

#[test]
fn the_cell_limit_refuses_with_the_estimated_count() {
    // A 1000 × 1000 square at a cell size that gives just over MAX_CELLS.
    let t = std::time::Instant::now();
    let e = Fracture::new(
        &square(1000.0),
        &Options {
            cell_size: 0.59,
            ..Options::default()
        },
    )
    .unwrap_err();
    assert!(
        t.elapsed().as_millis() < 100,
        "refused before any work, even in debug"
    );
    assert_eq!(
        e,
        Error::TooManyCells {
            estimated: 2_010_917,
            limit: MAX_CELLS
        }
    );
    assert_eq!(
        e.to_string(),
        "the cell size is too small: the pattern would have about 2010917 cells, \
         more than the limit of 2000000"
    );
}

#[test]
fn the_cell_limit_scales_to_absurd_requests() {
    // A billion and a trillion cells: refused at once, with the count.
    assert_eq!(
        estimate_refused(&square(1000.0), 0.026_457_513),
        1_000_000_009
    );
    assert!(estimate_refused(&square(1e6), 0.0265) > 1_000_000_000_000);
}

#[test]
fn the_estimate_is_honest() {
    // The estimate scales as 1/r²: read it off the refusal at r0, predict the count at a
    // buildable r1, and build. (For outlines that fill little of their bounding box the
    // refusal names the sampler's grid instead: see
    // `outline_thin_sliver_is_refused_by_its_bounding_box` in tests/hostile.rs.)
    let outline = square(200.0);
    let r0 = 0.02;
    let n0 = estimate_refused(&outline, r0) as f64;
    let r1 = 2.0;
    let predicted = n0 * (r0 / r1) * (r0 / r1);
    let f = Fracture::new(
        &outline,
        &Options {
            cell_size: r1,
            ..Options::default()
        },
    )
    .unwrap();
    let actual = f.pattern().cells().len() as f64;
    assert!(
        (actual / predicted - 1.0).abs() < 0.15,
        "predicted {predicted:.0} cells, built {actual}"
    );
}

#[test]
fn memory_per_cell_is_bounded() {
    let cells = if cfg!(debug_assertions) {
        10_000.0
    } else {
        1_000_000.0
    };
    let r = 10.0;
    let side = (cells / 0.62f64).sqrt() * r;
    let mut f = Fracture::new(
        &square(side),
        &Options {
            cell_size: r,
            step_size: 50.0,
            ..Options::default()
        },
    )
    .unwrap();
    let n = f.pattern().cells().len();
    assert!(
        (n as f64 / cells - 1.0).abs() < 0.1,
        "{n} cells, wanted about {cells}"
    );
    let built = f.heap_bytes() / n;
    assert!(
        built <= BUILT_BYTES_PER_CELL,
        "{built} B/cell built > {BUILT_BYTES_PER_CELL}"
    );
    f.strike([side / 2.0, side / 2.0], [0.0, -1.0], None)
        .unwrap();
    f.seek(4.0 * side).unwrap();
    assert_eq!(
        f.cracked_edges().len(),
        f.pattern().edges().len(),
        "shattered"
    );
    let shattered = f.heap_bytes() / n;
    assert!(
        shattered <= SHATTERED_BYTES_PER_CELL,
        "{shattered} B/cell shattered > {SHATTERED_BYTES_PER_CELL}"
    );
}

#[test]
fn one_cell_objects_and_huge_cells_are_fine() {
    // The opposite end: a cell size far larger than the object makes one cell.
    for r in [1e3, 1e9, 1e300, f64::MAX] {
        let f = Fracture::new(
            &square(100.0),
            &Options {
                cell_size: r,
                ..Options::default()
            },
        )
        .unwrap();
        assert_eq!(f.pattern().cells().len(), 1, "cell size {r}");
        f.pattern().check_invariants().unwrap();
    }
}
