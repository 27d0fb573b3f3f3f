//! The arrangement's faces as the pattern's cells, and each crack-graph edge's two cells.

use super::arrangement_error;
use super::clip::Graph;
use super::faces::{Face, HalfEdges};
use crate::error::Error;
use crate::pattern::csr::csr;
use crate::pattern::rims::Rims;
use crate::pattern::{Cell, Edge};

/// The cells with their polygons.
pub(super) struct Cells {
    pub cells: Vec<Cell>,
    /// The polygons, concatenated, and where each starts (`cells.len() + 1` offsets).
    pub poly: Vec<u32>,
    pub poly_starts: Vec<u32>,
    /// The cell of each face; the outer face has none.
    pub cell_of_face: Vec<Option<u32>>,
}

impl Cells {
    /// The faces inside the object as cells, in site order (a site's pieces in face
    /// order); `corner_count` is the outline's.
    pub fn new(faces: &[Face], half: &HalfEdges, site_count: usize, corner_count: usize) -> Cells {
        let (_, order) = csr(
            site_count.max(1),
            (0..faces.len() as u32)
                .filter(|&f| !faces[f as usize].outside)
                .map(|f| (faces[f as usize].site, f)),
        );
        let mut cell_of_face = vec![None; faces.len()];
        let mut cells = Vec::with_capacity(order.len());
        let mut poly_starts = Vec::with_capacity(order.len() + 1);
        let mut poly = Vec::with_capacity(half.len() / 2 + corner_count);
        poly_starts.push(0);
        for (c, &f) in order.iter().enumerate() {
            let Face {
                site,
                first,
                area,
                centroid,
                ..
            } = faces[f as usize];
            cell_of_face[f as usize] = Some(c as u32);
            let mut h = first;
            loop {
                poly.push(half.origin[h as usize]);
                h = half.next[h as usize];
                if h == first {
                    break;
                }
            }
            poly_starts.push(poly.len() as u32);
            cells.push(Cell {
                site,
                area,
                centroid,
            });
        }
        poly.shrink_to_fit();
        Cells {
            cells,
            poly,
            poly_starts,
            cell_of_face,
        }
    }
}

/// The rims with the cell along the ring after each of their nodes (the cell on the left
/// of the half-edge leaving it along the ring).
pub(super) fn rims(
    half: &HalfEdges,
    face_of: &[Option<u32>],
    cell_of_face: &[Option<u32>],
) -> Result<Rims, Error> {
    let mut rims = half.rims.clone();
    rims.cells = half
        .rim_half
        .iter()
        .map(|&h| face_of[h as usize].and_then(|f| cell_of_face[f as usize]))
        .collect::<Option<Vec<u32>>>()
        .ok_or_else(|| arrangement_error("a piece of the outline lies on no cell"))?;
    Ok(rims)
}

/// The graph's edges with the cells on their left and right (half-edges 2e and 2e + 1).
/// Errors if one lies on a face beyond the outline, or has one cell on both sides.
pub(super) fn edges(
    graph: &Graph,
    face_of: &[Option<u32>],
    cell_of_face: &[Option<u32>],
) -> Result<Vec<Edge>, Error> {
    let pts = &graph.points;
    let cell = |h: usize| face_of[h].and_then(|f| cell_of_face[f as usize]);
    let mut edges = Vec::with_capacity(graph.edges.len());
    for (e, &(u, v)) in graph.edges.iter().enumerate() {
        let (Some(cl), Some(cr)) = (cell(2 * e), cell(2 * e + 1)) else {
            return Err(arrangement_error("a Voronoi edge lies on the outer face"));
        };
        if cl == cr {
            return Err(arrangement_error("an edge has one cell on both sides"));
        }
        edges.push(Edge {
            nodes: [u, v],
            cells: [cl, cr],
            length: pts[u as usize].distance(pts[v as usize]),
        });
    }
    Ok(edges)
}
