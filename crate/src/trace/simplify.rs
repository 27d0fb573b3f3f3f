//! Douglas–Peucker simplification of all the traced rings at once, within a tolerance,
//! keeping them simple, apart and nested as traced.
//!
//! Each ring keeps three anchors (its lowest-left point, the point farthest from it, and
//! the point farthest from the line through both); the chains between them are
//! simplified top-down. A chain is replaced by the straight shortcut between its ends only
//! if every point of it lies within the tolerance of the shortcut and the shortcut sweeps
//! over no other point: no point of any ring (other than the chain's own) lies on it or
//! in the region between the chain and the shortcut (winding number ≠ 0), nor within
//! [`MARGIN`] of either. Otherwise the chain is split at its farthest point. An edge that
//! met the shortcut would have an end in that region (it cannot cross the chain, which
//! is part of the valid rings), so the rings stay simple and apart; and since no point
//! changes sides, every ring stays inside the rings it was inside. The test runs against
//! the traced points, a superset of the kept ones, so the outcome does not depend on the
//! order chains are taken in. Last, each anchor is dropped where the same test allows it
//! and its ring keeps at least three points.

use std::ops::Range;

use glam::DVec2;

use crate::grid::Grid;

/// How close, in pixels, a shortcut may come to another point: far above the rounding of
/// coordinates up to 2²⁴, so that the outline's own checks in `f64` see what this one
/// saw; far below anything visible.
const MARGIN: f64 = 1e-6;

/// Which points of `rings` (ranges of `points`, each a simple ring, all apart) to keep.
pub(super) fn simplify(points: &[DVec2], rings: &[Range<usize>], tolerance: f64) -> Vec<bool> {
    let mut s = Simplifier {
        points,
        tolerance_squared: tolerance * tolerance,
        index: PointIndex::new(points, tolerance),
        keep: vec![true; points.len()],
    };
    for ring in rings {
        s.ring(ring.clone());
    }
    s.keep
}

struct Simplifier<'a> {
    points: &'a [DVec2],
    tolerance_squared: f64,
    index: PointIndex,
    keep: Vec<bool>,
}

/// The points from `from` to `to`, both included, going forward round the ring whose
/// points are `start..end`.
#[derive(Clone, Copy, Debug)]
struct Chain {
    start: usize,
    end: usize,
    from: usize,
    to: usize,
}

impl Chain {
    fn step(&self, i: usize) -> usize {
        if i + 1 == self.end {
            self.start
        } else {
            i + 1
        }
    }

    fn back(&self, i: usize) -> usize {
        if i == self.start {
            self.end - 1
        } else {
            i - 1
        }
    }

    /// The points strictly between the ends.
    fn interior(&self) -> std::iter::Chain<Range<usize>, Range<usize>> {
        if self.from < self.to {
            (self.from + 1..self.to).chain(0..0)
        } else {
            (self.from + 1..self.end).chain(self.start..self.to)
        }
    }

    fn len(&self) -> usize {
        if self.from < self.to {
            self.to - self.from
        } else {
            self.to + (self.end - self.start) - self.from
        }
    }

    fn contains(&self, i: usize) -> bool {
        if i < self.start || i >= self.end {
            false
        } else if self.from < self.to {
            (self.from..=self.to).contains(&i)
        } else {
            i >= self.from || i <= self.to
        }
    }
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Squared distance from `p` to the segment `a`–`b`: off the ends, to the nearer end;
/// beside it, from the cross product, which is exactly 0 for points on an axis-parallel
/// segment (a projection's rounding would leave a trace there).
fn distance_squared(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let (ab, ap) = (b - a, p - a);
    let along = ap.dot(ab);
    let len = ab.length_squared();
    if along <= 0.0 || len == 0.0 {
        ap.length_squared()
    } else if along >= len {
        (p - b).length_squared()
    } else {
        let c = cross(ab, ap);
        c * c / len
    }
}

/// The change in winding number of the edge `p`–`q` about `x` (Sunday's rule).
fn winding(p: DVec2, q: DVec2, x: DVec2) -> i32 {
    let side = cross(q - p, x - p);
    if p.y <= x.y {
        i32::from(q.y > x.y && side > 0.0)
    } else {
        -i32::from(q.y <= x.y && side < 0.0)
    }
}

impl Simplifier<'_> {
    fn ring(&mut self, ring: Range<usize>) {
        let Some(mut anchors) = anchors(&self.points[ring.clone()]) else {
            return;
        };
        anchors.iter_mut().for_each(|a| *a += ring.start);
        anchors.sort_unstable();
        let chain = |from: usize, to: usize| Chain {
            start: ring.start,
            end: ring.end,
            from,
            to,
        };
        let mut count = ring.len();
        let mut stack = vec![
            chain(anchors[2], anchors[0]),
            chain(anchors[1], anchors[2]),
            chain(anchors[0], anchors[1]),
        ];
        while let Some(c) = stack.pop() {
            if c.len() < 2 {
                continue;
            }
            match self.shortcut(c) {
                Ok(()) => {
                    c.interior().for_each(|i| self.keep[i] = false);
                    count -= c.len() - 1;
                }
                Err(split) => {
                    stack.push(Chain { from: split, ..c });
                    stack.push(Chain { to: split, ..c });
                }
            }
        }
        for a in anchors {
            if count <= 3 {
                break;
            }
            let mut c = chain(a, a);
            while !self.keep[c.from] || c.from == a {
                c.from = c.back(c.from);
            }
            while !self.keep[c.to] || c.to == a {
                c.to = c.step(c.to);
            }
            if self.shortcut(c).is_ok() {
                self.keep[a] = false;
                count -= 1;
            }
        }
    }

