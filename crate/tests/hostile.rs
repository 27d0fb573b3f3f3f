//! Hostile input (issue 7): every bad input to the Rust API and the CLI is refused with an
//! error that names the problem, and a refused call leaves the object exactly as it was
//! and usable.
//!
//! Data-driven, in the style of rust-analyzer: every test is one [`check`] (Rust API) or
//! [`check_cli`] (the `kiretsu` binary) of an input against the exact expected outcome.
//! `docs/hostile-input.md` is the table of these cases; keep the two in step.
//!
//! What [`check`] proves for a call on an existing object: the call returns exactly the
//! expected error; `state_json` is byte-identical before and after (strikes recorded for
//! later times included — a refused strike while looking at the past must not branch
//! history); and the object then behaves exactly like a twin that never saw the call
//! (the same strike and steps give the same `state_json`).
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::kiretsu;

use glam::DVec2;
use kiretsu::scenario::state_json;
use kiretsu::{
    Anchor, Fracture, Frame, Geometry, Material, Mesh, Model, Options, Outline, Polygons, Refine,
    Sampler,
};

/// One call into the API, with its arguments.
#[derive(Clone, Debug)]
enum Call {
    /// `Fracture::new(outline, options)`.
    New(Vec<[f64; 2]>, Options),
    /// `Fracture::new(rings, options)`: the outer ring, then the holes.
    NewRings(Vec<Vec<[f64; 2]>>, Options),
    /// `sampler.sites(outline, cell_size, seed)` for both samplers (a valid outline).
    Sites(Vec<[f64; 2]>, f64),
    /// `strike(point, direction, reach)` on [`object`].
    Strike([f64; 2], [f64; 2], Option<f64>),
    /// `strike_moved(body, offset, angle, point, direction, reach)` on [`object`].
    StrikeMoved(u32, [f64; 2], f64, [f64; 2], [f64; 2], Option<f64>),
    /// `propagate(distance)` on [`object`].
    Propagate(f64),
    /// `seek(time)` on [`object`].
    Seek(f64),
    /// `set_step_size(Δd)` on [`object`].
    SetStepSize(f64),
    /// `set_material(material)` on [`object`].
    SetMaterial(Material),
    /// `refine(body)` on [`object`].
    Refine(u32),
    /// `refine_struck(body, point, direction, reach)` on [`object`].
    RefineStruck(u32, [f64; 2], [f64; 2], Option<f64>),
    /// `refine_debris(body, strike)` on [`object`].
    RefineDebris(u32, u32),
    /// `Geometry::body_outline` of a body of [`object`].
    BodyOutline(u32),
    /// `Geometry::body_mass_properties` of a body of [`object`].
    BodyMass(u32),
    /// `Geometry::body_convex_parts(body, max_vertices, Frame::World)` on [`object`].
    BodyParts(u32, usize),
    /// `Geometry::body_mesh(body, uv_rect)` on [`object`].
    BodyMesh(Option<u32>, Option<(DVec2, DVec2)>),
}

/// The expected outcome: the exact error text, or [`VALID`].
type Expect = &'static str;

/// The call succeeds (for `New`: a pattern that keeps its invariants and takes strikes).
const VALID: Expect = "valid";

fn options(cell_size: f64) -> Options {
    Options {
        cell_size,
        seed: 7,
        material: Material {
            alpha: 2.0,
            beta: 0.2,
            gamma: 1.0,
        },
        model: Model::BreakPoints,
        step_size: 4.0,
        anchors: vec![[5.0, 5.0].into()],
        refine: Some(REFINE),
        ..Options::default()
    }
}

/// The refinement every object is made with (it changes nothing until a body is refined).
const REFINE: Refine = Refine {
    factor: 0.4,
    min_cell_size: 1.0,
    max_depth: 2,
};

fn slab() -> Vec<[f64; 2]> {
    common::rect(200.0, 100.0)
}

/// The object every method call is tried on: two strikes, the second at t = 40, and the
/// view sought back to t = 20 — so a refused call that wrongly branched history (dropping
/// the later strike) or moved time would show in the state.
fn object() -> Fracture {
    let mut f = Fracture::new(&slab(), &options(12.0)).unwrap();
    f.strike([100.0, 99.0], [0.0, -1.0], None).unwrap();
    for _ in 0..10 {
        f.step();
    }
    f.strike([30.0, 10.0], [1.0, 0.3], Some(60.0)).unwrap();
    f.propagate(25.0).unwrap();
    f.seek(20.0).unwrap();
    f
}

/// What a caller does next with an object after a call: strike, step, seek.
fn use_it(f: &mut Fracture) -> String {
    f.strike([150.0, 50.0], [-1.0, 0.0], None)
        .expect("the object takes a normal strike");
    for _ in 0..8 {
        f.step();
    }
    f.seek(f.time() + 30.0).unwrap();
    state_json(f)
}

fn apply(f: &mut Fracture, call: &Call) -> Result<(), kiretsu::Error> {
    match *call {
        Call::New(..) | Call::NewRings(..) | Call::Sites(..) => unreachable!("not a method call"),
        Call::Strike(p, d, r) => f.strike(p, d, r).map(|_| ()),
        Call::StrikeMoved(b, o, a, p, d, r) => f.strike_moved(b, o, a, p, d, r).map(|_| ()),
        Call::Propagate(d) => f.propagate(d),
        Call::Seek(t) => f.seek(t),
        Call::SetStepSize(s) => f.set_step_size(s),
        Call::SetMaterial(m) => f.set_material(m),
        Call::Refine(b) => f.refine(b).map(|_| ()),
        Call::RefineStruck(b, p, d, r) => f.refine_struck(b, p, d, r).map(|_| ()),
        Call::RefineDebris(b, k) => f.refine_debris(b, k).map(|_| ()),
        Call::BodyOutline(b) => Geometry::new().body_outline(f, b, &mut Polygons::new()),
        Call::BodyMass(b) => Geometry::new().body_mass_properties(f, b).map(|_| ()),
        Call::BodyParts(b, max) => {
            let mut parts = Polygons::new();
            Geometry::new().body_convex_parts(f, b, max, Frame::World, &mut parts)
        }
        Call::BodyMesh(b, rect) => Geometry::new().body_mesh(f, b, rect, &mut Mesh::new()),
    }
}

/// Checks one call against its expected outcome (see the module docs).
fn check(call: Call, expect: Expect) {
    if let Call::Sites(points, r) = &call {
        let outline = Outline::new(points).unwrap();
        for sampler in [Sampler::Bridson, Sampler::Darts] {
            match (sampler.sites(&outline, *r, 7), expect) {
                (Ok(sites), VALID) => {
                    assert!(!sites.is_empty(), "{sampler:?}, {call:?}: no sites");
                    for (i, p) in sites.iter().enumerate() {
                        assert!(outline.contains(*p), "{sampler:?}, {call:?}: {p} outside");
                        assert!(sites[..i].iter().all(|q| q.distance(*p) >= *r));
                    }
                }
                (Ok(_), _) => panic!("{sampler:?}, {call:?}: sampled, expected {expect:?}"),
                (Err(e), _) => assert_eq!(e.to_string(), expect, "{sampler:?}, {call:?}"),
            }
        }
        return;
    }
    let built = match &call {
        Call::New(outline, options) => Some(Fracture::new(outline, options)),
        Call::NewRings(rings, options) => Some(Fracture::new(rings, options)),
        _ => None,
    };
    if let Some(result) = built {
        match (result, expect) {
            (Ok(mut f), VALID) => {
                f.pattern()
                    .check_invariants()
                    .unwrap_or_else(|e| panic!("{call:?}: broken pattern: {e}"));
                // It takes a strike at a cell's centroid and steps without trouble.
                let c = f.pattern().cells()[0].centroid;
                f.strike(c.into(), [0.3, -1.0], None).unwrap();
                for _ in 0..5 {
                    f.step();
                }
                f.propagate(f64::MAX).unwrap();
                assert!(state_json(&f).starts_with("{\"time\":"));
            }
            (Ok(_), _) => panic!("{call:?}: built, expected the error {expect:?}"),
            (Err(e), _) => assert_eq!(e.to_string(), expect, "{call:?}"),
        }
        return;
    }
    let mut f = object();
    let before = state_json(&f);
    let result = apply(&mut f, &call);
    if expect == VALID {
        result.unwrap_or_else(|e| panic!("{call:?}: expected success, got {e}"));
        use_it(&mut f);
        return;
    }
    let error = result.expect_err(expect);
    assert_eq!(error.to_string(), expect, "{call:?}");
    assert!(
        state_json(&f) == before,
        "{call:?}: a refused call changed the state"
    );
    assert_eq!(
        use_it(&mut f),
        use_it(&mut object()),
        "{call:?}: not usable"
    );
}

