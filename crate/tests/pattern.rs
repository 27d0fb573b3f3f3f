//! The pattern partitions the object (SPEC §1).
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use common::*;
use kiretsu::{Outline, Pattern};

fn build(outline: &[[f64; 2]], r: f64, seed: u64) -> Pattern {
    Pattern::new(Outline::new(outline).unwrap(), r, seed).unwrap()
}

/// Polygon overlap test: the cells' areas sum to the outline's, and every sample point
/// of a fine grid inside the outline lies in exactly one cell.
fn assert_partition(p: &Pattern) {
    p.check_invariants().unwrap();
    let (min, max) = p.outline().bounds();
    let n = 120;
    for i in 0..n {
        for j in 0..n {
            let q = glam::DVec2::new(
                min.x + (max.x - min.x) * (i as f64 + 0.371) / n as f64,
                min.y + (max.y - min.y) * (j as f64 + 0.529) / n as f64,
            );
            let holders = (0..p.cells().len() as u32)
                .filter(|&c| {
                    let poly: Vec<_> = p
                        .polygon(c)
                        .iter()
                        .map(|&k| p.points()[k as usize])
                        .collect();
                    contains(&poly, q)
                })
                .count();
            let inside = p.outline().contains(q);
            assert_eq!(holders, inside as usize, "point {q} is in {holders} cells");
        }
    }
}

fn contains(poly: &[glam::DVec2], p: glam::DVec2) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

#[test]
fn convex_rectangle_partitions() {
    let p = build(&rect(400.0, 200.0), 20.0, 7);
    assert!(p.cells().len() > 100);
    assert_partition(&p);
}

#[test]
fn concave_outlines_partition() {
    for (name, o) in [
        ("L", l_shape()),
        ("U", u_shape()),
        ("star", star(5, 180.0, 70.0)),
    ] {
        for seed in 0..3 {
            let p = build(&o, 15.0, seed);
            assert!(p.cells().len() > 50, "{name}");
            assert_partition(&p);
        }
    }
}

#[test]
fn clipped_cells_that_fall_apart_become_several_cells() {
    // A comb: thin teeth far narrower than the cell size, so one Voronoi cell spans
    // several teeth and must split into one cell per tooth.
    let mut o = vec![[0.0, 0.0], [200.0, 0.0], [200.0, 60.0]];
    for k in (0..10).rev() {
        let x = 20.0 * k as f64;
        o.push([x + 12.0, 60.0]);
        o.push([x + 12.0, 20.0]);
        o.push([x + 4.0, 20.0]);
        o.push([x + 4.0, 60.0]);
    }
    o.push([0.0, 60.0]);
    let p = build(&o, 40.0, 3);
    assert_partition(&p);
    let mut sites: Vec<u32> = p.cells().iter().map(|c| c.site).collect();
    let n = sites.len();
    sites.dedup();
    assert!(sites.len() < n, "some site should own several cells");
}

#[test]
fn tiny_and_degenerate_site_counts() {
    // One site (outline smaller than the cell size) and a handful of sites.
    for r in [1000.0, 150.0, 90.0] {
        let p = build(&rect(100.0, 100.0), r, 1);
        assert_partition(&p);
    }
}

#[test]
fn surface_nodes_lie_on_the_outline_and_edges_are_inside() {
    let p = build(&u_shape(), 12.0, 5);
    for n in 0..p.node_count() as u32 {
        let q = p.node(n);
        let on = p.outline().points().iter().enumerate().any(|(i, &a)| {
            let pts = p.outline().points();
            let b = pts[(i + 1) % pts.len()];
            let t = ((q - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
            (a + (b - a) * t).distance(q) < 1e-9
        });
        assert_eq!(on, p.is_surface(n), "node {n} at {q}");
    }
    for e in p.edges() {
        let m = (p.node(e.nodes[0]) + p.node(e.nodes[1])) * 0.5;
        assert!(p.outline().contains(m));
        assert!((p.node(e.nodes[0]).distance(p.node(e.nodes[1])) - e.length).abs() < 1e-12);
    }
}

#[test]
fn same_seed_same_pattern() {
    let a = build(&star(6, 150.0, 60.0), 10.0, 11);
    let b = build(&star(6, 150.0, 60.0), 10.0, 11);
    assert_eq!(a.points(), b.points());
    assert_eq!(a.edges(), b.edges());
    assert_eq!(a.cells(), b.cells());
}
