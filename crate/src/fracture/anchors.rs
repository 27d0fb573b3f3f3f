//! Anchors to cells: a point anchors the cell a strike there would hit; a polyline every
//! cell one of its segments touches.
//!
//! A segment's cells are found by walking from the cells where it starts, ends or crosses
//! the outline to neighbours it also touches: the cells a segment touches are joined
//! through neighbours it touches (where it passes from one cell to the next it touches
//! both, and where it passes through a node it touches every cell round it), so the walk
//! costs the cells touched, not the object.

use glam::DVec2;

use crate::error::Error;
use crate::pattern::Pattern;

use super::locate::{closest_on_segment, landing};
use super::options::Anchor;

/// The anchored cells of `pattern` (a flag per cell) for `anchors` (checked already by
/// `Options::validate`, so their points are finite and enough).
pub(super) fn anchored_cells(pattern: &Pattern, anchors: &[Anchor]) -> Result<Vec<bool>, Error> {
    let cells = pattern.cells().len();
    let mut anchored = vec![false; cells];
    // The segment that last looked at each cell, so each segment looks at a cell once.
    let mut seen: Vec<Option<usize>> = vec![None; cells];
    let mut segment = 0;
    let mut queue = Vec::new();
    let mut crossings = Vec::new();
    for (i, anchor) in anchors.iter().enumerate() {
        let points = anchor.points(i)?;
        if let Anchor::Point(_) = anchor {
            let p = points[0];
            let l = landing(pattern, p).ok_or_else(|| Error::Outside {
                what: format!("anchor {i}"),
                x: p.x,
                y: p.y,
            })?;
            anchored[l.cell as usize] = true;
            continue;
        }
        let mut touched = false;
        for pair in points.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let near = touch_tolerance(pattern, a, b);
            queue.clear();
            pattern.outline().crossings(a, b, &mut crossings);
            let starts = [a, b].into_iter().chain(crossings.iter().map(|c| c.point));
            for x in starts {
                if let Some(l) = landing(pattern, x) {
                    if l.point.distance_squared(x) <= near * near
                        && seen[l.cell as usize] != Some(segment)
                    {
                        seen[l.cell as usize] = Some(segment);
                        queue.push(l.cell);
                    }
                }
            }
            while let Some(c) = queue.pop() {
                anchored[c as usize] = true;
                touched = true;
                for &e in pattern.cell_edges(c) {
                    let [x, y] = pattern.edges()[e as usize].cells;
                    let other = if x == c { y } else { x };
                    if seen[other as usize] != Some(segment) {
                        seen[other as usize] = Some(segment);
                        if rim_distance2(pattern, other, a, b) <= near * near {
                            queue.push(other);
                        }
                    }
                }
            }
            segment += 1;
        }
        if !touched {
            return Err(Error::AnchorMisses { index: i });
        }
    }
    Ok(anchored)
}

/// How near a segment must come to a cell to touch it: a billionth of a cell size, or the
/// rounding of coordinates as large as the segment's.
fn touch_tolerance(pattern: &Pattern, a: DVec2, b: DVec2) -> f64 {
    let magnitude = a.abs().max(b.abs()).max_element();
    (1e-9 * pattern.cell_size()).max(8.0 * f64::EPSILON * magnitude)
}

/// The squared distance from segment `a`–`b` to the rim of cell `c`.
fn rim_distance2(pattern: &Pattern, c: u32, a: DVec2, b: DVec2) -> f64 {
    let points = pattern.points();
    let polygon = pattern.polygon(c);
    let n = polygon.len();
    (0..n)
        .map(|i| {
            let p = points[polygon[i] as usize];
            let q = points[polygon[(i + 1) % n] as usize];
            segment_distance2(a, b, p, q)
        })
        .fold(f64::INFINITY, f64::min)
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The squared distance between segments `a`–`b` and `c`–`d`: 0 where they cross, else
/// the least distance from an end of one to the other.
fn segment_distance2(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    let (d1, d2) = (cross(d - c, a - c), cross(d - c, b - c));
    let (d3, d4) = (cross(b - a, c - a), cross(b - a, d - a));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return 0.0;
    }
    [(a, c, d), (b, c, d), (c, a, b), (d, a, b)]
        .into_iter()
        .map(|(p, s, t)| p.distance_squared(closest_on_segment(p, s, t)))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::outline::Outline;

    fn slab() -> Pattern {
        let rect = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
        Pattern::new(Outline::new(&rect).unwrap(), 12.0, 7).unwrap()
    }

    /// The cells whose polygon comes within `near` of the segment, by looking at all.
    fn brute(p: &Pattern, a: DVec2, b: DVec2, near: f64) -> Vec<u32> {
        let inside = |c: u32| p.cell_at(a) == Some(c) || p.cell_at(b) == Some(c);
        (0..p.cells().len() as u32)
            .filter(|&c| inside(c) || rim_distance2(p, c, a, b) <= near * near)
            .collect()
    }

    fn anchored(p: &Pattern, anchor: Anchor) -> Vec<u32> {
        let flags = anchored_cells(p, &[anchor]).unwrap();
        (0..flags.len() as u32)
            .filter(|&c| flags[c as usize])
            .collect()
    }

    #[test]
    fn a_segment_anchors_every_cell_it_touches() {
        let p = slab();
        for (a, b) in [
            ([0.0, 0.0], [400.0, 0.0]),       // the foot, along the outline
            ([-30.0, 0.0], [430.0, 0.0]),     // the foot, beyond both ends
            ([10.0, 10.0], [390.0, 170.0]),   // across, inside
            ([-50.0, 100.0], [100.0, 250.0]), // in through one side, out through another
            ([200.0, 100.0], [201.0, 100.5]), // within a cell or two
        ] {
            let (a, b) = (DVec2::from(a), DVec2::from(b));
            let got = anchored(&p, Anchor::Polyline(vec![a.into(), b.into()]));
            assert_eq!(got, brute(&p, a, b, touch_tolerance(&p, a, b)), "{a} – {b}");
        }
        // The foot: the cells along the bottom, and no others.
        let foot = anchored(&p, Anchor::Polyline(vec![[0.0, 0.0], [400.0, 0.0]]));
        assert!(foot.len() > 20, "{} cells", foot.len());
        for c in foot {
            let lowest = p
                .polygon(c)
                .iter()
                .map(|&k| p.points()[k as usize].y)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(lowest, 0.0, "cell {c}");
        }
    }

    #[test]
    fn a_polyline_anchors_what_its_segments_do() {
        let p = slab();
        let points = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0]];
        let got = anchored(&p, Anchor::Polyline(points.to_vec()));
        let mut want = anchored(&p, Anchor::Polyline(points[..2].to_vec()));
        want.extend(anchored(&p, Anchor::Polyline(points[1..].to_vec())));
        want.sort_unstable();
        want.dedup();
        assert_eq!(got, want);
    }

    #[test]
    fn an_anchor_that_misses_is_an_error() {
        let p = slab();
        let far = Anchor::Polyline(vec![[500.0, 0.0], [600.0, 50.0]]);
        let near = Anchor::Polyline(vec![[0.0, -1.0], [400.0, -1.0]]);
        for anchor in [far, near] {
            let e = anchored_cells(&p, &[Anchor::Point([5.0, 5.0]), anchor]).unwrap_err();
            assert_eq!(e.to_string(), "anchor 1 touches no cell of the object");
        }
    }
}