fn new(outline: Vec<[f64; 2]>) -> Call {
    Call::New(outline, options(12.0))
}

/// The slab with these holes.
fn holed(holes: &[&[[f64; 2]]]) -> Call {
    let rings = std::iter::once(slab())
        .chain(holes.iter().map(|h| h.to_vec()))
        .collect();
    Call::NewRings(rings, options(12.0))
}

/// A hole well inside the slab.
const HOLE: &[[f64; 2]] = &[[40.0, 30.0], [80.0, 30.0], [80.0, 70.0], [40.0, 70.0]];

fn with(f: impl FnOnce(&mut Options)) -> Call {
    let mut o = options(12.0);
    f(&mut o);
    Call::New(slab(), o)
}

fn square(side: f64) -> Vec<[f64; 2]> {
    common::rect(side, side)
}

fn material(alpha: f64, beta: f64, gamma: f64) -> Material {
    Material { alpha, beta, gamma }
}

const NAN: f64 = f64::NAN;
const INF: f64 = f64::INFINITY;

// ---- Outlines with holes ----

#[test]
fn holes_either_way_round_and_closed_build() {
    check(holed(&[HOLE]), VALID);
    let reversed: Vec<[f64; 2]> = HOLE.iter().rev().copied().collect();
    let closed = [HOLE, &HOLE[..1]].concat();
    check(
        holed(&[&reversed, &[[120.0, 20.0], [160.0, 20.0], [140.0, 60.0]]]),
        VALID,
    );
    check(holed(&[&closed]), VALID);
}

#[test]
fn hole_smaller_than_a_cell_builds() {
    check(
        holed(&[&[[100.0, 50.0], [101.0, 50.0], [101.0, 51.0]]]),
        VALID,
    );
}

#[test]
fn outline_of_no_rings() {
    check(
        Call::NewRings(vec![], options(12.0)),
        "the outline needs at least 3 points, it has 0",
    );
}

#[test]
fn hole_crossing_the_outer_ring() {
    check(
        holed(&[&[[180.0, 40.0], [220.0, 40.0], [220.0, 60.0], [180.0, 60.0]]]),
        "hole 1 crosses or touches the outer ring",
    );
}

#[test]
fn hole_touching_the_outer_ring_at_a_point() {
    check(
        holed(&[&[[0.0, 50.0], [30.0, 40.0], [30.0, 60.0]]]),
        "hole 1 crosses or touches the outer ring",
    );
}

#[test]
fn hole_touching_another_hole() {
    check(
        holed(&[HOLE, &[[80.0, 50.0], [120.0, 40.0], [120.0, 60.0]]]),
        "holes 1 and 2 cross or touch",
    );
}

#[test]
fn holes_overlapping() {
    check(
        holed(&[HOLE, &[[60.0, 50.0], [120.0, 40.0], [120.0, 60.0]]]),
        "holes 1 and 2 cross or touch",
    );
}

#[test]
fn hole_not_simple() {
    check(
        holed(&[&[[120.0, 20.0], [160.0, 60.0], [160.0, 20.0], [120.0, 60.0]]]),
        "hole 1 intersects itself: edge 0 crosses edge 2",
    );
}

#[test]
fn hole_outside_the_outer_ring() {
    check(
        holed(&[&[[300.0, 20.0], [340.0, 20.0], [320.0, 60.0]]]),
        "hole 1 is not inside the outer ring",
    );
}

#[test]
fn hole_around_the_outer_ring() {
    check(
        holed(&[&[
            [-10.0, -10.0],
            [210.0, -10.0],
            [210.0, 110.0],
            [-10.0, 110.0],
        ]]),
        "hole 1 is not inside the outer ring",
    );
}

#[test]
fn hole_inside_another_hole() {
    check(
        holed(&[HOLE, &[[50.0, 40.0], [60.0, 40.0], [55.0, 50.0]]]),
        "hole 2 lies inside hole 1",
    );
}

#[test]
fn hole_of_two_points() {
    check(
        holed(&[&[[120.0, 20.0], [160.0, 60.0]]]),
        "hole 1 needs at least 3 points, it has 2",
    );
}

#[test]
fn hole_of_zero_area() {
    check(
        holed(&[HOLE, &[[120.0, 20.0], [140.0, 40.0], [160.0, 60.0]]]),
        "hole 2 encloses no area",
    );
}

#[test]
fn hole_with_a_repeated_point() {
    check(
        holed(&[&[[120.0, 20.0], [160.0, 20.0], [160.0, 60.0], [160.0, 20.0]]]),
        "points 1 and 3 of hole 1 are the same point",
    );
}

#[test]
fn hole_with_a_nan_coordinate() {
    check(
        holed(&[&[[120.0, 20.0], [NAN, 20.0], [160.0, 60.0]]]),
        "hole 1 point 1 x is not a finite number",
    );
}

// ---- Outlines ----

#[test]
fn outline_nan_coordinate() {
    check(
        new(vec![[0.0, 0.0], [10.0, 0.0], [NAN, 10.0]]),
        "outline point 2 x is not a finite number",
    );
}

#[test]
fn outline_infinite_coordinate() {
    check(
        new(vec![[0.0, 0.0], [10.0, -INF], [0.0, 10.0]]),
        "outline point 1 y is not a finite number",
    );
}

#[test]
fn outline_empty() {
    check(new(vec![]), "the outline needs at least 3 points, it has 0");
}

#[test]
fn outline_two_points() {
    check(
        new(vec![[0.0, 0.0], [10.0, 0.0]]),
        "the outline needs at least 3 points, it has 2",
    );
}

#[test]
fn outline_collinear_has_zero_area() {
    check(
        new(vec![[0.0, 0.0], [10.0, 0.0], [20.0, 0.0], [5.0, 0.0]]),
        "the outline encloses no area",
    );
}

#[test]
fn outline_bow_tie_is_self_intersecting() {
    check(
        new(vec![[0.0, 0.0], [100.0, 100.0], [100.0, 0.0], [0.0, 100.0]]),
        "the outline intersects itself: edge 0 crosses edge 2",
    );
}

#[test]
fn outline_touching_itself_is_self_intersecting() {
    // A vertex lying on another edge (a "pinched" outline).
    check(
        new(vec![
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 100.0],
            [50.0, 0.0],
            [0.0, 100.0],
        ]),
        "the outline intersects itself: edge 0 crosses edge 3",
    );
}

#[test]
fn outline_folding_back_is_self_intersecting() {
    // A spike that returns along itself: edges 1 and 2 overlap.
    check(
        new(vec![
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 100.0],
            [100.0, 50.0],
            [0.0, 100.0],
        ]),
        "the outline intersects itself: edge 1 crosses edge 2",
    );
}

#[test]
fn outline_repeated_point() {
    check(
        new(vec![
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 100.0],
            [100.0, 0.0],
            [0.0, 100.0],
        ]),
        "outline points 1 and 3 are the same point",
    );
}

#[test]
fn outline_repeated_consecutive_point() {
    check(
        new(vec![[0.0, 0.0], [100.0, 0.0], [100.0, 0.0], [0.0, 100.0]]),
        "outline points 1 and 2 are the same point",
    );
}

#[test]
fn outline_closed_explicitly_is_accepted() {
    // Writing the first point again at the end (as many formats do) closes the polygon:
    // the same object as without the repeat.
    let closed = vec![[0.0, 0.0], [100.0, 0.0], [0.0, 100.0], [0.0, 0.0]];
    check(new(closed.clone()), VALID);
    let mut o = options(12.0);
    o.anchors.clear();
    let a = Fracture::new(&closed, &o).unwrap();
    let b = Fracture::new(&closed[..3], &o).unwrap();
    assert!(state_json(&a) == state_json(&b));
    // Only the last point may close it: a repeat elsewhere is still refused.
    check(
        new(vec![[0.0, 0.0], [0.0, 0.0], [100.0, 0.0], [0.0, 100.0]]),
        "outline points 0 and 1 are the same point",
    );
}

