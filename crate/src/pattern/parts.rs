//! A pattern's parts — what the builder computes and a baked pattern stores — and the
//! indexes derived from them: the adjacency lists, each site's cells and the node grid.

use glam::DVec2;

use super::csr::{csr_of, row_starts};
use super::node_grid::NodeGrid;
use super::rims::Rims;
use super::{Cell, Edge, Pattern};
use crate::outline::Outline;
use crate::sampling::{Sampler, SiteGrid};

/// Hands out pattern identities: every pattern built or loaded gets a number no other
/// pattern of this process has, so caches keyed on it cannot mistake one for another.
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Everything a pattern holds that its indexes are derived from.
pub(super) struct Parts {
    pub outline: Outline,
    pub cell_size: f64,
    pub seed: u64,
    pub sampler: Sampler,
    pub sites: Vec<DVec2>,
    /// The nodes (`0..node_count`), then the outline's corners.
    pub points: Vec<DVec2>,
    pub node_count: u32,
    pub surface: Vec<bool>,
    pub edges: Vec<Edge>,
    /// Grouped by site, in site order.
    pub cells: Vec<Cell>,
    pub poly_starts: Vec<u32>,
    pub poly: Vec<u32>,
    pub rims: Rims,
}

impl Parts {
    /// The pattern of these parts, with `site_grid` indexing the sites. Every index in
    /// the parts must be in range (the builder makes them so; loading checks them first).
    pub fn index(self, site_grid: SiteGrid) -> Pattern {
        let Parts {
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
        } = self;
        let (node_edge_starts, node_edges) = csr_of(node_count as usize, &edges, |e| e.nodes);
        let (cell_edge_starts, cell_edges) = csr_of(cells.len(), &edges, |e| e.cells);
        let site_cell_starts = row_starts(sites.len(), cells.iter().map(|c| c.site));
        let (min, max) = outline.bounds();
        let node_grid = NodeGrid::new(&points[..node_count as usize], min, max, cell_size);
        Pattern {
            id: NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            outline,
            cell_size,
            seed,
            sampler,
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
        }
    }
}
