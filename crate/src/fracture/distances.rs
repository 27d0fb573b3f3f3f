//! A strike's Dijkstra distances: sparse while it is small, dense once it is large.

use crate::nonmax::NonMax;

/// The tentative distances of one strike's Dijkstra, and which nodes it has settled
/// (a settled node reads as −∞, so no relaxation can beat it; its distance lives in the
/// world's hits). Memory follows the strike's size: a small hash table while it has
/// touched few nodes, a dense array once it has touched many, nothing once it is done —
/// so thousands of strikes cost what they touched, not thousands of whole-graph arrays.
#[derive(Clone, Debug, Default)]
pub(super) struct Distances {
    /// Sparse form: open addressing with linear probing, `None` keys free; a power of
    /// two long (or empty).
    keys: Vec<Option<NonMax>>,
    vals: Vec<f64>,
    len: usize,
    /// Dense form (non-empty once switched): `!bits` of each distance, 0 when unset.
    dense: Vec<u64>,
}

impl Distances {
    fn slot(&self, n: u32) -> usize {
        // Fibonacci hashing; the table is small, so locality matters less than spread.
        let mask = self.keys.len() - 1;
        (n.wrapping_mul(0x9E37_79B9) as usize >> 7) & mask
    }

    #[inline]
    pub(super) fn get(&self, n: u32) -> f64 {
        if !self.dense.is_empty() {
            return match self.dense[n as usize] {
                0 => f64::INFINITY,
                b => f64::from_bits(!b),
            };
        }
        if self.keys.is_empty() {
            return f64::INFINITY;
        }
        let mask = self.keys.len() - 1;
        let mut i = self.slot(n);
        loop {
            match self.keys[i] {
                Some(k) if k.get() == n => return self.vals[i],
                None => return f64::INFINITY,
                _ => i = (i + 1) & mask,
            }
        }
    }

    /// Sets the distance of node `n` (below `u32::MAX`, as every node id is); `node_count`
    /// sizes the dense form when the table grows past an eighth of the graph.
    #[inline] // the dense form's store, once or twice per node settled
    pub(super) fn set(&mut self, n: u32, d: f64, node_count: usize) {
        if !self.dense.is_empty() {
            self.dense[n as usize] = !d.to_bits();
            return;
        }
        self.set_sparse(n, d, node_count);
    }

    #[inline(never)]
    fn set_sparse(&mut self, n: u32, d: f64, node_count: usize) {
        if 2 * (self.len + 1) > self.keys.len() {
            if 8 * (self.len + 1) > node_count {
                let mut dense = vec![0u64; node_count];
                for (&k, &v) in self.keys.iter().zip(&self.vals) {
                    if let Some(k) = k {
                        dense[k.get() as usize] = !v.to_bits();
                    }
                }
                (self.keys, self.vals, self.len) = (Vec::new(), Vec::new(), 0);
                self.dense = dense;
                self.dense[n as usize] = !d.to_bits();
                return;
            }
            self.grow();
        }
        let mask = self.keys.len() - 1;
        let mut i = self.slot(n);
        loop {
            match self.keys[i] {
                Some(k) if k.get() == n => break,
                None => {
                    self.keys[i] = NonMax::new(n);
                    self.len += 1;
                    break;
                }
                _ => i = (i + 1) & mask,
            }
        }
        self.vals[i] = d;
    }

    fn grow(&mut self) {
        let cap = (self.keys.len() * 2).max(16);
        let keys = std::mem::replace(&mut self.keys, vec![None; cap]);
        let vals = std::mem::replace(&mut self.vals, vec![0.0; cap]);
        self.len = 0;
        let mask = cap - 1;
        for (key, v) in keys.into_iter().zip(vals) {
            if let Some(k) = key {
                let mut i = self.slot(k.get());
                while self.keys[i].is_some() {
                    i = (i + 1) & mask;
                }
                self.keys[i] = key;
                self.vals[i] = v;
                self.len += 1;
            }
        }
    }

    /// Dense from the start, for a strike that will touch much of the graph anyway.
    pub(super) fn dense(node_count: usize) -> Distances {
        Distances {
            dense: vec![0; node_count],
            ..Distances::default()
        }
    }

    pub(super) fn heap_bytes(&self) -> usize {
        self.keys.capacity() * std::mem::size_of::<Option<NonMax>>()
            + self.vals.capacity() * 8
            + self.dense.capacity() * 8
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;
    use std::collections::HashMap;

    #[test]
    fn distances_agree_with_a_map_through_the_switch_to_dense() {
        for nodes in [1, 7, 100, 5000] {
            let mut distances = Distances::default();
            let mut model: HashMap<u32, f64> = HashMap::new();
            let mut rng = Rng::new(nodes as u64);
            for i in 0..3 * nodes {
                let n = (rng.next_f64() * nodes as f64) as u32;
                let d = if i % 5 == 0 {
                    f64::NEG_INFINITY
                } else {
                    (rng.next_f64() * 100.0).floor() // 0 included
                };
                distances.set(n, d, nodes);
                model.insert(n, d);
                let probe = (rng.next_f64() * nodes as f64) as u32;
                let want = model.get(&probe).copied().unwrap_or(f64::INFINITY);
                assert_eq!(
                    distances.get(probe),
                    want,
                    "{nodes} nodes, op {i}, node {probe}"
                );
            }
            for n in 0..nodes as u32 {
                let want = model.get(&n).copied().unwrap_or(f64::INFINITY);
                assert_eq!(distances.get(n), want, "{nodes} nodes, node {n}");
            }
            let dense = !distances.dense.is_empty();
            assert_eq!(
                dense,
                8 * model.len() > nodes,
                "{nodes} nodes, {} set",
                model.len()
            );
            if !dense {
                assert!(
                    distances.keys.len() <= 4 * model.len().max(8),
                    "sparse table too big"
                );
            }
        }
    }
}
