//! Triangulation of one simple counter-clockwise polygon (a cell): a fan when it is
//! strictly convex, else ear clipping that takes the best-shaped ear each time and never
//! makes a degenerate triangle where a proper one exists (flat vertices are kept and
//! become triangle corners, so the triangles meet the neighbouring cells' without
//! T-junctions).

use glam::DVec2;

use super::turn::{Points, Tolerance, Turn};

/// Where a diagonal of the triangulation lies: triangle `with` has the side `x → y`,
/// triangle `against` the side `y → x` (indices among the triangles of one call).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Diagonal {
    pub(super) with: u32,
    pub(super) against: u32,
    pub(super) x: u32,
    pub(super) y: u32,
}

/// Appends the triangles of a fan from the first corner of `poly`, which must be strictly
/// convex (triangle `k` is corners 0, k + 1, k + 2).
pub(super) fn fan(poly: &[u32], triangles: &mut Vec<[u32; 3]>) {
    triangles.extend((1..poly.len().saturating_sub(1)).map(|k| [poly[0], poly[k], poly[k + 1]]));
}

/// Working memory of the ear clipper, kept between polygons.
#[derive(Clone, Debug, Default)]
pub(super) struct Triangulator {
    prev: Vec<u32>,
    next: Vec<u32>,
    turn: Vec<Turn>,
    ear: Vec<bool>,
    /// Per remaining side `v → next[v]`: the triangle already cut off across it, if any.
    owner: Vec<Option<u32>>,
}

impl Triangulator {
    /// Appends the triangles of `poly` (point indices, counter-clockwise, simple) to
    /// `triangles` as point-index triples, counter-clockwise, and the diagonals between
    /// them to `diagonals` (triangle numbers count from this call's first triangle).
    pub(super) fn triangulate(
        &mut self,
        points: Points,
        poly: &[u32],
        triangles: &mut Vec<[u32; 3]>,
        diagonals: &mut Vec<Diagonal>,
    ) {
        let n = poly.len();
        if n < 3 {
            return;
        }
        let tolerance = points.tolerance;
        let at = |i: u32| points.get(poly[i as usize]);
        self.turn.clear();
        self.turn.extend((0..n).map(|k| points.turn_at(poly, k)));
        if self.turn.iter().all(|&t| t == Turn::Left) {
            fan(poly, triangles);
            for k in 2..n - 1 {
                let t = (k - 1) as u32;
                diagonals.push(Diagonal {
                    with: t,
                    against: t - 1,
                    x: poly[0],
                    y: poly[k],
                });
            }
            return;
        }
        let first = triangles.len() as u32;
        self.prev.clear();
        self.next.clear();
        self.prev
            .extend((0..n as u32).map(|i| (i + n as u32 - 1) % n as u32));
        self.next.extend((0..n as u32).map(|i| (i + 1) % n as u32));
        self.owner.clear();
        self.owner.resize(n, None);
        self.ear.clear();
        self.ear.resize(n, false);
        for i in 0..n as u32 {
            self.ear[i as usize] = self.is_ear(tolerance, &at, i);
        }
        let mut start = 0u32;
        let mut remaining = n;
        while remaining > 3 {
            let Some(v) = self.pick(&at, start) else {
                return; // nothing but flat vertices left: no area remains
            };
            let (u, w) = (self.prev[v as usize], self.next[v as usize]);
            let t = triangles.len() as u32 - first;
            triangles.push([poly[u as usize], poly[v as usize], poly[w as usize]]);
            self.note_sides(poly, t, [u, v], diagonals);
            self.next[u as usize] = w;
            self.prev[w as usize] = u;
            self.owner[u as usize] = Some(t);
            remaining -= 1;
            if start == v {
                start = w;
            }
            for k in [u, w] {
                let (a, c) = (self.prev[k as usize], self.next[k as usize]);
                self.turn[k as usize] = tolerance.turn(at(a), at(k), at(c));
            }
            for k in [u, w] {
                self.ear[k as usize] = self.is_ear(tolerance, &at, k);
            }
        }
        let v = self.next[start as usize];
        let (u, w) = (self.prev[v as usize], self.next[v as usize]);
        if tolerance.turn(at(u), at(v), at(w)) == Turn::Left {
            let t = triangles.len() as u32 - first;
            triangles.push([poly[u as usize], poly[v as usize], poly[w as usize]]);
            self.note_sides(poly, t, [u, v, w], diagonals);
        }
    }

    /// Records the diagonals between triangle `t` and the triangles already cut off across
    /// its sides starting at the given corners (each side `k → next[k]`).
    fn note_sides(
        &self,
        poly: &[u32],
        t: u32,
        corners: impl IntoIterator<Item = u32>,
        diagonals: &mut Vec<Diagonal>,
    ) {
        for k in corners {
            if let Some(other) = self.owner[k as usize] {
                diagonals.push(Diagonal {
                    with: t,
                    against: other,
                    x: poly[k as usize],
                    y: poly[self.next[k as usize] as usize],
                });
            }
        }
    }

