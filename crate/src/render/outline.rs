//! The object's outline cut into each cell's pieces, so the pieces move with their cells.

use crate::Fracture;

/// The pieces of the outline of the pattern with this identity, kept while it is drawn.
#[derive(Debug, Default)]
pub(super) struct OutlinePieces {
    pattern: Option<u64>,
    pieces: Vec<[u32; 3]>,
}

impl OutlinePieces {
    /// The pieces of the fracture's outline (see `outline_segments`).
    pub(super) fn of(&mut self, fracture: &Fracture) -> &[[u32; 3]] {
        let id = fracture.pattern().id();
        if self.pattern != Some(id) {
            (self.pattern, self.pieces) = (Some(id), outline_segments(fracture));
        }
        &self.pieces
    }
}

/// The pieces of the object's outline as `[cell, from, to]` (indices into the pattern's
/// points), each cell's runs along the outline in its polygon's order.
#[inline(never)]
fn outline_segments(fracture: &Fracture) -> Vec<[u32; 3]> {
    let pattern = fracture.pattern();
    let nodes = pattern.node_count() as u32;
    let mut out = Vec::new();
    for c in 0..pattern.cells().len() as u32 {
        let polygon = pattern.polygon(c);
        let n = polygon.len();
        // Segment i runs from polygon[i] to polygon[i + 1]: on the outline unless it is an
        // edge of the graph. Only a segment between two surface nodes needs a look-up.
        let on_outline = |i: usize| {
            let (a, b) = (polygon[i], polygon[(i + 1) % n]);
            if a >= nodes || b >= nodes {
                return true;
            }
            if !(pattern.is_surface(a) && pattern.is_surface(b)) {
                return false;
            }
            !pattern.cell_edges(c).iter().any(|&e| {
                let [u, v] = pattern.edges()[e as usize].nodes;
                (u == a && v == b) || (u == b && v == a)
            })
        };
        if n < 2 || !polygon.iter().any(|&p| p >= nodes || pattern.is_surface(p)) {
            continue; // an inner cell
        }
        // Start just after a segment that is not on the outline, so no run is split.
        let start = (0..n).find(|&i| !on_outline(i)).map_or(0, |i| (i + 1) % n);
        for k in 0..n {
            let i = (start + k) % n;
            if on_outline(i) {
                out.push([c, polygon[i], polygon[(i + 1) % n]]);
            }
        }
    }
    out
}
