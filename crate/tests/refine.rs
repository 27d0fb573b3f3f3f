//! Refinement (SPEC §4b, issue 19) as an object of its own: a body becomes a fracture
//! object with finer cells. The refined cells partition the body exactly, their sites keep
//! the finer distance, the depth and the floor hold, the parent is untouched, the same
//! history refines to the same object, time in a refined object does not depend on how it
//! was reached, the debris rule refines what lies near a strike, and long runs of strikes
//! on refined pieces keep memory level.

mod common;

use kiretsu::scenario::State;
use kiretsu::{
    Error, Fracture, Material, Model, Options, Refine, Rng, Sampler, DEBRIS_RADIUS_PER_REACH,
    MAX_REFINE_DEPTH,
};

const REFINE: Refine = Refine {
    factor: 0.4,
    min_cell_size: 1.0,
    max_depth: 3,
};

fn options(cell_size: f64, refine: Option<Refine>) -> Options {
    Options {
        cell_size,
        seed: 19,
        material: Material::default(),
        model: Model::BreakPoints,
        step_size: 4.0,
        refine,
        ..Options::default()
    }
}

fn wall(refine: Option<Refine>) -> Fracture {
    Fracture::new(&common::rect(400.0, 200.0), &options(25.0, refine)).unwrap()
}

/// The wall struck at its top with a limited reach and run until the cracks stop: one-cell
/// fragments near the strike and farther off, and the main body.
fn struck_wall() -> Fracture {
    // Bridson's pattern of this seed breaks debris both near the strike and farther off.
    let o = Options {
        sampler: Sampler::Bridson,
        ..options(25.0, Some(REFINE))
    };
    let mut f = Fracture::new(&common::rect(400.0, 200.0), &o).unwrap();
    f.strike([200.0, 195.0], [0.0, -1.0], Some(150.0)).unwrap();
    f.propagate(1000.0).unwrap();
    assert!(f.body_count() > 10, "the strike broke pieces off");
    f
}

/// A bar two cells high broken in the middle: its halves are bodies of many cells, one of
/// them a fragment. Returns the bar, that fragment and a one-cell fragment.
fn broken_bar() -> (Fracture, u32, u32) {
    let mut f = Fracture::new(&common::rect(400.0, 40.0), &options(20.0, Some(REFINE))).unwrap();
    f.strike([200.0, 39.0], [0.0, -1.0], Some(60.0)).unwrap();
    f.propagate(1000.0).unwrap();
    let bodies = f.bodies();
    let fragment = |many: bool| {
        (0..bodies.len() as u32)
            .find(|&b| !bodies[b as usize].main && (bodies[b as usize].cells.len() > 1) == many)
            .unwrap()
    };
    let (chunk, speck) = (fragment(true), fragment(false));
    assert!(
        bodies[chunk as usize].cells.len() > 10,
        "the bar broke in two"
    );
    (f, chunk, speck)
}

fn json(f: &Fracture) -> String {
    serde_json::to_string(&State::of(f)).unwrap()
}

/// Checks that `child`'s cells partition body `body` of `parent`: the pattern's own
/// invariants (areas sum to the outline's, no overlap, every edge on both its cells'
/// boundaries), the outline's area the body's, and every child cell inside the body.
fn assert_partitions(parent: &Fracture, body: u32, child: &Fracture) {
    let p = child.pattern();
    p.check_invariants().unwrap();
    let info = parent.body(body).unwrap();
    let total: f64 = p.cells().iter().map(|c| c.area).sum();
    let rel = (total - info.area).abs() / info.area;
    assert!(
        rel <= 1e-9,
        "cells {total} against the body's area {} ({rel:e})",
        info.area
    );
    for (c, cell) in p.cells().iter().enumerate() {
        let at = parent.pattern().cell_at(cell.centroid);
        assert!(
            at.is_some_and(|pc| info.cells.binary_search(&pc).is_ok()),
            "child cell {c} at {:?} lies outside body {body}",
            cell.centroid
        );
    }
    // Every edge lies on both its cells' boundaries: its end points are corners of both.
    for (e, edge) in p.edges().iter().enumerate() {
        for c in edge.cells {
            let corners: Vec<_> = p
                .polygon(c)
                .iter()
                .map(|&k| p.points()[k as usize])
                .collect();
            for n in edge.nodes {
                assert!(
                    corners.contains(&p.node(n)),
                    "edge {e}'s node {n} is not a corner of its cell {c}"
                );
            }
        }
    }
}

