//! Indices that are never `u32::MAX`, so that an optional one fits in a `u32`.

use std::fmt;
use std::num::NonZeroU32;

/// A `u32` below `u32::MAX`, stored inverted in a `NonZeroU32`: `Option<NonMax>` is four
/// bytes, its `None` the stored zero. For indices into lists that never get near 2³²
/// entries (nodes, cells, bodies, a strike's hits).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) struct NonMax(NonZeroU32);

impl NonMax {
    /// `value`, or `None` if it is `u32::MAX`.
    pub(crate) fn new(value: u32) -> Option<NonMax> {
        NonZeroU32::new(!value).map(NonMax)
    }

    pub(crate) fn get(self) -> u32 {
        !self.0.get()
    }
}

impl fmt::Debug for NonMax {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.get().fmt(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_but_the_largest_round_trips_in_four_bytes() {
        assert_eq!(std::mem::size_of::<Option<NonMax>>(), 4);
        for v in [0, 1, 7, 1 << 30, u32::MAX - 1] {
            assert_eq!(NonMax::new(v).map(NonMax::get), Some(v));
        }
        assert_eq!(NonMax::new(u32::MAX), None);
        assert_ne!(NonMax::new(3), NonMax::new(4));
        assert_eq!(format!("{:?}", NonMax::new(5)), "Some(5)");
    }
}
