//! What a pattern holds, read as it is stored.

use glam::DVec2;

use super::{Cell, Edge, Pattern};
use crate::outline::Outline;
use crate::sampling::Sampler;

impl Pattern {
    /// This pattern's identity: unique among the patterns built by this process (a clone
    /// shares it, as it shares every cell). Caches of drawn pictures key on it.
    pub(crate) fn id(&self) -> u64 {
        self.id
    }

    /// The outline the pattern fills.
    pub fn outline(&self) -> &Outline {
        &self.outline
    }
    /// The cell size (Poisson-disk minimum distance).
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }
    /// The seed the sites were drawn from.
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// The sampler that drew the sites.
    pub fn sampler(&self) -> Sampler {
        self.sampler
    }
    /// The Poisson-disk sites.
    pub fn sites(&self) -> &[DVec2] {
        &self.sites
    }
    /// The cells, grouped by site (cells of one site are consecutive).
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }
    /// The edges of the crack graph.
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }
    /// The number of graph nodes.
    pub fn node_count(&self) -> usize {
        self.node_count as usize
    }
    /// The position of node `n`.
    pub fn node(&self, n: u32) -> DVec2 {
        self.points[n as usize]
    }
    /// Whether node `n` lies on the outline.
    pub fn is_surface(&self, n: u32) -> bool {
        self.surface[n as usize]
    }
    /// All polygon points: the nodes (`0..node_count()`), then the outline's corners.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }
    /// The polygon of cell `c`, counter-clockwise, as indices into [`points`](Self::points).
    pub fn polygon(&self, c: u32) -> &[u32] {
        &self.poly[self.poly_starts[c as usize] as usize..self.poly_starts[c as usize + 1] as usize]
    }
    /// All polygons, concatenated, and where each starts (`cells().len() + 1` offsets).
    pub fn polygons(&self) -> (&[u32], &[u32]) {
        (&self.poly, &self.poly_starts)
    }
    /// The edges incident to node `n`.
    pub fn node_edges(&self, n: u32) -> &[u32] {
        &self.node_edges[self.node_edge_starts[n as usize] as usize
            ..self.node_edge_starts[n as usize + 1] as usize]
    }
    /// The edges on the boundary of cell `c`.
    pub fn cell_edges(&self, c: u32) -> &[u32] {
        &self.cell_edges[self.cell_edge_starts[c as usize] as usize
            ..self.cell_edge_starts[c as usize + 1] as usize]
    }

    /// Heap bytes held by the pattern (for the memory benchmark).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.sites.capacity() * size_of::<DVec2>()
            + self.site_grid.slots.capacity() * 4
            + self.site_cell_starts.capacity() * 4
            + self.points.capacity() * size_of::<DVec2>()
            + self.surface.capacity()
            + self.edges.capacity() * size_of::<Edge>()
            + self.cells.capacity() * size_of::<Cell>()
            + (self.poly_starts.capacity() + self.poly.capacity()) * 4
            + (self.node_edge_starts.capacity() + self.node_edges.capacity()) * 4
            + (self.cell_edge_starts.capacity() + self.cell_edges.capacity()) * 4
            + self.node_grid.heap_bytes()
            + self.outline.heap_bytes()
            + self.rims.heap_bytes()
    }
}
