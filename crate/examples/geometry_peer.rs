//! The native side of `tests/wasm/geometry.test.mjs`: runs a scenario and prints, as one
//! JSON object, the body geometry that `tests/wasm/geometry-dump.mjs` asks of the wasm
//! package — for every body its outline, convex parts at several limits in both frames,
//! mass properties and mesh, then the mesh of every body with the default and with a given
//! UV rectangle — in the shape the JS API returns them, so the test compares the two
//! number for number. `cargo run --release --example geometry_peer -- SCENARIO.json`.

use std::process::ExitCode;

use glam::DVec2;
use kiretsu::scenario::Scenario;
use kiretsu::{Fracture, Frame, Geometry, Mesh, Polygons};
use serde_json::{json, Value};

/// The convex parts asked for, as `tests/wasm/geometry-dump.mjs` asks them.
const PARTS: [(usize, Frame); 4] = [
    (3, Frame::World),
    (8, Frame::World),
    (8, Frame::Centroid),
    (5, Frame::Centroid),
];

/// The UV rectangle of the last mesh.
const UV_RECT: ([f64; 2], [f64; 2]) = ([-50.0, -20.0], [900.0, 700.0]);

fn polygons(p: &Polygons) -> Value {
    json!({ "coords": p.coords(), "offsets": p.offsets })
}

/// A mesh as `BodyMesh` has it: UVs as `f32` (written as the `f64` each one is, so JSON
/// carries it exactly), per body its first index and index count.
fn mesh(m: &Mesh, bodies: &[u32]) -> Value {
    let uvs: Vec<f64> = m
        .uvs
        .as_flattened()
        .iter()
        .map(|&x| f64::from(x as f32))
        .collect();
    let ranges: Vec<u32> = m
        .index_offsets
        .windows(2)
        .flat_map(|w| [w[0], w[1] - w[0]])
        .collect();
    json!({
        "positions": m.positions.as_flattened(),
        "uvs": uvs,
        "indices": m.indices,
        "ranges": ranges,
        "bodies": bodies,
    })
}

fn dump(f: &Fracture) -> Result<Value, kiretsu::Error> {
    let mut g = Geometry::new();
    let (mut out, mut m) = (Polygons::new(), Mesh::new());
    let mut bodies = Vec::new();
    for b in 0..f.body_count() as u32 {
        g.body_outline(f, b, &mut out)?;
        let outline = polygons(&out);
        let mut parts = Vec::new();
        for (max, frame) in PARTS {
            g.body_convex_parts(f, b, max, frame, &mut out)?;
            parts.push(polygons(&out));
        }
        let mass = g.body_mass_properties(f, b)?;
        g.body_mesh(f, Some(b), None, &mut m)?;
        bodies.push(json!({
            "outline": outline,
            "parts": parts,
            "mass": [mass.area, mass.centroid.x, mass.centroid.y, mass.inertia],
            "mesh": mesh(&m, &[b]),
        }));
    }
    let every: Vec<u32> = (0..f.body_count() as u32).collect();
    g.body_mesh(f, None, None, &mut m)?;
    let mesh_all = mesh(&m, &every);
    let rect = (DVec2::from(UV_RECT.0), DVec2::from(UV_RECT.1));
    g.body_mesh(f, None, Some(rect), &mut m)?;
    Ok(json!({ "bodies": bodies, "meshAll": mesh_all, "meshRect": mesh(&m, &every) }))
}

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: geometry_peer SCENARIO.json");
        return ExitCode::from(2);
    };
    let result = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {path}: {e}"))
        .and_then(|text| Scenario::from_json(&text).map_err(|e| e.to_string()))
        .and_then(|s| s.run().map_err(|e| e.to_string()))
        .and_then(|f| dump(&f).map_err(|e| e.to_string()));
    match result {
        Ok(v) => {
            println!("{v}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("geometry_peer: {path}: {e}");
            ExitCode::FAILURE
        }
    }
}
