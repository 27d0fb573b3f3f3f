//! Geometry written here independently of the library: triangle integrals, closed forms,
//! polygon clipping, segment crossings.

use glam::DVec2;
use kiretsu::Pattern;

pub fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

pub fn points(polygon: &[[f64; 2]]) -> Vec<DVec2> {
    polygon.iter().map(|&p| DVec2::from(p)).collect()
}

pub fn signed_area(poly: &[DVec2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| cross(poly[i], poly[(i + 1) % n]))
        .sum::<f64>()
        / 2.0
}

pub fn cell_polygon(p: &Pattern, c: u32) -> Vec<DVec2> {
    p.polygon(c)
        .iter()
        .map(|&k| p.points()[k as usize])
        .collect()
}

/// Area, centroid and polar moment about the centroid, from triangles: each polygon is
/// fanned from its first point, each (signed) triangle contributes its area at its
/// centroid and `A (l₁² + l₂² + l₃²) / 36` about it (parallel axes to the total centroid).
pub fn triangle_mass(polygons: &[Vec<DVec2>]) -> (f64, DVec2, f64) {
    let mut triangles = Vec::new();
    for poly in polygons {
        for k in 1..poly.len() - 1 {
            let (a, b, c) = (poly[0], poly[k], poly[k + 1]);
            let area = cross(b - a, c - a) / 2.0;
            let own = area
                * (a.distance_squared(b) + b.distance_squared(c) + c.distance_squared(a))
                / 36.0;
            triangles.push((area, (a + b + c) / 3.0, own));
        }
    }
    let area: f64 = triangles.iter().map(|t| t.0).sum();
    let centroid = triangles.iter().map(|t| t.1 * t.0).sum::<DVec2>() / area;
    let inertia = triangles
        .iter()
        .map(|&(a, g, own)| own + a * g.distance_squared(centroid))
        .sum();
    (area, centroid, inertia)
}

/// Sutherland–Hodgman: `subject` clipped by the convex counter-clockwise `window`.
pub fn clip(subject: &[DVec2], window: &[DVec2]) -> Vec<DVec2> {
    let mut out = subject.to_vec();
    for i in 0..window.len() {
        let (a, b) = (window[i], window[(i + 1) % window.len()]);
        let inside = |p: DVec2| cross(b - a, p - a) >= 0.0;
        let input = std::mem::take(&mut out);
        for j in 0..input.len() {
            let (p, q) = (input[j], input[(j + 1) % input.len()]);
            if inside(p) {
                out.push(p);
            }
            if inside(p) != inside(q) {
                let (dp, dq) = (cross(b - a, p - a), cross(b - a, q - a));
                out.push(p + (q - p) * (dp / (dp - dq)));
            }
        }
        if out.is_empty() {
            break;
        }
    }
    out
}

pub fn bounds(poly: &[DVec2]) -> (DVec2, DVec2) {
    poly.iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        })
}

/// The largest area in which two of the convex polygons overlap.
pub fn worst_overlap(polys: &[Vec<DVec2>]) -> f64 {
    let boxes: Vec<_> = polys.iter().map(|p| bounds(p)).collect();
    let mut order: Vec<usize> = (0..polys.len()).collect();
    order.sort_by(|&a, &b| boxes[a].0.x.total_cmp(&boxes[b].0.x));
    let mut worst: f64 = 0.0;
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if boxes[j].0.x > boxes[i].1.x {
                break;
            }
            if boxes[j].0.y > boxes[i].1.y || boxes[i].0.y > boxes[j].1.y {
                continue;
            }
            let common = clip(&polys[i], &polys[j]);
            if common.len() >= 3 {
                worst = worst.max(signed_area(&common).abs());
            }
        }
    }
    worst
}

/// Whether segments `ab` and `cd` have a point in common.
pub fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let side = |p: DVec2, q: DVec2, r: DVec2| cross(q - p, r - p);
    let on = |p: DVec2, q: DVec2, r: DVec2| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    let (d1, d2) = (side(c, d, a), side(c, d, b));
    let (d3, d4) = (side(a, b, c), side(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// A ring is simple: no point twice, and no two sides meet except neighbours at their
/// shared end.
pub fn assert_simple(ring: &[DVec2], what: &str) {
    let n = ring.len();
    assert!(n >= 3, "{what}: {n} points");
    for i in 0..n {
        for j in i + 1..n {
            assert_ne!(ring[i], ring[j], "{what}: point {i} repeats as {j}");
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if !adjacent {
                let (a, b) = (ring[i], ring[(i + 1) % n]);
                let (c, d) = (ring[j], ring[(j + 1) % n]);
                assert!(!segments_meet(a, b, c, d), "{what}: sides {i} and {j} meet");
            }
        }
    }
}

pub fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    p.distance(a + ab * t)
}

/// Area, centroid and polar moment of a union of disjoint axis-aligned rectangles
/// `[x0, y0, x1, y1]`, in closed form.
pub fn rectangles_mass(rects: &[[f64; 4]]) -> (f64, DVec2, f64) {
    let area: f64 = rects.iter().map(|r| (r[2] - r[0]) * (r[3] - r[1])).sum();
    let centre = |r: &[f64; 4]| DVec2::new(r[0] + r[2], r[1] + r[3]) / 2.0;
    let centroid = rects
        .iter()
        .map(|r| centre(r) * (r[2] - r[0]) * (r[3] - r[1]))
        .sum::<DVec2>()
        / area;
    let inertia = rects
        .iter()
        .map(|r| {
            let (w, h) = (r[2] - r[0], r[3] - r[1]);
            w * h * (w * w + h * h) / 12.0 + w * h * centre(r).distance_squared(centroid)
        })
        .sum();
    (area, centroid, inertia)
}
