//! The outline of a body as rings: its cells' sides that border no other cell of the body,
//! chained into closed loops.
//!
//! Sides shared by two cells of the body cancel. The rest are half-edges with the body on
//! their left; every point has as many leaving as arriving, so a walk along them always
//! closes. Where the boundary passes a point twice (a pinch: two cells touching only at a
//! corner, a hole touching the rim) a walk may visit it twice; the walk is then cut there
//! into loops that each visit every point once, so every ring is a simple polygon (rings
//! may touch each other at such a point). Outer rings run counter-clockwise, holes
//! clockwise, so the signed areas add up to the body's.

use glam::DVec2;

use super::polygons::Polygons;
use super::stamps::StampMap;
use super::turn::{clean, Keep, Points};
use super::Body;
use crate::sort::{f64_key, sort_by_key};

/// In `next`: no further half-edge leaves the point.
const LAST: u32 = u32::MAX;

/// Working memory of the ring tracing, kept between bodies.
#[derive(Clone, Debug, Default)]
pub(super) struct RingScratch {
    /// The sides of the current cell that another cell of the body shares.
    inner: Vec<[u32; 2]>,
    /// The boundary half-edges (from, to), and per half-edge the next one leaving the same
    /// point, and whether it has been walked.
    half: Vec<[u32; 2]>,
    next: Vec<u32>,
    used: Vec<bool>,
    /// Per point: the first half-edge leaving it that may be unwalked.
    heads: StampMap,
    walk: Vec<u32>,
    stack: Vec<u32>,
    /// Per point: its position on `stack` (valid if `stack` holds it there).
    on_stack: StampMap,
    cleaned: Vec<u32>,
    /// The rings found: signed area, start and length in `store`.
    rings: Vec<(f64, u32, u32)>,
    store: Vec<u32>,
}

/// Writes the rings of `body` into `out`: outer rings first, larger first, then holes,
/// larger first.
pub(super) fn outline_rings(s: &mut RingScratch, body: &Body, out: &mut Polygons) {
    let points = body.points;
    s.rings.clear();
    s.store.clear();
    if let [c] = *body.cells {
        s.add_ring(points, body.pattern.polygon(c));
    } else {
        s.boundary(body);
        s.trace(points);
    }
    // Outer rings (positive areas) first, each kind largest first, then by start.
    sort_by_key(&mut s.rings, |r| {
        u128::from(r.0 < 0.0) << 96 | u128::from(!f64_key(r.0.abs())) << 32 | u128::from(r.1)
    });
    out.clear();
    for &(_, start, len) in &s.rings {
        let ring = &s.store[start as usize..(start + len) as usize];
        out.push(points.at, ring, DVec2::ZERO);
    }
}

impl RingScratch {
    /// Collects the half-edges of the body's boundary and links those leaving each point.
    fn boundary(&mut self, body: &Body) {
        let pattern = body.pattern;
        self.half.clear();
        for &c in body.cells {
            self.inner.clear();
            for &e in pattern.cell_edges(c) {
                let edge = &pattern.edges()[e as usize];
                let [n0, n1] = edge.nodes;
                // The cell on an edge's left runs it n0 → n1, the one on its right n1 → n0.
                let (other, side) = if edge.cells[0] == c {
                    (edge.cells[1], [n0, n1])
                } else {
                    (edge.cells[0], [n1, n0])
                };
                if body.members.contains(other) {
                    self.inner.push(side);
                }
            }
            let poly = pattern.polygon(c);
            if self.inner.len() == poly.len() {
                continue; // inside the body: every side shared
            }
            for k in 0..poly.len() {
                let side = [poly[k], poly[(k + 1) % poly.len()]];
                if !self.inner.contains(&side) {
                    self.half.push(side);
                }
            }
        }
        self.link(pattern.points().len());
    }

    /// Links the half-edges leaving each point (of `point_count`).
    fn link(&mut self, point_count: usize) {
        self.heads.reset(point_count);
        self.next.clear();
        for (h, &[from, _]) in self.half.iter().enumerate() {
            self.next.push(self.heads.get(from).unwrap_or(LAST));
            self.heads.insert(from, h as u32);
        }
        self.used.clear();
        self.used.resize(self.half.len(), false);
    }

    /// An unwalked half-edge leaving `point`, marked walked.
    fn take(&mut self, point: u32) -> Option<u32> {
        loop {
            let h = self.heads.get(point).filter(|&h| h != LAST)?;
            self.heads.insert(point, self.next[h as usize]);
            if !self.used[h as usize] {
                self.used[h as usize] = true;
                return Some(h);
            }
        }
    }

    /// Walks the half-edges into closed walks and cuts each into simple rings.
    fn trace(&mut self, points: Points) {
        self.on_stack.reset(points.at.len());
        for h0 in 0..self.half.len() {
            if self.used[h0] {
                continue;
            }
            self.used[h0] = true;
            let [start, mut at] = self.half[h0];
            self.walk.clear();
            self.walk.push(start);
            let mut closed = true;
            while at != start {
                self.walk.push(at);
                match self.take(at) {
                    Some(h) => at = self.half[h as usize][1],
                    None => {
                        // Cannot happen for cells that partition the object; a broken
                        // walk is dropped rather than closed wrongly.
                        closed = false;
                        break;
                    }
                }
            }
            if closed {
                self.split_walk(points);
            }
        }
    }

