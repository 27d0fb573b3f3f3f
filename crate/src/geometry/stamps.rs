//! An index map that forgets all its entries in O(1), so one workspace serves bodies of any
//! size and touches only the memory a body uses.

/// A map from indices to `u32` values. An entry counts only while its stamp is the current
/// generation, so [`reset`](Self::reset) empties the map without writing to it.
#[derive(Clone, Debug, Default)]
pub(super) struct StampMap {
    generation: u32,
    /// Per index: its stamp, then its value.
    slots: Vec<[u32; 2]>,
}

impl StampMap {
    /// Empties the map and makes room for indices `0..len`.
    pub(super) fn reset(&mut self, len: usize) {
        if self.slots.len() < len {
            self.slots.resize(len, [0, 0]);
        }
        if self.generation == u32::MAX {
            // Stamps of four billion resets ago would otherwise read as current.
            self.slots.fill([0, 0]);
            self.generation = 0;
        }
        self.generation += 1;
    }

    /// The value at `i`, if set since the last reset.
    #[inline]
    pub(super) fn get(&self, i: u32) -> Option<u32> {
        let [stamp, value] = self.slots[i as usize];
        (stamp == self.generation).then_some(value)
    }

    /// Whether `i` is set since the last reset.
    #[inline]
    pub(super) fn contains(&self, i: u32) -> bool {
        self.slots[i as usize][0] == self.generation
    }

    /// Sets the value at `i`.
    #[inline]
    pub(super) fn insert(&mut self, i: u32, value: u32) {
        self.slots[i as usize] = [self.generation, value];
    }
}

#[cfg(test)]
mod tests {
    use super::StampMap;

    #[test]
    fn reset_forgets_and_grows() {
        let mut m = StampMap::default();
        m.reset(4);
        m.insert(2, 7);
        assert_eq!(m.get(2), Some(7));
        assert!(!m.contains(1));
        m.reset(8);
        assert_eq!(m.get(2), None);
        m.insert(7, 1);
        assert!(m.contains(7));
    }

    #[test]
    fn generation_wrap_clears_old_stamps() {
        let mut m = StampMap::default();
        m.reset(2);
        m.insert(0, 5);
        m.generation = u32::MAX;
        m.slots[1] = [1, 9]; // a stamp that generation 1 would take as its own
        m.reset(2);
        assert_eq!(m.generation, 1);
        assert_eq!(m.get(0), None);
        assert_eq!(m.get(1), None);
    }
}
