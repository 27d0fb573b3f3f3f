//! The object's outline: a validated simple polygon with the spatial index that point and
//! segment queries against it need.

use glam::DVec2;

use crate::error::{finite, Error};
use crate::grid::Grid;

/// A simple polygon (concave allowed), stored counter-clockwise, with a uniform grid over
/// its edges so that "is this point inside?" and "where does this segment cross the
/// outline?" cost O(1) away from the boundary.
#[derive(Clone, Debug)]
pub struct Outline {
    points: Vec<DVec2>,
    area: f64,
    min: DVec2,
    max: DVec2,
    grid: EdgeGrid,
}

/// A crossing of a segment with the outline.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Crossing {
    /// Parameter along the query segment, in `[0, 1]`.
    pub t: f64,
    /// The outline edge crossed (from point `edge` to `edge + 1`).
    pub edge: u32,
    /// Parameter along the outline edge, in `[0, 1)`.
    pub s: f64,
    /// The crossing point, computed on the outline edge.
    pub point: DVec2,
}

#[derive(Clone, Debug)]
struct EdgeGrid {
    grid: Grid,
    /// CSR: edges whose bounding box overlaps each grid cell.
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Per cell: 0 outside, 1 inside, 2 touched by the boundary.
    state: Vec<u8>,
    /// CSR: edges whose y-range overlaps each grid row (for crossing-number tests).
    row_starts: Vec<u32>,
    row_items: Vec<u32>,
}

/// The smallest outline (the larger side of its bounding box) taken: far enough above
/// the triangulation's smallest coordinate ([`spade::MIN_ALLOWED_VALUE`], ≈ 1.8e-43) that
/// no site falls below it, and cell areas stay normal numbers.
pub const MIN_EXTENT: f64 = 1e-30;

const OUTSIDE: u8 = 0;
const INSIDE: u8 = 1;
const BOUNDARY: u8 = 2;

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

impl Outline {
    /// Validates `points` as a simple polygon and indexes it. Either orientation is
    /// accepted; the outline is stored counter-clockwise (y up) — that is, with positive
    /// signed area.
    ///
    /// A "closed" list, whose last point repeats the first (as many formats write
    /// polygons), is taken as the polygon without the repeat.
    ///
    /// Errors: fewer than 3 points, a coordinate that is not finite, a repeated point,
    /// zero area, or two edges that cross or overlap.
    pub fn new(points: &[[f64; 2]]) -> Result<Outline, Error> {
        let points = match points {
            [first, .., last] if points.len() >= 4 && first == last => &points[..points.len() - 1],
            _ => points,
        };
        if points.len() < 3 {
            return Err(Error::TooFewPoints {
                count: points.len(),
            });
        }
        let mut pts = Vec::with_capacity(points.len());
        for (i, p) in points.iter().enumerate() {
            for (axis, v) in [("x", p[0]), ("y", p[1])] {
                let what = || format!("outline point {i} {axis}");
                finite(v, what)?;
                if v.abs() > spade::MAX_ALLOWED_VALUE {
                    return Err(Error::CoordinateTooLarge {
                        what: what(),
                        value: v,
                    });
                }
            }
            pts.push(DVec2::new(p[0], p[1]));
        }
        check_repeated(&pts)?;
        let (min, max) = bounds(&pts);
        let extent = (max - min).max_element();
        if extent < MIN_EXTENT {
            return Err(Error::OutlineTooSmall {
                extent,
                min: MIN_EXTENT,
            });
        }
        let area = signed_area(&pts);
        let scale = (max - min).length_squared();
        let flat = area.abs() <= 1e-12 * scale || area.abs() < f64::MIN_POSITIVE;
        if flat && collinear(&pts) {
            return Err(Error::ZeroArea);
        }
        check_simple(&pts)?;
        if flat {
            return Err(Error::ZeroArea);
        }
        if area < 0.0 {
            pts.reverse();
        }
        // The area of the points as stored, not as given: an outline made again from its
        // own points (a baked pattern's) then has the same area to the last bit.
        let area = signed_area(&pts);
        let grid = EdgeGrid::new(&pts, min, max);
        Ok(Outline {
            points: pts,
            area: area.abs(),
            min,
            max,
            grid,
        })
    }

