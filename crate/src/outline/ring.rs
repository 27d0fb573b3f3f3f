//! One ring of an outline read and checked on its own: enough points, finite and in
//! range, none repeated, not all on one line.

use glam::DVec2;

use crate::error::{finite, Error};
use crate::sort::{f64_key, sort_by_key};

/// The ring `points` as given, without a closing repeat of its first point (many formats
/// write polygons closed), checked on its own. `ring` is its number in the outline (0 for
/// the outer ring), for naming coordinates in errors.
///
/// Errors: fewer than 3 points, a coordinate that is not finite or beyond what the
/// triangulation takes, a repeated point.
pub(super) fn read(points: &[[f64; 2]], ring: usize) -> Result<Vec<DVec2>, Error> {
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
            let what = || match ring {
                0 => format!("outline point {i} {axis}"),
                _ => format!("hole {ring} point {i} {axis}"),
            };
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
    Ok(pts)
}

pub(super) fn bounds(pts: &[DVec2]) -> (DVec2, DVec2) {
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
        sum += super::simple::cross(pts[i] - o, pts[i + 1] - o);
    }
    sum * 0.5
}

/// Whether a ring's signed `area` is too small to tell from rounding: then it is refused
/// as enclosing no area (once it is known not to cross itself, if not all on one line).
pub(super) fn is_flat(pts: &[DVec2], area: f64) -> bool {
    let (min, max) = bounds(pts);
    let scale = (max - min).length_squared();
    area.abs() <= 1e-12 * scale || area.abs() < f64::MIN_POSITIVE
}

fn check_repeated(pts: &[DVec2]) -> Result<(), Error> {
    let mut order: Vec<usize> = (0..pts.len()).collect();
    // By x, then y, then index (the sort is stable).
    sort_by_key(&mut order, |&a| {
        u128::from(f64_key(pts[a].x)) << 64 | u128::from(f64_key(pts[a].y))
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
pub(super) fn collinear(pts: &[DVec2]) -> bool {
    let o = pts[0];
    let far = pts
        .iter()
        .copied()
        .max_by(|a, b| a.distance_squared(o).total_cmp(&b.distance_squared(o)))
        .unwrap_or(o);
    let d = far - o;
    let tol = 1e-12 * d.length_squared();
    pts.iter()
        .all(|&p| super::simple::cross(d, p - o).abs() <= tol)
}
