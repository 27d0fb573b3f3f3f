//! Which parts of the background grid are known to lie within `r` of a sample: each cell
//! split into 8×8 squares, one bit each, one `u64` per cell.

use super::dense::Dense;

/// Squares per cell side (a cell's 64 squares are the bits of one `u64`).
pub(super) const SUB: u32 = 8;

/// Every square of a cell covered: no dart there can be kept.
pub(super) const FULL: u64 = u64::MAX;

/// Positions of a sample in its cell that the stencil tells apart, per side.
const STEPS: u32 = 16;

/// Grid units per cell side in which the stencil is worked out exactly (integers): a
/// square is `UNIT / SUB` units wide, a stencil position `UNIT / STEPS`.
const UNIT: i64 = 16;

/// The bit of the square holding the point at fractions `u`, `v` (of 2³² each) of its
/// cell: the top three bits of each.
pub(super) fn bit(u: u32, v: u32) -> u32 {
    (v >> 29) * SUB + (u >> 29)
}

/// For each position of a sample in its cell (`STEPS`×`STEPS`, row by row), the squares
/// of the 5×5 block of cells around it (row by row, the sample's cell in the middle)
/// that lie wholly within `r` of every point of that position: conservative, so a
/// square it marks never holds a point that could be kept.
static STENCIL: [[u64; 25]; (STEPS * STEPS) as usize] = stencil();

const fn stencil() -> [[u64; 25]; (STEPS * STEPS) as usize] {
    let square = UNIT / SUB as i64;
    let step = UNIT / STEPS as i64;
    // r = √2 cells: a distance of d units is within r when d² < 2·UNIT².
    let limit = 2 * UNIT * UNIT;
    // The largest distance along one axis between the interval [a, a + wa] and the
    // interval [b, b + wb].
    const fn far(a: i64, wa: i64, b: i64, wb: i64) -> i64 {
        let one = b + wb - a;
        let other = a + wa - b;
        if one > other {
            one
        } else {
            other
        }
    }
    let mut table = [[0u64; 25]; (STEPS * STEPS) as usize];
    let mut q = 0;
    while q < (STEPS * STEPS) as usize {
        let (px, py) = (
            (q as i64 % STEPS as i64) * step,
            (q as i64 / STEPS as i64) * step,
        );
        let mut c = 0;
        while c < 25 {
            let (cx, cy) = ((c as i64 % 5 - 2) * UNIT, (c as i64 / 5 - 2) * UNIT);
            let mut mask = 0u64;
            let mut b = 0;
            while b < 64 {
                let sx = cx + (b % SUB as i64) * square;
                let sy = cy + (b / SUB as i64) * square;
                let dx = far(px, step, sx, square);
                let dy = far(py, step, sy, square);
                if dx * dx + dy * dy < limit {
                    mask |= 1 << b;
                }
                b += 1;
            }
            table[q][c] = mask;
            c += 1;
        }
        q += 1;
    }
    table
}

/// The coverage bits, laid out like [`Dense`] (same padded index per cell).
pub(super) struct Coverage {
    pub bits: Vec<u64>,
}

impl Coverage {
    pub fn new(dense: &Dense) -> Coverage {
        Coverage {
            bits: vec![0; dense.pos.len()],
        }
    }

    /// Marks what a sample placed in cell `i` (padded index; rows `stride` apart) at
    /// fractions `u`, `v` of it covers. Its own cell becomes full: it holds a sample.
    pub fn mark(&mut self, i: usize, stride: usize, u: u32, v: u32) {
        let shift = 32 - STEPS.trailing_zeros();
        let q = ((v >> shift) * STEPS + (u >> shift)) as usize;
        let masks = &STENCIL[q];
        for row in 0..5 {
            let at = i + row * stride - 2 * stride - 2;
            let cells = &mut self.bits[at..at + 5];
            for (cell, mask) in cells.iter_mut().zip(&masks[row * 5..row * 5 + 5]) {
                *cell |= mask;
            }
        }
        self.bits[i] = FULL;
    }
}

/// The position of the `k`-th set bit of `mask` (counting from the lowest, from 0);
/// `k` must be below `mask.count_ones()`.
pub(super) fn select(mask: u64, k: u32) -> u32 {
    let (mut m, mut k, mut at) = (mask, k, 0);
    for half in [32, 16, 8, 4, 2, 1] {
        let low = (m & ((1u64 << half) - 1)).count_ones();
        if k >= low {
            k -= low;
            m >>= half;
            at += half;
        }
    }
    at
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_marks_only_squares_within_r_of_its_whole_position() {
        // Checked at the corners of the position and of each marked square, in cell
        // units (r = √2), with floating point: independent of the integer working.
        let mut marked = 0;
        for (q, masks) in STENCIL.iter().enumerate() {
            let step = 1.0 / STEPS as f64;
            let (px, py) = (
                (q % STEPS as usize) as f64 * step,
                (q / STEPS as usize) as f64 * step,
            );
            for (c, &mask) in masks.iter().enumerate() {
                for b in 0..64 {
                    if mask >> b & 1 == 0 {
                        continue;
                    }
                    marked += 1;
                    let sx = (c % 5) as f64 - 2.0 + (b % 8) as f64 / 8.0;
                    let sy = (c / 5) as f64 - 2.0 + (b / 8) as f64 / 8.0;
                    for (ax, ay) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
                        for (bx, by) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
                            let dx = (sx + bx / 8.0) - (px + ax * step);
                            let dy = (sy + by / 8.0) - (py + ay * step);
                            assert!(dx * dx + dy * dy < 2.0, "position {q}, cell {c}, bit {b}");
                        }
                    }
                }
            }
            // The sample's own cell: most of it, never the far corner from the sample.
            assert!(masks[12].count_ones() > 40);
        }
        // The disc of radius r less the position's diagonal, about 0.82 of it in squares.
        let per_position = marked as f64 / (STEPS * STEPS) as f64;
        let disc = std::f64::consts::PI * 2.0 * 64.0;
        assert!(
            per_position > 0.7 * disc && per_position < disc,
            "{per_position}"
        );
    }

    #[test]
    fn select_finds_the_kth_set_bit() {
        for mask in [1u64, 0x8000_0000_0000_0000, 0xF0F0_1234_0000_FF01, u64::MAX] {
            let mut k = 0;
            for b in 0..64 {
                if mask >> b & 1 != 0 {
                    assert_eq!(select(mask, k), b);
                    k += 1;
                }
            }
        }
    }
}
