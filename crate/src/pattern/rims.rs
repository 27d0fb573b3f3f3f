//! The surface nodes along each ring of the outline, in order, and the cell the ring runs
//! along between one and the next: how the surface is laid out, for the rules that follow
//! the surface (each ring a boundary of its own, cracks running on along it).

use super::Pattern;

/// The surface nodes along each ring, in the ring's order (the object on the left), ring
/// after ring.
#[derive(Clone, Debug, Default)]
pub(crate) struct Rims {
    /// Where each ring's nodes start in `nodes`, then `nodes.len()`.
    pub starts: Vec<u32>,
    pub nodes: Vec<u32>,
    /// Per node: the cell whose side the ring is from it to the next node of its rim.
    pub cells: Vec<u32>,
}

impl Rims {
    pub(super) fn heap_bytes(&self) -> usize {
        (self.starts.capacity() + self.nodes.capacity() + self.cells.capacity()) * 4
    }
}

impl Pattern {
    /// The surface nodes on ring `r` of the outline (0 the outer ring, then the holes),
    /// in the ring's order, the object on their left (none on a ring no graph edge
    /// reaches: the outer ring of an object of one cell).
    pub(crate) fn rim(&self, r: usize) -> &[u32] {
        let s = &self.rims.starts;
        &self.rims.nodes[s[r] as usize..s[r + 1] as usize]
    }

    /// Per node of [`rim`](Self::rim)`(r)`: the cell the ring runs along from that node
    /// to the next one of the rim (from the last, round to the first).
    pub(crate) fn rim_cells(&self, r: usize) -> &[u32] {
        let s = &self.rims.starts;
        &self.rims.cells[s[r] as usize..s[r + 1] as usize]
    }
}