    /// Whether the chain may become its shortcut; if not, where to split it.
    fn shortcut(&self, c: Chain) -> Result<(), usize> {
        let (a, b) = (self.points[c.from], self.points[c.to]);
        let (mut lo, mut hi) = (a.min(b), a.max(b));
        let mut far = (-1.0, c.from);
        for i in c.interior() {
            let p = self.points[i];
            let d = distance_squared(p, a, b);
            if d > far.0 {
                far = (d, i);
            }
            lo = lo.min(p);
            hi = hi.max(p);
        }
        let split = if far.0 > 0.0 {
            far.1
        } else {
            // All on the shortcut: any inner point splits it.
            let mut mid = c.from;
            (0..c.len() / 2).for_each(|_| mid = c.step(mid));
            mid
        };
        if far.0 > self.tolerance_squared || self.swept(c, a, b, far.0.sqrt(), lo, hi) {
            return Err(split);
        }
        Ok(())
    }

    /// Whether a point not on the chain lies on the shortcut `a`–`b`, between it and the
    /// chain, or within [`MARGIN`] of either. `reach` is the chain's largest distance
    /// from the shortcut and `lo..hi` its bounding box: the region between them lies in
    /// both.
    fn swept(&self, c: Chain, a: DVec2, b: DVec2, reach: f64, lo: DVec2, hi: DVec2) -> bool {
        let reach = reach + MARGIN;
        let (lo, hi) = (lo - MARGIN, hi + MARGIN);
        self.index.any_near_segment(a, b, reach, lo, hi, |i| {
            if c.contains(i) {
                return false;
            }
            let x = self.points[i];
            if x.cmplt(lo).any() || x.cmpgt(hi).any() {
                return false;
            }
            let d = distance_squared(x, a, b);
            d <= reach * reach && (d <= MARGIN * MARGIN || self.inside(c, x))
        })
    }

    /// Whether `x` is within [`MARGIN`] of the chain's kept points' path or has a non-zero
    /// winding number about the closed path chain + shortcut back.
    fn inside(&self, c: Chain, x: DVec2) -> bool {
        let mut turns = 0;
        let mut p = self.points[c.from];
        for i in c.interior().filter(|&i| self.keep[i]).chain([c.to]) {
            let q = self.points[i];
            if distance_squared(x, p, q) <= MARGIN * MARGIN {
                return true;
            }
            turns += winding(p, q, x);
            p = q;
        }
        turns += winding(p, self.points[c.from], x);
        turns != 0
    }
}

/// Three points of a ring that are kept whatever the tolerance (indices into `ring`),
/// spread over it so that a ring keeps an area: the lowest-left point, the point
/// farthest from it, and the point farthest from the line through both. None if all
/// points are on one line.
fn anchors(ring: &[DVec2]) -> Option<[usize; 3]> {
    // The first point with the largest key.
    let most = |key: &dyn Fn(DVec2) -> f64| {
        let mut best = (f64::NEG_INFINITY, 0);
        for (i, &p) in ring.iter().enumerate() {
            let k = key(p);
            if k > best.0 {
                best = (k, i);
            }
        }
        best
    };
    let mut a = 0;
    for (i, p) in ring.iter().enumerate() {
        if (p.x, p.y) < (ring[a].x, ring[a].y) {
            a = i;
        }
    }
    let (_, b) = most(&|p: DVec2| p.distance_squared(ring[a]));
    let (side, c) = most(&|p: DVec2| cross(ring[b] - ring[a], p - ring[a]).abs());
    (side > 0.0).then_some([a, b, c])
}