    /// The outline's points, counter-clockwise.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// The enclosed area.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The bounding box as (min, max).
    pub fn bounds(&self) -> (DVec2, DVec2) {
        (self.min, self.max)
    }

    /// Whether `p` is strictly inside (points exactly on the outline may go either way).
    pub fn contains(&self, p: DVec2) -> bool {
        if !(p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y) {
            return false;
        }
        let (cx, cy) = self.grid.grid.cell_of(p);
        match self.grid.state[cy * self.grid.grid.nx + cx] {
            OUTSIDE => false,
            INSIDE => true,
            _ => self.crossing_number(p, cy),
        }
    }

    fn crossing_number(&self, p: DVec2, row: usize) -> bool {
        let g = &self.grid;
        let n = self.points.len();
        let mut inside = false;
        for &e in &g.row_items[g.row_starts[row] as usize..g.row_starts[row + 1] as usize] {
            let a = self.points[e as usize];
            let b = self.points[(e as usize + 1) % n];
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if p.x < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Whether the segment's bounding box touches any grid cell the outline passes
    /// through; when false the segment cannot cross the outline.
    pub(crate) fn near_boundary(&self, p: DVec2, q: DVec2) -> bool {
        let g = &self.grid;
        let lo = p.min(q);
        let hi = p.max(q);
        if hi.x < self.min.x || hi.y < self.min.y || lo.x > self.max.x || lo.y > self.max.y {
            return false;
        }
        let (x0, y0) = g.grid.cell_of(lo);
        let (x1, y1) = g.grid.cell_of(hi);
        (y0..=y1).any(|y| (x0..=x1).any(|x| g.state[y * g.grid.nx + x] == BOUNDARY))
    }

    /// Every crossing of segment `p`–`q` with the outline, in no particular order.
    pub(crate) fn crossings(&self, p: DVec2, q: DVec2, out: &mut Vec<Crossing>) {
        out.clear();
        if !self.near_boundary(p, q) {
            return;
        }
        let g = &self.grid;
        let (x0, y0) = g.grid.cell_of(p.min(q));
        let (x1, y1) = g.grid.cell_of(p.max(q));
        let mut candidates: Vec<u32> = Vec::new();
        for y in y0..=y1 {
            for x in x0..=x1 {
                let c = y * g.grid.nx + x;
                candidates
                    .extend_from_slice(&g.items[g.starts[c] as usize..g.starts[c + 1] as usize]);
            }
        }
        candidates.sort_unstable();
        candidates.dedup();
        let n = self.points.len();
        let d = q - p;
        for e in candidates {
            let a = self.points[e as usize];
            let b = self.points[(e as usize + 1) % n];
            let ab = b - a;
            let denom = cross(d, ab);
            if denom == 0.0 {
                continue; // parallel: a touching overlap is not a crossing
            }
            let ap = a - p;
            let t = cross(ap, ab) / denom;
            let s = cross(ap, d) / denom;
            if (0.0..=1.0).contains(&t) && (0.0..1.0).contains(&s) {
                out.push(Crossing {
                    t,
                    edge: e,
                    s,
                    point: a + ab * s,
                });
            }
        }
    }
}

fn bounds(pts: &[DVec2]) -> (DVec2, DVec2) {
    pts.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    )
}

/// Shoelace area, positive for counter-clockwise polygons (y up).
pub(crate) fn signed_area(pts: &[DVec2]) -> f64 {
    let o = pts[0];
    let mut sum = 0.0;
    for i in 1..pts.len().saturating_sub(1) {
        sum += cross(pts[i] - o, pts[i + 1] - o);
    }
    sum * 0.5
}

fn check_repeated(pts: &[DVec2]) -> Result<(), Error> {
    let mut order: Vec<usize> = (0..pts.len()).collect();
    order.sort_by(|&a, &b| {
        pts[a]
            .x
            .total_cmp(&pts[b].x)
            .then(pts[a].y.total_cmp(&pts[b].y))
            .then(a.cmp(&b))
    });
    for w in order.windows(2) {
        if pts[w[0]] == pts[w[1]] {
            return Err(Error::RepeatedPoint {
                first: w[0].min(w[1]),
                second: w[0].max(w[1]),
            });
        }
    }
    Ok(())
}

/// Whether all points lie on one line (through the first point and the one farthest from it).
fn collinear(pts: &[DVec2]) -> bool {
    let o = pts[0];
    let far = pts
        .iter()
        .copied()
        .max_by(|a, b| a.distance_squared(o).total_cmp(&b.distance_squared(o)))
        .unwrap_or(o);
    let d = far - o;
    let tol = 1e-12 * d.length_squared();
    pts.iter().all(|&p| cross(d, p - o).abs() <= tol)
}

fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    cross(b - a, c - a)
}

