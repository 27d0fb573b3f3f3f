//! Outlines traced from a sprite's alpha (`outline_from_alpha`, `islands_from_alpha`):
//! generated images with anti-aliased edges, checked against their analytic areas, and
//! every result checked by validators written here, apart from the library's: rings
//! simple and apart, holes inside, every traced point within the tolerance.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use kiretsu::{
    islands_from_alpha, outline_from_alpha, Error, Fracture, Options, Outline, Rings,
    MIN_TRACE_AREA,
};

use std::f64::consts::PI;

type Point = [f64; 2];

/// An image of a shape with 8 × 8 samples a pixel.
fn image(w: usize, h: usize, inside: impl Fn(f64, f64) -> bool) -> Vec<u8> {
    common::sprite(w, h, 8, inside)
}

/// An image from rows of text, top row first: `#` opaque, `.` clear.
fn pixels(rows: &[&str]) -> (Vec<u8>, u32, u32) {
    let rgba = rows
        .iter()
        .flat_map(|r| r.bytes())
        .flat_map(|c| [200, 40, 40, if c == b'#' { 255 } else { 0 }])
        .collect();
    (rgba, rows[0].len() as u32, rows.len() as u32)
}

fn disc(cx: f64, cy: f64, r: f64) -> impl Fn(f64, f64) -> bool {
    move |x, y| (x - cx).powi(2) + (y - cy).powi(2) < r * r
}

/// A square of side `s` centred on (cx, cy), turned by `angle`.
fn square(cx: f64, cy: f64, s: f64, angle: f64) -> impl Fn(f64, f64) -> bool {
    let (sin, cos) = angle.sin_cos();
    move |x, y| {
        let (dx, dy) = (x - cx, y - cy);
        let (u, v) = (cos * dx + sin * dy, -sin * dx + cos * dy);
        u.abs() < s / 2.0 && v.abs() < s / 2.0
    }
}

fn signed_area(ring: &[Point]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}

fn island_area(rings: &Rings) -> f64 {
    rings.iter().map(|r| signed_area(r)).sum()
}

