//! Bridson's Poisson-disk sampler (the paper's): growth outwards from active samples.

use glam::DVec2;

use super::dense::Dense;
use crate::grid::Grid;
use crate::outline::Outline;
use crate::rng::Rng;

/// Candidates tried around each active sample before it retires (Bridson's `k`).
const CANDIDATES: u32 = 30;

/// Squares of side `r/6` that lie wholly within `r` of some sample: a candidate in one
/// conflicts, which one bit test then tells instead of up to 21 distance tests (nine
/// candidates in ten are settled so). Conservative, so the sampler's choices do not
/// change: around a sample, a square is marked only when every point of it is closer
/// than `r` to every point of the sample's own square (a fixed stencil), with room left
/// for the rounding of the square indices and of the distance test.
struct Covered {
    grid: Grid,
    words: usize,
    bits: Vec<u64>,
    /// Per stencil row: (row offset, half-width in squares).
    stencil: Vec<(isize, usize)>,
}

/// Squares per `r` in [`Covered`].
const SUB: f64 = 6.0;

impl Covered {
    fn new(min: DVec2, max: DVec2, r: f64) -> Covered {
        let h = r / SUB;
        let grid = Grid::square(min, max, h);
        // How far (in squares) a point may sit outside the square its index names:
        // rounding of `p - origin` (an ulp of the largest coordinate) and of the product
        // with `1/h`, generously; then a relative margin for the distance test itself.
        let largest = min.abs().max(max.abs()).max_element() + (max - min).max_element();
        let slack = 8.0 * f64::EPSILON * largest / h + 1e-9;
        let limit = SUB * SUB * (1.0 - 1e-9);
        let reach = |d: usize| d as f64 + 1.0 + 2.0 * slack;
        let mut stencil = Vec::new();
        for dy in -(SUB as isize)..=SUB as isize {
            let fits = |dx: usize| reach(dx).powi(2) + reach(dy.unsigned_abs()).powi(2) < limit;
            if fits(0) {
                let w = (0..SUB as usize)
                    .take_while(|&dx| fits(dx))
                    .last()
                    .unwrap_or(0);
                stencil.push((dy, w));
            }
        }
        let words = (grid.nx + 1).div_ceil(64);
        Covered {
            grid,
            words,
            bits: vec![0; words * (grid.ny + 1)],
            stencil,
        }
    }

    /// Marks the squares the stencil around `p` covers.
    fn mark(&mut self, p: DVec2) {
        let (x, y) = self.grid.cell_of(p);
        for &(dy, w) in &self.stencil {
            let Some(row) = y.checked_add_signed(dy).filter(|&r| r < self.grid.ny) else {
                continue;
            };
            let (lo, hi) = (x.saturating_sub(w), (x + w).min(self.grid.nx - 1));
            // At most 2·SUB - 1 < 64 squares: one word, or two.
            let (at, shift) = (row * self.words + lo / 64, lo % 64);
            let run = (1u64 << (hi - lo + 1)) - 1;
            self.bits[at] |= run << shift;
            if shift + (hi - lo + 1) > 64 {
                self.bits[at + 1] |= run >> (64 - shift);
            }
        }
    }

    /// Whether `p`'s square is marked (then some sample is closer than `r` to `p`). `p`
    /// must lie in the bounds: its indices are then in `0..=n` (`n` only by rounding,
    /// a spare column and row that is never marked), so they need no clamping.
    fn covers(&self, p: DVec2) -> bool {
        let g = (p - self.grid.origin) * self.grid.inv;
        // Signed casts are one instruction; the differences are not negative.
        let (x, y) = (g.x as i64 as usize, g.y as i64 as usize);
        self.bits[y * self.words + x / 64] >> (x % 64) & 1 != 0
    }
}

/// Fills `dense` with Bridson's samples inside `outline` (minimum distance `r`, from
/// `seed`) and returns how many it placed.
///
/// `k = 30` candidates uniform in the annulus `[r, 2r]` around a random active sample.
/// Parts of the outline the growth cannot reach (behind a neck narrower than `r`) are
/// seeded again from the grid, so every part of the object gets sites.
pub(super) fn fill(outline: &Outline, r: f64, seed: u64, dense: &mut Dense) -> usize {
    let (min, max) = outline.bounds();
    fill_covered(outline, r, seed, dense, Covered::new(min, max, r))
}

