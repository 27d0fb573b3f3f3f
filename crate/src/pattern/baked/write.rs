//! Writing a pattern's stored parts in the baked format (see `mod.rs`).

use glam::DVec2;

use super::{sampler_code, MAGIC, VERSION};
use crate::pattern::Pattern;

impl Pattern {
    /// The pattern as bytes in the baked format (documented in `docs/baked-format.md`):
    /// [`Pattern::from_bytes`] turns them back into a pattern that behaves exactly as this
    /// one does.
    pub fn to_bytes(&self) -> Vec<u8> {
        let nodes = &self.points[..self.node_count as usize];
        let rings = || self.outline.rings();
        let len = 32
            + 4 * rings().len()
            + 16 * self.outline.corners().len()
            + 4
            + 16 * self.sites.len()
            + 4
            + 16 * nodes.len()
            + 4
            + 8 * self.cells.len()
            + 4 * self.poly.len()
            + 4
            + 16 * self.edges.len();
        let mut out = Vec::with_capacity(len);
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&self.cell_size.to_le_bytes());
        out.extend_from_slice(&self.seed.to_le_bytes());
        out.extend_from_slice(&sampler_code(self.sampler).to_le_bytes());
        // Every count is below 2³² (the pattern numbers everything with u32).
        put_u32s(&mut out, [rings().len() as u32]);
        put_u32s(&mut out, rings().map(|r| r.len() as u32));
        put_points(&mut out, self.outline.corners().iter().copied());
        put_u32s(&mut out, [self.sites.len() as u32]);
        put_points(&mut out, self.sites.iter().copied());
        put_u32s(&mut out, [self.node_count]);
        put_points(&mut out, nodes.iter().copied());
        put_u32s(&mut out, [self.cells.len() as u32]);
        put_u32s(&mut out, self.cells.iter().map(|c| c.site));
        put_u32s(&mut out, self.poly_starts.windows(2).map(|w| w[1] - w[0]));
        put_u32s(&mut out, self.poly.iter().copied());
        put_u32s(&mut out, [self.edges.len() as u32]);
        put_u32s(
            &mut out,
            self.edges
                .iter()
                .flat_map(|e| [e.nodes[0], e.nodes[1], e.cells[0], e.cells[1]]),
        );
        debug_assert_eq!(out.len(), len);
        out
    }
}

fn put_u32s(out: &mut Vec<u8>, values: impl IntoIterator<Item = u32>) {
    for v in values {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

fn put_points(out: &mut Vec<u8>, points: impl IntoIterator<Item = DVec2>) {
    for p in points {
        out.extend_from_slice(&p.x.to_le_bytes());
        out.extend_from_slice(&p.y.to_le_bytes());
    }
}