#[test]
fn outline_clockwise_is_accepted() {
    check(
        new(vec![[0.0, 0.0], [0.0, 100.0], [200.0, 100.0], [200.0, 0.0]]),
        VALID,
    );
}

// ---- Huge and tiny outlines: an error or a valid pattern, never a panic or a hang ----

#[test]
fn outline_huge_1e300_is_too_large_to_triangulate() {
    // Its area (1e600) would overflow too; the coordinate is named first.
    let mut o = options(1e299);
    o.anchors.clear();
    check(
        Call::New(square(1e300), o),
        "outline point 1 x is 1e300, beyond ±3.2e60 (2^201), the largest the triangulation \
         can take",
    );
}

#[test]
fn outline_huge_1e100_is_too_large_to_triangulate() {
    // Beyond spade's coordinate range (2^201 ≈ 3.2e60).
    let mut o = options(1e99);
    o.anchors.clear();
    check(
        Call::New(square(1e100), o),
        "outline point 1 x is 1e100, beyond ±3.2e60 (2^201), the largest the triangulation \
         can take",
    );
}

#[test]
fn outline_large_1e50_builds() {
    let mut o = options(1e49);
    o.anchors.clear();
    check(Call::New(square(1e50), o), VALID);
}

#[test]
fn outline_far_from_the_origin_loses_precision() {
    // A 1000-unit triangle at 1e17, where adjacent f64s are 16 apart: the Voronoi
    // arrangement is built from badly rounded points, and is either consistent or refused.
    let o = 1e17;
    let triangle = vec![[o, o], [o + 1000.0, o], [o, o + 1000.0]];
    let mut opts = options(100.0);
    opts.anchors.clear();
    check(Call::New(triangle.clone(), opts.clone()), VALID);
    // Bridson's sites from seed 0 meet a rounding that the arrangement refuses.
    opts.seed = 0;
    opts.sampler = kiretsu::Sampler::Bridson;
    check(
        Call::New(triangle, opts),
        "could not build the pattern: the Voronoi arrangement has more than one outer face; \
         another seed or cell size avoids it",
    );
}

#[test]
fn outline_tiny_1e_300_is_too_small() {
    // Its area would underflow to 0 too; the size is named.
    let mut o = options(1e-301);
    o.anchors.clear();
    check(
        Call::New(square(1e-300), o),
        "the outline is too small to triangulate: it spans 1e-300, at least 1e-30 is needed",
    );
}

#[test]
fn outline_tiny_1e_100_is_too_small_to_triangulate() {
    // Below spade's coordinate range (2^-142 ≈ 1.8e-43).
    let mut o = options(1e-101);
    o.anchors.clear();
    check(
        Call::New(square(1e-100), o),
        "the outline is too small to triangulate: it spans 1e-100, at least 1e-30 is needed",
    );
}

#[test]
fn outline_at_the_smallest_extent_builds() {
    let mut o = options(kiretsu::MIN_EXTENT / 10.0);
    o.anchors.clear();
    check(Call::New(square(kiretsu::MIN_EXTENT), o), VALID);
}

#[test]
fn outline_small_1e_20_builds() {
    let mut o = options(1e-21);
    o.anchors.clear();
    check(Call::New(square(1e-20), o), VALID);
}

#[test]
fn outline_of_extreme_values_is_refused() {
    let m = f64::MAX;
    let mut o = options(m);
    o.anchors.clear();
    check(
        Call::New(vec![[-m, -m], [m, -m], [0.0, m]], o),
        "outline point 0 x is -1.7976931348623157e308, beyond ±3.2e60 (2^201), the largest \
         the triangulation can take",
    );
}

#[test]
fn outline_thin_sliver_is_refused_by_its_bounding_box() {
    // A needle across a 1e6 × 1e6 box: area 500, about 350 cells at this size, but the
    // sampler's background grid would cover the whole bounding box, so it is refused,
    // saying so (not claiming that many cells).
    let mut o = options(1.0);
    o.anchors.clear();
    check(
        Call::New(vec![[0.0, 0.0], [1e6, 1e6], [1e6, 1e6 + 1e-3]], o),
        "the outline's bounding box is too large for the cell size: the sampler's grid over \
         it would have about 2000002830428 squares, more than the limit of 32000000 (the \
         pattern itself would have about 350 cells)",
    );
}

// ---- Pattern options ----

#[test]
fn cell_size_zero() {
    check(
        with(|o| o.cell_size = 0.0),
        "the cell size must be a positive number, got 0",
    );
}

#[test]
fn cell_size_negative() {
    check(
        with(|o| o.cell_size = -5.0),
        "the cell size must be a positive number, got -5",
    );
}

#[test]
fn cell_size_nan() {
    check(
        with(|o| o.cell_size = NAN),
        "the cell size must be a positive number, got NaN",
    );
}

#[test]
fn cell_size_infinite() {
    check(
        with(|o| o.cell_size = INF),
        "the cell size must be a positive number, got ∞",
    );
}

#[test]
fn cell_size_larger_than_the_object_makes_one_cell() {
    let mut f = Fracture::new(&slab(), &options(1e300)).unwrap();
    assert_eq!(f.pattern().cells().len(), 1);
    f.pattern().check_invariants().unwrap();
    check(with(|o| o.cell_size = 1e300), VALID);
    // One cell has no inner edge: a strike lands, with no root, and cracks nothing.
    assert_eq!(f.strike([100.0, 50.0], [0.0, -1.0], None), Ok(0));
    assert_eq!(f.strikes()[0].root, None);
    f.propagate(1000.0).unwrap();
    assert!(f.cracked_edges().is_empty());
}

#[test]
fn cell_size_too_small_says_how_many_cells() {
    check(
        with(|o| o.cell_size = 0.05),
        "the cell size is too small: the pattern would have about 5600000 cells, \
         more than the limit of 2000000",
    );
}

#[test]
fn cell_size_denormal_saturates_the_estimate() {
    check(
        with(|o| o.cell_size = 5e-324),
        "the cell size is too small: the pattern would have more than 1.8e19 cells, \
         more than the limit of 2000000",
    );
}

// ---- Sites without a pattern (`Sampler::sites`) ----

#[test]
fn sites_cell_size_not_positive() {
    for (r, words) in [(0.0, "0"), (-5.0, "-5"), (NAN, "NaN"), (INF, "∞")] {
        let expect = format!("the cell size must be a positive number, got {words}");
        check(Call::Sites(slab(), r), expect.leak());
    }
}

#[test]
fn sites_cell_size_too_small_says_how_many() {
    check(
        Call::Sites(slab(), 0.05),
        "the cell size is too small: the pattern would have about 5600000 cells, \
         more than the limit of 2000000",
    );
}

#[test]
fn sites_thin_sliver_is_refused_by_its_bounding_box() {
    check(
        Call::Sites(vec![[0.0, 0.0], [1e6, 1e6], [1e6, 1e6 + 1e-3]], 1.0),
        "the outline's bounding box is too large for the cell size: the sampler's grid over \
         it would have about 2000002830428 squares, more than the limit of 32000000 (the \
         pattern itself would have about 350 cells)",
    );
}

#[test]
fn sites_of_extreme_outlines() {
    // A cell size beyond the object (one site), a needle thinner than any grid cell (one
    // site), objects at 1e-20 and 1e50, and one far from the origin.
    check(Call::Sites(slab(), 1e300), VALID);
    check(
        Call::Sites(vec![[0.0, 0.0], [100.0, 0.0], [0.0, 0.01]], 5.0),
        VALID,
    );
    check(Call::Sites(square(1e-20), 1e-21), VALID);
    check(Call::Sites(square(1e50), 1e49), VALID);
    let far: Vec<[f64; 2]> = slab().iter().map(|&[x, y]| [x + 1e15, y - 1e15]).collect();
    check(Call::Sites(far, 12.0), VALID);
}

// ---- Material and step ----

#[test]
fn alpha_zero() {
    check(
        with(|o| o.material.alpha = 0.0),
        "alpha must be a positive number, got 0",
    );
}

#[test]
fn beta_negative() {
    check(
        with(|o| o.material.beta = -1.0),
        "beta must be a positive number, got -1",
    );
}

#[test]
fn gamma_nan() {
    check(
        with(|o| o.material.gamma = NAN),
        "gamma must be a positive number, got NaN",
    );
}

#[test]
fn alpha_infinite() {
    check(
        with(|o| o.material.alpha = INF),
        "alpha must be a positive number, got ∞",
    );
}

