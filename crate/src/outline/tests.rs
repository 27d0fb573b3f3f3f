//! The outline's validation, containment and crossings, with and without holes.

use super::*;

fn square() -> Vec<[f64; 2]> {
    vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]
}

#[test]
fn accepts_and_orients() {
    let mut cw = square();
    cw.reverse();
    let o = Outline::new(&cw).unwrap();
    assert_eq!(o.area(), 100.0);
    assert!(signed_area(o.points()) > 0.0);
    assert!(o.contains(DVec2::new(5.0, 5.0)));
    assert!(!o.contains(DVec2::new(10.5, 5.0)));
}

#[test]
fn concave_containment_matches_brute_force() {
    let u = [
        [0.0, 0.0],
        [30.0, 0.0],
        [30.0, 30.0],
        [20.0, 30.0],
        [20.0, 10.0],
        [10.0, 10.0],
        [10.0, 30.0],
        [0.0, 30.0],
    ];
    let o = Outline::new(&u).unwrap();
    assert_eq!(o.area(), 700.0);
    for i in 0..61 {
        for j in 0..61 {
            let p = DVec2::new(i as f64 * 0.5 + 0.013, j as f64 * 0.5 + 0.017);
            let expect = p.x > 0.0
                && p.x < 30.0
                && p.y > 0.0
                && p.y < 30.0
                && !(p.x > 10.0 && p.x < 20.0 && p.y > 10.0);
            assert_eq!(o.contains(p), expect, "{p}");
        }
    }
}

#[test]
fn rejects_bad_outlines() {
    assert_eq!(
        Outline::new(&[[0.0, 0.0], [1.0, 0.0]]).unwrap_err(),
        Error::TooFewPoints { count: 2 }
    );
    assert_eq!(
        Outline::new(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).unwrap_err(),
        Error::ZeroArea
    );
    let bow = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]; // zero net area too
    assert!(matches!(
        Outline::new(&bow).unwrap_err(),
        Error::SelfIntersecting { .. }
    ));
    let rep = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0]];
    assert!(matches!(
        Outline::new(&rep).unwrap_err(),
        Error::RepeatedPoint {
            first: 1,
            second: 3
        }
    ));
    let nan = [[0.0, 0.0], [f64::NAN, 0.0], [1.0, 1.0]];
    assert!(Outline::new(&nan)
        .unwrap_err()
        .to_string()
        .contains("outline point 1 x"));
}

#[test]
fn crossings_of_a_segment() {
    let o = Outline::new(&square()).unwrap();
    let mut out = Vec::new();
    o.crossings(DVec2::new(-5.0, 5.0), DVec2::new(15.0, 5.0), &mut out);
    out.sort_by(|a, b| a.t.total_cmp(&b.t));
    assert_eq!(out.len(), 2);
    assert_eq!(out[0].point, DVec2::new(0.0, 5.0));
    assert_eq!(out[1].point, DVec2::new(10.0, 5.0));
    o.crossings(DVec2::new(2.0, 2.0), DVec2::new(3.0, 3.0), &mut out);
    assert!(out.is_empty());
}

/// A 30 × 20 slab with a square hole and an L-shaped one (given counter-clockwise, as a
/// careless caller would).
fn holed() -> Vec<Vec<[f64; 2]>> {
    vec![
        vec![[0.0, 0.0], [30.0, 0.0], [30.0, 20.0], [0.0, 20.0]],
        vec![[3.0, 3.0], [9.0, 3.0], [9.0, 9.0], [3.0, 9.0]],
        vec![
            [15.0, 5.0],
            [25.0, 5.0],
            [25.0, 8.0],
            [18.0, 8.0],
            [18.0, 15.0],
            [15.0, 15.0],
        ],
    ]
}

fn in_holed(p: DVec2) -> bool {
    let in_box = |x0: f64, y0: f64, x1: f64, y1: f64| p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1;
    in_box(0.0, 0.0, 30.0, 20.0)
        && !in_box(3.0, 3.0, 9.0, 9.0)
        && !in_box(15.0, 5.0, 25.0, 8.0)
        && !in_box(15.0, 5.0, 18.0, 15.0)
}

#[test]
fn holes_are_stored_clockwise_and_leave_the_object() {
    let o = Outline::from_rings(&holed()).unwrap();
    assert_eq!(o.ring_count(), 3);
    assert_eq!(o.area(), 600.0 - 36.0 - (30.0 + 21.0));
    assert!(signed_area(o.ring(0)) > 0.0);
    assert!(signed_area(o.ring(1)) < 0.0 && signed_area(o.ring(2)) < 0.0);
    assert_eq!(o.points(), o.ring(0));
    assert_eq!(o.corners().len(), 4 + 4 + 6);
    // Every edge ends at the next point of its own ring.
    let mut start = 0;
    for ring in o.rings() {
        for k in 0..ring.len() {
            let e = (start + k) as u32;
            assert_eq!(
                o.corners()[o.edge_end(e) as usize],
                ring[(k + 1) % ring.len()]
            );
        }
        start += ring.len();
    }
    for i in 0..121 {
        for j in 0..81 {
            let p = DVec2::new(i as f64 * 0.25 + 0.013, j as f64 * 0.25 + 0.017);
            assert_eq!(o.contains(p), in_holed(p), "{p}");
        }
    }
}

