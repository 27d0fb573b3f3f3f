//! Dart throwing per background cell: the fast sampler.
//!
//! Every cell of the grid (side `r/√2`) is visited once, in one random order; up to
//! [`DARTS`] darts fall uniformly in it, and the first with no sample within `r` (and
//! inside the object) is kept. A coverage bitmap (8×8 squares per cell) turns away most
//! darts without a distance test, and skips cells that are covered whole. A second pass
//! over the same order visits the cells with a wide uncovered part left ([`GAP`] squares
//! or more) and throws darts only into their uncovered squares: that closes the gaps
//! which would make the largest empty disks, while the many slivers stay open as they do
//! in Bridson's patterns (closing them too would raise the density ~8 % above Bridson's).
//! The grid reaches every cell, so regions behind narrow necks fill like the rest.
//!
//! The order is random between neighbouring cells, as a shuffle of all cells would be,
//! but sweeps up the grid in a band (see [`swept`]): a shuffle touches the whole grid at
//! random, which past some tens of thousands of sites no longer stays in cache; the
//! band does.

use glam::DVec2;

use super::bitmap::{bit, select, Coverage, FULL, SUB};
use super::dense::{Dense, PAD};
use crate::outline::Outline;
use crate::rng::Rng;

/// Darts per cell in the first pass.
const DARTS: u32 = 4;

/// Uncovered squares (of 64) that send a cell to the second pass: the wide gaps.
const GAP: u32 = 24;

/// Darts per cell in the second pass (into uncovered squares only).
const GAP_DARTS: u32 = 8;

/// 2⁻³²: a 32-bit fraction to a number in `[0, 1)`.
const FRACTION: f64 = 1.0 / 4_294_967_296.0;

/// What became of a dart.
#[derive(Clone, Copy, PartialEq)]
enum Throw {
    Kept,
    /// Too close to a sample (or, by rounding, not in its cell).
    Conflict,
    /// Outside the object.
    Outside,
}

/// The sampler's state while it throws.
struct Darts<'a> {
    outline: &'a Outline,
    dense: &'a mut Dense,
    cover: Coverage,
    /// A cell's side over 2³²: a 32-bit fraction to a length.
    scale: f64,
    r2: f64,
    count: usize,
}

impl Darts<'_> {
    /// The lower corner of the cell with padded index `i`.
    fn corner(&self, i: u32) -> DVec2 {
        let stride = self.dense.stride as u32;
        let (x, y) = (i % stride - PAD as u32, i / stride - PAD as u32);
        self.dense.grid.origin + DVec2::new(f64::from(x), f64::from(y)) * self.dense.grid.cell.x
    }

    /// One dart at fractions `u`, `v` (of 2³² each) of the cell with padded index `i`:
    /// kept when no sample lies within `r` of it and it lies inside the object.
    fn throw(&mut self, i: u32, u: u32, v: u32) -> Throw {
        let p = self.corner(i) + DVec2::new(f64::from(u), f64::from(v)) * self.scale;
        // Rounding may put a point on a cell's border into its neighbour (as the grid
        // tells cells apart); such a dart is not kept, so every sample lies in its cell.
        let grid = &self.dense.grid;
        let g = (p - grid.origin) * grid.inv;
        let at = self.dense.at(g.x as i64 as usize, g.y as i64 as usize);
        if at != i as usize || self.dense.conflicts(at, p, self.r2) {
            return Throw::Conflict;
        }
        if !self.outline.contains(p) {
            return Throw::Outside;
        }
        self.dense.pos[at] = p;
        self.cover.mark(at, self.dense.stride, u, v);
        self.count += 1;
        Throw::Kept
    }

    /// Whether the cell with padded index `i`, which has a point outside the object,
    /// lies wholly outside it (no dart there can be kept).
    fn outside(&self, i: u32) -> bool {
        let lo = self.corner(i);
        !self
            .outline
            .near_boundary(lo, lo + DVec2::splat(self.dense.grid.cell.x))
    }
}