#[test]
fn step_zero() {
    check(
        with(|o| o.step_size = 0.0),
        "the step size Δd must be a positive number, got 0",
    );
}

#[test]
fn step_negative() {
    check(
        with(|o| o.step_size = -4.0),
        "the step size Δd must be a positive number, got -4",
    );
}

#[test]
fn step_nan() {
    check(
        with(|o| o.step_size = NAN),
        "the step size Δd must be a positive number, got NaN",
    );
}

#[test]
fn anchor_nan() {
    check(
        with(|o| o.anchors = vec![[5.0, 5.0].into(), [NAN, 1.0].into()]),
        "anchor 1 x is not a finite number",
    );
}

#[test]
fn anchor_outside() {
    check(
        with(|o| o.anchors = vec![[500.0, 5.0].into()]),
        "the anchor 0 point (500, 5) is outside the object",
    );
}

#[test]
fn anchor_just_outside_anchors_the_cell_at_the_surface() {
    // Within half a cell (6) of the outline, as a strike there lands.
    check(with(|o| o.anchors = vec![[-5.0, 50.0].into()]), VALID);
}

fn polyline(points: &[[f64; 2]]) -> Anchor {
    Anchor::Polyline(points.to_vec())
}

#[test]
fn anchor_polyline_of_one_point() {
    check(
        with(|o| o.anchors = vec![polyline(&[[5.0, 5.0]])]),
        "anchor 0 must be a point or a polyline of at least 2 points, got 1 point",
    );
    check(
        with(|o| o.anchors = vec![[5.0, 5.0].into(), polyline(&[])]),
        "anchor 1 must be a point or a polyline of at least 2 points, got 0 points",
    );
}

#[test]
fn anchor_polyline_nan() {
    check(
        with(|o| o.anchors = vec![polyline(&[[0.0, 0.0], [200.0, 0.0], [NAN, 1.0]])]),
        "anchor 0 point 2 x is not a finite number",
    );
    check(
        with(|o| o.anchors = vec![polyline(&[[0.0, 0.0], [200.0, INF]])]),
        "anchor 0 point 1 y is not a finite number",
    );
}

#[test]
fn anchor_polyline_that_misses_the_object() {
    check(
        with(|o| o.anchors = vec![polyline(&[[0.0, -1.0], [200.0, -1.0]])]),
        "anchor 0 touches no cell of the object",
    );
    check(
        with(|o| o.anchors = vec![polyline(&[[1e300, 0.0], [-1e300, 1e300]])]),
        "anchor 0 touches no cell of the object",
    );
}

#[test]
fn anchor_polyline_along_the_foot_and_beyond_it() {
    check(
        with(|o| o.anchors = vec![polyline(&[[0.0, 0.0], [200.0, 0.0]])]),
        VALID,
    );
    check(
        with(|o| o.anchors = vec![polyline(&[[-50.0, 0.0], [250.0, 0.0], [250.0, 100.0]])]),
        VALID,
    );
}

#[test]
fn set_material_alpha_zero() {
    check(
        Call::SetMaterial(material(0.0, 1.0, 1.0)),
        "alpha must be a positive number, got 0",
    );
}

#[test]
fn set_material_beta_nan() {
    check(
        Call::SetMaterial(material(1.0, NAN, 1.0)),
        "beta must be a positive number, got NaN",
    );
}

#[test]
fn set_material_gamma_negative_infinite() {
    check(
        Call::SetMaterial(material(1.0, 1.0, -INF)),
        "gamma must be a positive number, got -∞",
    );
}

#[test]
fn set_step_size_zero() {
    check(
        Call::SetStepSize(0.0),
        "the step size Δd must be a positive number, got 0",
    );
}

#[test]
fn set_step_size_negative() {
    check(
        Call::SetStepSize(-0.5),
        "the step size Δd must be a positive number, got -0.5",
    );
}

#[test]
fn set_step_size_nan() {
    check(
        Call::SetStepSize(NAN),
        "the step size Δd must be a positive number, got NaN",
    );
}

#[test]
fn set_step_size_infinite() {
    check(
        Call::SetStepSize(INF),
        "the step size Δd must be a positive number, got ∞",
    );
}

// ---- Strikes ----

#[test]
fn strike_nan_point() {
    check(
        Call::Strike([NAN, 50.0], [0.0, -1.0], None),
        "strike x is not a finite number",
    );
}

#[test]
fn strike_infinite_point() {
    check(
        Call::Strike([50.0, INF], [0.0, -1.0], None),
        "strike y is not a finite number",
    );
}

#[test]
fn strike_zero_direction() {
    check(
        Call::Strike([50.0, 50.0], [0.0, 0.0], None),
        "the strike direction must be a non-zero, finite vector",
    );
}

#[test]
fn strike_nan_direction() {
    check(
        Call::Strike([50.0, 50.0], [NAN, 1.0], None),
        "the strike direction must be a non-zero, finite vector",
    );
}

#[test]
fn strike_infinite_direction() {
    check(
        Call::Strike([50.0, 50.0], [INF, 0.0], None),
        "the strike direction must be a non-zero, finite vector",
    );
}

#[test]
fn strike_nan_reach() {
    check(
        Call::Strike([50.0, 50.0], [0.0, -1.0], Some(NAN)),
        "the reach must be a positive number (or none), got NaN",
    );
}

#[test]
fn strike_zero_reach() {
    check(
        Call::Strike([50.0, 50.0], [0.0, -1.0], Some(0.0)),
        "the reach must be a positive number (or none), got 0",
    );
}

#[test]
fn strike_negative_reach() {
    check(
        Call::Strike([50.0, 50.0], [0.0, -1.0], Some(-10.0)),
        "the reach must be a positive number (or none), got -10",
    );
}

#[test]
fn strike_infinite_reach_means_unlimited() {
    check(Call::Strike([50.0, 50.0], [0.0, -1.0], Some(INF)), VALID);
    let mut f = object();
    f.strike([50.0, 50.0], [0.0, -1.0], Some(INF)).unwrap();
    assert_eq!(f.strikes().last().unwrap().reach, None);
}

#[test]
fn strike_outside_the_object() {
    // Farther than half a cell (6) from the outline.
    check(
        Call::Strike([-7.0, 50.0], [0.0, -1.0], None),
        "the strike point (-7, 50) is outside the object",
    );
}

#[test]
fn strike_just_outside_lands_on_the_surface() {
    check(Call::Strike([-1.0, 50.0], [0.0, -1.0], None), VALID);
    check(Call::Strike([100.0, 105.9], [0.0, -1.0], None), VALID);
    // Exactly the strike at the nearest surface point.
    let (mut a, mut b) = (object(), object());
    a.strike([-1.0, 50.0], [1.0, 0.0], None).unwrap();
    b.strike([0.0, 50.0], [1.0, 0.0], None).unwrap();
    assert_eq!(use_it(&mut a), use_it(&mut b));
}

#[test]
fn strike_far_outside_the_object() {
    // Huge and tiny numbers are written with an exponent, not in 301 digits.
    check(
        Call::Strike([1e300, -1e300], [0.0, -1.0], None),
        "the strike point (1e300, -1e300) is outside the object",
    );
    check(
        Call::Strike([-5e-324, 1e20], [0.0, -1.0], None),
        "the strike point (-5e-324, 1e20) is outside the object",
    );
}

#[test]
fn strike_on_the_outline_corner() {
    // On the surface: the corner cell.
    for corner in [[0.0, 0.0], [200.0, 0.0], [200.0, 100.0], [0.0, 100.0]] {
        check(Call::Strike(corner, [1.0, 1.0], None), VALID);
    }
}

// ---- Strikes on a moved body ----

#[test]
fn strike_moved_on_a_body_that_does_not_exist() {
    assert_eq!(object().body_count(), 1);
    check(
        Call::StrikeMoved(1, [0.0, 0.0], 0.0, [50.0, 50.0], [0.0, -1.0], None),
        "body 1 does not exist: there is 1 body now (id 0)",
    );
    check(
        Call::StrikeMoved(u32::MAX, [0.0, 0.0], 0.0, [50.0, 50.0], [0.0, -1.0], None),
        "body 4294967295 does not exist: there is 1 body now (id 0)",
    );
}

