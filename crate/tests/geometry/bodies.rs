//! The `body_` methods (a body of a `Fracture` by id) against the same methods given the
//! body's cells from `Fracture::bodies`, through every way the object's bodies change:
//! steps, seeks back and forth, a strike in the past that rewrites history, and another
//! object in between — one kept workspace throughout, so a stale answer would show.

use kiretsu::scenario::State;
use kiretsu::{
    BodiesGeometry, Error, Fracture, Frame, Geometry, Mesh, Polygons, DEFAULT_MAX_VERTICES,
};

use super::fracture;
use super::shapes::*;

/// Every answer of the `body_` methods for every body of `f`, with `g`, checked against
/// a fresh workspace given the cells. Returns how many bodies there were.
fn check_by_id(g: &mut Geometry, f: &Fracture, what: &str) -> usize {
    let p = f.pattern();
    let bodies = f.bodies();
    let mut fresh = Geometry::new();
    let (mut got, mut want) = (Polygons::new(), Polygons::new());
    let (mut got_mesh, mut want_mesh) = (Mesh::new(), Mesh::new());
    for (b, body) in bodies.iter().enumerate() {
        let (id, cells, what) = (b as u32, &body.cells, format!("{what}: body {b}"));
        assert_eq!(g.body_cells(f, id).unwrap(), &cells[..], "{what}");
        let mass = g.body_mass_properties(f, id).unwrap();
        assert_eq!(mass, fresh.mass_properties(p, cells).unwrap(), "{what}");
        assert_eq!((mass.area, mass.centroid), (body.area, body.centroid));
        g.body_outline(f, id, &mut got).unwrap();
        fresh.outline(p, cells, &mut want).unwrap();
        assert_eq!(got, want, "{what}: outline");
        for max in [3, DEFAULT_MAX_VERTICES] {
            for frame in [Frame::World, Frame::Centroid] {
                g.body_convex_parts(f, id, max, frame, &mut got).unwrap();
                fresh.convex_parts(p, cells, max, frame, &mut want).unwrap();
                assert_eq!(got, want, "{what}: parts ({max}, {frame:?})");
            }
        }
        g.body_mesh(f, Some(id), None, &mut got_mesh).unwrap();
        fresh.mesh(p, &[cells], None, &mut want_mesh).unwrap();
        assert_eq!(got_mesh, want_mesh, "{what}: mesh");
    }
    check_batch(g, f, None, what);
    // Some bodies, in another order, one twice.
    let some: Vec<u32> = (0..bodies.len() as u32)
        .rev()
        .step_by(2)
        .chain([0])
        .collect();
    check_batch(g, f, Some(&some), what);
    let lists: Vec<&[u32]> = bodies.iter().map(|b| &b.cells[..]).collect();
    let rect = Some((glam::DVec2::new(-5.0, 10.0), glam::DVec2::new(300.0, 90.0)));
    g.body_mesh(f, None, rect, &mut got_mesh).unwrap();
    fresh.mesh(p, &lists, rect, &mut want_mesh).unwrap();
    assert_eq!(got_mesh, want_mesh, "{what}: the mesh of every body");
    bodies.len()
}

