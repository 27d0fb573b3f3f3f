//! The samplers' working grid: one position per background cell, tested without branches.

use glam::DVec2;

use crate::grid::Grid;

/// Positions stored in place (NaN where empty) over the background grid (cells of side
/// `r/√2`, so each holds at most one sample), with a border of two empty cells so
/// neighbour scans need no bounds tests.
pub(super) struct Dense {
    pub grid: Grid,
    pub stride: usize,
    pub pos: Vec<DVec2>,
}

/// Empty cells around the grid on every side.
pub(super) const PAD: usize = 2;

impl Dense {
    pub fn new(grid: &Grid) -> Dense {
        let stride = grid.nx + 2 * PAD;
        let rows = grid.ny + 2 * PAD;
        Dense {
            grid: *grid,
            stride,
            pos: vec![DVec2::NAN; stride * rows],
        }
    }

    /// The padded index of the cell holding `p` (which must be inside the bounds).
    pub fn index(&self, p: DVec2) -> usize {
        let (x, y) = self.grid.cell_of(p);
        self.at(x, y)
    }

    /// The padded index of cell (`x`, `y`).
    pub fn at(&self, x: usize, y: usize) -> usize {
        (y + PAD) * self.stride + x + PAD
    }

    /// Whether some sample lies closer than `√r2` to `p`, whose cell is `i`: the 5×5
    /// block of cells around it minus its corners (cells have side `r/√2`).
    pub fn conflicts(&self, i: usize, p: DVec2, r2: f64) -> bool {
        let s = self.stride;
        // Empty cells hold NaN, whose distance compares false. No early exits inside the
        // 3×3 block around `i` (it is ~35% full, so they would mispredict); it settles
        // nine candidates in ten, the block's twelve outer cells the rest.
        let near = |q: DVec2| (q - p).length_squared() < r2;
        let three = |at: usize| {
            let [a, b, c]: [DVec2; 3] = self.pos[at..at + 3].try_into().expect("3 cells");
            near(a) | near(b) | near(c)
        };
        if three(i - s - 1) | three(i - 1) | three(i + s - 1) {
            return true;
        }
        let column =
            |at: usize| near(self.pos[at - s]) | near(self.pos[at]) | near(self.pos[at + s]);
        three(i - 2 * s - 1) | three(i + 2 * s - 1) | column(i - 2) | column(i + 2)
    }
}
