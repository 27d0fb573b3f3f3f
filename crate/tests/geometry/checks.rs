//! The checks every body must pass, against the oracle.

use std::collections::HashSet;

use glam::DVec2;
use kiretsu::{Frame, Geometry, Mesh, Outline, Pattern, Polygons};

use super::oracle::*;

/// Everything about one body: `cells` of `pattern`, for the given vertex limits.
pub fn check_body(
    g: &mut Geometry,
    pattern: &Pattern,
    cells: &[u32],
    limits: &[usize],
    what: &str,
) {
    let in_body: HashSet<u32> = cells.iter().copied().collect();
    let polygons: Vec<Vec<DVec2>> = cells.iter().map(|&c| cell_polygon(pattern, c)).collect();
    let (area, centroid, inertia) = triangle_mass(&polygons);
    let scale = pattern.cell_size();
    let close = |a: f64, b: f64, rel: f64| (a - b).abs() <= rel * b.abs().max(1e-300);

    let mass = g.mass_properties(pattern, cells).unwrap();
    assert!(
        close(mass.area, area, 1e-9),
        "{what}: area {} vs {area}",
        mass.area
    );
    assert!(
        mass.centroid.distance(centroid) <= 1e-9 * scale,
        "{what}: centroid {} vs {centroid}",
        mass.centroid
    );
    assert!(
        close(mass.inertia, inertia, 1e-9),
        "{what}: inertia {} vs {inertia}",
        mass.inertia
    );

    check_rings(g, pattern, cells, area, what);
    for &max in limits {
        check_parts(g, pattern, cells, &in_body, area, mass.centroid, max, what);
    }
    check_mesh(g, pattern, cells, area, what);
}

pub fn check_rings(g: &mut Geometry, pattern: &Pattern, cells: &[u32], area: f64, what: &str) {
    let mut rings = Polygons::new();
    g.outline(pattern, cells, &mut rings).unwrap();
    let rings: Vec<Vec<DVec2>> = rings.iter().map(points).collect();
    assert!(!rings.is_empty(), "{what}: no ring");
    let areas: Vec<f64> = rings.iter().map(|r| signed_area(r)).collect();
    let total: f64 = areas.iter().sum();
    assert!(
        (total - area).abs() <= 1e-9 * area,
        "{what}: rings {total} vs {area}"
    );
    // A body is connected: one outer ring, first; holes after it.
    assert!(areas[0] > 0.0, "{what}: first ring {areas:?}");
    assert!(
        areas[1..].iter().all(|&a| a < 0.0),
        "{what}: rings {areas:?}"
    );
    for (i, ring) in rings.iter().enumerate() {
        assert_simple(ring, &format!("{what}: ring {i}"));
    }
    // Every side of a body cell whose other side is not in the body (another body, or
    // the outside) lies along a ring, in the same direction.
    let sides: HashSet<(u32, u32)> = cells
        .iter()
        .flat_map(|&c| {
            let poly = pattern.polygon(c);
            (0..poly.len()).map(move |k| (poly[k], poly[(k + 1) % poly.len()]))
        })
        .collect();
    let p = |k: u32| pattern.points()[k as usize];
    let tolerance = 1e-9 * pattern.cell_size();
    for &(a, b) in &sides {
        if sides.contains(&(b, a)) {
            continue;
        }
        let on_ring = rings.iter().any(|ring| {
            (0..ring.len()).any(|k| {
                let (r0, r1) = (ring[k], ring[(k + 1) % ring.len()]);
                (r1 - r0).dot(p(b) - p(a)) > 0.0
                    && distance_to_segment(p(a), r0, r1) <= tolerance
                    && distance_to_segment(p(b), r0, r1) <= tolerance
            })
        });
        assert!(on_ring, "{what}: boundary side {a} → {b} on no ring");
    }
}

