//! The fracture pattern (SPEC §1): Poisson-disk sites, their Voronoi cells clipped to the
//! outline, and the crack graph of Voronoi vertices and edge pieces.
//!
//! Cells are built as the faces of one planar arrangement — the Voronoi edge pieces inside
//! the object plus the outline split where those pieces meet it — so neighbouring cells
//! share their boundary points exactly and a clipped cell that falls apart into pieces
//! becomes one cell per piece.

mod accessors; // what a pattern holds, read as stored
mod baked; // the pattern as bytes and back: the baked format, checked on load
mod build; // the builder: sites → Delaunay → clipped Voronoi → faces → cells, graph
mod csr; // compressed sparse rows: the adjacency lists' layout
mod invariants; // the partition and graph invariants, checked
mod node_grid; // the nodes binned on a grid, for nearest-node queries
mod parts; // what a pattern is made of, and the indexes derived from it
mod polygon; // polygons as point indices: containment, area and centroid
mod queries; // the cell at a point, the nearest node, an edge's other end
mod rims; // the surface nodes along each ring of the outline, and the cells between

use glam::DVec2;

use crate::error::Error;
use crate::outline::Outline;
use crate::sampling::{check_size, Sampler, SiteGrid};

use node_grid::NodeGrid;
pub(crate) use polygon::{area_centroid, polygon_contains};

/// The most cells a pattern may have. A cell size that would make more is refused with
/// [`Error::TooManyCells`] before any work is done. At about 300 bytes a cell the largest
/// pattern needs about 600 MB, within wasm32's 4 GiB address space.
pub const MAX_CELLS: u64 = 2_000_000;

/// The most squares the sampler's background grid (one per `r/√2` square of the outline's
/// bounding box) may have: [`Error::GridTooLarge`] beyond. (An outline that fills little
/// of its bounding box, a long thin diagonal, meets this limit before [`MAX_CELLS`].)
pub const MAX_GRID: u64 = 16 * MAX_CELLS;

/// An edge of the crack graph: a piece of a Voronoi edge inside the object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// The two end nodes.
    pub nodes: [u32; 2],
    /// The cell on the left of `nodes[0] → nodes[1]`, then the cell on its right.
    pub cells: [u32; 2],
    /// Euclidean length (the paper's `W_org`).
    pub length: f64,
}

/// A cell of the pattern: one connected piece of a site's clipped Voronoi cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// The Poisson-disk site whose Voronoi cell this piece belongs to.
    pub site: u32,
    /// The area of the piece.
    pub area: f64,
    /// The centroid of the piece.
    pub centroid: DVec2,
}

/// A fracture pattern: built once per object, immutable afterwards.
#[derive(Clone, Debug)]
pub struct Pattern {
    id: u64,
    outline: Outline,
    cell_size: f64,
    seed: u64,
    sampler: Sampler,
    sites: Vec<DVec2>,
    site_grid: SiteGrid,
    site_cell_starts: Vec<u32>,
    points: Vec<DVec2>,
    node_count: u32,
    surface: Vec<bool>,
    edges: Vec<Edge>,
    cells: Vec<Cell>,
    poly_starts: Vec<u32>,
    poly: Vec<u32>,
    node_edge_starts: Vec<u32>,
    node_edges: Vec<u32>,
    cell_edge_starts: Vec<u32>,
    cell_edges: Vec<u32>,
    node_grid: NodeGrid,
    rims: rims::Rims,
}

impl Pattern {
    /// Builds the pattern of `outline` with cell size `cell_size` (the Poisson-disk
    /// minimum distance `r`) from `seed`, its sites drawn by the default sampler
    /// ([`Sampler::default`]).
    pub fn new(outline: Outline, cell_size: f64, seed: u64) -> Result<Pattern, Error> {
        Pattern::with_sampler(outline, cell_size, seed, Sampler::default())
    }

    /// As [`new`](Self::new), the sites drawn by `sampler` ([`Sampler::Bridson`] makes
    /// the paper's patterns).
    pub fn with_sampler(
        outline: Outline,
        cell_size: f64,
        seed: u64,
        sampler: Sampler,
    ) -> Result<Pattern, Error> {
        check_size(&outline, cell_size)?;
        build::build(outline, cell_size, seed, sampler)
    }
}
