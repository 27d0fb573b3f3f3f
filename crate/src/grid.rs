//! A uniform grid over a box: which cell holds a point, and the ring search for the
//! nearest point. The outline's edge grid, the sampler's site grid, the pattern's node
//! grid and its renumbering all use it.

use glam::DVec2;

/// `nx × ny` cells of size `cell` from `origin`; points outside fall in the nearest
/// border cell.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid {
    pub origin: DVec2,
    pub cell: DVec2,
    /// `1 / cell` per axis (`nx / size` for a fitted grid).
    pub inv: DVec2,
    pub nx: usize,
    pub ny: usize,
}

impl Grid {
    /// Square cells of side `cell` covering `min..max` (at least one cell).
    pub fn square(min: DVec2, max: DVec2, cell: f64) -> Grid {
        Grid {
            origin: min,
            cell: DVec2::splat(cell),
            inv: DVec2::splat(1.0 / cell),
            nx: (((max.x - min.x) / cell).ceil() as usize).max(1),
            ny: (((max.y - min.y) / cell).ceil() as usize).max(1),
        }
    }

    /// `nx × ny` cells exactly covering the box `min..min + size`.
    pub fn fitted(min: DVec2, size: DVec2, nx: usize, ny: usize) -> Grid {
        Grid {
            origin: min,
            cell: size / DVec2::new(nx as f64, ny as f64),
            inv: DVec2::new(nx as f64, ny as f64) / size,
            nx,
            ny,
        }
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// The column and row of the cell holding `p` (NaN goes to the first cell). By
    /// multiplication with `inv`: a point within an ulp of a cell border may land in the
    /// neighbour cell, which no caller's result depends on.
    pub fn cell_of(&self, p: DVec2) -> (usize, usize) {
        self.clamp((p - self.origin) * self.inv)
    }

    /// The row-major index of the cell holding `p`.
    pub fn slot(&self, p: DVec2) -> usize {
        let (x, y) = self.cell_of(p);
        y * self.nx + x
    }

    /// [`slot`](Self::slot) by division, `(p - origin) / cell`: for an order that must
    /// stay as it was (the node renumbering).
    pub fn slot_divided(&self, p: DVec2) -> usize {
        let (x, y) = self.clamp((p - self.origin) / self.cell);
        y * self.nx + x
    }

    fn clamp(&self, g: DVec2) -> (usize, usize) {
        // Signed casts are one instruction; they saturate, and NaN gives 0 (as unsigned
        // ones would, at several instructions each).
        let x = (g.x as i64).clamp(0, self.nx as i64 - 1) as usize;
        let y = (g.y as i64).clamp(0, self.ny as i64 - 1) as usize;
        (x, y)
    }

    /// The point nearest to `p` among those `accept` takes, searching rings of cells
    /// outwards from `p`'s; `items(c)` lists the points in cell `c` (ties: lowest index).
    /// Needs square cells.
    pub fn nearest<'a>(
        &self,
        points: &[DVec2],
        p: DVec2,
        items: impl Fn(usize) -> &'a [u32],
        accept: impl Fn(u32) -> bool,
    ) -> Option<u32> {
        let (cx, cy) = self.cell_of(p);
        let mut best = None;
        let mut best_d2 = f64::INFINITY;
        for ring in 0..=self.nx.max(self.ny) {
            // Every cell in this ring is at least (ring - 1) cells away from p.
            let reach = (ring as f64 - 1.0).max(0.0) * self.cell.x;
            if best.is_some() && reach * reach > best_d2 {
                break;
            }
            let (x0, x1) = (cx as i64 - ring as i64, cx as i64 + ring as i64);
            let (y0, y1) = (cy as i64 - ring as i64, cy as i64 + ring as i64);
            let (nx, ny) = (self.nx as i64, self.ny as i64);
            let mut visit = |x: i64, y: i64| {
                for &i in items(y as usize * self.nx + x as usize) {
                    let d2 = points[i as usize].distance_squared(p);
                    if (d2 < best_d2 || (d2 == best_d2 && Some(i) < best)) && accept(i) {
                        best_d2 = d2;
                        best = Some(i);
                    }
                }
            };
            // The ring's cells on the grid: its top and bottom rows, then its side columns
            // between them — so a tall, narrow grid costs a step per ring, not a row per
            // ring. (The order of visits does not matter: ties go to the lowest index.)
            let ends = |a: i64, b: i64| [a, b].into_iter().take(if a == b { 1 } else { 2 });
            for y in ends(y0, y1).filter(|y| (0..ny).contains(y)) {
                (x0.max(0)..=x1.min(nx - 1)).for_each(|x| visit(x, y));
            }
            for x in ends(x0, x1).filter(|x| (0..nx).contains(x)) {
                ((y0 + 1).max(0)..=(y1 - 1).min(ny - 1)).for_each(|y| visit(x, y));
            }
        }
        best
    }
}

/// Side of the square tiles that [`for_each_tiled`] walks.
pub(crate) const TILE: usize = 8;

/// Calls `f(x, y)` for every cell of an `nx`×`ny` grid, tile by tile (tiles row by row,
/// cells row by row inside a tile): a cheap locality-preserving order.
pub(crate) fn for_each_tiled(nx: usize, ny: usize, mut f: impl FnMut(usize, usize)) {
    for ty in (0..ny).step_by(TILE) {
        for tx in (0..nx).step_by(TILE) {
            for y in ty..(ty + TILE).min(ny) {
                for x in tx..(tx + TILE).min(nx) {
                    f(x, y);
                }
            }
        }
    }
}
