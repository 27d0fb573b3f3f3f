//! Poisson-disk sampling inside an outline (SPEC §1): the sites a pattern's cells grow
//! from.
//!
//! Two samplers fill the same background grid (cells of side `r/√2`, at most one sample
//! each) and hand their samples back in the same shape:
//! - [`Sampler::Bridson`] (`bridson.rs`): the paper's sampler, growing outwards from
//!   active samples, `k = 30` candidates each.
//! - [`Sampler::Darts`] (`darts.rs`): dart throwing cell by cell in a shuffled order.

mod bitmap;
mod bridson;
mod darts;
mod dense;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::grid::{for_each_tiled, Grid};
use crate::outline::Outline;

use dense::Dense;

/// Which Poisson-disk sampler draws a pattern's sites. In scenario files, by its
/// [`name`](Sampler::name).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sampler {
    /// Bridson's sampler (`k = 30` candidates in the annulus `[r, 2r]` around an active
    /// sample), as in the paper: its figures are drawn with it.
    Bridson,
    /// Dart throwing per background cell, in a shuffled order (several times faster than
    /// Bridson's, with the same statistics within SPEC §1's tolerances): the default.
    #[default]
    Darts,
}

/// The most sites a sampling may place, as [`MAX_CELLS`](crate::MAX_CELLS) (a pattern has
/// at least one cell per site).
const MAX_SITES: u64 = 2_000_000;

/// The most squares the background grid (one per `r/√2` square of the outline's bounding
/// box) may have, as [`MAX_GRID`](crate::MAX_GRID).
const MAX_GRID: u64 = 16 * MAX_SITES;

/// Poisson-disk samples per `r²` of area, as measured for Bridson's `k = 30` (both
/// samplers are within 1 % of it; used only to estimate the count before sampling).
const DENSITY: f64 = 0.70;

impl Sampler {
    /// Every sampler, as [`name`](Self::name) lists them in errors.
    pub const ALL: [Sampler; 2] = [Sampler::Bridson, Sampler::Darts];

    /// The sampler's name in JS options and scenario files: `"darts"` or `"bridson"`.
    pub fn name(self) -> &'static str {
        match self {
            Sampler::Darts => "darts",
            Sampler::Bridson => "bridson",
        }
    }

    /// The sampler of this [`name`](Self::name), if it is one.
    pub fn from_name(name: &str) -> Option<Sampler> {
        Sampler::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Poisson-disk points inside `outline`, no two closer than `cell_size`, the same for
    /// the same `seed` on every platform: the sites a [`Pattern`](crate::Pattern) of that
    /// cell size grows its cells from. Numbered tile by tile (nearby points have nearby
    /// numbers).
    ///
    /// Errors, before any work: a cell size that is not a positive number, one so small
    /// that there would be more than [`MAX_CELLS`](crate::MAX_CELLS) points, or an outline
    /// whose bounding box is too large for the cell size (as for a pattern).
    pub fn sites(self, outline: &Outline, cell_size: f64, seed: u64) -> Result<Vec<DVec2>, Error> {
        check_size(outline, cell_size)?;
        Ok(sample(outline, cell_size, seed, self).0)
    }
}

/// Refuses, before any work, a cell size that is not a positive number, or that would
/// make more than [`MAX_SITES`] sites or a background grid of more than [`MAX_GRID`]
/// squares.
pub(crate) fn check_size(outline: &Outline, r: f64) -> Result<(), Error> {
    if !(r.is_finite() && r > 0.0) {
        return Err(Error::BadCellSize { value: r });
    }
    let estimated = (outline.area() * DENSITY / (r * r)).ceil();
    let (min, max) = outline.bounds();
    let squares = ((max.x - min.x) / r * std::f64::consts::SQRT_2 + 1.0)
        * ((max.y - min.y) / r * std::f64::consts::SQRT_2 + 1.0);
    if estimated > MAX_SITES as f64 {
        return Err(Error::TooManyCells {
            estimated: estimated.min(u64::MAX as f64) as u64,
            limit: MAX_SITES,
        });
    }
    if squares > MAX_GRID as f64 {
        return Err(Error::GridTooLarge {
            squares: squares.min(u64::MAX as f64) as u64,
            limit: MAX_GRID,
            cells: estimated as u64,
        });
    }
    Ok(())
}