#[test]
fn refined_cells_partition_the_body_exactly() {
    let (f, chunk, speck) = broken_bar();
    for body in [chunk, speck, 0] {
        let child = f.refine(body).unwrap();
        assert_eq!(child.depth(), 1);
        assert_eq!(child.pattern().cell_size(), 20.0 * 0.4);
        assert!(child.pattern().cells().len() > 1, "body {body} was cut");
        assert_partitions(&f, body, &child);
    }
}

#[test]
fn refined_sites_keep_the_finer_distance() {
    let (f, chunk, _) = broken_bar();
    let child = f.refine(chunk).unwrap();
    let r = child.pattern().cell_size();
    let sites = child.pattern().sites();
    for (i, a) in sites.iter().enumerate() {
        for b in &sites[i + 1..] {
            assert!(a.distance(*b) >= r, "sites {a} and {b} closer than {r}");
        }
    }
}

#[test]
fn a_refinement_draws_its_sites_with_its_parents_sampler() {
    for sampler in Sampler::ALL {
        let o = Options {
            sampler,
            ..options(25.0, Some(REFINE))
        };
        let f = Fracture::new(&common::rect(400.0, 200.0), &o).unwrap();
        assert_eq!(f.pattern().sampler(), sampler);
        let child = f.refine(0).unwrap();
        assert_eq!(child.pattern().sampler(), sampler);
        assert_eq!(child.refine(0).unwrap().pattern().sampler(), sampler);
    }
}

#[test]
fn the_depth_limit_and_the_floor_hold() {
    // Down one level at a time, refining the largest body, to max_depth and no further.
    let mut f = Fracture::new(&common::rect(400.0, 200.0), &options(100.0, Some(REFINE))).unwrap();
    let mut cell_size = 100.0;
    for depth in 1..=REFINE.max_depth {
        f = f.refine(0).unwrap();
        cell_size *= REFINE.factor;
        assert_eq!(f.depth(), depth);
        assert_eq!(f.pattern().cell_size(), cell_size);
    }
    assert_eq!(
        f.refine(0).unwrap_err(),
        Error::RefineTooDeep {
            depth: 3,
            max_depth: 3
        }
    );
    // A floor above the next level's cell size refuses it.
    let floor = Refine {
        min_cell_size: 30.0,
        ..REFINE
    };
    let f = Fracture::new(&common::rect(400.0, 200.0), &options(100.0, Some(floor))).unwrap();
    let child = f.refine(0).unwrap();
    assert_eq!(
        child.refine(0).unwrap_err(),
        Error::RefineBelowFloor {
            cell_size: 100.0 * 0.4 * 0.4,
            min_cell_size: 30.0
        }
    );
    // Without the option nothing is refined.
    assert_eq!(wall(None).refine(0).unwrap_err(), Error::RefineOff);
}

#[test]
fn refining_changes_nothing_in_the_parent_and_repeats_exactly() {
    let (f, chunk, speck) = broken_bar();
    let before = json(&f);
    let heap = f.heap_bytes();
    let a = f.refine(chunk).unwrap();
    let b = f.refine(chunk).unwrap();
    assert_eq!(
        json(&a),
        json(&b),
        "the same body refines to the same object"
    );
    assert_eq!(json(&f), before, "the parent is unchanged");
    assert_eq!(f.heap_bytes(), heap);
    // Another body (another cell-id path) gets other sites; so does another root seed.
    let c = f.refine(speck).unwrap();
    assert_ne!(a.pattern().seed(), c.pattern().seed());
    let mut other = Fracture::new(
        &common::rect(400.0, 200.0),
        &Options {
            seed: 20,
            ..options(25.0, Some(REFINE))
        },
    )
    .unwrap();
    assert_ne!(
        other.refine(0).unwrap().pattern().seed(),
        wall(Some(REFINE)).refine(0).unwrap().pattern().seed()
    );
    // Errors change nothing either.
    assert!(matches!(
        other.refine(99),
        Err(Error::NoSuchBody { body: 99, .. })
    ));
    other.strike([10.0, 10.0], [1.0, 0.0], None).unwrap();
}

