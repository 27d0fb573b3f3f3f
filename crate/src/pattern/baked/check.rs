//! What a loaded pattern needs all of itself for, in time linear in its size whatever the
//! bytes: no polygon repeats a point, and every edge runs along both its cells' polygons;
//! the polygons' other sides are the outline's pieces, which must run round each ring
//! once, through its corners in order — walked, they are the rims and mark the surface
//! nodes; every cell has positive area and together they cover the outline's.

use super::load::Layout;
use super::read::bad;
use crate::error::{Error, Num};
use crate::nonmax::NonMax;
use crate::pattern::rims::Rims;
use crate::pattern::Pattern;

/// Checks `pattern`, loaded from bytes laid out as `layout` says, and gives it its rims
/// and surface flags.
pub(super) fn check(pattern: &mut Pattern, layout: &Layout) -> Result<(), Error> {
    let pieces = sides(pattern, layout)?;
    (pattern.rims, pattern.surface) = rims(pattern, &pieces, layout)?;
    areas(pattern, layout)
}

/// The outline's pieces: per point, the next point of the piece that starts there (if
/// one does), and the cell the piece is a side of.
struct Pieces {
    next: Vec<Option<NonMax>>,
    cell: Vec<u32>,
    count: usize,
}

/// No polygon repeats a point, and each edge runs along its left cell's polygon from its
/// first node to its second, and along its right cell's the other way, each side one
/// edge's at most. The sides no edge runs along are the outline's pieces.
fn sides(pattern: &Pattern, layout: &Layout) -> Result<Pieces, Error> {
    let (poly, starts) = pattern.polygons();
    let points = pattern.points().len();
    // Per point: the cell whose polygon was last seen to hold it, and its place there.
    let mut seen: Vec<(Option<NonMax>, u32)> = vec![(None, 0); points];
    // Per place in the polygon at hand: whether an edge runs along the side from it.
    let mut edge_side: Vec<bool> = Vec::new();
    let mut pieces = Pieces {
        next: vec![None; points],
        cell: vec![0; points],
        count: 0,
    };
    for (c, span) in starts.windows(2).enumerate() {
        let start = span[0] as usize;
        let ring = &poly[start..span[1] as usize];
        // Cell ids are below the cell count, itself a u32.
        let cell = NonMax::new(c as u32);
        for (k, &p) in ring.iter().enumerate() {
            if seen[p as usize].0 == cell {
                return Err(bad(
                    layout.poly + 4 * (start + k),
                    format!("cell {c}'s polygon passes point {p} twice"),
                ));
            }
            seen[p as usize] = (cell, k as u32);
        }
        edge_side.clear();
        edge_side.resize(ring.len(), false);
        for &e in pattern.cell_edges(c as u32) {
            let edge = &pattern.edges()[e as usize];
            let [a, b] = if edge.cells[0] == c as u32 {
                edge.nodes
            } else {
                [edge.nodes[1], edge.nodes[0]]
            };
            let (holder, k) = seen[a as usize];
            let k = k as usize;
            let next = if k + 1 == ring.len() { 0 } else { k + 1 };
            let at = layout.edges + 16 * e as usize;
            if !(holder == cell && ring[next] == b) {
                return Err(bad(
                    at,
                    format!(
                        "edge {e} is not a side of cell {c}'s polygon (from node {a} to node {b})"
                    ),
                ));
            }
            if edge_side[k] {
                return Err(bad(
                    at,
                    format!(
                        "edge {e} runs along a side of cell {c}'s polygon another edge runs along"
                    ),
                ));
            }
            edge_side[k] = true;
        }
        for (k, _) in edge_side.iter().enumerate().filter(|(_, &edge)| !edge) {
            let (a, b) = (ring[k], ring[if k + 1 == ring.len() { 0 } else { k + 1 }]);
            if pieces.next[a as usize].is_some() {
                return Err(bad(
                    layout.poly + 4 * (start + k),
                    format!(
                        "the side of cell {c}'s polygon from point {a} is no edge, and another \
                         cell's side from that point is no edge either (one piece of the \
                         outline starts at a point)"
                    ),
                ));
            }
            pieces.next[a as usize] = NonMax::new(b);
            pieces.cell[a as usize] = c as u32;
            pieces.count += 1;
        }
    }
    Ok(pieces)
}

/// The outline's pieces walked round each ring from its first corner: through every
/// corner of the ring in order and back, each piece once. The nodes passed are the rim
/// and the surface nodes.
fn rims(pattern: &Pattern, pieces: &Pieces, layout: &Layout) -> Result<(Rims, Vec<bool>), Error> {
    let outline = pattern.outline();
    let nodes = pattern.node_count() as u32;
    let mut surface = vec![false; nodes as usize];
    let mut rims = Rims {
        starts: vec![0],
        ..Rims::default()
    };
    let mut walked = 0;
    let lost = |what: String| bad(layout.poly, format!("the outline's pieces {what}"));
    for r in 0..outline.ring_count() {
        let first = outline.ring_corners(r).start;
        let (start, mut corner) = (nodes + first, first);
        let mut at = start;
        loop {
            let Some(next) = pieces.next[at as usize].map(NonMax::get) else {
                return Err(lost(format!(
                    "break off at point {at}: no cell has a side from it that is no edge"
                )));
            };
            walked += 1;
            if walked > pieces.count {
                return Err(lost(format!("run round ring {r} more than once")));
            }
            if at < nodes {
                if surface[at as usize] {
                    return Err(lost(format!("pass node {at} twice")));
                }
                surface[at as usize] = true;
                rims.nodes.push(at);
                rims.cells.push(pieces.cell[at as usize]);
            } else if at - nodes != corner {
                return Err(lost(format!(
                    "reach corner {} of the outline where corner {corner} comes next",
                    at - nodes
                )));
            } else {
                corner = outline.edge_end(corner);
            }
            at = next;
            if at == start {
                if corner != first {
                    return Err(lost(format!(
                        "close ring {r} before passing all its corners"
                    )));
                }
                break;
            }
        }
        rims.starts.push(rims.nodes.len() as u32);
    }
    if walked != pieces.count {
        return Err(lost(format!(
            "make {} sides no ring passes (sides that are neither an edge nor the outline)",
            pieces.count - walked
        )));
    }
    Ok((rims, surface))
}

/// Every cell has positive area, and the areas sum to the outline's (as
/// [`Pattern::check_invariants`] requires).
fn areas(pattern: &Pattern, layout: &Layout) -> Result<(), Error> {
    let (_, starts) = pattern.polygons();
    for (c, cell) in pattern.cells().iter().enumerate() {
        if cell.area <= 0.0 {
            return Err(bad(
                layout.poly + 4 * starts[c] as usize,
                format!(
                    "cell {c}'s polygon has area {} (a cell's runs counter-clockwise)",
                    Num(cell.area)
                ),
            ));
        }
    }
    let total: f64 = pattern.cells().iter().map(|c| c.area).sum();
    let whole = pattern.outline().area();
    if (total - whole).abs() > 1e-9 * whole {
        return Err(bad(
            layout.poly,
            format!(
                "the cells' areas sum to {}, the outline's area is {}",
                Num(total),
                Num(whole)
            ),
        ));
    }
    Ok(())
}