/// The background grid: cells of side `r/√2`, so each holds at most one sample.
#[derive(Clone, Debug)]
pub(crate) struct SiteGrid {
    pub grid: Grid,
    /// Sample index per cell, `u32::MAX` where empty.
    pub slots: Vec<u32>,
}

const EMPTY: u32 = u32::MAX;

impl SiteGrid {
    pub fn new(min: DVec2, max: DVec2, r: f64) -> SiteGrid {
        let grid = Grid::square(min, max, r / std::f64::consts::SQRT_2);
        SiteGrid {
            grid,
            slots: vec![EMPTY; grid.len()],
        }
    }

    /// The sample nearest to `p`, if any.
    pub fn nearest(&self, sites: &[DVec2], p: DVec2) -> Option<u32> {
        let items = |c: usize| {
            let s = &self.slots[c];
            if *s == EMPTY {
                &[]
            } else {
                std::slice::from_ref(s)
            }
        };
        self.grid.nearest(sites, p, items, |_| true)
    }

    /// Puts site `i` at `p` in its cell; if another site holds that cell already, leaves
    /// it and returns that site.
    pub fn place(&mut self, i: u32, p: DVec2) -> Result<(), u32> {
        let slot = &mut self.slots[self.grid.slot(p)];
        if *slot != EMPTY {
            return Err(*slot);
        }
        *slot = i;
        Ok(())
    }
}

/// Poisson-disk samples inside `outline` with minimum distance `r`, reproducible from
/// `seed`. Returns the samples, numbered tile by tile over the background grid (so
/// neighbouring sites have nearby numbers), and the grid that indexes them. Every part
/// of the object gets sites, behind narrow necks too; an outline thinner than any grid
/// cell gets one.
#[inline(never)]
pub(crate) fn sample(
    outline: &Outline,
    r: f64,
    seed: u64,
    sampler: Sampler,
) -> (Vec<DVec2>, SiteGrid) {
    let (min, max) = outline.bounds();
    let mut site_grid = SiteGrid::new(min, max, r);
    let mut dense = Dense::new(&site_grid.grid);
    let count = match sampler {
        Sampler::Bridson => bridson::fill(outline, r, seed, &mut dense),
        Sampler::Darts => darts::fill(outline, r, seed, &mut dense),
    };
    if count == 0 {
        if let Some(p) = interior_point(outline) {
            let i = dense.index(p);
            dense.pos[i] = p;
        }
    }
    let sites = number(&dense, &mut site_grid, count.max(1));
    (sites, site_grid)
}

/// Numbers the samples of `dense` tile by tile (tiles of TILE×TILE grid cells), so that
/// sites near each other in the plane are near each other in memory too.
fn number(dense: &Dense, site_grid: &mut SiteGrid, count: usize) -> Vec<DVec2> {
    let grid = site_grid.grid;
    let mut sites = Vec::with_capacity(count);
    for_each_tiled(grid.nx, grid.ny, |x, y| {
        let p = dense.pos[dense.at(x, y)];
        if !p.x.is_nan() {
            site_grid.slots[y * grid.nx + x] = sites.len() as u32;
            sites.push(p);
        }
    });
    sites
}

