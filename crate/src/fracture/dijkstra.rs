//! The strikes' lazy Dijkstra: settling only what a strike reaches before a time.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::nonmax::NonMax;

use super::candidates::Hop;
use super::distances::Distances;
use super::key::{Key, Keyed};
use super::world::Hit;
use super::{Fracture, Model};

impl Fracture {
    /// Settles the nodes strike `k` reaches before world time `t`; false once it has
    /// nothing left to settle ever (its Dijkstra state is freed then).
    pub(super) fn settle_strike(&mut self, k: usize, t: f64) -> bool {
        let nodes = self.pattern.node_count();
        loop {
            let s = &mut self.strikes[k];
            let Some(&Reverse(entry)) = s.heap.peek() else {
                s.distances = Distances::default();
                s.heap = BinaryHeap::new();
                return false;
            };
            let (d, n) = (entry.key().get(), entry.id());
            let at = s.info.time + d;
            if !(at < t && d < s.reach) {
                return true;
            }
            s.heap.pop();
            if s.distances.get(n) == f64::NEG_INFINITY {
                continue; // settled already
            }
            s.distances.set(n, f64::NEG_INFINITY, nodes);
            let reach = s.reach;
            self.record_hit(k, n, d, at);
            for i in self.graph.link_range(n) {
                let link = self.graph.link(i);
                let (v, e, back) = (link.to, link.edge(), link.back());
                if let Some(cell) = self.graph.along_surface(e) {
                    self.run_along_surface(k, e, v, d, cell);
                    continue;
                }
                if !self.traversable(k, e) {
                    continue;
                }
                if !self.world.touched.contains(e) {
                    self.world.touched.insert(e);
                    self.world.open.push(e);
                }
                let s = &self.strikes[k];
                let known = s.distances.get(v);
                // Back to a node this strike settled, the node model needs no weight (the
                // crack time is when the later end was reached): skip reading the edge's
                // geometry. NaN weights relax nothing and are never read.
                let (cos, length) = if known == f64::NEG_INFINITY && self.model == Model::Nodes {
                    (f64::NAN, f64::NAN)
                } else {
                    self.graph.slant(e, back, s.info.direction)
                };
                let w = length * s.material.factor(cos);
                let nd = d + w;
                let s = &mut self.strikes[k];
                if nd < known && nd < reach {
                    s.distances.set(v, nd, nodes);
                    s.heap.push(Reverse(Keyed::new(Key::new(nd), v)));
                }
                let hop = Hop {
                    e,
                    v,
                    back,
                    d,
                    w,
                    cos,
                    length,
                };
                self.crack_candidates(k, hop);
            }
        }
    }

    /// Relaxes surface link `e` to node `v` for strike `k` (settled here at distance `d`):
    /// only a front to carry, nothing to crack, and only past a cell of the struck body.
    #[cold]
    fn run_along_surface(&mut self, k: usize, e: u32, v: u32, d: f64, cell: u32) {
        if !self.in_struck_body(k, cell) {
            return;
        }
        let nodes = self.pattern.node_count();
        let nd = d + self.weight_along(k, e, false);
        let s = &mut self.strikes[k];
        if nd < s.distances.get(v) && nd < s.reach {
            s.distances.set(v, nd, nodes);
            s.heap.push(Reverse(Keyed::new(Key::new(nd), v)));
        }
    }

    fn record_hit(&mut self, k: usize, n: u32, d: f64, at: f64) {
        let w = &mut self.world;
        w.hits.push(Hit {
            strike: k as u32,
            dist: d,
            next: w.nodes[n as usize].hits,
        });
        w.nodes[n as usize].hits = NonMax::new((w.hits.len() - 1) as u32);
        if at < w.nodes[n as usize].reached {
            if w.nodes[n as usize].reached == f64::INFINITY {
                // Its event is written once every strike has settled this advance, so it
                // names the earliest strike whatever order the strikes settle in.
                w.fresh.push(n);
            }
            w.nodes[n as usize].reached = at;
            w.nodes[n as usize].strike = NonMax::new(k as u32);
        }
    }
}
