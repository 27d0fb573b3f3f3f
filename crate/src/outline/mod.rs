//! The object's outline: validated rings — the outer one and its holes — with the
//! spatial index that point and segment queries against them need.

mod edge_grid;
mod ring;
mod simple;

use glam::DVec2;

use crate::error::Error;

use edge_grid::{EdgeGrid, Edges, Place};
pub(crate) use ring::signed_area;

/// The object's outline: an outer ring and any number of holes, each a simple polygon
/// (concave allowed), the holes strictly inside the outer ring and apart from it and from
/// each other. The outer ring is stored counter-clockwise and the holes clockwise, so the
/// object lies on the left of every edge. A uniform grid over the edges makes "is this
/// point inside?" and "where does this segment cross the outline?" cost O(1) away from
/// the boundary.
#[derive(Clone, Debug)]
pub struct Outline {
    /// Every ring's points, one ring after another, the outer ring first.
    points: Vec<DVec2>,
    /// Per point: the next point of its ring, where the edge from it ends.
    ends: Vec<u32>,
    /// Where each ring starts in `points`, then `points.len()`.
    ring_starts: Vec<u32>,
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
    /// The outline edge crossed (from corner `edge` to [`Outline::edge_end`]`(edge)`).
    pub edge: u32,
    /// Parameter along the outline edge, in `[0, 1)`.
    pub s: f64,
    /// The crossing point, computed on the outline edge.
    pub point: DVec2,
}

/// The smallest outline (the larger side of its bounding box) taken: far enough above
/// the triangulation's smallest coordinate ([`spade::MIN_ALLOWED_VALUE`], ≈ 1.8e-43) that
/// no site falls below it, and cell areas stay normal numbers.
pub const MIN_EXTENT: f64 = 1e-30;

/// A ring's error as the outline reports it: the outer ring's as it is, a hole's wrapped
/// with its number (unless the error names the hole already).
fn in_ring(ring: usize, error: Error) -> Error {
    match error {
        Error::NotFinite { .. } | Error::CoordinateTooLarge { .. } => error,
        _ if ring == 0 => error,
        _ => Error::BadHole {
            hole: ring,
            error: Box::new(error),
        },
    }
}

impl Outline {
    /// Validates `points` as a simple polygon and indexes it: an outline without holes.
    /// Either orientation is accepted; the outline is stored counter-clockwise (y up) —
    /// that is, with positive signed area.
    ///
    /// A "closed" list, whose last point repeats the first (as many formats write
    /// polygons), is taken as the polygon without the repeat.
    ///
    /// Errors: fewer than 3 points, a coordinate that is not finite, a repeated point,
    /// zero area, or two edges that cross or overlap.
    pub fn new(points: &[[f64; 2]]) -> Result<Outline, Error> {
        Outline::from_rings(&[points])
    }