#[test]
fn a_segment_crosses_the_holes_rims_too() {
    let o = Outline::from_rings(&holed()).unwrap();
    let mut out = Vec::new();
    o.crossings(DVec2::new(-1.0, 6.0), DVec2::new(31.0, 6.0), &mut out);
    out.sort_by(|a, b| a.t.total_cmp(&b.t));
    let xs: Vec<f64> = out.iter().map(|c| c.point.x).collect();
    assert_eq!(xs, [0.0, 3.0, 9.0, 15.0, 25.0, 30.0]);
}

/// The error of the slab's outer ring with these holes.
fn with_holes(holes: &[&[[f64; 2]]]) -> Error {
    let outer: &[[f64; 2]] = &[[0.0, 0.0], [30.0, 0.0], [30.0, 20.0], [0.0, 20.0]];
    let rings: Vec<&[[f64; 2]]> = std::iter::once(outer)
        .chain(holes.iter().copied())
        .collect();
    Outline::from_rings(&rings).unwrap_err()
}

#[test]
fn rejects_bad_holes() {
    let hole: &[[f64; 2]] = &[[3.0, 3.0], [9.0, 3.0], [9.0, 9.0], [3.0, 9.0]];
    assert_eq!(
        Outline::from_rings::<Vec<[f64; 2]>>(&[]).unwrap_err(),
        Error::TooFewPoints { count: 0 }
    );
    let crossing: &[[f64; 2]] = &[[25.0, 5.0], [35.0, 5.0], [35.0, 9.0], [25.0, 9.0]];
    assert_eq!(
        with_holes(&[crossing]),
        Error::RingsTouch {
            first: 0,
            second: 1
        }
    );
    let on_rim: &[[f64; 2]] = &[[0.0, 5.0], [5.0, 4.0], [5.0, 6.0]];
    assert_eq!(
        with_holes(&[on_rim]),
        Error::RingsTouch {
            first: 0,
            second: 1
        }
    );
    let touching: &[[f64; 2]] = &[[9.0, 6.0], [12.0, 5.0], [12.0, 7.0]];
    assert_eq!(
        with_holes(&[hole, touching]),
        Error::RingsTouch {
            first: 1,
            second: 2
        }
    );
    let overlapping: &[[f64; 2]] = &[[5.0, 5.0], [12.0, 5.0], [12.0, 7.0]];
    assert_eq!(
        with_holes(&[hole, overlapping]),
        Error::RingsTouch {
            first: 1,
            second: 2
        }
    );
    let outside: &[[f64; 2]] = &[[40.0, 5.0], [45.0, 5.0], [45.0, 9.0]];
    assert_eq!(with_holes(&[outside]), Error::HoleOutside { hole: 1 });
    let around: &[[f64; 2]] = &[[-5.0, -5.0], [35.0, -5.0], [35.0, 25.0], [-5.0, 25.0]];
    assert_eq!(with_holes(&[around]), Error::HoleOutside { hole: 1 });
    let inner: &[[f64; 2]] = &[[4.0, 4.0], [5.0, 4.0], [5.0, 5.0]];
    assert_eq!(
        with_holes(&[hole, inner]),
        Error::HoleInHole { hole: 2, other: 1 }
    );
    assert_eq!(
        with_holes(&[inner, hole]),
        Error::HoleInHole { hole: 1, other: 2 }
    );
    let bow: &[[f64; 2]] = &[[11.0, 3.0], [13.0, 5.0], [13.0, 3.0], [11.0, 5.0]];
    let e = with_holes(&[hole, bow]);
    assert!(
        matches!(&e, Error::BadHole { hole: 2, error } if matches!(**error, Error::SelfIntersecting { .. })),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "hole 2 intersects itself: edge 0 crosses edge 2"
    );
    let short: &[[f64; 2]] = &[[3.0, 3.0], [5.0, 5.0]];
    assert_eq!(
        with_holes(&[short]).to_string(),
        "hole 1 needs at least 3 points, it has 2"
    );
    let flat: &[[f64; 2]] = &[[3.0, 3.0], [4.0, 3.0], [5.0, 3.0]];
    assert_eq!(with_holes(&[flat]).to_string(), "hole 1 encloses no area");
    let repeated: &[[f64; 2]] = &[[3.0, 3.0], [4.0, 3.0], [4.0, 4.0], [4.0, 3.0]];
    assert_eq!(
        with_holes(&[repeated]).to_string(),
        "points 1 and 3 of hole 1 are the same point"
    );
    let nan: &[[f64; 2]] = &[[3.0, 3.0], [4.0, f64::NAN], [4.0, 4.0]];
    assert_eq!(
        with_holes(&[hole, nan]).to_string(),
        "hole 2 point 1 y is not a finite number"
    );
    // A closed ring (first point repeated at the end) is the ring without the repeat.
    let closed: &[[f64; 2]] = &[[3.0, 3.0], [9.0, 3.0], [9.0, 9.0], [3.0, 3.0]];
    assert_eq!(
        Outline::from_rings(&[&holed()[0][..], closed])
            .unwrap()
            .ring(1)
            .len(),
        3
    );
}