#[test]
fn a_refined_object_reaches_a_time_the_same_way_whatever_the_way() {
    let (f, chunk, _) = broken_bar();
    let strike = |g: &mut Fracture| {
        let c = g.pattern().outline().points()[0];
        g.strike([c.x, c.y], [0.3, -1.0], Some(60.0)).unwrap();
    };
    let t = 37.0 * 4.0;
    let mut by_propagate = f.refine(chunk).unwrap();
    strike(&mut by_propagate);
    by_propagate.propagate(t).unwrap();
    let mut by_steps = f.refine(chunk).unwrap();
    strike(&mut by_steps);
    by_steps.steps(37);
    let mut by_seek = f.refine(chunk).unwrap();
    strike(&mut by_seek);
    by_seek.propagate(3.0 * t).unwrap();
    by_seek.seek(t).unwrap();
    assert!(
        by_propagate.cracked_edges().len() > 3,
        "the strike cracked it"
    );
    assert_eq!(json(&by_propagate), json(&by_steps));
    assert_eq!(json(&by_propagate), json(&by_seek));
}

#[test]
fn a_blow_carries_on_into_the_refined_piece() {
    let (f, chunk, _) = broken_bar();
    let centroid = f.body(chunk).unwrap().centroid;
    // From inside the piece, and from outside it (landing on its nearest surface point).
    for point in [centroid, centroid + glam::DVec2::new(0.0, 500.0)] {
        let mut child = f
            .refine_struck(chunk, point.into(), [0.0, -1.0], None)
            .unwrap();
        let s = &child.strikes()[0];
        assert!(child.pattern().outline().contains(s.point) || s.point != point);
        child.propagate(1000.0).unwrap();
        assert!(child.body_count() > 1, "the blow broke the piece");
    }
    assert!(matches!(
        f.refine_struck(chunk, [f64::NAN, 0.0], [0.0, -1.0], None),
        Err(Error::NotFinite { .. })
    ));
    assert_eq!(
        f.refine_struck(chunk, centroid.into(), [0.0, 0.0], None)
            .unwrap_err(),
        Error::ZeroDirection
    );
}

#[test]
fn debris_near_the_strike_is_refined_and_struck_farther_debris_stays_whole() {
    let f = struck_wall();
    let strike = f.strikes()[0].clone();
    let radius = DEBRIS_RADIUS_PER_REACH * strike.reach.unwrap();
    let mut near = 0;
    let mut far = 0;
    for b in 0..f.body_count() as u32 {
        let info = f.body(b).unwrap();
        let refined = f.refine_debris(b, 0).unwrap();
        if info.main {
            assert!(refined.is_none(), "the main body stays");
            continue;
        }
        // The nearest corner of the body bounds its distance from above.
        let p = f.pattern();
        let nearest = info
            .cells
            .iter()
            .flat_map(|&c| p.polygon(c).iter().map(|&k| p.points()[k as usize]))
            .map(|q| q.distance(strike.point))
            .fold(f64::INFINITY, f64::min);
        match refined {
            Some(child) => {
                near += 1;
                assert_eq!(child.depth(), 1);
                let s = &child.strikes()[0];
                assert!(s.reach.unwrap() > strike.reach.unwrap() - radius - 1e-9);
                assert_eq!(s.direction, strike.direction);
            }
            None => {
                far += 1;
                assert!(
                    nearest > radius,
                    "body {b}, {nearest} from the strike, is within {radius}"
                );
            }
        }
    }
    assert!(near > 0 && far > 0, "{near} refined, {far} left whole");
    assert_eq!(
        f.refine_debris(0, 5).unwrap_err(),
        Error::NoSuchStrike {
            strike: 5,
            count: 1
        }
    );
    assert!(matches!(
        f.refine_debris(999, 0),
        Err(Error::NoSuchBody { body: 999, .. })
    ));
    assert_eq!(
        wall(None).refine_debris(0, 0).unwrap_err(),
        Error::RefineOff
    );
}

