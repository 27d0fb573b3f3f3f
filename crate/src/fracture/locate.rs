//! Where a point lands: the cell at a point, also on the object's surface or just outside
//! it (SPEC §2), and the cell of a given body nearest a point.
//!
//! Physics contacts and clicks on an edge pixel fall on the outline or a little outside
//! it, so a point within [`SURFACE_TOLERANCE`] cell sizes outside the outer ring lands at
//! the nearest point of that ring, in the cell there. A hole's rim is a surface too, but a
//! point inside a hole is a miss (SPEC §2): one there lands only on a rim it lies on, up
//! to rounding. The rings are searched segment by segment.

use glam::DVec2;

use crate::pattern::Pattern;

use super::strike::unit;
use super::Fracture;

/// How far outside the object a point still lands on its surface, in cell sizes: a
/// point on the outline, or at most half a cell size outside its outer ring, hits the
/// cell at the nearest surface point. Points farther out, or inside a hole (off its rim),
/// are outside.
pub const SURFACE_TOLERANCE: f64 = 0.5;

/// Where a point landed: the cell, and the point in it (the point itself when it lies
/// inside the object, else the nearest point of the surface).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Landing {
    pub(super) cell: u32,
    pub(super) point: DVec2,
}

/// The nearest point of the rings' segments to a point.
#[derive(Clone, Copy, Debug)]
struct Nearest {
    /// Which ring it is on.
    ring: usize,
    point: DVec2,
    distance2: f64,
    /// The segment's direction there (the sum of both at a corner), so a point exactly on
    /// the surface knows which way is across it.
    along: DVec2,
}

/// The nearest point to `p` of segment `a`–`b`.
pub(super) fn closest_on_segment(p: DVec2, a: DVec2, b: DVec2) -> DVec2 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if t == 1.0 {
        b // exactly, not a + (b − a)
    } else {
        a + ab * t
    }
}

/// The nearest point to `p` on any ring (each closed: its last point joins its first).
fn nearest_on_rings<'a>(rings: impl IntoIterator<Item = &'a [DVec2]>, p: DVec2) -> Option<Nearest> {
    let mut best: Option<Nearest> = None;
    for (r, ring) in rings.into_iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            let q = closest_on_segment(p, a, b);
            let distance2 = (p - q).length_squared();
            if best.is_some_and(|best| best.distance2 <= distance2) {
                continue;
            }
            // At a corner the way across is between the two sides' normals: the sides'
            // directions summed as unit vectors, so a long side does not outweigh a short
            // one (the probe across would then miss a narrow wedge).
            let side = |from: DVec2, to: DVec2| (to - from).normalize_or_zero();
            let along = if q == a {
                side(ring[(i + n - 1) % n], a) + side(a, b)
            } else if q == b {
                side(a, b) + side(b, ring[(i + 2) % n])
            } else {
                b - a
            };
            best = Some(Nearest {
                ring: r,
                point: q,
                distance2,
                along,
            });
        }
    }
    best
}

/// The nearest point to `p` on any of the rings (each closed), `None` for no ring.
pub(crate) fn nearest_point_on_rings<'a>(
    rings: impl IntoIterator<Item = &'a [DVec2]>,
    p: DVec2,
) -> Option<DVec2> {
    nearest_on_rings(rings, p).map(|n| n.point)
}

/// How near two points count as one where only rounding parts them: a billionth of a
/// cell size, or a few ulps of coordinates of `magnitude`.
pub(super) fn rounding(pattern: &Pattern, magnitude: f64) -> f64 {
    (1e-9 * pattern.cell_size()).max(8.0 * f64::EPSILON * magnitude)
}

/// The cell just inside the surface at `q`, probing along `inward` at growing depths
/// (the first depth that leaves the point's coordinates where they are is usually
/// enough; the later ones catch coordinates so large that a small step rounds away).
fn cell_inside(pattern: &Pattern, q: DVec2, inward: DVec2) -> Option<u32> {
    let r = pattern.cell_size();
    [1e-9, 1e-6, 1e-3, 0.1, 0.25]
        .into_iter()
        .find_map(|depth| pattern.cell_at(q + inward * (depth * r)))
}

