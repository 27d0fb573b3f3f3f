//! Body geometry (issue 17): outline rings, convex parts, mass properties and meshes of
//! bodies, checked against computations written here independently of the library —
//! triangle integrals, polygon clipping, segment crossings — on whole objects with known
//! answers and on every body of real fractures.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

#[path = "../common/mod.rs"]
mod common;

mod bodies;
mod checks;
mod oracle;
mod shapes;

use std::collections::HashSet;

use glam::DVec2;
use kiretsu::{
    Error, Fracture, Frame, Geometry, Mesh, Model, Options, Pattern, Polygons, DEFAULT_MAX_VERTICES,
};

use checks::*;
use oracle::*;
use shapes::*;

// ---- Whole objects, against what is known of them. ----

#[test]
fn whole_concave_objects_have_their_known_mass_properties() {
    let u_rects = [
        [0.0, 0.0, 360.0, 100.0],
        [0.0, 100.0, 100.0, 280.0],
        [260.0, 100.0, 360.0, 280.0],
    ];
    let l_rects = [[0.0, 0.0, 400.0, 90.0], [0.0, 90.0, 110.0, 320.0]];
    let star_mass = {
        // The star is star-shaped about its centre: a fan of triangles from there.
        let s: Vec<DVec2> = star().iter().map(|&[x, y]| DVec2::new(x, y)).collect();
        let c = DVec2::new(180.0, 180.0);
        let fan: Vec<Vec<DVec2>> = (0..s.len())
            .map(|i| vec![c, s[i], s[(i + 1) % s.len()]])
            .collect();
        triangle_mass(&fan)
    };
    let mut g = Geometry::new();
    for (name, outline, expected) in [
        ("U", u(), rectangles_mass(&u_rects)),
        ("L-beam", lbeam(), rectangles_mass(&l_rects)),
        ("star", star(), star_mass),
    ] {
        for seed in [1, 2] {
            let p = pattern(&outline, 17.0, seed);
            let m = g.mass_properties(&p, &all_cells(&p)).unwrap();
            let (area, centroid, inertia) = expected;
            assert!(
                (m.area - area).abs() <= 1e-9 * area,
                "{name}: area {} vs {area}",
                m.area
            );
            assert!(
                m.centroid.distance(centroid) <= 1e-9 * 400.0,
                "{name}: centroid {}",
                m.centroid
            );
            assert!(
                (m.inertia - inertia).abs() <= 1e-9 * inertia,
                "{name}: inertia {} vs {inertia}",
                m.inertia
            );
        }
    }
}

#[test]
fn the_outline_of_a_whole_object_is_its_outline() {
    let mut g = Geometry::new();
    for (outline, corners) in [
        (slab(), slab()),
        (slab_with_midpoints(), slab()),
        (lbeam(), lbeam()),
        (u(), u()),
        (star(), star()),
    ] {
        let p = pattern(&outline, 19.0, 3);
        let mut rings = Polygons::new();
        g.outline(&p, &all_cells(&p), &mut rings).unwrap();
        assert_eq!(rings.len(), 1);
        // The surface nodes along the sides are flat and dropped: the corners remain.
        let mut got: Vec<[u64; 2]> = rings
            .polygon(0)
            .iter()
            .map(|q| [q[0].to_bits(), q[1].to_bits()])
            .collect();
        let mut want: Vec<[u64; 2]> = corners
            .iter()
            .map(|&[x, y]| [x.to_bits(), y.to_bits()])
            .collect();
        got.sort_unstable();
        want.sort_unstable();
        assert_eq!(got, want);
        assert!(signed_area(&points(rings.polygon(0))) > 0.0);
    }
}

