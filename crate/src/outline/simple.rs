//! Whether the outline's rings are simple and apart: no two edges, of one ring or of two,
//! cross, overlap or touch, except neighbours of one ring at their common point.

use glam::DVec2;

use super::edge_grid::Edges;
use crate::sort::{f64_key, sort_by_key};

pub(super) fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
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

/// The first pair of edges that cross, touch or fold back on each other (an edge and the
/// next in its ring when folding back, otherwise the smaller index first), found by a sweep over x; `None` when every ring is simple and the rings are apart.
pub(super) fn first_touch(edges: Edges<'_>) -> Option<(usize, usize)> {
    let n = edges.points.len();
    let end = |i: usize| edges.ends[i] as usize;
    // Neighbours only share their common point; folding back on each other is an overlap.
    for i in 0..n {
        let (a, b) = edges.get(i);
        let c = edges.points[end(end(i))];
        if orient(a, b, c) == 0.0 && (b - a).dot(c - b) < 0.0 {
            return Some((i, end(i)));
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    let min_x = |i: usize| edges.points[i].x.min(edges.points[end(i)].x);
    sort_by_key(&mut order, |&a| u128::from(f64_key(min_x(a)))); // ties by index
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        let (a, b) = edges.get(i);
        let lo = a.x.min(b.x);
        active.retain(|&j| edges.points[j].x.max(edges.points[end(j)].x) >= lo);
        for &j in &active {
            if end(i) == j || end(j) == i {
                continue; // neighbours in their ring
            }
            let (c, d) = edges.get(j);
            if a.y.max(b.y) < c.y.min(d.y) || c.y.max(d.y) < a.y.min(b.y) {
                continue;
            }
            if segments_touch(a, b, c, d) {
                return Some((i.min(j), i.max(j)));
            }
        }
        active.push(i);
    }
    None
}