    /// Cuts the closed walk in `self.walk` into loops that visit each point once.
    fn split_walk(&mut self, points: Points) {
        self.stack.clear();
        for k in 0..self.walk.len() {
            let v = self.walk[k];
            match self.on_stack.get(v) {
                Some(at) if self.stack.get(at as usize) == Some(&v) => {
                    let ring = std::mem::take(&mut self.stack);
                    self.add_ring(points, &ring[at as usize..]);
                    self.stack = ring;
                    self.stack.truncate(at as usize + 1);
                }
                _ => {
                    self.on_stack.insert(v, self.stack.len() as u32);
                    self.stack.push(v);
                }
            }
        }
        let ring = std::mem::take(&mut self.stack);
        self.add_ring(points, &ring);
        self.stack = ring;
    }

    /// Stores a ring without its flat vertices (none if nothing with area is left).
    fn add_ring(&mut self, points: Points, ring: &[u32]) {
        clean(points, ring, Keep::Corners, &mut self.cleaned);
        if self.cleaned.len() < 3 {
            return;
        }
        let area = signed_area(points.at, &self.cleaned);
        self.rings
            .push((area, self.store.len() as u32, self.cleaned.len() as u32));
        self.store.extend_from_slice(&self.cleaned);
    }
}

/// The signed area of a polygon of point indices (positive counter-clockwise).
fn signed_area(points: &[DVec2], poly: &[u32]) -> f64 {
    let o = points[poly[0] as usize];
    let mut twice = 0.0;
    for k in 1..poly.len() - 1 {
        let p = points[poly[k] as usize] - o;
        let q = points[poly[k + 1] as usize] - o;
        twice += p.x * q.y - p.y * q.x;
    }
    twice * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Traces the given half-edges over the points of a 4 × 4 grid (point `k` at
    /// `(k % 4, k / 4)`) and returns the rings as point lists, in output order.
    fn rings_of(half: &[[u32; 2]]) -> Vec<(f64, Vec<u32>)> {
        let points: Vec<DVec2> = (0..16)
            .map(|k| DVec2::new((k % 4) as f64, (k / 4) as f64))
            .collect();
        let mut s = RingScratch {
            half: half.to_vec(),
            ..RingScratch::default()
        };
        s.link(points.len());
        s.trace(Points {
            at: &points,
            tolerance: super::super::turn::Tolerance::new(1e-9),
        });
        sort_by_key(&mut s.rings, |r| u128::from(!f64_key(r.0)));
        s.rings
            .iter()
            .map(|&(area, start, len)| {
                (
                    area,
                    s.store[start as usize..(start + len) as usize].to_vec(),
                )
            })
            .collect()
    }

    /// The half-edges of unit squares (by lower-left point), counter-clockwise, with the
    /// sides two of them share cancelled.
    fn squares(corners: &[u32]) -> Vec<[u32; 2]> {
        let mut half: Vec<[u32; 2]> = Vec::new();
        for &k in corners {
            for side in [[k, k + 1], [k + 1, k + 5], [k + 5, k + 4], [k + 4, k]] {
                if let Some(i) = half.iter().position(|h| *h == [side[1], side[0]]) {
                    half.remove(i);
                } else {
                    half.push(side);
                }
            }
        }
        half
    }

    #[test]
    fn two_squares_touching_at_a_corner_give_two_simple_rings() {
        // Squares at (0,0) and (1,1) meet only at point 5.
        let rings = rings_of(&squares(&[0, 5]));
        assert_eq!(rings.len(), 2, "{rings:?}");
        for (area, ring) in &rings {
            assert_eq!(*area, 1.0);
            assert_eq!(ring.len(), 4);
        }
    }

    #[test]
    fn a_hole_touching_the_rim_at_a_point_is_its_own_ring() {
        // A 3 × 3 block of squares without the centre one and without the one at the
        // bottom-right, so the hole (square 5) touches the outside at point 6.
        let rings = rings_of(&squares(&[0, 1, 4, 8, 9, 10, 6]));
        let areas: Vec<f64> = rings.iter().map(|r| r.0).collect();
        assert_eq!(areas, [8.0, -1.0], "{rings:?}");
        for (_, ring) in &rings {
            let mut sorted = ring.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(sorted.len(), ring.len(), "a point twice in {ring:?}");
        }
    }

    #[test]
    fn a_ring_of_squares_has_an_outer_ring_and_a_hole() {
        let rings = rings_of(&squares(&[0, 1, 2, 4, 6, 8, 9, 10]));
        let areas: Vec<f64> = rings.iter().map(|r| r.0).collect();
        assert_eq!(areas, [9.0, -1.0]);
        // Flat points along the sides are dropped: both rings are squares.
        assert!(rings.iter().all(|r| r.1.len() == 4), "{rings:?}");
    }
}