/// `bodies_geometry` of `ids` (every body for `None`) with `g`, against a fresh workspace
/// given each body's cells, at both vertex limits and in both frames.
fn check_batch(g: &mut Geometry, f: &Fracture, ids: Option<&[u32]>, what: &str) {
    let (p, bodies) = (f.pattern(), f.bodies());
    let mut fresh = Geometry::new();
    let mut want = Polygons::new();
    let mut batch = BodiesGeometry::new();
    for max in [3, DEFAULT_MAX_VERTICES] {
        for frame in [Frame::World, Frame::Centroid] {
            let what = format!("{what}: batch of {ids:?} ({max}, {frame:?})");
            g.bodies_geometry(f, ids, max, frame, &mut batch).unwrap();
            let all: Vec<u32> = (0..bodies.len() as u32).collect();
            assert_eq!(batch.bodies, ids.unwrap_or(&all), "{what}");
            assert_eq!(batch.part_starts.len(), batch.len() + 1, "{what}");
            assert_eq!(batch.ring_starts.len(), batch.len() + 1, "{what}");
            for (i, &b) in batch.bodies.iter().enumerate() {
                let cells = &bodies[b as usize].cells;
                assert_eq!(
                    batch.mass[i],
                    fresh.mass_properties(p, cells).unwrap(),
                    "{what}"
                );
                fresh.convex_parts(p, cells, max, frame, &mut want).unwrap();
                let got = polygons_of(&batch.parts, &batch.part_starts, i);
                assert_eq!(got, want.iter().collect::<Vec<_>>(), "{what}: {b}'s parts");
                fresh.outline(p, cells, &mut want).unwrap();
                let got = polygons_of(&batch.outlines, &batch.ring_starts, i);
                assert_eq!(got, want.iter().collect::<Vec<_>>(), "{what}: {b}'s rings");
            }
        }
    }
}

/// Body `i`'s polygons of `all`, by the per-body ranges `starts`.
fn polygons_of<'a>(all: &'a Polygons, starts: &[u32], i: usize) -> Vec<&'a [[f64; 2]]> {
    (starts[i] as usize..starts[i + 1] as usize)
        .map(|k| all.polygon(k))
        .collect()
}

#[test]
fn bodies_by_id_follow_the_object_through_seeks_and_rewritten_history() {
    let mut g = Geometry::new();
    let mut f = fracture(&slab(), 4);
    let mut other = fracture(&u(), 4);
    other.strike([180.0, 90.0], [0.0, -1.0], None).unwrap();
    other.propagate(4000.0).unwrap();

    assert_eq!(check_by_id(&mut g, &f, "unstruck"), 1);
    f.strike([200.0, 190.0], [0.0, -1.0], Some(260.0)).unwrap();
    f.propagate(40.0).unwrap();
    f.strike([60.0, 20.0], [1.0, 0.4], None).unwrap();
    let mut seen = Vec::new();
    for t in [60.0, 120.0, 400.0] {
        f.seek(t).unwrap();
        seen.push(check_by_id(&mut g, &f, &format!("t = {t}")));
    }
    assert!(
        seen[2] > seen[0] && seen[2] > 20,
        "bodies at each time: {seen:?}"
    );
    // Back in time: bodies the workspace has seen no longer exist, or are bigger again.
    f.seek(70.0).unwrap();
    check_by_id(&mut g, &f, "back at t = 70");
    // The other object, then this one again, with the same workspace.
    check_by_id(&mut g, &other, "another object");
    // A strike in the past drops the later one; the same time then holds other bodies
    // under the same ids.
    f.seek(30.0).unwrap();
    f.strike([340.0, 30.0], [-1.0, 0.2], None).unwrap();
    f.seek(400.0).unwrap();
    let rewritten = check_by_id(&mut g, &f, "rewritten, t = 400");
    assert!(rewritten > 20);
    check_by_id(&mut g, &other, "another object again");
}

