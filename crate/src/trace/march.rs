//! Marching squares: where the contours cross the edges between samples, and which
//! crossing follows which.
//!
//! A square ("cell") has four samples at its corners; its edges are crossed where the two
//! samples differ, at the alpha level `threshold − ½` interpolated linearly between the
//! two pixel centres (alpha is an integer, so the level never falls on a sample and a
//! crossing never on a corner). An edge to the empty frame is crossed at the image's
//! border, so the outline stays within `[0, W] × [0, H]` and a solid border pixel reaches
//! the border. Segments run with the solid side on their left (y up): outer contours
//! turn counter-clockwise, holes clockwise. Of the two ways to join the four crossings of
//! a saddle (solid corners diagonally opposite), the one the mean of the four alphas
//! picks: solid corners are joined when the mean is at least the level. Either way the
//! two segments stay apart, and every crossing has one segment in and one out, so the
//! contours are disjoint simple rings.

use glam::DVec2;

use super::bitmap::{shifted, Solid};
use crate::error::Error;

/// No crossing.
const NO_CROSSING: u32 = u32::MAX;

/// The crossings of one image. Ids `0..h_starts[last]` are those on horizontal edges in
/// raster order (sample row by sample row, left to right), the rest those on vertical
/// edges.
pub(super) struct Crossings {
    /// Each crossing's position, in pixels, y up.
    pub points: Vec<DVec2>,
    /// The crossing each one's segment leads to.
    pub next: Vec<u32>,
    /// As [`Solid::h_starts`]: the first horizontal crossing of each sample row.
    pub h_starts: Vec<u32>,
}

/// Corners of a cell counter-clockwise (y up): bottom-left, bottom-right, top-right,
/// top-left. Edge `k` runs from corner `k` to corner `k + 1`: bottom, right, top, left.
/// A case has bit `k` set when corner `k` is solid.
const UNUSED: u8 = 4;

/// For each case and saddle choice (`[case][joined]`), up to two segments as (from
/// edge, to edge). A segment leaves an edge whose start corner is solid and its end
/// corner empty, and enters one that goes from empty to solid; at a saddle, joined solid
/// corners pair each such edge with the next edge, separated ones with the previous.
const SEGMENTS: [[[[u8; 2]; 2]; 2]; 16] = segment_table();

const fn segment_table() -> [[[[u8; 2]; 2]; 2]; 16] {
    let mut table = [[[[UNUSED; 2]; 2]; 2]; 16];
    let mut case = 0;
    while case < 16 {
        let saddle = case == 0b0101 || case == 0b1010;
        let mut joined = 0;
        while joined < 2 {
            let mut n = 0;
            let mut k = 0;
            while k < 4 {
                if solid(case, k) && !solid(case, k + 1) {
                    let to = if saddle {
                        if joined == 1 {
                            (k + 1) % 4
                        } else {
                            (k + 3) % 4
                        }
                    } else {
                        // The one edge going from empty to solid.
                        let mut e = 0;
                        while solid(case, e) || !solid(case, e + 1) {
                            e += 1;
                        }
                        e
                    };
                    table[case][joined][n] = [k as u8, to as u8];
                    n += 1;
                }
                k += 1;
            }
            joined += 1;
        }
        case += 1;
    }
    table
}

/// Whether corner `c` (taken round, mod 4) is solid in `case`.
const fn solid(case: usize, c: usize) -> bool {
    (case >> (c % 4)) & 1 == 1
}

/// The alpha channel read as marching squares' samples.
struct Alpha<'a> {
    rgba: &'a [u8],
    width: usize,
    height: usize,
    level: f64,
}