#[test]
fn a_body_around_an_enclosed_piece_has_a_hole_ring() {
    let p = pattern(&slab(), 20.0, 5);
    // An inner cell, far from the outline, and the cells around it.
    let inner = (0..p.cells().len() as u32)
        .find(|&c| {
            p.polygon(c)
                .iter()
                .all(|&k| (k as usize) < p.node_count() && !p.is_surface(k))
                && p.cells()[c as usize]
                    .centroid
                    .distance(DVec2::new(200.0, 100.0))
                    < 40.0
        })
        .unwrap();
    let around: Vec<u32> = (0..p.cells().len() as u32)
        .filter(|&c| c != inner && p.polygon(c).iter().any(|k| p.polygon(inner).contains(k)))
        .collect();
    let mut g = Geometry::new();
    let mut rings = Polygons::new();
    for (what, body) in [
        (
            "all but one cell",
            all_cells(&p)
                .into_iter()
                .filter(|&c| c != inner)
                .collect::<Vec<_>>(),
        ),
        ("the ring of cells around it", around.clone()),
    ] {
        g.outline(&p, &body, &mut rings).unwrap();
        assert_eq!(rings.len(), 2, "{what}");
        let hole = points(rings.polygon(1));
        let cell_area = p.cells()[inner as usize].area;
        assert!(
            (signed_area(&hole) + cell_area).abs() <= 1e-9 * cell_area,
            "{what}"
        );
        let mut hole_points: Vec<DVec2> = hole.clone();
        let mut cell_points = cell_polygon(&p, inner);
        let key = |q: &DVec2| (q.x.to_bits(), q.y.to_bits());
        hole_points.sort_by_key(key);
        cell_points.sort_by_key(key);
        assert_eq!(
            hole_points, cell_points,
            "{what}: the hole is the enclosed cell"
        );
        check_body(&mut g, &p, &body, &[3, 8], what);
    }
    // Open the ring by one cell: the hole joins the outside, one ring remains.
    let open = &around[1..];
    g.outline(&p, open, &mut rings).unwrap();
    assert_eq!(rings.len(), 1);
}

#[test]
fn cells_are_split_where_they_must_be() {
    let p = pattern(&u(), 23.0, 4);
    let mut g = Geometry::new();
    let mut parts = Polygons::new();
    // Corners and concave corners of a cell, by the test's own reckoning.
    let corners = |c: u32| {
        let poly = cell_polygon(&p, c);
        let n = poly.len();
        let turns: Vec<f64> = (0..n)
            .map(|k| {
                cross(
                    poly[(k + 1) % n] - poly[k],
                    poly[(k + 2) % n] - poly[(k + 1) % n],
                )
            })
            .collect();
        (
            turns.iter().filter(|&&t| t > 1e-9).count(),
            turns.iter().filter(|&&t| t < -1e-9).count(),
        )
    };
    let mut concave = 0;
    for c in 0..p.cells().len() as u32 {
        let (count, reflex) = corners(c);
        g.convex_parts(&p, &[c], 3, Frame::World, &mut parts)
            .unwrap();
        if reflex == 0 {
            // A convex cell under max_vertices = 3: the fewest triangles, n − 2.
            assert_eq!(parts.len(), count - 2, "cell {c}");
        }
        g.convex_parts(&p, &[c], 16, Frame::World, &mut parts)
            .unwrap();
        if reflex > 0 {
            concave += 1;
            // Triangles merged back while convex leave at most 2r + 1 pieces for r
            // concave corners (Hertel–Mehlhorn's bound).
            assert!(
                (2..=2 * reflex + 1).contains(&parts.len()),
                "non-convex cell {c} ({reflex} concave corners) in {} parts",
                parts.len()
            );
        } else {
            assert_eq!(parts.len(), 1, "convex cell {c}");
        }
        check_body(&mut g, &p, &[c], &[3, 4, 8], &format!("cell {c}"));
    }
    assert!(concave >= 2, "the U's inner corners cut {concave} cells");
}

#[test]
fn neighbouring_cells_merge_while_convex() {
    // A strip thinner than the cell size: every cell spans it, every inner edge runs from
    // the bottom side to the top one, so neighbours merge into ever larger quadrilaterals.
    let p = pattern(&common::rect(400.0, 12.0), 20.0, 6);
    let cells = all_cells(&p);
    assert!(cells.len() >= 10);
    let mut g = Geometry::new();
    let mut parts = Polygons::new();
    g.convex_parts(&p, &cells, 4, Frame::World, &mut parts)
        .unwrap();
    assert_eq!(parts.len(), 1, "{parts:?}");
    // The rectangle itself, from whichever corner.
    let corners = [[0.0, 0.0], [400.0, 0.0], [400.0, 12.0], [0.0, 12.0]];
    let got = parts.polygon(0);
    let start = corners.iter().position(|c| *c == got[0]).unwrap();
    assert_eq!(got, [0, 1, 2, 3].map(|k| corners[(start + k) % 4]));
    check_body(&mut g, &p, &cells, &[3, 4, 8], "strip");
    // Half of it: still one part.
    let half: Vec<u32> = cells
        .iter()
        .copied()
        .filter(|&c| p.cells()[c as usize].centroid.x < 200.0)
        .collect();
    g.convex_parts(&p, &half, 4, Frame::World, &mut parts)
        .unwrap();
    assert_eq!(parts.len(), 1);
}
// ---- Every body of real fractures. ----