    /// Validates `rings` as an outline with holes and indexes it: the outer ring first,
    /// then the holes, each ring as [`Outline::new`] takes one (either orientation, closed
    /// or not). [`outline_from_alpha`](crate::outline_from_alpha) returns rings in this
    /// form.
    ///
    /// Errors: no ring; the errors of [`Outline::new`] for the outer ring, and for a hole
    /// the same wrapped in [`Error::BadHole`]; two rings that cross or touch
    /// ([`Error::RingsTouch`]); a hole not inside the outer ring ([`Error::HoleOutside`])
    /// or inside another hole ([`Error::HoleInHole`]).
    pub fn from_rings<R: AsRef<[[f64; 2]]>>(rings: &[R]) -> Result<Outline, Error> {
        let mut points = Vec::new();
        let mut ring_starts = vec![0u32];
        let mut areas = Vec::with_capacity(rings.len());
        if rings.is_empty() {
            return Err(Error::TooFewPoints { count: 0 });
        }
        for (r, ring) in rings.iter().enumerate() {
            let pts = ring::read(ring.as_ref(), r).map_err(|e| in_ring(r, e))?;
            if r == 0 {
                let (min, max) = ring::bounds(&pts);
                let extent = (max - min).max_element();
                if extent < MIN_EXTENT {
                    return Err(Error::OutlineTooSmall {
                        extent,
                        min: MIN_EXTENT,
                    });
                }
            }
            let area = signed_area(&pts);
            if ring::is_flat(&pts, area) && ring::collinear(&pts) {
                return Err(in_ring(r, Error::ZeroArea));
            }
            areas.push(area);
            points.extend_from_slice(&pts);
            ring_starts.push(points.len() as u32);
        }
        let mut ends: Vec<u32> = (1..=points.len() as u32).collect();
        for w in ring_starts.windows(2) {
            ends[w[1] as usize - 1] = w[0];
        }
        if let Some((i, j)) = simple::first_touch(Edges {
            points: &points,
            ends: &ends,
        }) {
            let (ri, rj) = (
                ring_of(&ring_starts, i as u32),
                ring_of(&ring_starts, j as u32),
            );
            if ri != rj {
                return Err(Error::RingsTouch {
                    first: ri.min(rj),
                    second: ri.max(rj),
                });
            }
            let local = |e: usize| e - ring_starts[ri] as usize;
            let error = Error::SelfIntersecting {
                first: local(i),
                second: local(j),
            };
            return Err(in_ring(ri, error));
        }
        for (r, w) in ring_starts.windows(2).enumerate() {
            let ring = &mut points[w[0] as usize..w[1] as usize];
            if ring::is_flat(ring, areas[r]) {
                return Err(in_ring(r, Error::ZeroArea));
            }
            // The outer ring counter-clockwise, the holes clockwise.
            if (areas[r] < 0.0) == (r == 0) {
                ring.reverse();
                // The area of the points as stored, not as given: an outline made again
                // from its own rings (a baked pattern's) has the same area to the last bit.
                areas[r] = signed_area(ring);
            }
        }
        let (min, max) = ring::bounds(&points[..ring_starts[1] as usize]);
        let edges = Edges {
            points: &points,
            ends: &ends,
        };
        let grid = EdgeGrid::new(edges, min, max);
        check_nesting(&grid, edges, &ring_starts)?;
        let area = areas[0].abs() - areas[1..].iter().map(|a| a.abs()).sum::<f64>();
        Ok(Outline {
            points,
            ends,
            ring_starts,
            area,
            min,
            max,
            grid,
        })
    }

    /// The outer ring's points, counter-clockwise (every point, for an outline without
    /// holes).
    pub fn points(&self) -> &[DVec2] {
        self.ring(0)
    }

    /// How many rings the outline has: the outer one and its holes.
    pub fn ring_count(&self) -> usize {
        self.ring_starts.len() - 1
    }

    /// Ring `i`'s points: ring 0 is the outer ring (counter-clockwise), rings 1 and on the
    /// holes (clockwise), in the order they were given.
    pub fn ring(&self, i: usize) -> &[DVec2] {
        &self.points[self.ring_starts[i] as usize..self.ring_starts[i + 1] as usize]
    }