    /// The ear to cut next: the best-shaped one, or failing any (rounding), the sharpest
    /// convex corner; `None` when no corner of the rest turns.
    fn pick(&self, at: &impl Fn(u32) -> DVec2, start: u32) -> Option<u32> {
        let mut best: Option<(u32, f64)> = None;
        let mut fallback: Option<(u32, f64)> = None;
        let mut v = start;
        loop {
            if self.turn[v as usize] == Turn::Left {
                let (a, b, c) = (at(self.prev[v as usize]), at(v), at(self.next[v as usize]));
                let (ab, bc, ca) = (b - a, c - b, a - c);
                let cross = ab.x * bc.y - ab.y * bc.x;
                let longest = ab
                    .length_squared()
                    .max(bc.length_squared())
                    .max(ca.length_squared());
                let shape = cross / longest;
                let slot = if self.ear[v as usize] {
                    &mut best
                } else {
                    &mut fallback
                };
                if slot.is_none_or(|(_, s)| shape > s) {
                    *slot = Some((v, shape));
                }
            }
            v = self.next[v as usize];
            if v == start {
                break;
            }
        }
        best.or(fallback).map(|(v, _)| v)
    }

    /// Whether the corner at `v` can be cut off: it turns left and no other corner that
    /// does not (only those can) lies in or on its triangle.
    fn is_ear(&self, tolerance: Tolerance, at: &impl Fn(u32) -> DVec2, v: u32) -> bool {
        if self.turn[v as usize] != Turn::Left {
            return false;
        }
        let (u, w) = (self.prev[v as usize], self.next[v as usize]);
        let (a, b, c) = (at(u), at(v), at(w));
        let mut k = self.next[w as usize];
        while k != u {
            if self.turn[k as usize] != Turn::Left {
                let p = at(k);
                if tolerance.side(a, b, p) != Turn::Right
                    && tolerance.side(b, c, p) != Turn::Right
                    && tolerance.side(c, a, p) != Turn::Right
                {
                    return false;
                }
            }
            k = self.next[k as usize];
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(points: &[DVec2], t: [u32; 3]) -> f64 {
        let [a, b, c] = t.map(|k| points[k as usize]);
        ((b - a).x * (c - a).y - (b - a).y * (c - a).x) / 2.0
    }

    fn run(coords: &[[f64; 2]]) -> (Vec<DVec2>, Vec<[u32; 3]>, Vec<Diagonal>) {
        let points: Vec<DVec2> = coords.iter().map(|&[x, y]| DVec2::new(x, y)).collect();
        let poly: Vec<u32> = (0..points.len() as u32).collect();
        let (mut triangles, mut diagonals) = (Vec::new(), Vec::new());
        let view = Points {
            at: &points,
            tolerance: Tolerance::new(1e-9),
        };
        Triangulator::default().triangulate(view, &poly, &mut triangles, &mut diagonals);
        (points, triangles, diagonals)
    }

    #[test]
    fn a_comb_is_covered_by_proper_triangles() {
        // A comb: three teeth up from a base, with a flat point on the base.
        let (points, triangles, diagonals) = run(&[
            [0.0, 0.0],
            [3.0, 0.0],
            [6.0, 0.0],
            [6.0, 4.0],
            [5.0, 4.0],
            [5.0, 1.0],
            [3.5, 1.0],
            [3.5, 4.0],
            [2.5, 4.0],
            [2.5, 1.0],
            [1.0, 1.0],
            [1.0, 4.0],
            [0.0, 4.0],
        ]);
        assert_eq!(triangles.len(), 11); // n − 2: every vertex, the flat one too, is used
        let total: f64 = triangles.iter().map(|&t| area(&points, t)).sum();
        assert!((total - 15.0).abs() < 1e-12, "{total}");
        assert!(triangles.iter().all(|&t| area(&points, t) > 1e-6));
        assert_eq!(diagonals.len(), triangles.len() - 1);
        for d in &diagonals {
            let has = |t: u32, x: u32, y: u32| {
                let t = triangles[t as usize];
                (0..3).any(|k| t[k] == x && t[(k + 1) % 3] == y)
            };
            assert!(has(d.with, d.x, d.y) && has(d.against, d.y, d.x), "{d:?}");
        }
    }

    #[test]
    fn a_convex_polygon_with_flat_points_gets_no_sliver() {
        let (points, triangles, _) = run(&[
            [0.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [2.0, 2.0],
            [0.0, 2.0],
        ]);
        assert_eq!(triangles.len(), 4);
        assert!(
            triangles.iter().all(|&t| area(&points, t) > 0.1),
            "{triangles:?}"
        );
    }
}