fn fracture(outline: &[[f64; 2]], seed: u64) -> Fracture {
    Fracture::new(
        outline,
        &Options {
            cell_size: 21.0,
            seed,
            model: Model::BreakPoints,
            step_size: 4.0,
            ..Options::default()
        },
    )
    .unwrap()
}

fn check_every_body(f: &Fracture, what: &str) -> usize {
    let mut g = Geometry::new();
    let bodies = f.bodies();
    for (b, body) in bodies.iter().enumerate() {
        check_body(
            &mut g,
            f.pattern(),
            &body.cells,
            &[3, 4, 8, 16],
            &format!("{what}: body {b}"),
        );
        // Area and centroid are the body's own, bit for bit.
        let m = g.mass_properties(f.pattern(), &body.cells).unwrap();
        assert_eq!(
            (m.area, m.centroid),
            (body.area, body.centroid),
            "{what}: body {b}"
        );
    }
    // One mesh for every body.
    let lists: Vec<&[u32]> = bodies.iter().map(|b| &b.cells[..]).collect();
    let mut mesh = Mesh::new();
    g.mesh(f.pattern(), &lists, None, &mut mesh).unwrap();
    assert_eq!(mesh.body_count(), bodies.len());
    for (b, body) in bodies.iter().enumerate() {
        let total: f64 = mesh_triangles(&mesh, b)
            .iter()
            .map(|t| signed_area(t))
            .sum();
        assert!(
            (total - body.area).abs() <= 1e-9 * body.area,
            "{what}: body {b} mesh"
        );
    }
    bodies.iter().filter(|b| b.cells.len() > 1).count()
}

#[test]
fn every_body_of_partial_fractures() {
    let mut multi = 0;
    for (name, outline) in [
        ("slab", slab()),
        ("slab with midpoints", slab_with_midpoints()),
        ("L-beam", lbeam()),
        ("U", u()),
        ("star", star()),
    ] {
        let (lo, hi) = bounds(
            &outline
                .iter()
                .map(|&[x, y]| DVec2::new(x, y))
                .collect::<Vec<_>>(),
        );
        for seed in [1, 2, 3] {
            let mut f = fracture(&outline, seed);
            // Strikes of limited reach here and there break off pieces of several cells.
            for (k, (fx, fy)) in [(0.5, 0.9), (0.2, 0.3), (0.8, 0.2), (0.35, 0.6)]
                .into_iter()
                .enumerate()
            {
                let at = [lo.x + (hi.x - lo.x) * fx, lo.y + (hi.y - lo.y) * fy];
                if let Some(c) = f.pattern().cell_at(DVec2::from(at)) {
                    let aim = f.pattern().cells()[c as usize].centroid;
                    let dir = [(k as f64 * 1.7).cos(), -(k as f64 * 1.7).sin().abs() - 0.2];
                    f.strike(aim.to_array(), dir, Some(90.0)).unwrap();
                    f.propagate(60.0).unwrap();
                }
            }
            f.propagate(200.0).unwrap();
            multi += check_every_body(&f, &format!("{name} seed {seed}"));
        }
    }
    assert!(
        multi >= 10,
        "only {multi} bodies of several cells were checked"
    );
}

#[test]
fn every_body_of_full_shatterings() {
    for (name, outline, at) in [
        ("slab", slab(), [200.0, 190.0]),
        ("U", u(), [180.0, 90.0]),
        ("star", star(), [180.0, 180.0]),
    ] {
        let mut f = fracture(&outline, 9);
        let c = f.pattern().cell_at(DVec2::from(at)).unwrap();
        let aim = f.pattern().cells()[c as usize].centroid;
        f.strike(aim.to_array(), [0.0, -1.0], None).unwrap();
        f.propagate(4000.0).unwrap();
        assert!(f.body_count() > f.pattern().cells().len() / 2, "{name}");
        check_every_body(&f, &format!("{name} shattered"));
    }
}