#[test]
fn a_body_the_object_does_not_have_is_an_error_and_writes_nothing() {
    let mut f = fracture(&slab(), 4);
    let mut g = Geometry::new();
    let mut parts = Polygons::new();
    g.body_convex_parts(&f, 0, 8, Frame::World, &mut parts)
        .unwrap();
    let before = parts.clone();
    let mut mesh = Mesh::new();
    g.body_mesh(&f, None, None, &mut mesh).unwrap();
    let mesh_before = mesh.clone();

    let one = "body 1 does not exist: there is 1 body now (id 0)";
    assert_eq!(g.body_cells(&f, 1).unwrap_err().to_string(), one);
    assert_eq!(g.body_mass_properties(&f, 1).unwrap_err().to_string(), one);
    assert_eq!(
        g.body_outline(&f, 1, &mut parts).unwrap_err().to_string(),
        one
    );
    let e = g.body_convex_parts(&f, u32::MAX, 8, Frame::Centroid, &mut parts);
    assert_eq!(
        e.unwrap_err(),
        Error::NoSuchBody {
            body: u32::MAX,
            count: 1
        }
    );
    // The vertex limit is checked first, then the body.
    let e = g.body_convex_parts(&f, 7, 2, Frame::World, &mut parts);
    assert_eq!(
        e.unwrap_err().to_string(),
        "max_vertices must be at least 3, got 2"
    );
    assert_eq!(parts, before);
    let e = g.body_mesh(&f, Some(1), None, &mut mesh).unwrap_err();
    assert_eq!(e.to_string(), one);
    let flat = (glam::DVec2::new(0.0, 0.0), glam::DVec2::new(10.0, 0.0));
    let e = g.body_mesh(&f, None, Some(flat), &mut mesh).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the UV rectangle must be finite with a positive width and height, got (0, 0) to (10, 0)"
    );
    assert_eq!(mesh, mesh_before);
    let mut batch = BodiesGeometry::new();
    g.bodies_geometry(&f, None, 8, Frame::World, &mut batch)
        .unwrap();
    let batch_before = batch.clone();
    let e = g.bodies_geometry(&f, Some(&[0, 1]), 8, Frame::World, &mut batch);
    assert_eq!(e.unwrap_err().to_string(), one);
    let e = g.bodies_geometry(&f, Some(&[0]), 2, Frame::World, &mut batch);
    assert_eq!(
        e.unwrap_err().to_string(),
        "max_vertices must be at least 3, got 2"
    );
    assert_eq!(batch, batch_before);

    f.strike([200.0, 190.0], [0.0, -1.0], None).unwrap();
    f.propagate(4000.0).unwrap();
    let n = f.body_count();
    assert_eq!(
        g.body_cells(&f, n as u32).unwrap_err().to_string(),
        format!(
            "body {n} does not exist: there are {n} bodies now (ids 0 to {})",
            n - 1
        )
    );
    // Seeking back makes the later bodies not exist yet.
    f.seek(1.0).unwrap();
    assert_eq!(g.body_cells(&f, 1).unwrap_err().to_string(), one);
}

#[test]
fn the_state_bodies_carry_their_geometry_in_world_coordinates() {
    let mut f = fracture(&star(), 9);
    f.strike([180.0, 300.0], [0.0, -1.0], Some(300.0)).unwrap();
    f.propagate(500.0).unwrap();
    let state = State::of(&f);
    let mut g = Geometry::new();
    let mut out = Polygons::new();
    let lists = |p: &Polygons| -> Vec<Vec<[f64; 2]>> { p.iter().map(<[_]>::to_vec).collect() };
    assert!(state.bodies.len() > 10);
    for (b, (body, info)) in state.bodies.iter().zip(f.bodies()).enumerate() {
        let id = b as u32;
        let mass = g.body_mass_properties(&f, id).unwrap();
        assert_eq!(body.cells, info.cells);
        assert_eq!(
            (body.area, body.centroid),
            (mass.area, mass.centroid.into())
        );
        assert_eq!(body.inertia, mass.inertia);
        g.body_outline(&f, id, &mut out).unwrap();
        assert_eq!(body.outline, lists(&out), "body {b}");
        g.body_convex_parts(&f, id, DEFAULT_MAX_VERTICES, Frame::World, &mut out)
            .unwrap();
        assert_eq!(body.parts, lists(&out), "body {b}");
    }
    // The JSON names them so.
    let json = state.to_json();
    let first = &json[json.find("\"bodies\":[{").unwrap()..];
    for key in [
        "\"cells\":[",
        "\"area\":",
        "\"centroid\":[",
        "\"inertia\":",
        "\"main\":",
        "\"detached_at\":",
        "\"outline\":[[[",
        "\"parts\":[[[",
    ] {
        assert!(first[..first.find('}').unwrap()].contains(key), "{key}");
    }
}
