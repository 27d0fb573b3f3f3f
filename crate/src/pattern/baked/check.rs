//! The checks of a loaded pattern that need all of it: no polygon repeats a point; every
//! edge runs along both its cells' polygons; every cell has positive area and together
//! they cover the outline's. In time linear in the pattern's size, whatever the bytes.

use super::load::Layout;
use super::read::bad;
use crate::error::{Error, Num};
use crate::nonmax::NonMax;
use crate::pattern::Pattern;

/// Checks `pattern`, loaded from bytes laid out as `layout` says.
pub(super) fn check(pattern: &Pattern, layout: &Layout) -> Result<(), Error> {
    sides(pattern, layout)?;
    areas(pattern, layout)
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

/// No polygon repeats a point, and each edge runs along its left cell's polygon from its
/// first node to its second, and along its right cell's the other way.
fn sides(pattern: &Pattern, layout: &Layout) -> Result<(), Error> {
    let (poly, starts) = pattern.polygons();
    // Per point: the cell whose polygon was last seen to hold it, and its place there.
    let mut seen: Vec<(Option<NonMax>, u32)> = vec![(None, 0); pattern.points().len()];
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
        for &e in pattern.cell_edges(c as u32) {
            let edge = &pattern.edges()[e as usize];
            let [a, b] = if edge.cells[0] == c as u32 {
                edge.nodes
            } else {
                [edge.nodes[1], edge.nodes[0]]
            };
            let (holder, k) = seen[a as usize];
            let next = if k as usize + 1 == ring.len() {
                0
            } else {
                k as usize + 1
            };
            let along = holder == cell && ring[next] == b;
            if !along {
                return Err(bad(
                    layout.edges + 16 * e as usize,
                    format!(
                        "edge {e} is not a side of cell {c}'s polygon (from node {a} to node {b})"
                    ),
                ));
            }
        }
    }
    Ok(())
}
