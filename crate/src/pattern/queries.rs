//! Questions about a pattern's plane: the cell at a point, the nearest node, the other end
//! of an edge.

use glam::DVec2;

use super::{polygon_contains, Pattern};

impl Pattern {
    /// The other end of edge `e` seen from node `n`.
    pub fn other(&self, e: u32, n: u32) -> u32 {
        let [a, b] = self.edges[e as usize].nodes;
        if a == n {
            b
        } else {
            a
        }
    }

    /// The cell containing `p`, if `p` is inside the object.
    pub fn cell_at(&self, p: DVec2) -> Option<u32> {
        if !p.is_finite() || !self.outline.contains(p) {
            return None;
        }
        let site = self.site_grid.nearest(&self.sites, p)?;
        let range = self.site_cell_starts[site as usize]..self.site_cell_starts[site as usize + 1];
        let mut fallback = None;
        for c in range {
            if polygon_contains(&self.points, self.polygon(c), p) {
                return Some(c);
            }
            fallback.get_or_insert(c);
        }
        // On a shared border rounding may miss every piece; the site's cell is right.
        fallback
    }

    /// The node nearest to `p` among those `accept` takes.
    pub fn nearest_node(&self, p: DVec2, accept: impl Fn(u32) -> bool) -> Option<u32> {
        self.node_grid.nearest(&self.points, p, accept)
    }
}
