//! Outlines with holes (SPEC §1): the cells partition the material around the holes, a
//! hole's rim is a surface like the outer one, strikes in a hole are refused, and cracks
//! between the rims separate material as planar duality says.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use common::*;
use glam::DVec2;
use kiretsu::{Error, Fracture, Model, Options, Outline, Pattern};

/// A square ring of side `side` around (`cx`, `cy`), counter-clockwise.
fn square(cx: f64, cy: f64, side: f64) -> Vec<[f64; 2]> {
    let h = side / 2.0;
    vec![
        [cx - h, cy - h],
        [cx + h, cy - h],
        [cx + h, cy + h],
        [cx - h, cy + h],
    ]
}

/// A 400 × 200 slab with holes of several kinds: a large disc, a small square (smaller
/// than a cell at the larger cell sizes), a concave L and a star.
fn holed_slab() -> Vec<Vec<[f64; 2]>> {
    let shift = |ring: Vec<[f64; 2]>, dx: f64, dy: f64| -> Vec<[f64; 2]> {
        ring.into_iter().map(|[x, y]| [x + dx, y + dy]).collect()
    };
    let l: Vec<[f64; 2]> = l_shape()
        .into_iter()
        .map(|[x, y]| [x * 0.2, y * 0.2])
        .collect();
    vec![
        rect(400.0, 200.0),
        shift(disc(40, 45.0), 80.0, 100.0),
        square(200.0, 40.0, 6.0),
        shift(l, 170.0, 110.0),
        shift(star(5, 30.0, 12.0), 120.0, -100.0),
    ]
}

fn pattern(rings: &[Vec<[f64; 2]>], cell: f64, seed: u64) -> Pattern {
    Pattern::new(Outline::from_rings(rings).unwrap(), cell, seed).unwrap()
}

/// Whether `p` is inside the ring (even-odd).
fn in_ring(ring: &[DVec2], p: DVec2) -> bool {
    let mut inside = false;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

fn cell_polygon(p: &Pattern, c: u32) -> Vec<DVec2> {
    p.polygon(c)
        .iter()
        .map(|&k| p.points()[k as usize])
        .collect()
}

/// The partition with holes: the pattern's own check (areas sum to the outer ring's less
/// the holes', within 1e-9; every edge between two distinct cells, on both boundaries),
/// and a fine grid of points, each in exactly one cell when in the material and in none
/// when in a hole.
fn assert_partition(p: &Pattern) {
    p.check_invariants().unwrap();
    let o = p.outline();
    let holes: f64 = o.rings().skip(1).map(area).sum();
    let total: f64 = p.cells().iter().map(|c| c.area).sum();
    let expected = area(o.ring(0)) - holes;
    assert!(
        (total - expected).abs() <= 1e-9 * expected,
        "{total} vs {expected}"
    );
    let polygons: Vec<Vec<DVec2>> = (0..p.cells().len() as u32)
        .map(|c| cell_polygon(p, c))
        .collect();
    let (min, max) = o.bounds();
    let n = 150;
    for i in 0..n {
        for j in 0..n {
            let q = DVec2::new(
                min.x + (max.x - min.x) * (i as f64 + 0.371) / n as f64,
                min.y + (max.y - min.y) * (j as f64 + 0.529) / n as f64,
            );
            let in_hole = o.rings().skip(1).any(|r| in_ring(r, q));
            let holders = polygons.iter().filter(|poly| in_ring(poly, q)).count();
            let material = in_ring(o.ring(0), q) && !in_hole;
            assert_eq!(
                holders, material as usize,
                "point {q} is in {holders} cells"
            );
        }
    }
}

fn area(ring: &[DVec2]) -> f64 {
    let mut twice = 0.0;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        twice += a.x * b.y - a.y * b.x;
    }
    (twice / 2.0).abs()
}

#[test]
fn cells_partition_the_material_around_the_holes() {
    for (cell, seed) in [(8.0, 1), (15.0, 2), (25.0, 3), (40.0, 4), (90.0, 5)] {
        let p = pattern(&holed_slab(), cell, seed);
        assert_partition(&p);
    }
}