fn orient(a: Point, b: Point, c: Point) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn within_box(a: Point, b: Point, p: Point) -> bool {
    p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// Whether the closed segments a–b and c–d share a point.
fn touch(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (d1, d2, d3, d4) = (
        orient(c, d, a),
        orient(c, d, b),
        orient(a, b, c),
        orient(a, b, d),
    );
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    (d1 == 0.0 && within_box(c, d, a))
        || (d2 == 0.0 && within_box(c, d, b))
        || (d3 == 0.0 && within_box(a, b, c))
        || (d4 == 0.0 && within_box(a, b, d))
}

/// Crossing-number test (for points known not to lie on the ring).
fn inside(p: Point, ring: &[Point]) -> bool {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let (ab, ap) = ([b[0] - a[0], b[1] - a[1]], [p[0] - a[0], p[1] - a[1]]);
    let len = ab[0] * ab[0] + ab[1] * ab[1];
    let t = ((ap[0] * ab[0] + ap[1] * ab[1]) / len).clamp(0.0, 1.0);
    ((ap[0] - t * ab[0]).powi(2) + (ap[1] - t * ab[1]).powi(2)).sqrt()
}

fn ring_distance(p: Point, ring: &[Point]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| segment_distance(p, ring[i], ring[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Checks everything a traced result promises, by brute force: each ring has at least 3
/// points, all within the image; outer rings counter-clockwise, holes clockwise; no
/// repeated point and no two edges touching, across all rings of all islands (edges
/// next to each other share only their common point); holes inside their outer ring;
/// an island inside another's outer ring lies inside one of its holes.
fn check_valid(islands: &[Rings], w: u32, h: u32) {
    let mut edges: Vec<(Point, Point, usize, usize, usize)> = Vec::new(); // a, b, ring, i, n
    let mut ring_no = 0;
    for (k, island) in islands.iter().enumerate() {
        assert!(!island.is_empty());
        for (r, ring) in island.iter().enumerate() {
            assert!(
                ring.len() >= 3,
                "island {k} ring {r}: {} points",
                ring.len()
            );
            for p in ring {
                assert!(
                    (0.0..=w as f64).contains(&p[0]) && (0.0..=h as f64).contains(&p[1]),
                    "{p:?} outside the image"
                );
            }
            let area = signed_area(ring);
            if r == 0 {
                assert!(area > 0.0, "island {k}: outer ring clockwise ({area})");
            } else {
                assert!(
                    area < 0.0,
                    "island {k}: hole {r} counter-clockwise ({area})"
                );
                assert!(
                    ring.iter().all(|&p| inside(p, &island[0])),
                    "island {k}: hole {r} not inside its outer ring"
                );
            }
            let n = ring.len();
            for i in 0..n {
                edges.push((ring[i], ring[(i + 1) % n], ring_no, i, n));
            }
            ring_no += 1;
        }
    }
    for (x, &(a, b, r, i, n)) in edges.iter().enumerate() {
        for &(c, d, s, j, _) in &edges[x + 1..] {
            if r == s && (j == (i + 1) % n || i == (j + 1) % n) {
                // Neighbours: only the shared point, no folding back.
                let (p, q, o) = if j == (i + 1) % n {
                    (a, b, d)
                } else {
                    (c, d, b)
                };
                assert!(
                    !(orient(p, q, o) == 0.0
                        && (q[0] - p[0]) * (o[0] - q[0]) + (q[1] - p[1]) * (o[1] - q[1]) < 0.0),
                    "ring {r} folds back at point {}",
                    (i + 1) % n
                );
                continue;
            }
            assert!(
                !touch(a, b, c, d),
                "edges {a:?}–{b:?} (ring {r}) and {c:?}–{d:?} (ring {s}) touch"
            );
        }
    }
    for (i, a) in islands.iter().enumerate() {
        for (j, b) in islands.iter().enumerate() {
            if i != j && inside(b[0][0], &a[0]) {
                assert!(
                    a[1..].iter().any(|hole| inside(b[0][0], hole)),
                    "island {j} lies on island {i}'s material"
                );
            }
        }
    }
}

/// Checks that every point of `fine` (traced with tolerance 0, which keeps every traced
/// corner) lies within `tolerance` of the matching ring of `coarse`, and every point of
/// `coarse` on `fine`.
fn check_within(fine: &[Rings], coarse: &[Rings], tolerance: f64) {
    assert_eq!(fine.len(), coarse.len(), "island count");
    for (f, c) in fine.iter().zip(coarse) {
        assert_eq!(f.len(), c.len(), "ring count");
        for (fr, cr) in f.iter().zip(c) {
            for &p in fr {
                let d = ring_distance(p, cr);
                assert!(
                    d <= tolerance + 1e-9,
                    "{p:?} is {d} from the simplified ring"
                );
            }
            for &p in cr {
                assert!(ring_distance(p, fr) < 1e-9, "{p:?} is not a traced point");
            }
        }
    }
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b
}

fn centroid(ring: &[Point]) -> Point {
    let n = ring.len() as f64;
    let (x, y) = ring
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
    [x / n, y / n]
}

#[test]
fn disc_with_a_square_hole() {
    let (w, h) = (256, 240);
    let (r, s) = (100.0, 60.0);
    let outer = disc(130.0, 115.0, r);
    let hole = square(140.0, 125.0, s, 0.5);
    let rgba = image(w, h, |x, y| outer(x, y) && !hole(x, y));
    let expected = PI * r * r - s * s;
    for tolerance in [0.0, 0.5] {
        let rings = outline_from_alpha(&rgba, w as u32, h as u32, 128, tolerance).unwrap();
        assert_eq!(rings.len(), 2, "tolerance {tolerance}");
        let area = island_area(&rings);
        // Unsimplified, the level crossings find the edges to a small fraction of a pixel.
        let bound = if tolerance == 0.0 { 0.001 } else { 0.01 };
        assert!(
            relative(area, expected) < bound,
            "tolerance {tolerance}: area {area}, expected {expected}"
        );
        assert!(relative(signed_area(&rings[0]), PI * r * r) < bound);
        assert!(relative(-signed_area(&rings[1]), s * s) < bound);
        // y up: the hole is where it was drawn, not mirrored.
        let c = centroid(&rings[1]);
        assert!(
            (c[0] - 140.0).abs() < 0.5 && (c[1] - 125.0).abs() < 0.5,
            "{c:?}"
        );
        check_valid(&[rings], w as u32, h as u32);
    }
}

#[test]
fn annulus() {
    let (w, h) = (240, 240);
    let (big, small) = (110.0, 60.0);
    let (outer, inner) = (disc(120.0, 120.0, big), disc(120.0, 120.0, small));
    let rgba = image(w, h, |x, y| outer(x, y) && !inner(x, y));
    let rings = outline_from_alpha(&rgba, w as u32, h as u32, 128, 0.5).unwrap();
    assert_eq!(rings.len(), 2);
    let expected = PI * (big * big - small * small);
    assert!(relative(island_area(&rings), expected) < 0.01);
    check_valid(&[rings], w as u32, h as u32);
}

#[test]
fn a_detached_speck_is_dropped() {
    // A disc, a 2×2 opaque speck away from it and a one-pixel clear speck inside it.
    let body = disc(40.0, 40.0, 30.0);
    let with_speck = |speck: f64| {
        image(100, 80, |x, y| {
            let in_speck = (80.0..80.0 + speck).contains(&x) && (60.0..60.0 + speck).contains(&y);
            let in_hole = (40.0..41.0).contains(&x) && (40.0..41.0).contains(&y);
            (body(x, y) && !in_hole) || in_speck
        })
    };
    let islands = islands_from_alpha(&with_speck(2.0), 100, 80, 128, 0.5).unwrap();
    assert_eq!(islands.len(), 1);
    assert_eq!(islands[0].len(), 1, "the one-pixel hole is a speck");
    assert!(relative(island_area(&islands[0]), PI * 900.0) < 0.01);
    // A 3×3 block encloses 8.5 px² (an opaque block's outline cuts each corner by ⅛):
    // above the rule, an island.
    let islands = islands_from_alpha(&with_speck(3.0), 100, 80, 128, 0.0).unwrap();
    assert_eq!(islands.len(), 2);
    assert_eq!(island_area(&islands[1]), 9.0 - 0.5);
    const { assert!(MIN_TRACE_AREA > 2.0 * 2.0 - 0.5 && MIN_TRACE_AREA < 9.0 - 0.5) };
}

#[test]
fn several_islands_largest_first() {
    let (a, b, c) = (
        disc(60.0, 60.0, 50.0),
        disc(160.0, 40.0, 30.0),
        disc(150.0, 100.0, 20.0),
    );
    let rgba = image(200, 130, |x, y| a(x, y) || b(x, y) || c(x, y));
    // Areas as traced (simplification cuts a convex shape's corners: a disc of radius 20
    // at tolerance 0.5 loses up to about 3 %).
    let traced = islands_from_alpha(&rgba, 200, 130, 128, 0.0).unwrap();
    assert_eq!(traced.len(), 3);
    for (island, r) in traced.iter().zip([50.0, 30.0, 20.0]) {
        assert_eq!(island.len(), 1);
        assert!(
            relative(island_area(island), PI * r * r) < 0.003,
            "radius {r}: {}",
            island_area(island)
        );
    }
    let islands = islands_from_alpha(&rgba, 200, 130, 128, 0.5).unwrap();
    assert_eq!(islands.len(), 3);
    check_valid(&islands, 200, 130);
    check_within(&traced, &islands, 0.5);
    let largest = outline_from_alpha(&rgba, 200, 130, 128, 0.5).unwrap();
    assert_eq!(largest, islands[0]);
}

/// A star with a round hole, a small square hole near a tip, a slit 1.2 px wide across
/// another tip and a cut that severs a third, so that simplification meets curves,
/// corners, straight edges and narrow gaps within a ring and between islands.
fn intricate() -> Vec<u8> {
    let hole = disc(100.0, 95.0, 22.0);
    let small = square(150.0, 90.0, 5.0, 0.3);
    image(200, 190, move |x, y| {
        let (dx, dy) = (x - 100.0, y - 95.0);
        let (r, a) = ((dx * dx + dy * dy).sqrt(), dy.atan2(dx));
        let edge = 60.0 + 25.0 * (5.0 * a).cos();
        let slit = (160.0..161.2).contains(&x) && (85.0..105.0).contains(&y);
        let cut = (172.0..173.2).contains(&x);
        r < edge && !hole(x, y) && !small(x, y) && !slit && !cut
    })
}

#[test]
fn simplification_stays_within_the_tolerance() {
    let rgba = intricate();
    let fine = islands_from_alpha(&rgba, 200, 190, 128, 0.0).unwrap();
    check_valid(&fine, 200, 190);
    let points = |islands: &[Rings]| islands.iter().flatten().map(Vec::len).sum::<usize>();
    let traced = points(&fine);
    for tolerance in [0.2, 0.5, 1.0, 2.5, 8.0, 40.0, f64::INFINITY] {
        let coarse = islands_from_alpha(&rgba, 200, 190, 128, tolerance).unwrap();
        check_valid(&coarse, 200, 190);
        check_within(&fine, &coarse, tolerance);
        if tolerance >= 1.0 {
            assert!(
                points(&coarse) * 4 < traced,
                "tolerance {tolerance}: {} of {traced} points",
                points(&coarse)
            );
        }
    }
}

#[test]
fn simplification_keeps_a_small_hole_inside() {
    // A slab with a 4×4 hole 1 px from its top edge: a shortcut of the top edge at any
    // tolerance above 1 px would cut through or pass over the hole.
    let rgba = image(120, 40, |x, y| {
        let slab = (5.0..115.0).contains(&x) && (5.0..39.0).contains(&y);
        let hole = (60.0..64.0).contains(&x) && (34.0..38.0).contains(&y);
        slab && !hole
    });
    for tolerance in [0.0, 2.0, 10.0, f64::INFINITY] {
        let rings = outline_from_alpha(&rgba, 120, 40, 128, tolerance).unwrap();
        assert_eq!(rings.len(), 2, "tolerance {tolerance}");
        check_valid(&[rings], 120, 40);
    }
}

#[test]
fn traced_rings_build_outlines_and_fractures() {
    let outer = disc(130.0, 115.0, 100.0);
    let hole = square(140.0, 125.0, 60.0, 0.5);
    let rgba = image(256, 240, |x, y| outer(x, y) && !hole(x, y));
    let rings = outline_from_alpha(&rgba, 256, 240, 128, 0.5).unwrap();
    for ring in &rings {
        let o = Outline::new(ring).unwrap();
        assert!((o.area() - signed_area(ring).abs()).abs() < 1e-6);
    }
    let options = Options {
        cell_size: 12.0,
        ..Options::default()
    };
    // The rings as they come, hole and all, are an outline: its area is the island's.
    let mut f = Fracture::new(&rings, &options).unwrap();
    f.pattern().check_invariants().unwrap();
    let area = f.pattern().outline().area();
    assert!(relative(area, island_area(&rings)) < 1e-12, "{area}");
    assert_eq!(f.pattern().outline().ring_count(), 2);
    f.strike([130.0, 214.0], [0.0, -1.0], None).unwrap();
    for _ in 0..20 {
        f.step();
    }
    assert!(!f.cracked_edges().is_empty());
}

#[test]
fn an_opaque_image_is_its_rectangle() {
    // Marching squares through pixel centres cuts each corner by ⅛ pixel².
    let (w, h) = (40.0, 30.0);
    let rgba = vec![255; 4 * 40 * 30];
    let rings = outline_from_alpha(&rgba, 40, 30, 255, 0.0).unwrap();
    let mut expected = vec![
        [0.0, 0.5],
        [0.5, 0.0],
        [w - 0.5, 0.0],
        [w, 0.5],
        [w, h - 0.5],
        [w - 0.5, h],
        [0.5, h],
        [0.0, h - 0.5],
    ];
    let ring = &rings[0];
    let start = expected.iter().position(|p| *p == ring[0]).unwrap();
    expected.rotate_left(start);
    assert_eq!(rings, [expected]);
    assert_eq!(signed_area(ring), w * h - 0.5);
}

#[test]
fn y_runs_up_from_the_bottom_left_corner() {
    let (rgba, w, h) = pixels(&["###..", "###..", "###..", ".....", "....."]);
    let rings = outline_from_alpha(&rgba, w, h, 128, 0.0).unwrap();
    for p in &rings[0] {
        assert!(
            (0.0..=3.0).contains(&p[0]) && (2.0..=5.0).contains(&p[1]),
            "{p:?}"
        );
    }
    assert_eq!(signed_area(&rings[0]), 9.0 - 0.5);
}

#[test]
fn the_threshold_is_inclusive() {
    let mut rgba = vec![0u8; 4 * 10 * 10];
    for j in 2..7 {
        for i in 3..8 {
            rgba[4 * (10 * j + i) + 3] = 100;
        }
    }
    // Alpha exactly at the threshold is solid; the contour at level 99.5 runs 0.995 of
    // the way from a clear pixel's centre to the block's: just outside its centres.
    let rings = outline_from_alpha(&rgba, 10, 10, 100, 0.0).unwrap();
    let side = 4.0 + 2.0 * 0.005;
    let area = signed_area(&rings[0]);
    assert!((area - side * side).abs() < 0.01, "{area}");
    assert_eq!(
        outline_from_alpha(&rgba, 10, 10, 101, 0.0),
        Err(Error::NoSolidPixel { threshold: 101 })
    );
    // Threshold 0: every pixel is solid.
    let rings = outline_from_alpha(&rgba, 10, 10, 0, 0.0).unwrap();
    assert_eq!(signed_area(&rings[0]), 100.0 - 0.5);
}

#[test]
fn blocks_meeting_at_a_corner_join_by_the_mean_alpha() {
    let (rgba, w, h) = pixels(&[
        "........", ".###....", ".###....", ".###....", "....###.", "....###.", "....###.",
        "........",
    ]);
    // The corner's four alphas average 127.5: joined at level 127.5 (threshold 128)...
    let joined = islands_from_alpha(&rgba, w, h, 128, 0.0).unwrap();
    assert_eq!(joined.len(), 1);
    assert_eq!(island_area(&joined[0]), 18.0 - 0.5);
    // ...apart at level 199.5.
    let apart = islands_from_alpha(&rgba, w, h, 200, 0.0).unwrap();
    assert_eq!(apart.len(), 2);
    for islands in [&joined, &apart] {
        check_valid(islands, w, h);
    }
}

#[test]
fn random_images_give_valid_rings() {
    // Blobs of random alpha with noise: saddles, specks, holes in holes, islands in holes,
    // pixels on the border; every threshold and tolerance.
    let mut rng = kiretsu::Rng::new(18);
    let (w, h) = (40usize, 36usize);
    for round in 0..40 {
        let blobs: Vec<(f64, f64, f64, f64)> = (0..6)
            .map(|_| {
                (
                    rng.next_f64() * w as f64,
                    rng.next_f64() * h as f64,
                    2.0 + rng.next_f64() * 14.0,
                    rng.next_f64() * 255.0,
                )
            })
            .collect();
        let noise = rng.next_f64() * 120.0;
        let mut rgba = Vec::with_capacity(4 * w * h);
        for j in 0..h {
            for i in 0..w {
                let (x, y) = (i as f64 + 0.5, (h - j) as f64 - 0.5);
                let mut a: f64 = 0.0;
                for &(bx, by, r, level) in &blobs {
                    let d = ((x - bx).powi(2) + (y - by).powi(2)).sqrt();
                    // Rings round each blob's centre: holes, and islands in them.
                    if d < r && ((d / 3.0) as u32).is_multiple_of(2) {
                        a = a.max(level);
                    }
                }
                a += (rng.next_f64() - 0.5) * noise;
                rgba.extend([0, 0, 0, a.clamp(0.0, 255.0) as u8]);
            }
        }
        let threshold = 1 + (rng.next_u64() % 255) as u8;
        let fine = match islands_from_alpha(&rgba, w as u32, h as u32, threshold, 0.0) {
            Ok(islands) => islands,
            Err(Error::NoSolidPixel { .. } | Error::OnlySpecks { .. }) => continue,
            Err(e) => panic!("round {round}: {e}"),
        };
        check_valid(&fine, w as u32, h as u32);
        for tolerance in [0.5, 1.5, 4.0, 20.0, f64::INFINITY] {
            let coarse =
                islands_from_alpha(&rgba, w as u32, h as u32, threshold, tolerance).unwrap();
            check_valid(&coarse, w as u32, h as u32);
            check_within(&fine, &coarse, tolerance);
            for island in &coarse {
                for ring in island {
                    Outline::new(ring)
                        .unwrap_or_else(|e| panic!("round {round}, tolerance {tolerance}: {e}"));
                }
                Outline::from_rings(island)
                    .unwrap_or_else(|e| panic!("round {round}, tolerance {tolerance}: {e}"));
            }
        }
    }
}
