//! What the fuzz targets share: the size caps that keep an iteration fast, and the checks
//! every fracture object must pass after any call.

use std::collections::HashSet;

use kiretsu::scenario::{state_json, OutlineSpec};
use kiretsu::{Fracture, Model, ToOutline};

/// The most outline points a fuzz input may have (all rings together).
pub const MAX_POINTS: usize = 64;
/// The most cells a fuzz input may ask for (estimated as the core does, before building).
pub const MAX_FUZZ_CELLS: f64 = 5_000.0;
/// The most steps one action may take.
pub const MAX_STEPS: u64 = 200;
/// The most actions one input may have.
pub const MAX_ACTIONS: usize = 64;

/// Whether an outline (one ring or rings) and cell size are small enough to fuzz
/// quickly: at most [`MAX_POINTS`] points and about [`MAX_FUZZ_CELLS`] cells. Inputs that
/// are not valid outlines or cell sizes pass (they are refused quickly by the core itself).
pub fn small_enough(outline: &OutlineSpec, cell_size: f64) -> bool {
    let points = match outline {
        OutlineSpec::Ring(ring) => ring.len(),
        OutlineSpec::Rings(rings) => rings.iter().map(Vec::len).sum(),
    };
    if points > MAX_POINTS {
        return false;
    }
    let Ok(o) = outline.to_outline() else {
        return true;
    };
    if !(cell_size.is_finite() && cell_size > 0.0) {
        return true;
    }
    let (min, max) = o.bounds();
    let r = cell_size;
    // The core's own estimate (sampling): 0.70 sites per r² of area, and the sampler's
    // background grid of cell r/√2 over the bounding box.
    let cells = o.area() * 0.70 / (r * r);
    let grid = ((max.x - min.x) / r * std::f64::consts::SQRT_2 + 1.0)
        * ((max.y - min.y) / r * std::f64::consts::SQRT_2 + 1.0);
    cells <= MAX_FUZZ_CELLS && grid <= 16.0 * MAX_FUZZ_CELLS
}

/// The pattern's invariants (it is immutable: once per object is enough).
pub fn check_pattern(f: &Fracture) {
    if let Err(e) = f.pattern().check_invariants() {
        panic!("pattern invariants: {e}");
    }
}

/// What must hold for any fracture object at any time; panics (a fuzz crash) otherwise.
pub fn check_fracture(f: &Fracture) {
    let p = f.pattern();
    let t = f.time();
    assert!(t >= 0.0, "time {t} is negative");
    // Bodies partition the cells; exactly one is the main body.
    let bodies = f.bodies();
    assert_eq!(
        bodies.iter().filter(|b| b.main).count(),
        1,
        "exactly one main body"
    );
    assert_eq!(
        bodies.iter().map(|b| b.cells.len()).sum::<usize>(),
        p.cells().len(),
        "bodies partition the cells"
    );
    let cell_bodies = f.cell_bodies();
    for (b, body) in bodies.iter().enumerate() {
        for &c in &body.cells {
            assert_eq!(cell_bodies[c as usize], b as u32, "cell {c} body");
        }
    }
    // Events are in time order and all before now.
    let events = f.events().to_vec();
    for w in events.windows(2) {
        assert!(w[0].time <= w[1].time, "events out of order");
    }
    if let Some(last) = events.last() {
        assert!(last.time < t || t.is_nan(), "an event from the future");
    }
    // Cracked edges: a front summing to 1 (break points) or both ends reached (nodes).
    for e in f.cracked_edges() {
        let [a, b] = f.edge_front(e);
        match f.model() {
            Model::BreakPoints => assert!((a + b - 1.0).abs() < 1e-9, "edge {e} front {a} + {b}"),
            Model::Nodes => assert_eq!([a, b], [1.0, 1.0], "edge {e}"),
        }
    }
    for (e, [a, b]) in f.partial_edges() {
        assert!(
            (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b),
            "edge {e} front {a}, {b}"
        );
    }
    for tip in f.tips() {
        assert!(
            tip.pos.is_finite(),
            "tip on edge {} at {:?}",
            tip.edge,
            tip.pos
        );
    }
}

/// The set of edges cracked now (for "cracks never heal as time moves forward").
pub fn cracked_set(f: &Fracture) -> HashSet<u32> {
    f.cracked_edges().into_iter().collect()
}

/// Asserts that `call` either succeeded or, having failed, changed nothing.
pub fn refused_changes_nothing<T, E: std::fmt::Display>(
    f: &mut Fracture,
    call: impl FnOnce(&mut Fracture) -> Result<T, E>,
) -> Option<T> {
    let before = state_json(f);
    match call(f) {
        Ok(x) => Some(x),
        Err(e) => {
            let message = e.to_string();
            assert!(!message.is_empty(), "an error without words");
            assert!(
                state_json(f) == before,
                "a refused call ({message}) changed the state"
            );
            None
        }
    }
}