    /// Every ring, the outer one first (see [`ring`](Self::ring)).
    pub fn rings(&self) -> impl ExactSizeIterator<Item = &[DVec2]> + '_ {
        (0..self.ring_count()).map(|i| self.ring(i))
    }

    /// Every ring's points, one ring after another: the outline's corners, numbered as
    /// [`Crossing::edge`] and [`edge_end`](Self::edge_end) number them.
    pub(crate) fn corners(&self) -> &[DVec2] {
        &self.points
    }

    /// Ring `i`'s corners in [`corners`](Self::corners)' numbering.
    pub(crate) fn ring_corners(&self, i: usize) -> std::ops::Range<u32> {
        self.ring_starts[i]..self.ring_starts[i + 1]
    }

    /// The ring that corner `e` (and the edge from it) belongs to.
    pub(crate) fn ring_of(&self, e: u32) -> usize {
        ring_of(&self.ring_starts, e)
    }

    /// The corner where the outline edge from corner `e` ends (the next one of its ring).
    pub(crate) fn edge_end(&self, e: u32) -> u32 {
        self.ends[e as usize]
    }

    /// The enclosed area: the outer ring's less the holes'.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The bounding box as (min, max).
    pub fn bounds(&self) -> (DVec2, DVec2) {
        (self.min, self.max)
    }

    /// Heap bytes held (for the memory benchmark).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.points.capacity() * std::mem::size_of::<DVec2>()
            + (self.ends.capacity() + self.ring_starts.capacity()) * 4
    }

    fn edges(&self) -> Edges<'_> {
        Edges {
            points: &self.points,
            ends: &self.ends,
        }
    }

    /// Whether `p` is strictly inside the object: inside the outer ring and in no hole
    /// (points exactly on a ring may go either way).
    pub fn contains(&self, p: DVec2) -> bool {
        if !(p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y) {
            return false;
        }
        let (cx, cy) = self.grid.grid.cell_of(p);
        match self.grid.place(cx, cy) {
            Place::Outside => false,
            Place::Inside => true,
            Place::Boundary => self.grid.crossing_number(self.edges(), p),
        }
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
        (y0..=y1).any(|y| (x0..=x1).any(|x| g.place(x, y) == Place::Boundary))
    }

    /// Every crossing of segment `p`–`q` with the outline's rings, in no particular order.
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
                candidates.extend_from_slice(g.cell_edges(x, y));
            }
        }
        candidates.sort_unstable();
        candidates.dedup();
        let d = q - p;
        for e in candidates {
            let (a, b) = self.edges().get(e as usize);
            let ab = b - a;
            let denom = simple::cross(d, ab);
            if denom == 0.0 {
                continue; // parallel: a touching overlap is not a crossing
            }
            let ap = a - p;
            let t = simple::cross(ap, ab) / denom;
            let s = simple::cross(ap, d) / denom;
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

/// What an outline is built from: one ring of points (an outline without holes), or a
/// list of rings, the outer one first, then the holes (as
/// [`outline_from_alpha`](crate::outline_from_alpha) returns them).
/// [`Fracture::new`](crate::Fracture::new) takes any of these.
pub trait ToOutline {
    /// Validates the points as an outline ([`Outline::new`] for one ring,
    /// [`Outline::from_rings`] for several).
    fn to_outline(&self) -> Result<Outline, Error>;
}

impl ToOutline for [[f64; 2]] {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::new(self)
    }
}

impl<const N: usize> ToOutline for [[f64; 2]; N] {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::new(self)
    }
}

impl ToOutline for Vec<[f64; 2]> {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::new(self)
    }
}

impl ToOutline for [Vec<[f64; 2]>] {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::from_rings(self)
    }
}

impl<const N: usize> ToOutline for [Vec<[f64; 2]>; N] {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::from_rings(self)
    }
}

impl ToOutline for Vec<Vec<[f64; 2]>> {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::from_rings(self)
    }
}

impl ToOutline for [&[[f64; 2]]] {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::from_rings(self)
    }
}

impl<const N: usize> ToOutline for [&[[f64; 2]]; N] {
    fn to_outline(&self) -> Result<Outline, Error> {
        Outline::from_rings(self)
    }
}

impl ToOutline for Outline {
    fn to_outline(&self) -> Result<Outline, Error> {
        Ok(self.clone())
    }
}

/// The ring of corner `e`, given where each ring starts.
fn ring_of(ring_starts: &[u32], e: u32) -> usize {
    ring_starts.partition_point(|&s| s <= e) - 1
}

/// Refuses a hole that is not inside the outer ring or that lies inside another hole.
/// The rings are known not to touch, so one point of a hole tells where all of it lies:
/// inside a ring when a ray from it crosses that ring an odd number of times.
fn check_nesting(grid: &EdgeGrid, edges: Edges<'_>, ring_starts: &[u32]) -> Result<(), Error> {
    let rings = ring_starts.len() - 1;
    let mut odd = vec![false; rings];
    let mut seen: Vec<usize> = Vec::new();
    for hole in 1..rings {
        let p = edges.points[ring_starts[hole] as usize];
        for e in grid.ray_crossings(edges, p) {
            let r = ring_of(ring_starts, e);
            odd[r] = !odd[r];
            seen.push(r);
        }
        if !odd[0] {
            return Err(Error::HoleOutside { hole });
        }
        let around = seen
            .iter()
            .copied()
            .filter(|&r| r != 0 && r != hole && odd[r]);
        if let Some(other) = around.min() {
            return Err(Error::HoleInHole { hole, other });
        }
        for r in seen.drain(..) {
            odd[r] = false;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