/// The surface nodes on ring `r` of the pattern's outline.
fn rim_nodes(p: &Pattern, r: usize) -> usize {
    let ring = p.outline().ring(r);
    (0..p.node_count() as u32)
        .filter(|&n| p.is_surface(n))
        .filter(|&n| {
            let q = p.node(n);
            (0..ring.len()).any(|i| {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                let ab = b - a;
                let t = ((q - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                (a + ab * t).distance(q) <= 1e-9 * ab.length()
            })
        })
        .count()
}

#[test]
fn every_hole_rim_is_a_surface_even_one_smaller_than_a_cell() {
    // At cell size 90 the 6-unit square and others lie inside one site's cell; that cell
    // is cut in two through the hole, so its rim gets surface nodes too.
    for (cell, seed) in [(8.0, 1), (40.0, 4), (90.0, 5), (90.0, 6), (150.0, 7)] {
        let p = pattern(&holed_slab(), cell, seed);
        assert_partition(&p);
        for r in 1..p.outline().ring_count() {
            assert!(rim_nodes(&p, r) >= 2, "hole {r} at cell {cell}: no surface");
        }
    }
}

#[test]
fn many_small_holes_in_few_cells_partition() {
    // A perforated plate: 5 × 3 holes, several in one cell at the larger sizes.
    let mut rings = vec![rect(300.0, 180.0)];
    for i in 0..5 {
        for j in 0..3 {
            let (x, y) = (40.0 + 55.0 * i as f64, 40.0 + 50.0 * j as f64);
            rings.push(if (i + j) % 2 == 0 {
                square(x, y, 10.0)
            } else {
                disc(9, 6.0)
                    .into_iter()
                    .map(|[a, b]| [a + x, b + y])
                    .collect()
            });
        }
    }
    for seed in 0..12 {
        for cell in [20.0, 60.0, 110.0, 200.0] {
            let p = pattern(&rings, cell, seed);
            assert_partition(&p);
        }
    }
}

fn options(cell: f64, seed: u64) -> Options {
    Options {
        cell_size: cell,
        seed,
        model: Model::BreakPoints,
        step_size: 4.0,
        ..Options::default()
    }
}

#[test]
fn a_strike_inside_a_hole_is_refused_and_changes_nothing() {
    let mut f = Fracture::new(&holed_slab(), &options(15.0, 2)).unwrap();
    f.strike([300.0, 20.0], [0.0, 1.0], None).unwrap();
    f.steps(10);
    let before = kiretsu::scenario::state_json(&f);
    for point in [[80.0, 100.0], [200.0, 40.0], [320.0, 100.0]] {
        let e = f.strike(point, [0.0, -1.0], None).unwrap_err();
        assert!(matches!(e, Error::Outside { .. }), "{e:?}");
    }
    assert_eq!(kiretsu::scenario::state_json(&f), before);
}

#[test]
fn holes_in_the_scenario_json_build_the_same_object() {
    let rings = holed_slab();
    let text = serde_json::json!({ "outline": rings, "cell_size": 15.0, "seed": 2 }).to_string();
    let s = kiretsu::scenario::Scenario::from_json(&text).unwrap();
    let from_json = s.build().unwrap();
    let direct = Fracture::new(&rings, &options(15.0, 2)).unwrap();
    assert_eq!(
        kiretsu::scenario::state_json(&from_json),
        kiretsu::scenario::state_json(&direct)
    );
    // The rings in the other orientation, closed, give the same pattern.
    let flipped: Vec<Vec<[f64; 2]>> = rings
        .iter()
        .map(|r| {
            let mut r = r.clone();
            r.reverse();
            r.push(r[0]);
            r
        })
        .collect();
    let flipped = Fracture::new(&flipped, &options(15.0, 2)).unwrap();
    assert_eq!(
        flipped.pattern().cells().len(),
        direct.pattern().cells().len()
    );
    assert_eq!(
        flipped.pattern().outline().area(),
        direct.pattern().outline().area()
    );
}

/// The bodies by a search over the uncracked edges: cells joined when an edge between
/// them has not cracked.
fn bodies_by_search(f: &Fracture) -> Vec<u32> {
    let p = f.pattern();
    let cracked: std::collections::HashSet<u32> = f.cracked_edges().into_iter().collect();
    let mut body = vec![u32::MAX; p.cells().len()];
    let mut next = 0;
    for start in 0..p.cells().len() {
        if body[start] != u32::MAX {
            continue;
        }
        let mut stack = vec![start as u32];
        body[start] = next;
        while let Some(c) = stack.pop() {
            for &e in p.cell_edges(c) {
                if cracked.contains(&e) {
                    continue;
                }
                let [a, b] = p.edges()[e as usize].cells;
                let other = if a == c { b } else { a };
                if body[other as usize] == u32::MAX {
                    body[other as usize] = next;
                    stack.push(other);
                }
            }
        }
        next += 1;
    }
    body
}

/// Whether two labellings group the cells alike.
fn same_grouping(a: &[u32], b: &[u32]) -> bool {
    let mut pairs = std::collections::HashMap::new();
    let mut back = std::collections::HashMap::new();
    a.iter()
        .zip(b)
        .all(|(x, y)| *pairs.entry(*x).or_insert(*y) == *y && *back.entry(*y).or_insert(*x) == *x)
}

#[test]
fn cracks_from_the_outer_rim_to_a_hole_detach_the_piece_between() {
    // A slab with a wide window near its top: a bridge 15 units deep between the window
    // and the top edge. A strike on the bridge with a short reach cracks across it on
    // both sides of the point — each crack from the outer rim to the window's rim — and
    // the piece of bridge between breaks off; nothing else does.
    let rings = vec![
        rect(400.0, 200.0),
        vec![
            [100.0, 150.0],
            [300.0, 150.0],
            [300.0, 185.0],
            [100.0, 185.0],
        ],
    ];
    for seed in 0..6 {
        let mut f = Fracture::new(&rings, &options(8.0, seed)).unwrap();
        f.strike([200.0, 192.0], [0.0, -1.0], Some(40.0)).unwrap();
        f.propagate(200.0).unwrap();
        assert!(same_grouping(&f.cell_bodies(), &bodies_by_search(&f)));
        let fragments: Vec<_> = f.bodies().into_iter().filter(|b| !b.main).collect();
        assert!(!fragments.is_empty(), "seed {seed}: nothing broke off");
        let p = f.pattern();
        let bridge = fragments.iter().any(|b| {
            b.cells.iter().any(|&c| {
                let cell = p.cells()[c as usize];
                cell.centroid.y > 185.0 && cell.area > 20.0
            })
        });
        assert!(bridge, "seed {seed}: no piece of the bridge broke off");
        for b in &fragments {
            for &c in &b.cells {
                let m = p.cells()[c as usize].centroid;
                assert!(
                    m.y > 140.0 && (m.x - 200.0).abs() < 60.0,
                    "seed {seed}: {m}"
                );
            }
        }
    }
}

#[test]
fn bodies_split_as_a_search_finds_them_around_holes() {
    // Shattering the holed slab with several strikes: at every stage the bodies are the
    // groups a search over the uncracked edges finds.
    for seed in 0..3 {
        let mut f = Fracture::new(&holed_slab(), &options(15.0, seed)).unwrap();
        for (k, point) in [[20.0, 100.0], [150.0, 60.0], [380.0, 20.0]]
            .into_iter()
            .enumerate()
        {
            f.strike(point, [0.0, -1.0], Some(60.0 + 40.0 * k as f64))
                .unwrap();
            for _ in 0..8 {
                f.steps(5);
                assert!(
                    same_grouping(&f.cell_bodies(), &bodies_by_search(&f)),
                    "seed {seed}"
                );
            }
        }
        assert!(f.body_count() > 3);
    }
}