#[test]
fn bad_refine_options_are_refused() {
    let cases = [
        (
            Refine {
                factor: 0.0,
                ..REFINE
            },
            "the refinement factor must be a number between 0 and 1 (both excluded), got 0",
        ),
        (
            Refine {
                factor: 1.0,
                ..REFINE
            },
            "the refinement factor must be a number between 0 and 1 (both excluded), got 1",
        ),
        (
            Refine {
                factor: f64::NAN,
                ..REFINE
            },
            "the refinement factor must be a number between 0 and 1 (both excluded), got NaN",
        ),
        (
            Refine {
                min_cell_size: -1.0,
                ..REFINE
            },
            "the refinement's smallest cell size must be a positive number, got -1",
        ),
        (
            Refine {
                min_cell_size: f64::NAN,
                ..REFINE
            },
            "the refinement's smallest cell size must be a positive number, got NaN",
        ),
        (
            Refine {
                min_cell_size: f64::INFINITY,
                ..REFINE
            },
            "the refinement's smallest cell size must be a positive number, got ∞",
        ),
        (
            Refine {
                max_depth: MAX_REFINE_DEPTH + 1,
                ..REFINE
            },
            "the refinement's depth must be at most 8, got 9",
        ),
    ];
    let pattern = wall(None).pattern().clone();
    for (refine, message) in cases {
        let o = options(25.0, Some(refine));
        assert_eq!(
            Fracture::new(&common::rect(400.0, 200.0), &o)
                .unwrap_err()
                .to_string(),
            message
        );
        assert_eq!(
            Fracture::from_pattern(pattern.clone(), &o)
                .unwrap_err()
                .to_string(),
            message
        );
    }
}

#[test]
fn thousands_of_strikes_on_refined_pieces_keep_memory_level() {
    // Each cycle seeks a refined piece back before its last strike and strikes anew (a new
    // branch, the old one dropped), runs it to pieces, and refines one of its fragments,
    // which is dropped: memory after warm-up stays where it was.
    let cycles = if cfg!(debug_assertions) { 400 } else { 2000 };
    let (f, chunk, _) = broken_bar();
    let mut piece = f.refine(chunk).unwrap();
    let (lo, hi) = piece.pattern().outline().bounds();
    let mut rng = Rng::new(3);
    let mut heap = Vec::new();
    for k in 0..cycles {
        piece.seek((cycles - k) as f64).unwrap();
        let p = [
            lo.x + rng.next_f64() * (hi.x - lo.x),
            lo.y + rng.next_f64() * (hi.y - lo.y),
        ];
        if piece.strike(p, [0.0, -1.0], Some(30.0)).is_err() {
            continue; // outside the piece: nothing changed
        }
        piece.propagate(100.0).unwrap();
        let _ = piece.drain_events();
        let grandchild = piece.refine((piece.body_count() - 1) as u32).unwrap();
        assert_eq!(grandchild.depth(), 2);
        heap.push(piece.heap_bytes());
    }
    assert!(heap.len() > cycles / 2, "{} strikes landed", heap.len());
    let warm = heap[heap.len() / 10..].iter().max().unwrap();
    let late = heap[heap.len() * 9 / 10..].iter().max().unwrap();
    assert!(late <= warm, "memory grew from {warm} to {late}");
    assert_eq!(piece.strikes().len(), 1, "old branches were dropped");
}
