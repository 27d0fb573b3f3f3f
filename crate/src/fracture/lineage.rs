//! Where an object sits in a chain of refinements: the seed of the object the chain began
//! with and the cell-id path down to this one. A refined object's pattern is seeded from
//! them alone, so the same history gives the same sites natively and in wasm.

use crate::rng::Rng;

/// An object's place among refinements: depth 0 for one built from an outline.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Lineage {
    /// The seed of the depth-0 object's pattern.
    root_seed: u64,
    /// Per refinement, the smallest cell id of the body refined, in its object.
    path: Vec<u32>,
}

impl Lineage {
    /// The lineage of an object built from an outline with pattern seed `seed`.
    pub(crate) fn root(seed: u64) -> Lineage {
        Lineage {
            root_seed: seed,
            path: Vec::new(),
        }
    }

    /// How many refinements lie between the depth-0 object and this one.
    pub(crate) fn depth(&self) -> u32 {
        self.path.len() as u32
    }

    /// The cell-id path from the depth-0 object.
    pub(crate) fn path(&self) -> &[u32] {
        &self.path
    }

    /// The lineage of the object refined from the body whose smallest cell is `cell`.
    pub(crate) fn child(&self, cell: u32) -> Lineage {
        let mut path = self.path.clone();
        path.push(cell);
        Lineage {
            root_seed: self.root_seed,
            path,
        }
    }

    /// The pattern seed of this lineage's object: the root seed for depth 0, else the root
    /// seed mixed with each id of the path in turn (SplitMix64's integer steps, so the
    /// same on every platform). Each step scrambles the seed so far before the id goes in,
    /// so paths that differ anywhere give unrelated seeds.
    pub(crate) fn seed(&self) -> u64 {
        self.path.iter().fold(self.root_seed, |seed, &id| {
            Rng::new(Rng::new(seed).next_u64() ^ u64::from(id)).next_u64()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_seed_follows_the_path() {
        let root = Lineage::root(7);
        assert_eq!(root.seed(), 7);
        assert_eq!(root.depth(), 0);
        let a = root.child(3);
        assert_eq!((a.depth(), a.path()), (1, &[3][..]));
        assert_eq!(a.seed(), root.child(3).seed());
        assert_ne!(a.seed(), root.child(4).seed());
        assert_ne!(a.child(4).seed(), root.child(4).child(3).seed());
        assert_ne!(a.seed(), Lineage::root(8).child(3).seed());
    }
}