/// Fills `dense` with samples inside `outline` (minimum distance `r`, from `seed`) and
/// returns how many it placed.
pub(super) fn fill(outline: &Outline, r: f64, seed: u64, dense: &mut Dense) -> usize {
    let mut rng = Rng::new(seed);
    let order = swept(dense, &mut rng);
    let mut d = Darts {
        outline,
        cover: Coverage::new(dense),
        scale: dense.grid.cell.x * FRACTION,
        r2: r * r,
        count: 0,
        dense,
    };
    for &i in &order {
        if d.cover.bits[i as usize] == FULL {
            continue;
        }
        for _ in 0..DARTS {
            let bits = rng.next_u64();
            let (u, v) = ((bits >> 32) as u32, bits as u32);
            if d.cover.bits[i as usize] >> bit(u, v) & 1 != 0 {
                continue;
            }
            match d.throw(i, u, v) {
                Throw::Kept => break,
                Throw::Conflict => {}
                Throw::Outside => {
                    if d.outside(i) {
                        d.cover.bits[i as usize] = FULL;
                        break;
                    }
                }
            }
        }
    }
    for &i in &order {
        let free = !d.cover.bits[i as usize];
        if free.count_ones() < GAP {
            continue;
        }
        for _ in 0..GAP_DARTS {
            let free = !d.cover.bits[i as usize];
            // One draw picks an uncovered square, the next the point in it.
            let pick = (((rng.next_u64() >> 32) * u64::from(free.count_ones())) >> 32) as u32;
            let b = select(free, pick);
            let bits = rng.next_u64();
            let u = (b % SUB) << 29 | (bits >> 32) as u32 >> 3;
            let v = (b / SUB) << 29 | bits as u32 >> 3;
            match d.throw(i, u, v) {
                Throw::Kept => break,
                Throw::Conflict => {}
                Throw::Outside => {
                    if d.outside(i) {
                        break;
                    }
                }
            }
        }
    }
    d.count
}

/// Rows a cell's visit may come late by, in [`swept`].
const WINDOW: u32 = 64;

/// Steps per row in [`swept`]'s visit times.
const STEPS_PER_ROW: u32 = 4;

/// The padded indices of the grid's cells in a random order that sweeps up the grid:
/// cell `(x, y)` is visited at a time uniform in `[y, y + WINDOW)` rows (in steps of
/// `1/STEPS_PER_ROW`, row-major order within a step). Neighbouring cells come in an
/// all but uniformly random order relative to each other, as in a shuffle, while the
/// cells being visited at any time lie in a band of `WINDOW` rows, whose data stays in
/// cache.
fn swept(dense: &Dense, rng: &mut Rng) -> Vec<u32> {
    let grid = &dense.grid;
    let span = WINDOW * STEPS_PER_ROW;
    let slots = (grid.ny + WINDOW as usize) * STEPS_PER_ROW as usize;
    let mut time = Vec::with_capacity(grid.len());
    let mut bits = 0u64;
    for y in 0..grid.ny {
        for x in 0..grid.nx {
            // Two 32-bit delays from each 64-bit draw.
            let half = if x % 2 == 0 {
                bits = rng.next_u64();
                bits >> 32
            } else {
                bits & 0xFFFF_FFFF
            };
            let late = ((half * u64::from(span)) >> 32) as usize;
            time.push((y * STEPS_PER_ROW as usize + late) as u32);
        }
    }
    // Counting sort by visit time.
    let mut starts = vec![0u32; slots + 1];
    for &t in &time {
        starts[t as usize + 1] += 1;
    }
    for s in 1..=slots {
        starts[s] += starts[s - 1];
    }
    let mut order = vec![0u32; time.len()];
    for (c, &t) in time.iter().enumerate() {
        let (x, y) = (c % grid.nx, c / grid.nx);
        order[starts[t as usize] as usize] = dense.at(x, y) as u32;
        starts[t as usize] += 1;
    }
    order
}