impl Alpha<'_> {
    /// The alpha of the pixel at sample `(px, py)` (not on the frame).
    fn at(&self, px: usize, py: usize) -> f64 {
        f64::from(self.rgba[4 * ((py - 1) * self.width + px - 1) + 3])
    }

    /// Where the level lies between sample values `a0` at 0 and `a1` at 1.
    fn fraction(&self, a0: f64, a1: f64) -> f64 {
        (self.level - a0) / (a1 - a0)
    }

    /// Where the level crosses the edge from sample `i` to `i + 1` along an axis of `n`
    /// pixels (from the image's left or top): at the border when a sample is on the
    /// frame, else between the pixel centres `i − ½` and `i + ½` by the two alphas.
    fn along(&self, i: usize, n: usize, alphas: impl FnOnce() -> (f64, f64)) -> f64 {
        if i == 0 {
            0.0
        } else if i == n {
            n as f64
        } else {
            let (a0, a1) = alphas();
            (i as f64 - 0.5) + self.fraction(a0, a1)
        }
    }

    /// The crossing on the horizontal edge from sample `(cx, py)` to `(cx + 1, py)`.
    fn horizontal(&self, cx: usize, py: usize) -> DVec2 {
        let x = self.along(cx, self.width, || (self.at(cx, py), self.at(cx + 1, py)));
        DVec2::new(x, self.height as f64 + 0.5 - py as f64)
    }

    /// The crossing on the vertical edge from sample `(px, cy)` down to `(px, cy + 1)`.
    fn vertical(&self, px: usize, cy: usize) -> DVec2 {
        let down = self.along(cy, self.height, || (self.at(px, cy), self.at(px, cy + 1)));
        DVec2::new(px as f64 - 0.5, self.height as f64 - down)
    }

    /// Whether the saddle in the cell whose top-left sample is `(cx, cy)` joins its solid
    /// corners: the mean of the four alphas is at least the level. A saddle's samples are
    /// never on the frame (the frame's samples are all empty).
    fn joined(&self, cx: usize, cy: usize) -> bool {
        let sum =
            self.at(cx, cy) + self.at(cx + 1, cy) + self.at(cx, cy + 1) + self.at(cx + 1, cy + 1);
        sum >= 4.0 * self.level
    }
}

/// A vector of `n` copies of `value`, or an error if the memory cannot be had.
fn filled<T: Clone>(n: usize, value: T) -> Result<Vec<T>, Error> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| Error::OutOfMemory {
        what: "the image's contours",
        bytes: (n as u64).saturating_mul(std::mem::size_of::<T>() as u64),
    })?;
    v.resize(n, value);
    Ok(v)
}