/// [`fill`] with the coverage given (tests compare it with an empty stencil).
fn fill_covered(
    outline: &Outline,
    r: f64,
    seed: u64,
    dense: &mut Dense,
    mut covered: Covered,
) -> usize {
    let (min, max) = outline.bounds();
    let grid = dense.grid;
    let mut rng = Rng::new(seed);
    let mut active: Vec<DVec2> = Vec::new();
    let mut count = 0usize;
    let r2 = r * r;
    let size = max - min;
    let inside = |c: DVec2| c.x >= min.x && c.y >= min.y && c.x <= max.x && c.y <= max.y;

    let add = |p: DVec2,
               i: usize,
               dense: &mut Dense,
               covered: &mut Covered,
               active: &mut Vec<DVec2>,
               count: &mut usize| {
        dense.pos[i] = p;
        covered.mark(p);
        active.push(p);
        *count += 1;
    };

    // First sample: uniform in the bounding box until inside.
    for _ in 0..64 {
        let p = min + DVec2::new(rng.next_f64() * size.x, rng.next_f64() * size.y);
        if outline.contains(p) {
            let i = dense.index(p);
            add(p, i, dense, &mut covered, &mut active, &mut count);
            break;
        }
    }

    let mut scan = 0usize; // next grid cell to try as a seed for an unreached region
    loop {
        while !active.is_empty() {
            // Bridson picks a random active sample; swapping it to the end makes its
            // removal O(1).
            let n = active.len();
            let slot = (((rng.next_u64() >> 32) * n as u64) >> 32) as usize;
            active.swap(slot, n - 1);
            let centre = active[n - 1];
            let mut placed = false;
            for _ in 0..CANDIDATES {
                // Uniform in the annulus by rejection from its bounding square; one
                // 64-bit draw gives both coordinates.
                let c = loop {
                    let bits = rng.next_u64();
                    // (Through i64: exact for 32-bit values, and a single instruction.)
                    let u = (bits >> 32) as i64 as f64 * (4.0 / 4_294_967_296.0) - 2.0;
                    let v = (bits & 0xFFFF_FFFF) as i64 as f64 * (4.0 / 4_294_967_296.0) - 2.0;
                    let l2 = u * u + v * v;
                    if (1.0..=4.0).contains(&l2) {
                        break centre + DVec2::new(u, v) * r;
                    }
                };
                if !inside(c) || covered.covers(c) {
                    continue;
                }
                let i = dense.index(c);
                if dense.conflicts(i, c, r2) || !outline.contains(c) {
                    continue;
                }
                add(c, i, dense, &mut covered, &mut active, &mut count);
                placed = true;
                break;
            }
            if !placed {
                active.pop();
            }
        }
        // Seed the next empty, uncovered grid cell inside the outline, if any.
        let mut seeded = false;
        while scan < grid.nx * grid.ny {
            let (x, y) = (scan % grid.nx, scan / grid.nx);
            scan += 1;
            let i = dense.at(x, y);
            if !dense.pos[i].x.is_nan() {
                continue;
            }
            let p = min
                + DVec2::new(
                    (x as f64 + 0.5) * grid.cell.x,
                    (y as f64 + 0.5) * grid.cell.y,
                );
            if !inside(p) || covered.covers(p) || dense.conflicts(i, p, r2) || !outline.contains(p)
            {
                continue;
            }
            add(p, i, dense, &mut covered, &mut active, &mut count);
            seeded = true;
            break;
        }
        if !seeded {
            break;
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::SiteGrid;

    /// The samples [`fill_covered`] places with `covered`, in grid order.
    fn filled(o: &Outline, r: f64, covered: Covered) -> Vec<DVec2> {
        let (min, max) = o.bounds();
        let mut dense = Dense::new(&SiteGrid::new(min, max, r).grid);
        fill_covered(o, r, 5, &mut dense, covered);
        dense.pos.into_iter().filter(|p| !p.x.is_nan()).collect()
    }

    #[test]
    fn coverage_changes_nothing_and_marks_only_covered_squares() {
        let square = [[0.0, 0.0], [100.0, 0.0], [100.0, 60.0], [0.0, 60.0]];
        let star: Vec<[f64; 2]> = (0..10)
            .map(|i| {
                let a = i as f64 * std::f64::consts::PI / 5.0;
                let l = if i % 2 == 0 { 50.0 } else { 20.0 };
                [l * a.cos(), l * a.sin()]
            })
            .collect();
        // Far from the origin the rounding slack grows; at 1e15 it leaves no stencil.
        let far = |d: f64| square.map(|[x, y]| [x + d, y - d]);
        for (pts, r) in [
            (square.to_vec(), 3.0),
            (star, 2.5),
            (far(1e9).to_vec(), 3.0),
            (far(1e15).to_vec(), 3.0),
        ] {
            let o = Outline::new(&pts).unwrap();
            let (min, max) = o.bounds();
            let covered = Covered::new(min, max, r);
            let mut bare = Covered::new(min, max, r);
            bare.stencil.clear();
            let with = filled(&o, r, covered);
            let without = filled(&o, r, bare);
            assert_eq!(with, without);
            // Marks from all samples; every marked square's corners are closer than r to
            // some sample.
            let mut c = Covered::new(min, max, r);
            for &p in &with {
                c.mark(p);
            }
            let g = c.grid;
            let mut marked = 0;
            for y in 0..g.ny {
                for x in 0..g.nx {
                    let centre = g.origin + (DVec2::new(x as f64, y as f64) + 0.5) * g.cell;
                    if !c.covers(centre) {
                        continue;
                    }
                    marked += 1;
                    for corner in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
                        let q = g.origin
                            + (DVec2::new(x as f64, y as f64) + DVec2::from(corner)) * g.cell;
                        let d2 = with
                            .iter()
                            .map(|s| s.distance_squared(q))
                            .fold(f64::MAX, f64::min);
                        assert!(
                            d2 < r * r,
                            "square ({x}, {y}) marked, corner {q} is {} away",
                            d2.sqrt()
                        );
                    }
                }
            }
            if min.x < 1e12 {
                assert!(
                    marked * 2 > g.len() / 3,
                    "{marked} of {} squares marked",
                    g.len()
                );
            } else {
                assert_eq!(marked, 0);
            }
        }
    }
}