fn on_segment(a: DVec2, b: DVec2, p: DVec2) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Whether closed segments `a`–`b` and `c`–`d` share a point.
fn segments_touch(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let d1 = orient(c, d, a);
    let d2 = orient(c, d, b);
    let d3 = orient(a, b, c);
    let d4 = orient(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// Rejects crossing, touching or folded-back edges with a sweep over x.
fn check_simple(pts: &[DVec2]) -> Result<(), Error> {
    let n = pts.len();
    let seg = |i: usize| (pts[i], pts[(i + 1) % n]);
    // Adjacent edges only share their common point; folding back on each other is an overlap.
    for i in 0..n {
        let (a, b) = seg(i);
        let c = pts[(i + 2) % n];
        if orient(a, b, c) == 0.0 && (b - a).dot(c - b) < 0.0 {
            return Err(Error::SelfIntersecting {
                first: i,
                second: (i + 1) % n,
            });
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    let min_x = |i: usize| pts[i].x.min(pts[(i + 1) % n].x);
    order.sort_by(|&a, &b| min_x(a).total_cmp(&min_x(b)).then(a.cmp(&b)));
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        let (a, b) = seg(i);
        let lo = a.x.min(b.x);
        active.retain(|&j| pts[j].x.max(pts[(j + 1) % n].x) >= lo);
        for &j in &active {
            let adjacent = (i + 1) % n == j || (j + 1) % n == i;
            if adjacent {
                continue;
            }
            let (c, d) = seg(j);
            if a.y.max(b.y) < c.y.min(d.y) || c.y.max(d.y) < a.y.min(b.y) {
                continue;
            }
            if segments_touch(a, b, c, d) {
                return Err(Error::SelfIntersecting {
                    first: i.min(j),
                    second: i.max(j),
                });
            }
        }
        active.push(i);
    }
    Ok(())
}

impl EdgeGrid {
    fn new(pts: &[DVec2], min: DVec2, max: DVec2) -> EdgeGrid {
        let n = pts.len();
        let size = (max - min).max(DVec2::splat(f64::MIN_POSITIVE));
        let long = ((2.0 * (n as f64).sqrt()) as usize + 16).min(256);
        let (nx, ny) = if size.x >= size.y {
            (
                long,
                ((long as f64 * size.y / size.x).ceil() as usize).clamp(1, long),
            )
        } else {
            (
                ((long as f64 * size.x / size.y).ceil() as usize).clamp(1, long),
                long,
            )
        };
        let mut grid = EdgeGrid {
            grid: Grid::fitted(min, size, nx, ny),
            starts: vec![0; nx * ny + 1],
            items: Vec::new(),
            state: vec![OUTSIDE; nx * ny],
            row_starts: vec![0; ny + 1],
            row_items: Vec::new(),
        };
        let boxes: Vec<(usize, usize, usize, usize)> = (0..n)
            .map(|i| {
                let (a, b) = (pts[i], pts[(i + 1) % n]);
                let (x0, y0) = grid.grid.cell_of(a.min(b));
                let (x1, y1) = grid.grid.cell_of(a.max(b));
                (x0, y0, x1, y1)
            })
            .collect();
        for &(x0, y0, x1, y1) in &boxes {
            for y in y0..=y1 {
                grid.row_starts[y + 1] += 1;
                for x in x0..=x1 {
                    grid.starts[y * nx + x + 1] += 1;
                }
            }
        }
        for i in 0..nx * ny {
            grid.starts[i + 1] += grid.starts[i];
        }
        for i in 0..ny {
            grid.row_starts[i + 1] += grid.row_starts[i];
        }
        grid.items = vec![0; grid.starts[nx * ny] as usize];
        grid.row_items = vec![0; grid.row_starts[ny] as usize];
        let mut fill = grid.starts.clone();
        let mut row_fill = grid.row_starts.clone();
        for (e, &(x0, y0, x1, y1)) in boxes.iter().enumerate() {
            #[allow(clippy::needless_range_loop)]
            for y in y0..=y1 {
                grid.row_items[row_fill[y] as usize] = e as u32;
                row_fill[y] += 1;
                for x in x0..=x1 {
                    let c = y * nx + x;
                    grid.items[fill[c] as usize] = e as u32;
                    fill[c] += 1;
                }
            }
        }
        // Classify the cells the boundary does not touch by their centre.
        let probe = Outline {
            points: pts.to_vec(),
            area: 0.0,
            min,
            max,
            grid: grid.clone(),
        };
        for y in 0..ny {
            for x in 0..nx {
                let c = y * nx + x;
                grid.state[c] = if grid.starts[c] != grid.starts[c + 1] {
                    BOUNDARY
                } else {
                    let centre = min + DVec2::new(x as f64 + 0.5, y as f64 + 0.5) * grid.grid.cell;
                    if probe.crossing_number(centre, y) {
                        INSIDE
                    } else {
                        OUTSIDE
                    }
                };
            }
        }
        grid
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<[f64; 2]> {
        vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]
    }

    #[test]
    fn accepts_and_orients() {
        let mut cw = square();
        cw.reverse();
        let o = Outline::new(&cw).unwrap();
        assert_eq!(o.area(), 100.0);
        assert!(signed_area(o.points()) > 0.0);
        assert!(o.contains(DVec2::new(5.0, 5.0)));
        assert!(!o.contains(DVec2::new(10.5, 5.0)));
    }

    #[test]
    fn concave_containment_matches_brute_force() {
        let u = [
            [0.0, 0.0],
            [30.0, 0.0],
            [30.0, 30.0],
            [20.0, 30.0],
            [20.0, 10.0],
            [10.0, 10.0],
            [10.0, 30.0],
            [0.0, 30.0],
        ];
        let o = Outline::new(&u).unwrap();
        assert_eq!(o.area(), 700.0);
        for i in 0..61 {
            for j in 0..61 {
                let p = DVec2::new(i as f64 * 0.5 + 0.013, j as f64 * 0.5 + 0.017);
                let expect = p.x > 0.0
                    && p.x < 30.0
                    && p.y > 0.0
                    && p.y < 30.0
                    && !(p.x > 10.0 && p.x < 20.0 && p.y > 10.0);
                assert_eq!(o.contains(p), expect, "{p}");
            }
        }
    }

    #[test]
    fn rejects_bad_outlines() {
        assert_eq!(
            Outline::new(&[[0.0, 0.0], [1.0, 0.0]]).unwrap_err(),
            Error::TooFewPoints { count: 2 }
        );
        assert_eq!(
            Outline::new(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).unwrap_err(),
            Error::ZeroArea
        );
        let bow = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]; // zero net area too
        assert!(matches!(
            Outline::new(&bow).unwrap_err(),
            Error::SelfIntersecting { .. }
        ));
        let rep = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0]];
        assert!(matches!(
            Outline::new(&rep).unwrap_err(),
            Error::RepeatedPoint {
                first: 1,
                second: 3
            }
        ));
        let nan = [[0.0, 0.0], [f64::NAN, 0.0], [1.0, 1.0]];
        assert!(Outline::new(&nan)
            .unwrap_err()
            .to_string()
            .contains("outline point 1 x"));
    }

    #[test]
    fn crossings_of_a_segment() {
        let o = Outline::new(&square()).unwrap();
        let mut out = Vec::new();
        o.crossings(DVec2::new(-5.0, 5.0), DVec2::new(15.0, 5.0), &mut out);
        out.sort_by(|a, b| a.t.total_cmp(&b.t));
        assert_eq!(out.len(), 2);
        assert_eq!(out[0].point, DVec2::new(0.0, 5.0));
        assert_eq!(out[1].point, DVec2::new(10.0, 5.0));
        o.crossings(DVec2::new(2.0, 2.0), DVec2::new(3.0, 3.0), &mut out);
        assert!(out.is_empty());
    }
}