/// The points in a uniform grid of square cells, for the points near a segment.
struct PointIndex {
    grid: Grid,
    /// CSR: the points in each cell.
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl PointIndex {
    /// About one cell a point, but no smaller than the tolerance (the reach of a query).
    fn new(points: &[DVec2], tolerance: f64) -> PointIndex {
        let (lo, hi) = points.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let size = (hi - lo).max(DVec2::splat(1.0));
        let cell = (size.x * size.y / points.len().max(1) as f64)
            .sqrt()
            .max(tolerance.min(size.max_element()));
        let grid = Grid::square(lo, lo + size, cell);
        let mut starts = vec![0u32; grid.len() + 1];
        for &p in points {
            starts[grid.slot(p) + 1] += 1;
        }
        for i in 0..grid.len() {
            starts[i + 1] += starts[i];
        }
        let mut fill = starts.clone();
        let mut items = vec![0u32; points.len()];
        for (i, &p) in points.iter().enumerate() {
            let s = grid.slot(p);
            items[fill[s] as usize] = i as u32;
            fill[s] += 1;
        }
        PointIndex {
            grid,
            starts,
            items,
        }
    }

    /// Whether `test` holds for any of the points it is called with: (at least) every
    /// point within `reach` of the segment `a`–`b` that lies in the box `lo..hi`, taken
    /// row by row of cells, the stretch of each row the segment's `reach`-neighbourhood
    /// covers.
    fn any_near_segment(
        &self,
        a: DVec2,
        b: DVec2,
        reach: f64,
        lo: DVec2,
        hi: DVec2,
        mut test: impl FnMut(usize) -> bool,
    ) -> bool {
        let g = &self.grid;
        let (_, row0) = g.cell_of(lo);
        let (_, row1) = g.cell_of(hi);
        let (y_min, y_max) = (a.y.min(b.y), a.y.max(b.y));
        for row in row0..=row1 {
            let band = g.origin.y + row as f64 * g.cell.y;
            let y0 = (band - reach).max(y_min);
            let y1 = (band + g.cell.y + reach).min(y_max);
            if y0 > y1 {
                continue;
            }
            let (x0, x1) = if a.y == b.y {
                (a.x.min(b.x), a.x.max(b.x))
            } else {
                let at = |y: f64| {
                    let t = ((y - a.y) / (b.y - a.y)).clamp(0.0, 1.0);
                    a.x + t * (b.x - a.x)
                };
                let (p, q) = (at(y0), at(y1));
                (p.min(q), p.max(q))
            };
            let x0 = (x0 - reach).max(lo.x);
            let x1 = (x1 + reach).min(hi.x);
            if x0 > x1 {
                continue;
            }
            let (col0, _) = g.cell_of(DVec2::new(x0, band));
            let (col1, _) = g.cell_of(DVec2::new(x1, band));
            let cells = row * g.nx + col0..=row * g.nx + col1;
            let (first, last) = (self.starts[*cells.start()], self.starts[cells.end() + 1]);
            if self.items[first as usize..last as usize]
                .iter()
                .any(|&i| test(i as usize))
            {
                return true;
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(points: &[[f64; 2]]) -> Vec<DVec2> {
        points.iter().map(|&p| DVec2::from(p)).collect()
    }

    /// `simplify` of one ring.
    fn alone(points: &[DVec2], tolerance: f64) -> Vec<bool> {
        simplify(points, std::slice::from_ref(&(0..points.len())), tolerance)
    }

    fn kept(points: &[DVec2], keep: &[bool], ring: Range<usize>) -> Vec<[f64; 2]> {
        ring.filter(|&i| keep[i])
            .map(|i| points[i].into())
            .collect()
    }

    #[test]
    fn collinear_points_go_at_zero_tolerance() {
        let p = ring(&[
            [0.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [2.0, 2.0],
            [1.0, 2.0],
            [0.0, 2.0],
            [0.0, 1.0],
        ]);
        let keep = alone(&p, 0.0);
        assert_eq!(
            kept(&p, &keep, 0..8),
            [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
        );
    }

    #[test]
    fn a_shortcut_never_passes_a_point_of_another_ring() {
        // A bump of height 1 over a long edge, and a small ring just under the bump's
        // top: with tolerance 2 the bump would go, and the small ring would end up outside.
        let outer = [
            [0.0, 0.0],
            [10.0, 0.0],
            [10.0, 10.0],
            [6.0, 10.0],
            [5.0, 11.0],
            [4.0, 10.0],
            [0.0, 10.0],
        ];
        let inner = [[4.8, 10.2], [5.2, 10.2], [5.0, 10.6]];
        let mut p = ring(&outer);
        p.extend(ring(&inner));
        let keep = simplify(&p, &[0..7, 7..10], 2.0);
        let out = kept(&p, &keep, 0..7);
        assert!(out.contains(&[5.0, 11.0]), "{out:?}");
        // Without the small ring, the bump goes.
        let p = ring(&outer);
        let keep = alone(&p, 2.0);
        assert!(!kept(&p, &keep, 0..7).contains(&[5.0, 11.0]));
    }

    #[test]
    fn infinite_tolerance_keeps_three_points() {
        let p = ring(&[[0.0, 0.0], [4.0, 0.0], [5.0, 3.0], [4.0, 4.0], [0.0, 4.0]]);
        let keep = alone(&p, f64::INFINITY);
        assert_eq!(keep.iter().filter(|&&k| k).count(), 3);
    }
}
