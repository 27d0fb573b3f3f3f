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