// ---- Any set of cells. ----

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]

    /// Any set of cells, connected or not: the rings' signed areas sum to its area and
    /// every ring is simple; parts and triangles tile it; nothing panics.
    #[test]
    fn any_set_of_cells(
        shape in 0usize..5,
        seed in 0u64..1000,
        cell in 12.0f64..30.0,
        mask in proptest::prelude::any::<u64>(),
        max in 3usize..10,
    ) {
        let outline = [slab(), slab_with_midpoints(), lbeam(), u(), star()][shape].clone();
        let p = pattern(&outline, cell, seed);
        // About half the cells, by a hash of the cell and the mask.
        let cells: Vec<u32> = all_cells(&p)
            .into_iter()
            .filter(|&c| (u64::from(c) ^ mask).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 63 == 1)
            .collect();
        if cells.is_empty() {
            return Ok(());
        }
        let area: f64 = cells.iter().map(|&c| p.cells()[c as usize].area).sum();
        let mut g = Geometry::new();
        let mut out = Polygons::new();
        g.outline(&p, &cells, &mut out).unwrap();
        let rings: Vec<Vec<DVec2>> = out.iter().map(points).collect();
        let total: f64 = rings.iter().map(|r| signed_area(r)).sum();
        proptest::prop_assert!((total - area).abs() <= 1e-9 * area, "rings {} vs {}", total, area);
        for (i, ring) in rings.iter().enumerate() {
            assert_simple(ring, &format!("ring {i}"));
        }
        g.convex_parts(&p, &cells, max, Frame::World, &mut out).unwrap();
        let parts: Vec<Vec<DVec2>> = out.iter().map(points).collect();
        proptest::prop_assert!(parts.iter().all(|q| (3..=max).contains(&q.len())));
        assert_tiles(&parts, area, "parts");
        let mut mesh = Mesh::new();
        g.mesh(&p, &[&cells], None, &mut mesh).unwrap();
        assert_tiles(&mesh_triangles(&mesh, 0), area, "triangles");
    }
}

// ---- Reuse and bad input. ----

#[test]
fn outputs_are_refilled_not_appended() {
    let p = pattern(&slab(), 20.0, 1);
    let mut g = Geometry::new();
    let (mut a, mut b) = (Polygons::new(), Polygons::new());
    g.convex_parts(
        &p,
        &all_cells(&p),
        DEFAULT_MAX_VERTICES,
        Frame::World,
        &mut a,
    )
    .unwrap();
    g.convex_parts(&p, &[0, 1, 2], DEFAULT_MAX_VERTICES, Frame::World, &mut a)
        .unwrap();
    Geometry::new()
        .convex_parts(&p, &[0, 1, 2], DEFAULT_MAX_VERTICES, Frame::World, &mut b)
        .unwrap();
    assert_eq!(a, b);
    let (mut m1, mut m2) = (Mesh::new(), Mesh::new());
    g.mesh(&p, &[&all_cells(&p)], None, &mut m1).unwrap();
    g.mesh(&p, &[&[4, 5]], None, &mut m1).unwrap();
    Geometry::new().mesh(&p, &[&[4, 5]], None, &mut m2).unwrap();
    assert_eq!(m1, m2);
}

#[test]
fn one_workspace_serves_several_patterns() {
    let a = pattern(&slab(), 20.0, 1);
    let b = pattern(&u(), 20.0, 1);
    let mut g = Geometry::new();
    let answers = |g: &mut Geometry, p: &Pattern| {
        (0..p.cells().len().min(60) as u32)
            .map(|c| {
                let mut parts = Polygons::new();
                let mut rings = Polygons::new();
                g.convex_parts(p, &[c], 4, Frame::Centroid, &mut parts)
                    .unwrap();
                g.outline(p, &[c], &mut rings).unwrap();
                (g.mass_properties(p, &[c]).unwrap(), parts, rings)
            })
            .collect::<Vec<_>>()
    };
    let fresh_a = answers(&mut Geometry::new(), &a);
    let fresh_b = answers(&mut Geometry::new(), &b);
    assert_eq!(answers(&mut g, &a), fresh_a);
    assert_eq!(answers(&mut g, &b), fresh_b);
    assert_eq!(answers(&mut g, &a), fresh_a);
}