#[test]
fn strike_moved_with_a_transform_that_is_not_finite() {
    check(
        Call::StrikeMoved(0, [NAN, 0.0], 0.0, [50.0, 50.0], [0.0, -1.0], None),
        "transform dx is not a finite number",
    );
    check(
        Call::StrikeMoved(0, [0.0, -INF], 0.0, [50.0, 50.0], [0.0, -1.0], None),
        "transform dy is not a finite number",
    );
    check(
        Call::StrikeMoved(0, [0.0, 0.0], INF, [50.0, 50.0], [0.0, -1.0], None),
        "transform angle is not a finite number",
    );
}

#[test]
fn strike_moved_with_a_bad_point_direction_or_reach() {
    check(
        Call::StrikeMoved(0, [10.0, 0.0], 0.5, [NAN, 50.0], [0.0, -1.0], None),
        "strike x is not a finite number",
    );
    check(
        Call::StrikeMoved(0, [10.0, 0.0], 0.5, [50.0, 50.0], [0.0, 0.0], None),
        "the strike direction must be a non-zero, finite vector",
    );
    check(
        Call::StrikeMoved(0, [10.0, 0.0], 0.5, [50.0, 50.0], [0.0, 1.0], Some(-1.0)),
        "the reach must be a positive number (or none), got -1",
    );
}

#[test]
fn strike_moved_off_the_body() {
    // The body moved 1000 to the right: the old place is off it, the new one on it.
    check(
        Call::StrikeMoved(0, [1000.0, 0.0], 0.0, [50.0, 50.0], [0.0, -1.0], None),
        "the strike point (50, 50) is not on body 0 where its transform puts it",
    );
    check(
        Call::StrikeMoved(0, [1000.0, 0.0], 0.0, [1050.0, 50.0], [0.0, -1.0], None),
        VALID,
    );
}

/// Strikes `object()` with `direction` and with `same`, which points the same way.
fn same_direction(direction: [f64; 2], same: [f64; 2]) {
    check(Call::Strike([50.0, 50.0], direction, None), VALID);
    let (mut a, mut b) = (object(), object());
    a.strike([50.0, 50.0], direction, None).unwrap();
    b.strike([50.0, 50.0], same, None).unwrap();
    let last = |f: &Fracture| f.strikes().last().unwrap().direction;
    assert_eq!(last(&a), last(&b));
    a.propagate(40.0).unwrap();
    b.propagate(40.0).unwrap();
    assert!(state_json(&a) == state_json(&b), "{direction:?} ≠ {same:?}");
}

#[test]
fn strike_huge_direction_is_normalised() {
    // Finite and non-zero, but |d|² overflows: normalised without squaring.
    same_direction([1e300, 1e300], [1.0, 1.0]);
    same_direction([f64::MAX, -f64::MAX], [1.0, -1.0]);
}

#[test]
fn strike_tiny_direction_is_normalised() {
    // Finite and non-zero, but |d|² underflows to 0.
    same_direction([1e-200, -1e-200], [1.0, -1.0]);
    same_direction([0.0, 5e-324], [0.0, 1.0]);
}

#[test]
fn strike_denormal_reach_is_accepted() {
    check(Call::Strike([50.0, 50.0], [0.0, -1.0], Some(5e-324)), VALID);
}

// ---- Time ----

#[test]
fn seek_negative() {
    check(
        Call::Seek(-1.0),
        "the seek time must be a finite number ≥ 0, got -1",
    );
}

#[test]
fn seek_nan() {
    check(
        Call::Seek(NAN),
        "the seek time must be a finite number ≥ 0, got NaN",
    );
}

#[test]
fn seek_infinite() {
    check(
        Call::Seek(INF),
        "the seek time must be a finite number ≥ 0, got ∞",
    );
}

#[test]
fn seek_negative_zero_is_time_zero() {
    check(Call::Seek(-0.0), VALID);
}

#[test]
fn seek_to_the_largest_time_settles_everything() {
    check(Call::Seek(f64::MAX), VALID);
}

#[test]
fn propagate_negative() {
    check(
        Call::Propagate(-3.0),
        "the propagation distance must be a finite number ≥ 0, got -3",
    );
}

#[test]
fn propagate_nan() {
    check(
        Call::Propagate(NAN),
        "the propagation distance must be a finite number ≥ 0, got NaN",
    );
}

#[test]
fn propagate_infinite() {
    check(
        Call::Propagate(INF),
        "the propagation distance must be a finite number ≥ 0, got ∞",
    );
}

#[test]
fn propagate_past_the_largest_time() {
    // Finite, but time + distance overflows: refused, saying so.
    let mut f = object();
    f.seek(f64::MAX).unwrap();
    let before = state_json(&f);
    let e = f.propagate(f64::MAX).unwrap_err();
    assert_eq!(
        e.to_string(),
        "propagating 1.7976931348623157e308 from time 1.7976931348623157e308 would pass the \
         largest time, 1.7976931348623157e308"
    );
    assert!(state_json(&f) == before);
    let mut f = object();
    check(Call::Propagate(1e308), VALID);
    f.propagate(1e308).unwrap();
    let e = f.propagate(1e308).unwrap_err().to_string();
    assert!(
        e.starts_with("propagating 1e308 from time 1e308 would pass"),
        "{e}"
    );
}

#[test]
fn steps_stop_at_the_largest_time() {
    // Huge steps: time saturates at f64::MAX instead of overflowing to ∞ (the state's
    // "time" would not be a number), and further steps change nothing.
    let mut f = object();
    f.set_step_size(1e308).unwrap();
    f.step();
    f.step();
    assert_eq!(f.time(), f64::MAX);
    let at_max = state_json(&f);
    assert!(
        at_max.starts_with("{\"time\":1.7976931348623157e+308,"),
        "{}",
        &at_max[..40]
    );
    f.steps(u64::MAX);
    f.step();
    assert!(state_json(&f) == at_max);
    let mut g = object();
    g.seek(f64::MAX).unwrap();
    assert!(state_json(&g) == at_max, "the same as seeking there");
}

#[test]
fn many_steps_at_once_equal_single_steps() {
    let (mut a, mut b) = (object(), object());
    for _ in 0..37 {
        a.step();
    }
    b.steps(37);
    assert!(state_json(&a) == state_json(&b));
    b.steps(0);
    assert!(state_json(&a) == state_json(&b));
}

// ---- Body geometry by body id ----

/// The object has one body at the time it is looked at.
const ONE_BODY: &str = "body 1 does not exist: there is 1 body now (id 0)";

#[test]
fn body_outline_of_a_body_that_does_not_exist() {
    check(Call::BodyOutline(1), ONE_BODY);
}

#[test]
fn body_mass_of_the_largest_body_id() {
    check(
        Call::BodyMass(u32::MAX),
        "body 4294967295 does not exist: there is 1 body now (id 0)",
    );
}

#[test]
fn body_parts_of_a_body_that_does_not_exist() {
    check(Call::BodyParts(1, 8), ONE_BODY);
}

#[test]
fn body_parts_below_three_vertices() {
    check(
        Call::BodyParts(0, 2),
        "max_vertices must be at least 3, got 2",
    );
    check(
        Call::BodyParts(7, 0),
        "max_vertices must be at least 3, got 0",
    );
}

#[test]
fn body_mesh_of_a_body_that_does_not_exist() {
    check(Call::BodyMesh(Some(1), None), ONE_BODY);
}

#[test]
fn body_mesh_with_a_bad_uv_rectangle() {
    let rect = |a: [f64; 2], b: [f64; 2]| Some((DVec2::from(a), DVec2::from(b)));
    check(
        Call::BodyMesh(None, rect([0.0, 0.0], [0.0, 10.0])),
        "the UV rectangle must be finite with a positive width and height, got (0, 0) to (0, 10)",
    );
    check(
        Call::BodyMesh(Some(0), rect([0.0, NAN], [10.0, 10.0])),
        "the UV rectangle must be finite with a positive width and height, got (0, NaN) to (10, 10)",
    );
    check(
        Call::BodyMesh(None, rect([0.0, 5.0], [INF, 1.0])),
        "the UV rectangle must be finite with a positive width and height, got (0, 5) to (∞, 1)",
    );
}

#[test]
fn body_geometry_of_every_body_is_accepted() {
    check(Call::BodyOutline(0), VALID);
    check(Call::BodyParts(0, 3), VALID);
    check(Call::BodyMesh(None, None), VALID);
}

// ---- Many bad calls in a row change nothing ----