/// Every crossing of the contours at alpha `threshold − ½` and their links. Visits only
/// the cells the contours pass through (found a word of 64 cells at a time).
pub(super) fn march(
    solid: &Solid,
    rgba: &[u8],
    width: usize,
    height: usize,
    threshold: u8,
) -> Result<Crossings, Error> {
    let alpha = Alpha {
        rgba,
        width,
        height,
        level: f64::from(threshold) - 0.5,
    };
    let total = solid.crossings() as usize;
    let mut points = filled(total, DVec2::ZERO)?;
    let mut next = filled(total, NO_CROSSING)?;
    let mut vertical = solid.h_starts[height + 2];
    for cy in 0..=height {
        let (a, b) = (solid.row(cy), solid.row(cy + 1));
        let mut top = solid.h_starts[cy];
        let mut bottom = solid.h_starts[cy + 1];
        let mut left = NO_CROSSING;
        for w in 0..solid.stride {
            // Bit k of these: the corners of cell 64w + k.
            let (tl, tr) = (a[w], shifted(a, w));
            let (bl, br) = (b[w], shifted(b, w));
            let mut cells = (tl ^ tr) | (bl ^ br) | (tl ^ bl) | (tr ^ br);
            while cells != 0 {
                let k = cells.trailing_zeros();
                cells &= cells - 1;
                let cx = 64 * w + k as usize;
                let bit = |x: u64| ((x >> k) & 1) as usize;
                let case = bit(bl) | bit(br) << 1 | bit(tr) << 2 | bit(tl) << 3;
                let mut ids = [NO_CROSSING; 4];
                if bit(tl) != bit(bl) {
                    ids[3] = left;
                }
                if bit(bl) != bit(br) {
                    ids[0] = bottom;
                    points[bottom as usize] = alpha.horizontal(cx, cy + 1);
                    bottom += 1;
                }
                if bit(br) != bit(tr) {
                    ids[1] = vertical;
                    points[vertical as usize] = alpha.vertical(cx + 1, cy);
                    left = vertical;
                    vertical += 1;
                }
                if bit(tl) != bit(tr) {
                    ids[2] = top;
                    top += 1;
                }
                let joined = (case == 0b0101 || case == 0b1010) && alpha.joined(cx, cy);
                for &[from, to] in &SEGMENTS[case][usize::from(joined)] {
                    if from == UNUSED {
                        break;
                    }
                    next[ids[from as usize] as usize] = ids[to as usize];
                }
            }
        }
    }
    Ok(Crossings {
        points,
        next,
        h_starts: solid.h_starts.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_case_links_out_to_in() {
        for (case, choices) in SEGMENTS.iter().enumerate() {
            let solid = |c: u8| (case >> (c % 4)) & 1 == 1;
            let saddle = case == 0b0101 || case == 0b1010;
            for segments in choices {
                let used: Vec<_> = segments.iter().filter(|s| s[0] != UNUSED).collect();
                let crossed = (0..4).filter(|&k| solid(k) != solid(k + 1)).count();
                assert_eq!(used.len() * 2, crossed, "case {case:04b}");
                for &&[from, to] in &used {
                    assert!(solid(from) && !solid(from + 1), "case {case:04b}");
                    assert!(!solid(to) && solid(to + 1), "case {case:04b}");
                }
                if !saddle {
                    assert_eq!(choices[0], choices[1]);
                }
            }
            if saddle {
                assert_ne!(choices[0], choices[1], "case {case:04b}");
            }
        }
    }

    fn trace(width: usize, height: usize, alphas: &[u8], threshold: u8) -> Crossings {
        let rgba: Vec<u8> = alphas.iter().flat_map(|&a| [0, 0, 0, a]).collect();
        let solid = Solid::new(&rgba, width, height, threshold);
        march(&solid, &rgba, width, height, threshold).unwrap()
    }

    #[test]
    fn one_pixel_is_a_counter_clockwise_diamond() {
        let c = trace(1, 1, &[255], 128);
        // Horizontal crossings first (left, right), then vertical ones (top, bottom).
        assert_eq!(
            c.points,
            [[0.0, 0.5], [1.0, 0.5], [0.5, 1.0], [0.5, 0.0]].map(DVec2::from)
        );
        // Left → bottom → right → top → left: counter-clockwise.
        assert_eq!(c.next, [3, 2, 0, 1]);
    }

    #[test]
    fn crossings_interpolate_alpha_between_centres() {
        // Alpha 0, 255, 64 in a row, threshold 128: level 127.5 halfway between the first
        // two centres, 63.5/191 of the way from the second to the third.
        let c = trace(3, 1, &[0, 255, 64], 128);
        let xs: Vec<f64> = c.points[..2].iter().map(|p| p.x).collect();
        assert_eq!(xs, [1.0, 1.5 + 127.5 / 191.0]);
    }

    #[test]
    fn saddles_follow_the_mean() {
        // Two diagonal pixels: joined (one ring) when the mean of the four alphas, 127.5,
        // is at least the level; two diamonds otherwise.
        for (threshold, rings) in [(128, 1), (129, 2)] {
            let c = trace(2, 2, &[255, 0, 0, 255], threshold);
            let mut seen = vec![false; c.next.len()];
            let mut count = 0;
            for s in 0..c.next.len() {
                if !seen[s] {
                    count += 1;
                    let mut i = s;
                    while !seen[i] {
                        seen[i] = true;
                        i = c.next[i] as usize;
                    }
                    assert_eq!(i, s, "a ring closes where it started");
                }
            }
            assert_eq!(count, rings, "threshold {threshold}");
        }
    }
}