#[allow(clippy::too_many_arguments)]
pub fn check_parts(
    g: &mut Geometry,
    pattern: &Pattern,
    cells: &[u32],
    in_body: &HashSet<u32>,
    area: f64,
    centroid: DVec2,
    max: usize,
    what: &str,
) {
    let what = format!("{what}, max_vertices {max}");
    let mut world = Polygons::new();
    let mut local = Polygons::new();
    g.convex_parts(pattern, cells, max, Frame::World, &mut world)
        .unwrap();
    g.convex_parts(pattern, cells, max, Frame::Centroid, &mut local)
        .unwrap();
    assert_eq!(
        world.offsets, local.offsets,
        "{what}: frames differ in shape"
    );
    for (&w, &l) in world.points.iter().zip(&local.points) {
        let shifted = DVec2::from(l) + centroid;
        assert!(shifted.distance(DVec2::from(w)) <= 1e-9 * pattern.cell_size());
    }
    assert_eq!(world.coords().len(), 2 * world.points.len());
    let parts: Vec<Vec<DVec2>> = world.iter().map(points).collect();
    assert!(!parts.is_empty(), "{what}: no part");
    for (i, part) in parts.iter().enumerate() {
        let n = part.len();
        assert!((3..=max).contains(&n), "{what}: part {i} has {n} vertices");
        for k in 0..n {
            let turn = cross(
                part[(k + 1) % n] - part[k],
                part[(k + 2) % n] - part[(k + 1) % n],
            );
            assert!(
                turn > 0.0,
                "{what}: part {i} is not strictly convex at {k}: {part:?}"
            );
        }
        // Inside the body: points between the part's centroid and its corners lie in
        // the body's cells.
        let mid = part.iter().sum::<DVec2>() / n as f64;
        for &corner in part {
            let q = (mid + corner) / 2.0;
            let cell = pattern.cell_at(q);
            assert!(
                cell.is_some_and(|c| in_body.contains(&c)),
                "{what}: part {i} reaches outside the body at {q}"
            );
        }
    }
    assert_tiles(&parts, area, &format!("{what}: parts"));
}

/// The convex polygons tile a region of `area`: their areas sum to it (relative error
/// ≤ 1e-9) and no two overlap.
pub fn assert_tiles(polys: &[Vec<DVec2>], area: f64, what: &str) {
    let total: f64 = polys.iter().map(|p| signed_area(p)).sum();
    assert!(
        (total - area).abs() <= 1e-9 * area,
        "{what}: area {total}, not {area}"
    );
    let overlap = worst_overlap(polys);
    assert!(overlap <= 1e-9 * area, "{what}: two overlap by {overlap}");
}

pub fn check_mesh(g: &mut Geometry, pattern: &Pattern, cells: &[u32], area: f64, what: &str) {
    let mut mesh = Mesh::new();
    g.mesh(pattern, &[cells], None, &mut mesh).unwrap();
    assert_eq!(mesh.index_offsets, [0, mesh.indices.len() as u32]);
    assert_eq!(mesh.vertex_offsets, [0, mesh.vertex_count() as u32]);
    let triangles = mesh_triangles(&mesh, 0);
    for (i, t) in triangles.iter().enumerate() {
        assert!(
            signed_area(t) > 0.0,
            "{what}: triangle {i} is not counter-clockwise"
        );
    }
    assert_tiles(&triangles, area, &format!("{what}: triangles"));
    assert!(
        mesh.uvs
            .as_flattened()
            .iter()
            .all(|&t| (0.0..=1.0).contains(&t)),
        "{what}: UV outside [0, 1]"
    );
}

/// The triangles of body `b` of a mesh.
pub fn mesh_triangles(mesh: &Mesh, b: usize) -> Vec<Vec<DVec2>> {
    let (lo, hi) = (
        mesh.index_offsets[b] as usize,
        mesh.index_offsets[b + 1] as usize,
    );
    let (vlo, vhi) = (mesh.vertex_offsets[b], mesh.vertex_offsets[b + 1]);
    mesh.indices[lo..hi]
        .chunks_exact(3)
        .map(|t| {
            t.iter()
                .map(|&v| {
                    assert!(
                        (vlo..vhi).contains(&v),
                        "index {v} outside body {b}'s vertices"
                    );
                    DVec2::from(mesh.positions[v as usize])
                })
                .collect()
        })
        .collect()
}

pub fn pattern(outline: &[[f64; 2]], cell: f64, seed: u64) -> Pattern {
    Pattern::new(Outline::new(outline).unwrap(), cell, seed).unwrap()
}

pub fn all_cells(p: &Pattern) -> Vec<u32> {
    (0..p.cells().len() as u32).collect()
}