#[test]
fn a_barrage_of_bad_calls_changes_nothing() {
    let bad = [
        Call::Strike([NAN, NAN], [NAN, NAN], Some(NAN)),
        Call::Strike([-5.0, -5.0], [0.0, 1.0], None),
        Call::Strike([50.0, 50.0], [0.0, 0.0], None),
        Call::Seek(-INF),
        Call::Propagate(NAN),
        Call::SetStepSize(-0.0),
        Call::SetMaterial(material(NAN, NAN, NAN)),
        Call::BodyParts(5, 1),
        Call::BodyMesh(Some(9), None),
    ];
    let mut f = object();
    let before = state_json(&f);
    for _ in 0..50 {
        for call in &bad {
            assert!(apply(&mut f, call).is_err(), "{call:?}");
        }
    }
    assert!(state_json(&f) == before);
    assert_eq!(use_it(&mut f), use_it(&mut object()));
}

// ---- Outlines traced from an image's alpha ----

/// An RGBA image of `w × h` pixels, all of alpha `alpha`.
fn rgba(w: usize, h: usize, alpha: u8) -> Vec<u8> {
    [10, 20, 30, alpha].repeat(w * h)
}

/// Checks `outline_from_alpha` and `islands_from_alpha` against the expected outcome: the
/// exact error text from both, or [`VALID`]: rings that make an outline.
fn check_trace(image: &[u8], w: u32, h: u32, threshold: u8, tolerance: f64, expect: &str) {
    let one = kiretsu::outline_from_alpha(image, w, h, threshold, tolerance);
    let all = kiretsu::islands_from_alpha(image, w, h, threshold, tolerance);
    match (one, all, expect) {
        (Ok(rings), Ok(islands), VALID) => {
            assert_eq!(rings, islands[0]);
            kiretsu::Outline::from_rings(&rings).unwrap();
        }
        (Err(a), Err(b), _) => {
            assert_eq!(a.to_string(), expect);
            assert_eq!(b.to_string(), expect);
        }
        (one, all, _) => panic!("{w}×{h}: {one:?} / {all:?}, expected {expect:?}"),
    }
}

#[test]
fn trace_rgba_length_not_four_bytes_a_pixel() {
    let mut image = rgba(3, 2, 255);
    image.pop();
    check_trace(
        &image,
        3,
        2,
        128,
        0.5,
        "the RGBA buffer has 23 bytes, a 3×2 image needs 4 × 3 × 2 = 24",
    );
    check_trace(
        &rgba(3, 3, 255),
        3,
        2,
        128,
        0.5,
        "the RGBA buffer has 36 bytes, a 3×2 image needs 4 × 3 × 2 = 24",
    );
    check_trace(
        &[],
        3,
        2,
        128,
        0.5,
        "the RGBA buffer has 0 bytes, a 3×2 image needs 4 × 3 × 2 = 24",
    );
}

#[test]
fn trace_image_without_pixels() {
    check_trace(
        &[],
        0,
        5,
        128,
        0.5,
        "the image is 0×5 pixels: it has no pixel",
    );
    check_trace(
        &[],
        5,
        0,
        128,
        0.5,
        "the image is 5×0 pixels: it has no pixel",
    );
}

#[test]
fn trace_image_too_large() {
    // Refused by its size before its buffer is looked at.
    check_trace(
        &[],
        4097,
        4096,
        128,
        0.5,
        "the image is 4097×4096 = 16781312 pixels, more than the limit of 16777216",
    );
    check_trace(
        &[],
        u32::MAX,
        u32::MAX,
        128,
        0.5,
        "the image is 4294967295×4294967295 = 18446744065119617025 pixels, more than the \
         limit of 16777216",
    );
}

#[test]
fn trace_tolerance_nan_or_negative() {
    let image = rgba(8, 8, 255);
    for (tolerance, shown) in [
        (NAN, "NaN"),
        (-1.0, "-1"),
        (-INF, "-∞"),
        (-1e-300, "-1e-300"),
    ] {
        check_trace(
            &image,
            8,
            8,
            128,
            tolerance,
            &format!("the tolerance must be a number of pixels ≥ 0, got {shown}"),
        );
    }
    // Zero (either sign) keeps every corner; infinity simplifies as far as rings allow.
    for tolerance in [0.0, -0.0, INF] {
        check_trace(&image, 8, 8, 128, tolerance, VALID);
    }
}

#[test]
fn trace_no_pixel_at_the_threshold() {
    check_trace(
        &rgba(8, 8, 0),
        8,
        8,
        1,
        0.5,
        "no pixel of the image has alpha ≥ 1: there is nothing to trace",
    );
    check_trace(
        &rgba(8, 8, 254),
        8,
        8,
        255,
        0.5,
        "no pixel of the image has alpha ≥ 255: there is nothing to trace",
    );
    // Threshold 0: every pixel is solid, even a clear one.
    check_trace(&rgba(8, 8, 0), 8, 8, 0, 0.5, VALID);
}

#[test]
fn trace_only_specks() {
    // One opaque pixel, and a 2×2 block: each encloses under 4 pixels².
    let mut image = rgba(8, 8, 0);
    image[4 * 9 + 3] = 255;
    for i in [5 * 8 + 5, 5 * 8 + 6, 6 * 8 + 5, 6 * 8 + 6] {
        image[4 * i + 3] = 255;
    }
    check_trace(
        &image,
        8,
        8,
        128,
        0.5,
        "the pixels with alpha ≥ 128 form only specks of under 4 pixels², which tracing \
         drops: there is nothing to trace",
    );
}

// ---- The CLI ----

