//! Polygons given as indices into a point list: containment, area and centroid.

use glam::DVec2;

/// Even-odd containment of `p` in a polygon given by point indices.
pub(crate) fn polygon_contains(points: &[DVec2], poly: &[u32], p: DVec2) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let a = points[poly[i] as usize];
        let b = points[poly[(i + 1) % n] as usize];
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Area and centroid of a polygon given by point indices, relative to its first point.
pub(crate) fn area_centroid(points: &[DVec2], poly: &[u32]) -> (f64, DVec2) {
    let o = points[poly[0] as usize];
    let mut a2 = 0.0;
    let mut c = DVec2::ZERO;
    for i in 1..poly.len().saturating_sub(1) {
        let p = points[poly[i] as usize] - o;
        let q = points[poly[i + 1] as usize] - o;
        let cr = p.x * q.y - p.y * q.x;
        a2 += cr;
        c += (p + q) * cr;
    }
    if a2 == 0.0 {
        return (0.0, o);
    }
    (a2 * 0.5, o + c / (3.0 * a2))
}
