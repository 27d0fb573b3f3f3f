//! Rings from the linked crossings, each with its signed area and the ring immediately
//! around it; specks dropped.
//!
//! Rings are numbered in the order of their first crossing on a horizontal edge (sample
//! row by sample row, left to right). What lies around a ring is found from the crossing
//! just left of that first one on the same sample row: a horizontal line through a row
//! of samples meets the contours only at such crossings, so the nearest one to the left
//! belongs either to the ring around (when of the other kind: an outer ring around a
//! hole, a hole around an island) or to a sibling with the same ring around it (when of
//! the same kind) — and that ring has a smaller number, so it is already known.

use std::ops::Range;

use glam::DVec2;

use super::march::Crossings;

/// A traced ring that is not a speck.
pub(super) struct Ring {
    /// Its number among all the image's rings, specks included.
    pub id: u32,
    /// Its points in [`Traced::points`], solid on the left (y up).
    pub points: Range<usize>,
    /// Its signed area: positive for an island's outer ring (counter-clockwise),
    /// negative for a hole.
    pub area: f64,
    /// The number of the ring immediately around it, if any.
    pub parent: Option<u32>,
}

/// The image's rings, specks dropped.
pub(super) struct Traced {
    /// The points of the rings, one ring after another.
    pub points: Vec<DVec2>,
    /// The rings, by number.
    pub rings: Vec<Ring>,
}

/// Marks a crossing whose ring is known (its `next` then holds the ring's number).
const SEEN: u32 = 1 << 31;

/// What placing a ring needs to know of every ring before it, specks included.
#[derive(Clone, Copy)]
struct Nesting {
    /// The number of the ring immediately around it, if any.
    parent: Option<u32>,
    hole: bool,
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Follows the links into rings. A ring enclosing less than `min_area` pixels² is a speck:
/// its points are dropped, though its nesting is kept to place the rings after it. Every
/// ring inside a speck is smaller than it, so a speck's contents go too.
pub(super) fn rings(crossings: Crossings, min_area: f64) -> Traced {
    let Crossings {
        points: at,
        mut next,
        h_starts,
    } = crossings;
    let horizontal = h_starts[h_starts.len() - 1] as usize;
    let mut nesting: Vec<Nesting> = Vec::new();
    let mut traced = Traced {
        points: Vec::new(),
        rings: Vec::new(),
    };
    let mut row = 0;
    for first in 0..horizontal {
        if next[first] & SEEN != 0 {
            continue;
        }
        while h_starts[row + 1] as usize <= first {
            row += 1;
        }
        let id = nesting.len() as u32;
        let start = traced.points.len();
        let origin = at[first];
        let mut twice_area = 0.0;
        let mut i = first;
        loop {
            let n = next[i] as usize;
            debug_assert!(n < at.len(), "every crossing has a successor");
            traced.points.push(at[i]);
            twice_area += cross(at[i] - origin, at[n] - origin);
            next[i] = SEEN | id;
            i = n;
            if i == first {
                break;
            }
        }
        let hole = twice_area < 0.0;
        let parent = if first > h_starts[row] as usize {
            // The nearest crossing to the left is on a ring around this one, or on a
            // sibling (same orientation), whose parent is this one's too.
            let left = next[first - 1] & !SEEN;
            let record = nesting[left as usize];
            if record.hole == hole {
                record.parent
            } else {
                Some(left)
            }
        } else {
            None
        };
        debug_assert!(!hole || parent.is_some(), "a hole lies inside a ring");
        nesting.push(Nesting { parent, hole });
        let area = 0.5 * twice_area;
        if area.abs() < min_area {
            traced.points.truncate(start);
        } else {
            traced.rings.push(Ring {
                id,
                points: start..traced.points.len(),
                area,
                parent,
            });
        }
    }
    traced
}

#[cfg(test)]
mod tests {
    use super::super::bitmap::Solid;
    use super::super::march::march;
    use super::*;

    /// An image from rows of text: `#` opaque, `.` clear.
    fn traced(rows: &[&str], min_area: f64) -> Traced {
        let (w, h) = (rows[0].len(), rows.len());
        let rgba: Vec<u8> = rows
            .iter()
            .flat_map(|r| r.bytes())
            .flat_map(|c| [0, 0, 0, if c == b'#' { 255 } else { 0 }])
            .collect();
        let solid = Solid::new(&rgba, w, h, 128);
        rings(march(&solid, &rgba, w, h, 128).unwrap(), min_area)
    }

    #[test]
    fn nesting_and_kinds() {
        let t = traced(
            &[
                "#######...##",
                "#.....#...##",
                "#.###.#.....",
                "#.###.#..#..",
                "#.....#.....",
                "#######.....",
            ],
            0.0,
        );
        // Frame (0), the block top right (1), the frame's hole (2), the island in it (3),
        // the dot (4).
        let summary: Vec<(u32, bool, Option<u32>)> = t
            .rings
            .iter()
            .map(|r| (r.id, r.area < 0.0, r.parent))
            .collect();
        assert_eq!(
            summary,
            [
                (0, false, None),
                (1, false, None),
                (2, true, Some(0)),
                (3, false, Some(2)),
                (4, false, None)
            ]
        );
        // Opaque blocks meet the level halfway between centres: pixel edges, with the
        // corners cut by ⅛ pixel².
        let areas: Vec<f64> = t.rings.iter().map(|r| r.area).collect();
        // The hole encloses its 20 pixels (the island in it included) less its corners.
        assert_eq!(
            areas,
            [42.0 - 0.5, 4.0 - 0.5, -(20.0 - 0.5), 6.0 - 0.5, 0.5]
        );
    }

    #[test]
    fn specks_go_with_their_contents() {
        let rows = [
            "........", ".#####..", ".#...#..", ".#.#.#..", ".#...#..", ".#####.#",
        ];
        let all = traced(&rows, 0.0);
        assert_eq!(all.rings.len(), 4);
        // Under 4 px²: the dot in the hole and the dot at the bottom right.
        let t = traced(&rows, 4.0);
        let ids: Vec<u32> = t.rings.iter().map(|r| r.id).collect();
        assert_eq!(ids, [0, 1]);
        assert_eq!(t.points.len(), t.rings[1].points.end);
        // A larger rule drops the hole, then the dot inside it could only be smaller.
        let t = traced(&rows, 10.0);
        let ids: Vec<u32> = t.rings.iter().map(|r| r.id).collect();
        assert_eq!(ids, [0]);
    }
}
