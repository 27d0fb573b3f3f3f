//! Building a pattern from an outline, a cell size and a seed, stage by stage: the sites
//! are sampled, triangulated and turned into Voronoi segments; the segments are cut
//! against the outline into the crack graph (a hole no segment reaches is cut to the rim
//! of the cell around it), which is renumbered; the graph and the
//! outline split at its surface nodes form a planar arrangement whose faces are walked
//! into the cells; last come the adjacency lists and the node grid.

mod cells; // the faces as cells, and each edge's two cells
mod clip; // the Voronoi segments cut against the outline: the crack graph
mod faces; // the arrangement's half-edges and the faces they bound
mod holes; // holes no Voronoi edge reaches, each cut to its cell's rim
mod renumber; // nodes tile by tile, edges by their first node
mod voronoi; // the Delaunay triangulation's dual: Voronoi segments and their ends

use super::csr::{csr, row_starts};
use super::node_grid::NodeGrid;
use super::Pattern;
use crate::error::Error;
use crate::outline::Outline;
use crate::sampling::poisson_disk;

use cells::Cells;
use clip::Graph;
use faces::{Faces, HalfEdges};
use renumber::renumber;
use voronoi::Voronoi;

/// Hands out pattern identities: every built pattern gets a number no other pattern of
/// this process has, so caches keyed on it cannot mistake one pattern for another.
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Builds the pattern of `outline` (the cell size already checked).
pub(super) fn build(outline: Outline, cell_size: f64, seed: u64) -> Result<Pattern, Error> {
    let (sites, site_grid) = poisson_disk(&outline, cell_size, seed);
    let mut graph = if sites.len() < 2 {
        Graph::empty(&outline)
    } else {
        Graph::clip(&outline, &Voronoi::new(&sites, &outline, cell_size)?)
    };
    holes::cut_lone_holes(&mut graph, &outline, &sites, &site_grid)?;
    renumber(&mut graph, &outline, cell_size);
    // The arrangement's points: the nodes, then the outline's corners.
    let node_count = graph.points.len() as u32;
    graph.points.extend_from_slice(outline.corners());
    let half = HalfEdges::new(&mut graph, &outline, node_count);
    let Faces { faces, face_of } = Faces::walk(&half, &graph, outline.ring_count())?;
    let Cells {
        cells,
        poly,
        poly_starts,
        cell_of_face,
    } = Cells::new(&faces, &half, sites.len(), outline.corners().len());
    let edges = cells::edges(&graph, &face_of, &cell_of_face)?;
    let rims = cells::rims(&half, &face_of, &cell_of_face)?;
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
    let Graph {
        mut points,
        mut surface,
        ..
    } = graph;
    surface.shrink_to_fit();
    points.shrink_to_fit();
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
        rims,
    })
}

/// A pattern that cannot be built from this arrangement (rounding in a degenerate one).
fn arrangement_error(what: &str) -> Error {
    Error::Pattern {
        message: format!("{what}; another seed or cell size avoids it"),
    }
}