/// Some point strictly inside the outline: near the midpoint of an edge, stepped inward.
fn interior_point(outline: &Outline) -> Option<DVec2> {
    let pts = outline.points();
    let n = pts.len();
    for i in 0..n {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        let m = (a + b) * 0.5;
        let inward = DVec2::new(-(b - a).y, (b - a).x); // left of a→b is inside (CCW)
        let mut step = 0.25;
        for _ in 0..60 {
            let p = m + inward * step;
            if outline.contains(p) {
                return Some(p);
            }
            step *= 0.5;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    const BOTH: [Sampler; 2] = [Sampler::Bridson, Sampler::Darts];

    #[test]
    fn samples_keep_their_distance_and_stay_inside() {
        let o = Outline::new(&[[0.0, 0.0], [100.0, 0.0], [100.0, 60.0], [0.0, 60.0]]).unwrap();
        for sampler in BOTH {
            let (s, g) = sample(&o, 5.0, 3, sampler);
            assert!(s.len() > 100);
            for (i, a) in s.iter().enumerate() {
                assert!(o.contains(*a));
                // Each sample sits in the grid cell that indexes it.
                assert_eq!(g.slots[g.grid.slot(*a)], i as u32);
                for b in &s[i + 1..] {
                    assert!(a.distance(*b) >= 5.0);
                }
            }
            let (again, _) = sample(&o, 5.0, 3, sampler);
            assert_eq!(s, again);
            let (other, _) = sample(&o, 5.0, 4, sampler);
            assert_ne!(s, other);
        }
    }

    #[test]
    fn reaches_behind_a_narrow_neck() {
        // Two 40×40 rooms joined by a corridor 1 unit wide, much narrower than r = 4.
        let o = Outline::new(&[
            [0.0, 0.0],
            [40.0, 0.0],
            [40.0, 20.0],
            [60.0, 20.0],
            [60.0, 0.0],
            [100.0, 0.0],
            [100.0, 40.0],
            [60.0, 40.0],
            [60.0, 21.0],
            [40.0, 21.0],
            [40.0, 40.0],
            [0.0, 40.0],
        ])
        .unwrap();
        for sampler in BOTH {
            let (s, _) = sample(&o, 4.0, 1, sampler);
            assert!(s.iter().filter(|p| p.x < 40.0).count() > 30);
            assert!(s.iter().filter(|p| p.x > 60.0).count() > 30);
            assert!(s.iter().any(|p| p.x > 40.0 && p.x < 60.0), "{sampler:?}");
        }
    }

    #[test]
    fn a_sliver_thinner_than_a_cell_gets_one_site() {
        let o = Outline::new(&[[0.0, 0.0], [100.0, 0.0], [0.0, 0.01]]).unwrap();
        for sampler in BOTH {
            let (s, _) = sample(&o, 50.0, 2, sampler);
            assert!(
                !s.is_empty() && s.iter().all(|p| o.contains(*p)),
                "{sampler:?}"
            );
        }
    }

    #[test]
    fn darts_give_the_same_sites_everywhere() {
        // A fingerprint of the sites' bits: the sampler uses only integer arithmetic and
        // IEEE + − × on f64, so this holds on every platform (the wasm determinism test
        // compares whole patterns).
        let o = Outline::new(&[[0.0, 0.0], [300.0, 0.0], [300.0, 200.0], [0.0, 200.0]]).unwrap();
        let (s, _) = sample(&o, 4.0, 21, Sampler::Darts);
        let print = s.iter().fold(0xCBF2_9CE4_8422_2325u64, |h, p| {
            [p.x.to_bits(), p.y.to_bits()]
                .iter()
                .fold(h, |h, &b| (h ^ b).wrapping_mul(0x0100_0000_01B3))
        });
        assert_eq!((s.len(), print), (2341, 0x55F5_C8E5_E1D8_D875));
    }

    #[test]
    fn nearest_matches_brute_force() {
        let o = Outline::new(&[[0.0, 0.0], [50.0, 0.0], [50.0, 50.0], [0.0, 50.0]]).unwrap();
        for sampler in BOTH {
            let (s, g) = sample(&o, 3.0, 9, sampler);
            let mut rng = Rng::new(5);
            for _ in 0..500 {
                let p = DVec2::new(rng.next_f64() * 70.0 - 10.0, rng.next_f64() * 70.0 - 10.0);
                let brute = (0..s.len() as u32)
                    .min_by(|&a, &b| {
                        s[a as usize]
                            .distance_squared(p)
                            .total_cmp(&s[b as usize].distance_squared(p))
                            .then(a.cmp(&b))
                    })
                    .unwrap();
                assert_eq!(g.nearest(&s, p), Some(brute));
            }
        }
    }
}
