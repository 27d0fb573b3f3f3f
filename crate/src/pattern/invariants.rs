//! The pattern's invariants, checked: the cells partition the outline and every edge lies
//! between two distinct cells on both their boundaries.

use super::Pattern;

impl Pattern {
    /// Checks the pattern's invariants; returns what is wrong. For tests and fuzzing.
    pub fn check_invariants(&self) -> Result<(), String> {
        let total: f64 = self.cells.iter().map(|c| c.area).sum();
        let rel = (total - self.outline.area()).abs() / self.outline.area();
        if rel > 1e-9 {
            return Err(format!(
                "cell areas sum to {total}, the outline's area is {} (relative error {rel:e})",
                self.outline.area()
            ));
        }
        for (i, c) in self.cells.iter().enumerate() {
            if c.area <= 0.0 {
                return Err(format!("cell {i} has area {}", c.area));
            }
        }
        for (i, e) in self.edges.iter().enumerate() {
            if e.cells[0] == e.cells[1] {
                return Err(format!("edge {i} has cell {} on both sides", e.cells[0]));
            }
            if e.nodes[0] == e.nodes[1] {
                return Err(format!("edge {i} is a loop at node {}", e.nodes[0]));
            }
            for (side, &c) in e.cells.iter().enumerate() {
                // The edge runs along the polygon: forwards for the left cell, backwards
                // for the right one.
                let (a, b) = if side == 0 {
                    (e.nodes[0], e.nodes[1])
                } else {
                    (e.nodes[1], e.nodes[0])
                };
                let poly = self.polygon(c);
                let found =
                    (0..poly.len()).any(|k| poly[k] == a && poly[(k + 1) % poly.len()] == b);
                if !found {
                    return Err(format!("edge {i} is not on the boundary of cell {c}"));
                }
            }
        }
        Ok(())
    }
}
