//! Building a pattern from an outline, a cell size and a seed.

mod clip; // the Voronoi segments cut against the outline: the crack graph
mod faces; // the arrangement's half-edges and the faces they bound
mod renumber; // nodes tile by tile, edges by their first node
mod voronoi; // the Delaunay triangulation's dual: Voronoi segments and their ends

use glam::DVec2;

use super::csr::{csr, row_starts};
use super::node_grid::NodeGrid;
use super::{Cell, Edge, Pattern};
use crate::error::Error;
use crate::outline::Outline;
use crate::sampling::{poisson_disk, SiteGrid};

use clip::Graph;
use faces::{Face, Faces, HalfEdges};
use renumber::renumber;
use voronoi::Voronoi;

const NONE: u32 = u32::MAX;

/// Hands out pattern identities: every built pattern gets a number no other pattern of
/// this process has, so caches keyed on it cannot mistake one pattern for another.
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Samples the sites and builds the pattern over them (the cell size already checked).
pub(super) fn build(outline: Outline, cell_size: f64, seed: u64) -> Result<Pattern, Error> {
    let r = cell_size;
    let (sites, site_grid) = poisson_disk(&outline, r, seed);
    let graph = if sites.len() < 2 {
        Graph::empty(&outline)
    } else {
        Graph::clip(&outline, &Voronoi::new(&sites, &outline, r)?)
    };
    finish(graph, outline, cell_size, seed, sites, site_grid)
}

/// A pattern that cannot be built from this arrangement (rounding in a degenerate one).
fn arrangement_error(what: &str) -> Error {
    Error::Pattern {
        message: format!("{what}; another seed or cell size avoids it"),
    }
}

/// Walks the faces of the arrangement and assembles the pattern.
fn finish(
    mut graph: Graph,
    outline: Outline,
    cell_size: f64,
    seed: u64,
    sites: Vec<DVec2>,
    site_grid: SiteGrid,
) -> Result<Pattern, Error> {
    renumber(&mut graph, &outline, cell_size);
    let node_count = graph.points.len() as u32;
    let corners = outline.points();
    let nc = corners.len() as u32;
    graph.points.extend_from_slice(corners);
    let ne = graph.edges.len();

    let half = HalfEdges::new(&mut graph, node_count);
    let nh = half.len();
    let pts = &graph.points;
    let Faces { faces, face_of } = Faces::walk(&half, pts)?;

    // Cells in site order; the outer face gets no cell.
    let (_, order) = csr(
        sites.len().max(1),
        (0..faces.len() as u32)
            .filter(|&f| faces[f as usize].area > 0.0)
            .map(|f| (faces[f as usize].site, f)),
    );
    let mut cell_of_face = vec![NONE; faces.len()];
    let mut cells = Vec::with_capacity(order.len());
    let mut poly_starts = Vec::with_capacity(order.len() + 1);
    let mut poly = Vec::with_capacity(nh / 2 + nc as usize);
    poly_starts.push(0);
    for (c, &f) in order.iter().enumerate() {
        let Face {
            site,
            first,
            area,
            centroid,
        } = faces[f as usize];
        cell_of_face[f as usize] = c as u32;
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
    let mut edges = Vec::with_capacity(ne);
    for (e, &(u, v)) in graph.edges.iter().enumerate() {
        let cl = cell_of_face[face_of[2 * e] as usize];
        let cr = cell_of_face[face_of[2 * e + 1] as usize];
        if cl == NONE || cr == NONE {
            return Err(arrangement_error("a Voronoi edge lies on the outer face"));
        }
        edges.push(Edge {
            nodes: [u, v],
            cells: [cl, cr],
            length: pts[u as usize].distance(pts[v as usize]),
        });
    }
    let (node_edge_starts, node_edges) = csr(
        node_count as usize,
        edges
            .iter()
            .enumerate()
            .flat_map(|(e, ed)| ed.nodes.map(|n| (n, e as u32))),
    );
    let (cell_edge_starts, cell_edges) = csr(
        cells.len(),
        edges
            .iter()
            .enumerate()
            .flat_map(|(e, ed)| ed.cells.map(|c| (c, e as u32))),
    );
    let site_cell_starts = row_starts(sites.len(), cells.iter().map(|c| c.site));
    let (min, max) = outline.bounds();
    let node_grid = NodeGrid::new(&graph.points[..node_count as usize], min, max, cell_size);
    let mut surface = graph.surface;
    surface.shrink_to_fit();
    let mut points = graph.points;
    points.shrink_to_fit();
    poly.shrink_to_fit();
    Ok(Pattern {
        id: NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        outline,
        cell_size,
        seed,
        sites,
        site_grid,
        site_cell_starts,
        points,
        node_count,
        surface,
        edges,
        cells,
        poly_starts,
        poly,
        node_edge_starts,
        node_edges,
        cell_edge_starts,
        cell_edges,
        node_grid,
    })
}
