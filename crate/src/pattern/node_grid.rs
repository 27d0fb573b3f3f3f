//! The nodes binned on a uniform grid, for nearest-node queries.

use glam::DVec2;

use super::csr::csr_of;
use crate::grid::Grid;

/// A uniform grid of nodes for nearest-node queries.
#[derive(Clone, Debug)]
pub(super) struct NodeGrid {
    grid: Grid,
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl NodeGrid {
    /// Bins `points` on squares of side `cell` over the box `min..max`.
    pub fn new(points: &[DVec2], min: DVec2, max: DVec2, cell: f64) -> NodeGrid {
        let grid = Grid::square(min, max, cell);
        // Each slot once: the rows are read twice.
        let slots: Vec<u32> = points.iter().map(|&p| grid.slot(p) as u32).collect();
        let (starts, items) = csr_of(grid.len(), &slots, |&s| [s]);
        NodeGrid {
            grid,
            starts,
            items,
        }
    }

    /// The nearest point to `p` among those `accept` takes (ties: lowest index).
    pub fn nearest(&self, points: &[DVec2], p: DVec2, accept: impl Fn(u32) -> bool) -> Option<u32> {
        let items = |c: usize| &self.items[self.starts[c] as usize..self.starts[c + 1] as usize];
        self.grid.nearest(points, p, items, accept)
    }

    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        (self.starts.capacity() + self.items.capacity()) * 4
    }
}
