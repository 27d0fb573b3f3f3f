//! Building a pattern from an outline, a cell size and a seed, stage by stage: the sites
//! are sampled, triangulated and turned into Voronoi segments; the segments are cut
//! against the outline into the crack graph (a hole no segment reaches is cut to the rim
//! of the cell around it), which is renumbered; the graph and the
//! outline split at its surface nodes form a planar arrangement whose faces are walked
//! into the cells; last come the adjacency lists and the node grid (`parts.rs`).

mod cells; // the faces as cells, and each edge's two cells
mod clip; // the Voronoi segments cut against the outline: the crack graph
mod faces; // the arrangement's half-edges and the faces they bound
mod holes; // holes no Voronoi edge reaches, each cut to its cell's rim
mod pieces; // work cut into pieces by its size, on threads where there are some
mod renumber; // nodes tile by tile, edges by their first node
mod voronoi; // the Delaunay triangulation's dual: Voronoi segments and their ends

use super::parts::Parts;
use super::Pattern;
use crate::error::Error;
use crate::outline::Outline;
use crate::sampling::{sample, Sampler};

use cells::Cells;
use clip::Graph;
use faces::{Faces, HalfEdges};
use renumber::renumber;
use voronoi::Voronoi;

/// Builds the pattern of `outline` (the cell size already checked).
pub(super) fn build(
    outline: Outline,
    cell_size: f64,
    seed: u64,
    sampler: Sampler,
) -> Result<Pattern, Error> {
    let (sites, site_grid) = sample(&outline, cell_size, seed, sampler);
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
    let Graph {
        mut points,
        mut surface,
        ..
    } = graph;
    surface.shrink_to_fit();
    points.shrink_to_fit();
    let parts = Parts {
        outline,
        cell_size,
        seed,
        sampler,
        sites,
        points,
        node_count,
        surface,
        edges,
        cells,
        poly_starts,
        poly,
        rims,
    };
    Ok(parts.index(site_grid))
}

/// A pattern that cannot be built from this arrangement (rounding in a degenerate one).
fn arrangement_error(what: &str) -> Error {
    Error::Pattern {
        message: format!("{what}; another seed or cell size avoids it"),
    }
}

#[cfg(test)]
mod tests {
    use super::pieces::with_threads;
    use super::*;

    #[test]
    fn one_thread_or_many_build_the_same_bytes() {
        // A concave outline with a hole, large enough to be cut into pieces.
        let outline = Outline::from_rings(&[
            vec![
                [0.0, 0.0],
                [900.0, 0.0],
                [900.0, 500.0],
                [450.0, 250.0],
                [0.0, 500.0],
            ],
            vec![
                [200.0, 100.0],
                [300.0, 100.0],
                [300.0, 200.0],
                [200.0, 200.0],
            ],
        ])
        .unwrap();
        let build = |threads| {
            with_threads(threads, || {
                Pattern::with_sampler(outline.clone(), 3.0, 5, Sampler::Darts).unwrap()
            })
        };
        let one = build(1);
        assert!(one.cells().len() > 20_000);
        for threads in [2, 3, 8] {
            assert!(
                build(threads).to_bytes() == one.to_bytes(),
                "{threads} threads"
            );
        }
    }
}
