//! Union-find (disjoint sets) over `0..len`.

/// Disjoint sets over `0..len`, joined by [`UnionFind::union`] (the smaller of the two
/// roots stays the root), with path halving on every look-up.
#[derive(Clone, Debug)]
pub(crate) struct UnionFind {
    parent: Vec<u32>,
}

impl UnionFind {
    /// Every element in a set of its own.
    pub(crate) fn new(len: usize) -> UnionFind {
        UnionFind {
            parent: (0..len as u32).collect(),
        }
    }

    /// The root of `x`'s set.
    pub(crate) fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            self.parent[x as usize] = self.parent[p as usize];
            x = p;
        }
        x
    }

    /// Joins the sets of `a` and `b`; false if they were one set already.
    #[inline] // one call per crack, in the timeline's innermost loop
    pub(crate) fn union(&mut self, a: u32, b: u32) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        self.parent[ra.max(rb) as usize] = ra.min(rb);
        true
    }

    pub(crate) fn heap_bytes(&self) -> usize {
        self.parent.capacity() * 4
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn union_find_agrees_with_relabelling_by_hand() {
        let n = 200;
        let mut uf = UnionFind::new(n);
        // The oracle: a label per element, relabelled in full at each join.
        let mut label: Vec<usize> = (0..n).collect();
        let mut rng = Rng::new(3);
        for _ in 0..300 {
            let a = (rng.next_f64() * n as f64) as u32;
            let b = (rng.next_f64() * n as f64) as u32;
            let (la, lb) = (label[a as usize], label[b as usize]);
            assert_eq!(uf.union(a, b), la != lb, "join {a} {b}");
            label.iter_mut().filter(|l| **l == lb).for_each(|l| *l = la);
            for _ in 0..5 {
                let x = (rng.next_f64() * n as f64) as u32;
                let y = (rng.next_f64() * n as f64) as u32;
                let same = label[x as usize] == label[y as usize];
                assert_eq!(uf.find(x) == uf.find(y), same, "{x} and {y}");
            }
        }
    }
}