#[test]
fn bad_input_is_refused_in_words_and_writes_nothing() {
    let p = pattern(&slab(), 20.0, 1);
    let n = p.cells().len() as u32;
    let mut g = Geometry::new();
    let mut parts = Polygons::new();
    g.convex_parts(&p, &[0], 8, Frame::World, &mut parts)
        .unwrap();
    let before = parts.clone();
    let mut mesh = Mesh::new();
    g.mesh(&p, &[&[0]], None, &mut mesh).unwrap();
    let mesh_before = mesh.clone();
    let mut rings = Polygons::new();
    g.outline(&p, &[0], &mut rings).unwrap();
    let rings_before = rings.clone();

    let message = |e: Error| e.to_string();
    let parts_error = |g: &mut Geometry, parts: &mut Polygons, cells: &[u32], max: usize| {
        message(
            g.convex_parts(&p, cells, max, Frame::Centroid, parts)
                .unwrap_err(),
        )
    };
    assert_eq!(
        parts_error(&mut g, &mut parts, &[0], 2),
        "max_vertices must be at least 3, got 2"
    );
    assert_eq!(
        parts_error(&mut g, &mut parts, &[0], 0),
        "max_vertices must be at least 3, got 0"
    );
    assert_eq!(
        parts_error(&mut g, &mut parts, &[0, n], 8),
        format!(
            "cell {n} does not exist: the pattern has {n} cells (ids 0 to {})",
            n - 1
        )
    );
    assert_eq!(
        parts_error(&mut g, &mut parts, &[3, 1, 3], 8),
        "cell 3 is listed twice in the body's cells"
    );
    assert_eq!(
        parts_error(&mut g, &mut parts, &[], 8),
        "the body has no cells"
    );
    assert_eq!(parts, before);

    assert_eq!(
        message(g.outline(&p, &[u32::MAX], &mut rings).unwrap_err()),
        format!(
            "cell 4294967295 does not exist: the pattern has {n} cells (ids 0 to {})",
            n - 1
        )
    );
    assert_eq!(rings, rings_before);
    assert_eq!(
        message(g.mass_properties(&p, &[7, 7]).unwrap_err()),
        "cell 7 is listed twice in the body's cells"
    );

    let v = |x: f64, y: f64| DVec2::new(x, y);
    for (rect, text) in [
        ((v(f64::NAN, 0.0), v(10.0, 10.0)), "(NaN, 0) to (10, 10)"),
        ((v(0.0, 0.0), v(f64::INFINITY, 10.0)), "(0, 0) to (∞, 10)"),
        ((v(0.0, 0.0), v(0.0, 10.0)), "(0, 0) to (0, 10)"),
        ((v(0.0, 5.0), v(10.0, 1.0)), "(0, 5) to (10, 1)"),
    ] {
        let e = g.mesh(&p, &[&[0]], Some(rect), &mut mesh).unwrap_err();
        assert_eq!(
            message(e),
            format!("the UV rectangle must be finite with a positive width and height, got {text}")
        );
    }
    // A bad body anywhere in the list: nothing is written, not even the good ones.
    let e = g
        .mesh(&p, &[&[1, 2], &[n + 5]], None, &mut mesh)
        .unwrap_err();
    assert_eq!(
        e,
        Error::NoSuchCell {
            cell: n + 5,
            count: n as usize
        }
    );
    assert_eq!(mesh, mesh_before);

    // A refused call leaves the workspace as good as new.
    let mut fresh = Polygons::new();
    Geometry::new()
        .convex_parts(&p, &[0], 8, Frame::World, &mut fresh)
        .unwrap();
    g.convex_parts(&p, &[0], 8, Frame::World, &mut parts)
        .unwrap();
    assert_eq!(parts, fresh);
}

#[test]
fn uv_rectangles_map_onto_the_unit_square_with_v_from_the_top() {
    let p = pattern(&slab(), 20.0, 2);
    let mut g = Geometry::new();
    let mut mesh = Mesh::new();
    g.mesh(&p, &[&all_cells(&p)], None, &mut mesh).unwrap();
    let corner = |mesh: &Mesh, x: f64, y: f64| {
        let v = (0..mesh.vertex_count())
            .find(|&v| mesh.positions[v] == [x, y])
            .unwrap();
        mesh.uvs[v]
    };
    assert_eq!(corner(&mesh, 0.0, 200.0), [0.0, 0.0]); // top left
    assert_eq!(corner(&mesh, 400.0, 200.0), [1.0, 0.0]);
    assert_eq!(corner(&mesh, 0.0, 0.0), [0.0, 1.0]); // bottom left
    assert_eq!(corner(&mesh, 400.0, 0.0), [1.0, 1.0]);
    // A rectangle of our own: the slab's left half.
    g.mesh(
        &p,
        &[&all_cells(&p)],
        Some((DVec2::new(0.0, 0.0), DVec2::new(200.0, 200.0))),
        &mut mesh,
    )
    .unwrap();
    assert_eq!(corner(&mesh, 400.0, 0.0), [2.0, 1.0]);
    // Each pattern point is one vertex per body: the mesh is welded.
    let points: HashSet<u32> = all_cells(&p)
        .iter()
        .flat_map(|&c| p.polygon(c).to_vec())
        .collect();
    assert_eq!(mesh.vertex_count(), points.len());
}
