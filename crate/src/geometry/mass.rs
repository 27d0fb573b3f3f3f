//! Mass properties of a body at unit density: area, centroid, and the polar second moment
//! of area about the centroid (Ixx + Iyy), what a 2D physics engine calls angular inertia.

use glam::DVec2;

use super::shapes::CellShapes;
use crate::Pattern;

/// A body's area, centroid and polar second moment of area (unit density).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// The area (the mass at unit density).
    pub area: f64,
    /// The centroid (the centre of mass).
    pub centroid: DVec2,
    /// The polar second moment of area about the centroid, `∫ |p − centroid|² dA`: the
    /// moment of inertia about an axis through the centroid, at unit density. Scale it
    /// by the density, as the area is.
    pub inertia: f64,
}

/// The mass properties of `cells` (valid, distinct, not empty). Area and centroid are
/// summed from the pattern's cells in the order given, as `Fracture` sums a body's:
/// cells in increasing order give them bit for bit as `Fracture::bodies` reports them.
pub(super) fn mass_properties(
    shapes: &mut CellShapes,
    pattern: &Pattern,
    cells: &[u32],
) -> MassProperties {
    let info = pattern.cells();
    let (area, centroid) = area_centroid(pattern, cells);
    // Each cell about its own centroid, moved to the body's (parallel axes): every term
    // is small and positive, so nothing cancels.
    let mut inertia = 0.0;
    for &c in cells {
        let cell = &info[c as usize];
        let d = cell.centroid - centroid;
        inertia += shapes.moment(pattern, c) + cell.area * (d.x * d.x + d.y * d.y);
    }
    MassProperties {
        area,
        centroid,
        inertia,
    }
}

/// The area and centroid of `cells`, summed as `Fracture` sums a body's.
pub(super) fn area_centroid(pattern: &Pattern, cells: &[u32]) -> (f64, DVec2) {
    let info = pattern.cells();
    let mut area = 0.0;
    let mut moment = DVec2::ZERO;
    for &c in cells {
        let cell = &info[c as usize];
        area += cell.area;
        moment += cell.centroid * cell.area;
    }
    let centroid = if area > 0.0 {
        moment / area
    } else {
        DVec2::ZERO
    };
    (area, centroid)
}

/// `∫ |p − o|² dA` over the counter-clockwise polygon `poly`: the sum over its sides of
/// the triangle (o, p, q) terms `(p × q)(p·p + p·q + q·q) / 12`, relative to `o`.
pub(super) fn polar_moment(points: &[DVec2], poly: &[u32], o: DVec2) -> f64 {
    let n = poly.len();
    let mut sum = 0.0;
    let mut p = points[poly[n - 1] as usize] - o;
    for &k in poly {
        let q = points[k as usize] - o;
        let cross = p.x * q.y - p.y * q.x;
        sum += cross * (p.x * p.x + p.y * p.y + p.x * q.x + p.y * q.y + q.x * q.x + q.y * q.y);
        p = q;
    }
    sum / 12.0
}