/// A scenario over the slab with the given extra fields (`"key": value, ...`).
fn scenario(fields: &str) -> String {
    let mut s = String::from(r#"{"outline": [[0,0],[200,0],[200,100],[0,100]], "cell_size": 12"#);
    if !fields.is_empty() {
        s.push_str(", ");
        s.push_str(fields);
    }
    s.push('}');
    s
}

/// Runs `kiretsu simulate` on `text`; with `expect == VALID` it must succeed and write a
/// state, otherwise exit 1 with exactly `kiretsu: error: FILE: EXPECT` on stderr. Returns
/// what went wrong, if anything.
fn check_cli(name: &str, text: &str, expect: Expect) -> Result<(), String> {
    let path = scratch(&format!("{name}.json"), text);
    let (code, stdout, stderr) = kiretsu(&["simulate", &path]);
    let stderr = stderr.trim_end().replace(&path, "FILE");
    if expect == VALID {
        if code != 0 || !stdout.starts_with("{\"time\":") {
            return Err(format!("{name}: exit {code}, {stderr}"));
        }
        return Ok(());
    }
    let want = format!("kiretsu: error: FILE: {expect}");
    if code != 1 || !stdout.is_empty() || stderr != want {
        return Err(format!(
            "{name}: exit {code}, stdout {} bytes\n   got: {stderr}\n  want: {want}",
            stdout.len()
        ));
    }
    Ok(())
}

/// An action error as the CLI words it.
macro_rules! action {
    ($i:literal, $text:literal) => {
        concat!("bad scenario: action ", $i, ": ", $text)
    };
}

#[test]
fn cli_cases() {
    let strike = |fields: &str| {
        scenario(&format!(
            r#""actions": [{{"steps": 3}}, {{"strike": {{{fields}}}}}]"#
        ))
    };
    let cases: &[(&str, String, Expect)] = &[
        ("valid", scenario(r#""actions": [{"strike": {"point": [100,99], "direction": [0,-1]}}, {"steps": 20}]"#), VALID),
        ("empty_file", String::new(), "bad scenario: EOF while parsing a value at line 1 column 0"),
        ("not_json", "kiretsu".into(), "bad scenario: expected value at line 1 column 1"),
        // JSON has no NaN or ∞: they can only be written as out-of-range numbers or bare words.
        ("nan_literal", r#"{"outline": [[0,0],[10,0],[NaN,10]], "cell_size": 1}"#.into(),
            "bad scenario: expected value at line 1 column 28"),
        ("number_out_of_range", r#"{"outline": [[0,0],[1e999,0],[0,10]], "cell_size": 1}"#.into(),
            "bad scenario: number out of range at line 1 column 25"),
        ("null_coordinate", r#"{"outline": [[0,0],[10,0],[null,10]], "cell_size": 1}"#.into(),
            "bad scenario: invalid type: null, expected f64 at line 1 column 31"),
        ("three_coordinates", r#"{"outline": [[0,0,0],[10,0],[0,10]], "cell_size": 1}"#.into(),
            "bad scenario: invalid length 3, expected a point [x, y] at line 1 column 20"),
        ("missing_cell_size", r#"{"outline": [[0,0],[10,0],[0,10]]}"#.into(),
            "bad scenario: missing field `cell_size` at line 1 column 34"),
        ("unknown_field", scenario(r#""colour": 3"#),
            "bad scenario: unknown field `colour`, expected one of `outline`, `cell_size`, `seed`, `sampler`, `material`, `model`, `step`, `step_size`, `anchors`, `refine`, `actions` at line 1 column 72"),
        ("unknown_model", scenario(r#""model": "springs""#),
            "bad scenario: unknown variant `springs`, expected `nodes` or `breakpoints` at line 1 column 82"),
        ("unknown_sampler", scenario(r#""sampler": "roberts""#),
            "bad scenario: unknown variant `roberts`, expected `bridson` or `darts` at line 1 column 84"),
        ("negative_seed", scenario(r#""seed": -1"#),
            "bad scenario: invalid value: integer `-1`, expected u64 at line 1 column 74"),
        ("negative_steps", scenario(r#""actions": [{"steps": -1}]"#),
            "bad scenario: invalid value: integer `-1`, expected u64 at line 1 column 88"),
        ("two_points", r#"{"outline": [[0,0],[10,0]], "cell_size": 1}"#.into(),
            "the outline needs at least 3 points, it has 2"),
        ("zero_area", r#"{"outline": [[0,0],[10,0],[20,0]], "cell_size": 1}"#.into(),
            "the outline encloses no area"),
        ("self_intersecting", r#"{"outline": [[0,0],[100,100],[100,0],[0,100]], "cell_size": 10}"#.into(),
            "the outline intersects itself: edge 0 crosses edge 2"),
        ("rings", r#"{"outline": [[[0,0],[100,0],[100,50],[0,50]], [[40,20],[60,20],[50,30]]], "cell_size": 10}"#.into(), VALID),
        ("hole_outside", r#"{"outline": [[[0,0],[100,0],[100,50],[0,50]], [[140,20],[160,20],[150,30]]], "cell_size": 10}"#.into(),
            "hole 1 is not inside the outer ring"),
        ("ring_mixed_with_points", r#"{"outline": [[[0,0],[100,0],[100,50]], [5,5]], "cell_size": 10}"#.into(),
            "bad scenario: invalid type: integer `5`, expected a point [x, y] at line 1 column 41"),
        ("repeated_point", r#"{"outline": [[0,0],[100,0],[100,0],[0,100]], "cell_size": 10}"#.into(),
            "outline points 1 and 2 are the same point"),
        ("huge_outline", r#"{"outline": [[0,0],[1e300,0],[1e300,1e300],[0,1e300]], "cell_size": 1e299}"#.into(),
            "outline point 1 x is 1e300, beyond ±3.2e60 (2^201), the largest the triangulation can take"),
        ("tiny_outline", r#"{"outline": [[0,0],[1e-100,0],[1e-100,1e-100],[0,1e-100]], "cell_size": 1e-101}"#.into(),
            "the outline is too small to triangulate: it spans 1e-100, at least 1e-30 is needed"),
        ("cell_size_zero", scenario("").replace("12", "0"),
            "the cell size must be a positive number, got 0"),
        ("too_many_cells", scenario("").replace("12", "0.05"),
            "the cell size is too small: the pattern would have about 5600000 cells, more than the limit of 2000000"),
        ("alpha_zero", scenario(r#""material": {"alpha": 0, "beta": 1, "gamma": 1}"#),
            "alpha must be a positive number, got 0"),
        ("gamma_negative", scenario(r#""material": {"alpha": 1, "beta": 1, "gamma": -2}"#),
            "gamma must be a positive number, got -2"),
        ("material_incomplete", scenario(r#""material": {"alpha": 1}"#),
            "bad scenario: missing field `beta` at line 1 column 88"),
        ("step_zero", scenario(r#""step_size": 0"#), "the step size Δd must be a positive number, got 0"),
        ("step_negative", scenario(r#""step_size": -4"#), "the step size Δd must be a positive number, got -4"),
        ("step_by_its_old_name", scenario(r#""step": -4"#), "the step size Δd must be a positive number, got -4"),
        ("step_under_both_names", scenario(r#""step": 4, "step_size": 4"#),
            "bad scenario: duplicate field `step_size` at line 1 column 86"),
        ("anchor_outside", scenario(r#""anchors": [[500, 5]]"#),
            "the anchor 0 point (500, 5) is outside the object"),
        ("anchor_foot_polyline", scenario(r#""anchors": [[[0, 0], [200, 0]], [5, 5]]"#), VALID),
        ("anchor_polyline_of_one_point", scenario(r#""anchors": [[[0, 0]]]"#),
            "anchor 0 must be a point or a polyline of at least 2 points, got 1 point"),
        ("anchor_not_a_point_or_polyline", scenario(r#""anchors": [[[0, 0], 5]]"#),
            "bad scenario: an anchor: a point [x, y] or a polyline [[x, y], [x, y], ...] at line 1 column 88"),
        ("anchor_polyline_missing", scenario(r#""anchors": [[[0, -1], [200, -1]]]"#),
            "anchor 0 touches no cell of the object"),
        ("strike_zero_direction", strike(r#""point": [50,50], "direction": [0,0]"#),
            action!("1", "the strike direction must be a non-zero, finite vector")),
        ("strike_zero_reach", strike(r#""point": [50,50], "direction": [0,1], "reach": 0"#),
            action!("1", "the reach must be a positive number (or none), got 0")),
        ("strike_negative_reach", strike(r#""point": [50,50], "direction": [0,1], "reach": -1"#),
            action!("1", "the reach must be a positive number (or none), got -1")),
        ("strike_null_reach_is_unlimited", strike(r#""point": [50,50], "direction": [0,1], "reach": null"#), VALID),
        ("strike_outside", strike(r#""point": [-7,50], "direction": [0,1]"#),
            action!("1", "the strike point (-7, 50) is outside the object")),
        ("strike_on_the_surface", strike(r#""point": [-1,50], "direction": [1,0]"#), VALID),
        ("strike_missing_direction", strike(r#""point": [50,50]"#),
            "bad scenario: missing field `direction` at line 1 column 119"),
        ("seek_negative", scenario(r#""actions": [{"seek": -2}]"#),
            action!("0", "the seek time must be a finite number ≥ 0, got -2")),
        ("propagate_negative", scenario(r#""actions": [{"steps": 1}, {"propagate": -0.5}]"#),
            action!("1", "the propagation distance must be a finite number ≥ 0, got -0.5")),
        ("propagate_overflowing_time", scenario(r#""actions": [{"propagate": 1e308}, {"propagate": 1e308}]"#),
            action!("1", "propagating 1e308 from time 1e308 would pass the largest time, 1.7976931348623157e308")),
        // 2^64 − 1 steps take one advance, and time stops at the largest finite number.
        ("huge_steps", scenario(r#""actions": [{"strike": {"point": [100,99], "direction": [0,-1]}}, {"steps": 18446744073709551615}]"#), VALID),
        ("refine_without_the_option", scenario(r#""actions": [{"refine": {"body": 0}}]"#),
            action!("0", "this object cannot be refined: it was made without the refine option")),
        ("refine_factor_one", scenario(r#""refine": {"factor": 1, "min_cell_size": 1, "max_depth": 2}"#),
            "the refinement factor must be a number between 0 and 1 (both excluded), got 1"),
        ("refine_missing_floor", scenario(r#""refine": {"factor": 0.5, "max_depth": 2}"#),
            "bad scenario: missing field `min_cell_size` at line 1 column 105"),
        ("refine_a_missing_body", scenario(r#""refine": {"factor": 0.5, "min_cell_size": 1, "max_depth": 2}, "actions": [{"refine": {"body": 3}}]"#),
            action!("0", "body 3 does not exist: there is 1 body now (id 0)")),
        ("refine_struck", scenario(r#""refine": {"factor": 0.5, "min_cell_size": 1, "max_depth": 2}, "actions": [{"refine": {"body": 0, "strike": {"point": [50,50], "direction": [0,1]}}}, {"steps": 5}]"#), VALID),
        ("unknown_action", scenario(r#""actions": [{"explode": 1}]"#),
            "bad scenario: unknown variant `explode`, expected one of `strike`, `steps`, `propagate`, `seek`, `refine` at line 1 column 86"),
    ];
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|(name, text, expect)| check_cli(name, text, expect).err())
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A scratch file for the CLI tests.
fn scratch(name: &str, text: &str) -> String {
    common::scratch_file("hostile", name, text)
}

#[test]
fn cli_usage_errors() {
    let good = scratch("usage.json", &scenario(""));
    let scratch_dir = std::env::temp_dir().to_string_lossy().into_owned();
    let png = format!("{scratch_dir}/kiretsu-hostile-{}.png", std::process::id());
    // (arguments, exit code, what stderr starts with)
    let cases: &[(&[&str], i32, &str)] = &[
        (&[], 2, "kiretsu: missing command\nusage:"),
        (&["explode"], 2, "kiretsu: unknown command explode\n"),
        (&["simulate"], 2, "kiretsu: missing SCENARIO.json\n"),
        (
            &["simulate", &good, "--out"],
            2,
            "kiretsu: --out needs a value\n",
        ),
        (
            &["simulate", &good, "--colour", "3"],
            2,
            "kiretsu: unknown option --colour\n",
        ),
        (
            &["simulate", &good, "extra.json"],
            2,
            "kiretsu: unexpected argument extra.json\n",
        ),
        (
            &["simulate", &good, "--every", "2"],
            2,
            "kiretsu: --every and --size go with --frames\n",
        ),
        (
            &["simulate", &good, "--frames", &scratch_dir, "--every", "0"],
            2,
            "kiretsu: --every needs a whole number ≥ 1, got 0\n",
        ),
        (
            &["simulate", &good, "--frames", &scratch_dir, "--every", "-3"],
            2,
            "kiretsu: --every needs a whole number ≥ 1, got -3\n",
        ),
        (
            &["render", &good],
            2,
            "kiretsu: render needs --out FILE.png\n",
        ),
        (
            &["render", &good, "--out", &png, "--size", "0x10"],
            2,
            "kiretsu: --size needs WIDTHxHEIGHT, each 1 to 16384, got 0x10\n",
        ),
        (
            &["render", &good, "--out", &png, "--size", "16385x1"],
            2,
            "kiretsu: --size needs WIDTHxHEIGHT, each 1 to 16384, got 16385x1\n",
        ),
        (
            &["render", &good, "--out", &png, "--size", "wide"],
            2,
            "kiretsu: --size needs WIDTHxHEIGHT, each 1 to 16384, got wide\n",
        ),
        (
            &["simulate", "/nonexistent/kiretsu.json"],
            1,
            "kiretsu: error: cannot read /nonexistent/kiretsu.json: ",
        ),
        // A directory is not a scenario.
        (
            &["simulate", &scratch_dir],
            1,
            "kiretsu: error: cannot read ",
        ),
        (
            &["simulate", &good, "--out", "/nonexistent/state.json"],
            1,
            "kiretsu: error: cannot write /nonexistent/state.json: ",
        ),
        (
            &["render", &good, "--out", "/nonexistent/x.png"],
            1,
            "kiretsu: error: cannot write /nonexistent/x.png: ",
        ),
        (
            &["simulate", &good, "--frames", "/proc/kiretsu"],
            1,
            "kiretsu: error: cannot create /proc/kiretsu: ",
        ),
    ];
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|&(args, want_code, want)| {
            let (code, _, stderr) = kiretsu(args);
            (code != want_code || !stderr.starts_with(want)).then(|| {
                format!("{args:?}: exit {code}, {stderr:?}\n  want: exit {want_code}, {want:?}")
            })
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn cli_render_and_frames_take_extreme_objects() {
    // Objects at the edges of what builds (tiny, huge, far from the origin, one cell),
    // shattered, drawn and filmed: pictures, never a panic.
    let scenes = [
        (
            "tiny",
            r#"[[0,0],[1e-20,0],[1e-20,1e-20],[0,1e-20]]"#,
            "1e-21",
            "[5e-21,5e-21]",
        ),
        (
            "huge",
            r#"[[0,0],[1e50,0],[1e50,1e50],[0,1e50]]"#,
            "1e49",
            "[5e49,5e49]",
        ),
        (
            "far",
            r#"[[1e17,1e17],[1.00000000000001e17,1e17],[1e17,1.00000000000001e17]]"#,
            "100",
            "[1.0000000000000002e17,1.0000000000000002e17]",
        ),
        (
            "one_cell",
            r#"[[0,0],[100,0],[100,100],[0,100]]"#,
            "1e300",
            "[50,50]",
        ),
    ];
    for (name, outline, cell_size, point) in scenes {
        let text = format!(
            r#"{{"outline": {outline}, "cell_size": {cell_size}, "seed": 7, "actions": [
                {{"strike": {{"point": {point}, "direction": [0,-1]}}}},
                {{"steps": 3}}, {{"propagate": 1e300}}]}}"#
        );
        let input = scratch(&format!("extreme_{name}.json"), &text);
        let png = input.replace(".json", ".png");
        let (code, _, stderr) = kiretsu(&["render", &input, "--out", &png, "--size", "48x32"]);
        assert_eq!(code, 0, "{name}: {stderr}");
        let bytes = std::fs::read(&png).unwrap();
        assert!(bytes.starts_with(b"\x89PNG"), "{name}: not a PNG");
        let frames = input.replace(".json", "_frames");
        let (code, _, stderr) = kiretsu(&[
            "simulate", &input, "--frames", &frames, "--size", "16x16", "--out", &png,
        ]);
        assert_eq!(code, 0, "{name}: {stderr}");
        // The first frame, one per step, one after the propagate.
        assert_eq!(std::fs::read_dir(&frames).unwrap().count(), 5, "{name}");
    }
}

#[test]
fn refine_factor_outside_zero_to_one() {
    for (factor, shown) in [
        (0.0, "0"),
        (1.0, "1"),
        (-0.5, "-0.5"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "∞"),
    ] {
        check(
            with(|o| o.refine = Some(Refine { factor, ..REFINE })),
            format!("the refinement factor must be a number between 0 and 1 (both excluded), got {shown}")
                .leak(),
        );
    }
}

#[test]
fn refine_floor_not_positive() {
    for (min_cell_size, shown) in [
        (0.0, "0"),
        (-1.0, "-1"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "∞"),
    ] {
        check(
            with(|o| {
                o.refine = Some(Refine {
                    min_cell_size,
                    ..REFINE
                })
            }),
            format!("the refinement's smallest cell size must be a positive number, got {shown}")
                .leak(),
        );
    }
}

#[test]
fn refine_depth_over_the_limit() {
    check(
        with(|o| {
            o.refine = Some(Refine {
                max_depth: kiretsu::MAX_REFINE_DEPTH + 1,
                ..REFINE
            })
        }),
        "the refinement's depth must be at most 8, got 9",
    );
    check(
        with(|o| {
            o.refine = Some(Refine {
                max_depth: kiretsu::MAX_REFINE_DEPTH,
                ..REFINE
            })
        }),
        VALID,
    );
}

#[test]
fn refine_a_body_that_does_not_exist() {
    check(
        Call::Refine(7),
        "body 7 does not exist: there is 1 body now (id 0)",
    );
    check(
        Call::RefineDebris(u32::MAX, 0),
        "body 4294967295 does not exist: there is 1 body now (id 0)",
    );
    check(Call::Refine(0), VALID);
}

#[test]
fn refine_struck_with_a_bad_blow() {
    check(
        Call::RefineStruck(0, [f64::NAN, 5.0], [0.0, -1.0], None),
        "strike x is not a finite number",
    );
    check(
        Call::RefineStruck(0, [50.0, 50.0], [0.0, 0.0], None),
        "the strike direction must be a non-zero, finite vector",
    );
    check(
        Call::RefineStruck(0, [50.0, 50.0], [0.0, -1.0], Some(-1.0)),
        "the reach must be a positive number (or none), got -1",
    );
    check(
        Call::RefineStruck(0, [500.0, 50.0], [0.0, -1.0], Some(40.0)),
        VALID,
    );
}

#[test]
fn refine_debris_of_a_strike_that_does_not_exist() {
    check(
        Call::RefineDebris(0, 2),
        "strike 2 does not exist: there are 2 strikes (ids 0 to 1)",
    );
}