/// Where `p` lands on `pattern`: in the cell containing it, else at the nearest point of
/// the outline's rings — if that is on the outer ring within [`SURFACE_TOLERANCE`] cell
/// sizes, or on a hole's rim with only rounding between them. (Outside the object, the
/// nearest ring says where `p` is: the way from a hole to the outer ring crosses the
/// hole's rim, and the way from outside to a hole crosses the outer ring.)
pub(super) fn landing(pattern: &Pattern, p: DVec2) -> Option<Landing> {
    if let Some(cell) = pattern.cell_at(p) {
        return Some(Landing { cell, point: p });
    }
    let near = nearest_on_rings(pattern.outline().rings(), p)?;
    let tolerance = if near.ring == 0 {
        SURFACE_TOLERANCE * pattern.cell_size()
    } else {
        rounding(pattern, p.abs().max_element()) // in a hole: a miss unless on its rim
    };
    // Finite points are never NaN apart (∞ at worst, which is too far).
    if near.distance2 > tolerance * tolerance {
        return None;
    }
    let q = near.point;
    let cell = match unit(q - p) {
        // From outside, the way in is on through the nearest point.
        Some(inward) => cell_inside(pattern, q, inward),
        // On the surface: across it, one side or the other.
        None => unit(near.along).and_then(|d| {
            let across = d.perp();
            cell_inside(pattern, q, across).or_else(|| cell_inside(pattern, q, -across))
        }),
    }?;
    Some(Landing { cell, point: q })
}

impl Fracture {
    /// The cell a strike at `point` would hit now: the cell containing it, or, for a point
    /// on the outline (a hole's rim included) or at most [`SURFACE_TOLERANCE`] cell sizes
    /// outside its outer ring, the cell at the nearest surface point. `None` farther out,
    /// inside a hole, or for a non-finite point.
    ///
    /// Unlike [`Pattern::cell_at`], which takes only points strictly inside, this is the
    /// rule strikes and point anchors follow.
    pub fn cell_at(&self, point: [f64; 2]) -> Option<u32> {
        let p = DVec2::from(point);
        p.is_finite()
            .then(|| landing(&self.pattern, p))
            .flatten()
            .map(|l| l.cell)
    }

    /// The body a strike at `point` would hit now ([`cell_at`](Self::cell_at)'s cell's
    /// body), `None` where that has no cell.
    pub fn body_at(&self, point: [f64; 2]) -> Option<u32> {
        self.cell_at(point).map(|c| self.cell_body(c))
    }

