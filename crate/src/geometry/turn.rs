//! Orientation with a tolerance: which way a boundary turns at a vertex, and when a vertex
//! counts as lying on the line through its neighbours.
//!
//! A vertex is *flat* when its distance from the chord of its neighbours is at most the
//! tolerance: ten billionths of the cell size (or of the object, if smaller), plus a few
//! ulps of the largest coordinate. That is far above the rounding of the pattern's points
//! and far below anything visible, so dropping flat vertices changes areas by a relative
//! ~1e-10 at most, and what is kept turns by a margin physics engines accept.

use glam::DVec2;

use crate::Pattern;

/// How a path turns at a vertex (or where a point lies relative to a directed line).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Turn {
    /// Counter-clockwise (to the left of the line).
    Left,
    /// Within the tolerance of straight (on the line).
    Flat,
    /// Clockwise (to the right of the line).
    Right,
}

/// The distance tolerance of one pattern, squared.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Tolerance {
    squared: f64,
}

impl Tolerance {
    /// The tolerance for `pattern`'s points.
    pub(super) fn of(pattern: &Pattern) -> Tolerance {
        let (min, max) = pattern.outline().bounds();
        let scale = pattern.cell_size().min((max - min).max_element());
        let magnitude = min.abs().max(max.abs()).max_element();
        Tolerance::new(1e-10 * scale + 64.0 * f64::EPSILON * magnitude)
    }

    /// The tolerance of `distance`.
    pub(super) fn new(distance: f64) -> Tolerance {
        Tolerance {
            squared: distance * distance,
        }
    }

    /// Where `x` lies relative to the directed line `a → b`.
    #[inline]
    pub(super) fn side(self, a: DVec2, b: DVec2, x: DVec2) -> Turn {
        let ab = b - a;
        let ax = x - a;
        let cross = ab.x * ax.y - ab.y * ax.x;
        if cross * cross <= self.squared * (ab.x * ab.x + ab.y * ab.y) {
            Turn::Flat
        } else if cross > 0.0 {
            Turn::Left
        } else {
            Turn::Right
        }
    }

    /// How the path `a → b → c` turns at `b` (flat when `b` is within the tolerance of
    /// the chord `a c`).
    #[inline]
    pub(super) fn turn(self, a: DVec2, b: DVec2, c: DVec2) -> Turn {
        match self.side(a, c, b) {
            Turn::Left => Turn::Right,
            Turn::Flat => Turn::Flat,
            Turn::Right => Turn::Left,
        }
    }
}

/// A pattern's points with the tolerance they are judged by, addressed by index.
#[derive(Clone, Copy, Debug)]
pub(super) struct Points<'a> {
    pub(super) at: &'a [DVec2],
    pub(super) tolerance: Tolerance,
}

impl Points<'_> {
    /// Point `k`.
    #[inline]
    pub(super) fn get(self, k: u32) -> DVec2 {
        self.at[k as usize]
    }

    /// How the path `a → b → c` turns at `b`.
    #[inline]
    pub(super) fn turn(self, a: u32, b: u32, c: u32) -> Turn {
        self.tolerance.turn(self.get(a), self.get(b), self.get(c))
    }

    /// How the cyclic polygon `poly` turns at its vertex `k`.
    #[inline]
    pub(super) fn turn_at(self, poly: &[u32], k: usize) -> Turn {
        let n = poly.len();
        self.turn(poly[(k + n - 1) % n], poly[k], poly[(k + 1) % n])
    }
}

/// Which vertices [`clean`] keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Keep {
    /// Every vertex that is not flat: the boundary of a ring, concave corners included.
    Corners,
    /// Only counter-clockwise turns: a convex part comes out strictly convex.
    LeftTurns,
}

/// Writes the cyclic polygon `poly` into `out` (cleared first) without the vertices `keep`
/// drops, judging each against the neighbours it ends up with. Fewer than three vertices
/// left means the polygon had no area to speak of.
pub(super) fn clean(points: Points, poly: &[u32], keep: Keep, out: &mut Vec<u32>) {
    let drop = |a: u32, b: u32, c: u32| {
        let t = points.turn(a, b, c);
        match keep {
            Keep::Corners => t == Turn::Flat,
            Keep::LeftTurns => t != Turn::Left,
        }
    };
    out.clear();
    for &v in poly {
        out.push(v);
        while out.len() >= 3 {
            let n = out.len();
            if drop(out[n - 3], out[n - 2], out[n - 1]) {
                out[n - 2] = out[n - 1];
                out.pop();
            } else {
                break;
            }
        }
    }
    // Where the end meets the start.
    let mut start = 0;
    while out.len() - start >= 3 {
        let n = out.len();
        if drop(out[n - 2], out[n - 1], out[start]) {
            out.pop();
        } else if drop(out[n - 1], out[start], out[start + 1]) {
            start += 1;
        } else {
            break;
        }
    }
    out.drain(..start);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tol() -> Tolerance {
        Tolerance::new(1e-9)
    }

    #[test]
    fn turns() {
        let (a, b) = (DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0));
        assert_eq!(tol().turn(a, b, DVec2::new(2.0, 1.0)), Turn::Left);
        assert_eq!(tol().turn(a, b, DVec2::new(2.0, -1.0)), Turn::Right);
        assert_eq!(tol().turn(a, b, DVec2::new(2.0, 1e-12)), Turn::Flat);
        assert_eq!(tol().turn(a, b, DVec2::new(2.0, 1e-6)), Turn::Left);
    }

    #[test]
    fn clean_drops_flat_vertices_also_across_the_start() {
        // A square with a point in the middle of every side, starting at one of them.
        let points: Vec<DVec2> = [
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [2.0, 2.0],
            [1.0, 2.0],
            [0.0, 2.0],
            [0.0, 1.0],
            [0.0, 0.0],
        ]
        .iter()
        .map(|&[x, y]| DVec2::new(x, y))
        .collect();
        let poly: Vec<u32> = (0..8).collect();
        let mut out = Vec::new();
        let points = Points {
            at: &points,
            tolerance: tol(),
        };
        clean(points, &poly, Keep::Corners, &mut out);
        assert_eq!(out, [1, 3, 5, 7]);
    }

    #[test]
    fn left_turns_only_drops_a_concave_corner() {
        let points: Vec<DVec2> = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.5], [2.0, 2.0]]
            .iter()
            .map(|&[x, y]| DVec2::new(x, y))
            .collect();
        let mut out = Vec::new();
        let points = Points {
            at: &points,
            tolerance: tol(),
        };
        clean(points, &[0, 1, 2, 3], Keep::Corners, &mut out);
        assert_eq!(out, [0, 1, 2, 3]);
        clean(points, &[0, 1, 2, 3], Keep::LeftTurns, &mut out);
        assert_eq!(out, [0, 1, 3]);
    }
}
