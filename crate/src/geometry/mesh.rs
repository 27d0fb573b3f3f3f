//! Triangle meshes of bodies for a renderer: each cell triangulated, the vertices of one
//! body shared among its triangles, UVs from a rectangle.

use glam::DVec2;

use super::shapes::CellShapes;
use super::stamps::StampMap;
use super::triangulate::{fan, Diagonal, Triangulator};
use super::turn::Points;
use crate::Pattern;

/// Triangles of one or more bodies, in flat arrays (as WebGL, PixiJS's `Mesh` or a
/// three.js `BufferGeometry` take them).
///
/// Body `b` (in the order given) owns the vertices `vertex_offsets[b]..vertex_offsets[b+1]`
/// and the indices `index_offsets[b]..index_offsets[b+1]`; indices count vertices from the
/// start of the whole mesh, so one buffer serves one draw call for every body, or one per
/// body with its index range. Vertices are not shared between bodies, so each can move on
/// its own; within a body every pattern point is one vertex.
///
/// UVs map the rectangle asked for onto [0, 1]²: `u` grows with x, `v` runs from the
/// rectangle's top edge (largest y, `v = 0`) to its bottom edge (`v = 1`). The world is
/// y-up, while images are stored top row first and WebGL (without `UNPACK_FLIP_Y`),
/// PixiJS and three.js (with `texture.flipY = false`) sample the top row at `v = 0`:
/// so a picture of the object appears upright on it. Points outside the rectangle get UVs
/// outside [0, 1].
///
/// `positions` and `uvs` flattened (`as_flattened()`) are `x0, y0, x1, y1, …` and
/// `u0, v0, …`, as `Float64Array`s take them without copying.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 2]>,
    /// Texture coordinates `[u, v]`, per vertex.
    pub uvs: Vec<[f64; 2]>,
    /// Three vertex indices per triangle, counter-clockwise (y up).
    pub indices: Vec<u32>,
    /// Per body, where its indices start; one more at the end.
    pub index_offsets: Vec<u32>,
    /// Per body, where its vertices start (counted in vertices); one more at the end.
    pub vertex_offsets: Vec<u32>,
}

impl Mesh {
    /// An empty mesh.
    pub fn new() -> Mesh {
        Mesh::default()
    }

    /// The number of bodies.
    pub fn body_count(&self) -> usize {
        self.index_offsets.len().saturating_sub(1)
    }

    /// The number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    fn clear(&mut self) {
        self.positions.clear();
        self.uvs.clear();
        self.indices.clear();
        self.index_offsets.clear();
        self.index_offsets.push(0);
        self.vertex_offsets.clear();
        self.vertex_offsets.push(0);
    }
}

/// Working memory of the meshing, kept between calls.
#[derive(Clone, Debug, Default)]
pub(super) struct MeshScratch {
    /// Per point: its vertex in the current body.
    vertex: StampMap,
    triangulator: Triangulator,
    triangles: Vec<[u32; 3]>,
    diagonals: Vec<Diagonal>,
}

/// Writes the mesh of `bodies` (each valid) into `out`, UVs from `rect` (finite, with
/// area).
pub(super) fn mesh(
    s: &mut MeshScratch,
    pattern: &Pattern,
    points: Points,
    shapes: &mut CellShapes,
    bodies: &[&[u32]],
    rect: (DVec2, DVec2),
    out: &mut Mesh,
) {
    let (min, max) = rect;
    let (width, height) = (max.x - min.x, max.y - min.y);
    out.clear();
    for body in bodies {
        s.vertex.reset(points.at.len());
        for &c in body.iter() {
            s.triangles.clear();
            let poly = pattern.polygon(c);
            if shapes.convex_corners(pattern, points, c).is_some() {
                fan(poly, &mut s.triangles);
            } else {
                s.diagonals.clear();
                s.triangulator
                    .triangulate(points, poly, &mut s.triangles, &mut s.diagonals);
            }
            for triangle in &s.triangles {
                for &k in triangle {
                    let v = match s.vertex.get(k) {
                        Some(v) => v,
                        None => {
                            let v = out.vertex_count() as u32;
                            let p = points.get(k);
                            out.positions.push([p.x, p.y]);
                            out.uvs
                                .push([(p.x - min.x) / width, (max.y - p.y) / height]);
                            s.vertex.insert(k, v);
                            v
                        }
                    };
                    out.indices.push(v);
                }
            }
        }
        out.index_offsets.push(out.indices.len() as u32);
        out.vertex_offsets.push(out.vertex_count() as u32);
    }
}
