//! Poisson-disk sampling inside an outline (SPEC §1): the sites a pattern's cells grow
//! from.
//!
//! The sampler fills the background grid (cells of side `r/√2`, at most one sample
//! each, `dense.rs`); this module numbers its samples and indexes them.

mod bridson;
mod dense;

use glam::DVec2;

use crate::grid::{for_each_tiled, Grid};
use crate::outline::Outline;

use dense::Dense;

/// Which Poisson-disk sampler draws a pattern's sites.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sampler {
    /// Bridson's sampler (`k = 30` candidates in the annulus `[r, 2r]` around an active
    /// sample), as in the paper.
    Bridson,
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
}

/// Poisson-disk samples inside `outline` with minimum distance `r`, reproducible from
/// `seed`, by Bridson's sampler.
pub(crate) fn poisson_disk(outline: &Outline, r: f64, seed: u64) -> (Vec<DVec2>, SiteGrid) {
    sample(outline, r, seed, Sampler::Bridson)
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

    #[test]
    fn samples_keep_their_distance_and_stay_inside() {
        let o = Outline::new(&[[0.0, 0.0], [100.0, 0.0], [100.0, 60.0], [0.0, 60.0]]).unwrap();
        let (s, _) = poisson_disk(&o, 5.0, 3);
        assert!(s.len() > 100);
        for (i, a) in s.iter().enumerate() {
            assert!(o.contains(*a));
            for b in &s[i + 1..] {
                assert!(a.distance(*b) >= 5.0);
            }
        }
        let (again, _) = poisson_disk(&o, 5.0, 3);
        assert_eq!(s, again);
        let (other, _) = poisson_disk(&o, 5.0, 4);
        assert_ne!(s, other);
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
        let (s, _) = poisson_disk(&o, 4.0, 1);
        assert!(s.iter().filter(|p| p.x < 40.0).count() > 30);
        assert!(s.iter().filter(|p| p.x > 60.0).count() > 30);
    }

    #[test]
    fn nearest_matches_brute_force() {
        let o = Outline::new(&[[0.0, 0.0], [50.0, 0.0], [50.0, 50.0], [0.0, 50.0]]).unwrap();
        let (s, g) = poisson_disk(&o, 3.0, 9);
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
