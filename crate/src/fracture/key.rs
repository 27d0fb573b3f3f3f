//! Distances and times as integer keys, for the heaps and sorts.

/// A distance or time (never negative) as a heap key: the bits of a non-negative `f64`
/// order like the number, so keys compare as plain integers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Key(u64);

impl Key {
    pub(super) fn new(x: f64) -> Key {
        debug_assert!(x >= 0.0, "a heap key is never negative: {x}");
        Key((x + 0.0).to_bits()) // + 0.0 turns −0 into +0
    }
    pub(super) fn get(self) -> f64 {
        f64::from_bits(self.0)
    }
}

/// A key with a node's or an edge's id, ordered by the key and then the id — as the pair
/// `(Key, u32)` orders — packed in one integer, so the heaps and sorts compare it at once.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Keyed(u128);

impl Keyed {
    pub(super) fn new(key: Key, id: u32) -> Keyed {
        Keyed(u128::from(key.0) << 32 | u128::from(id))
    }
    pub(super) fn key(self) -> Key {
        Key((self.0 >> 32) as u64)
    }
    pub(super) fn id(self) -> u32 {
        self.0 as u32
    }
}