    /// Where `p` lands on the body made of `cells` (in increasing order): the cell of
    /// theirs containing it, or the nearest point of their polygons if it is within
    /// [`SURFACE_TOLERANCE`] cell sizes (a contact on a piece's rim, which may border
    /// another body).
    pub(super) fn landing_on_cells(&self, cells: &[u32], p: DVec2) -> Option<Landing> {
        if let Some(cell) = self.pattern.cell_at(p) {
            if cells.binary_search(&cell).is_ok() {
                return Some(Landing { cell, point: p });
            }
        }
        let tolerance = SURFACE_TOLERANCE * self.pattern.cell_size();
        let points = self.pattern.points();
        let mut best: Option<(f64, Landing)> = None;
        for &cell in cells {
            let polygon = self.pattern.polygon(cell);
            let n = polygon.len();
            for i in 0..n {
                let a = points[polygon[i] as usize];
                let b = points[polygon[(i + 1) % n] as usize];
                let q = closest_on_segment(p, a, b);
                let d2 = (p - q).length_squared();
                if d2 <= tolerance * tolerance && best.is_none_or(|(best, _)| d2 < best) {
                    best = Some((d2, Landing { cell, point: q }));
                }
            }
        }
        best.map(|(_, landing)| landing)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fracture::Options;

    fn wall() -> Fracture {
        let rect = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
        let options = Options {
            cell_size: 12.0,
            seed: 7,
            ..Options::default()
        };
        Fracture::new(&rect, &options).unwrap()
    }

    /// Checks that `point` lands at `surface`, in the cell whose polygon comes nearest it.
    fn lands_at(f: &Fracture, point: [f64; 2], surface: [f64; 2]) {
        let p = f.pattern();
        let l = landing(p, DVec2::from(point)).unwrap_or_else(|| panic!("{point:?} missed"));
        assert_eq!(l.point, DVec2::from(surface), "{point:?}");
        let distance = |c: u32| {
            let poly = p.polygon(c);
            (0..poly.len())
                .map(|i| {
                    let a = p.points()[poly[i] as usize];
                    let b = p.points()[poly[(i + 1) % poly.len()] as usize];
                    closest_on_segment(l.point, a, b).distance(l.point)
                })
                .fold(f64::INFINITY, f64::min)
        };
        assert!(distance(l.cell) < 1e-9, "{point:?}: cell {}", l.cell);
        assert_eq!(f.cell_at(point), Some(l.cell));
    }

    #[test]
    fn points_on_and_just_outside_the_outline_land_on_it() {
        let f = wall();
        for (point, surface) in [
            ([200.0, 200.0], [200.0, 200.0]),
            ([400.0, 100.0], [400.0, 100.0]),
            ([0.0, 0.0], [0.0, 0.0]),
            ([400.0, 200.0], [400.0, 200.0]),
            ([200.0, 205.9], [200.0, 200.0]),
            ([-3.0, 50.0], [0.0, 50.0]),
            ([404.0, -4.0], [400.0, 0.0]),
        ] {
            lands_at(&f, point, surface);
        }
        for point in [
            [200.0, 206.1],
            [-6.5, 50.0],
            [405.0, -5.0],
            [200.0, f64::NAN],
        ] {
            assert_eq!(f.cell_at(point), None, "{point:?}");
        }
    }

    #[test]
    fn a_holes_rim_is_a_surface_but_inside_a_hole_is_a_miss() {
        let rings = [
            vec![[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]],
            vec![[150.0, 50.0], [250.0, 50.0], [250.0, 150.0], [150.0, 150.0]],
        ];
        let options = Options {
            cell_size: 12.0,
            seed: 7,
            ..Options::default()
        };
        let f = Fracture::new(&rings[..], &options).unwrap();
        for (point, surface) in [
            ([200.0, 50.0], [200.0, 50.0]),
            ([150.0, 100.0], [150.0, 100.0]),
            ([250.0, 150.0], [250.0, 150.0]),
            ([-3.0, 100.0], [0.0, 100.0]),
        ] {
            lands_at(&f, point, surface);
        }
        // A little inside the hole, well within half a cell of its rim: a miss.
        for point in [[200.0, 51.0], [200.0, 100.0], [249.0, 149.0]] {
            assert_eq!(f.cell_at(point), None, "{point:?}");
        }
    }

    #[test]
    fn inside_the_object_the_cell_is_the_patterns() {
        let f = wall();
        for c in [0, 17, 300] {
            let centroid = f.pattern().cells()[c as usize].centroid;
            assert_eq!(f.cell_at(centroid.into()), Some(c));
            assert_eq!(f.body_at(centroid.into()), Some(0));
        }
    }

    #[test]
    fn a_corner_between_a_long_side_and_a_short_one_is_on_the_surface() {
        // A piece whose corner at (207.76, 200) joins a long side to one a fiftieth as
        // long: probing across the long side alone misses the wedge between them.
        let ring = [
            [216.6833160477888, 193.5434508598558],
            [217.30670086632665, 193.66746274740254],
            [221.1651911930462, 200.0],
            [207.76226432038044, 200.0],
            [207.78276959238926, 199.7309858289349],
        ];
        let options = Options {
            cell_size: 2.56,
            seed: 3,
            ..Options::default()
        };
        let f = Fracture::new(&ring, &options).unwrap();
        for corner in ring {
            assert!(f.cell_at(corner).is_some(), "{corner:?}");
        }
    }
}
