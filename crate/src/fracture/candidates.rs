//! Crack-time candidates: when an edge cracks, from the strikes that reached its ends.

use super::key::{Key, Keyed};
use super::world::{Hit, Hits};
use super::{Fracture, Model};

/// Strike `k` relaxing an edge: edge `e` from a node it settled at distance `d` to the
/// node `v`, `back`wards or not, `w` its weight that way, `cos` and `length` what it
/// was made of (the weight the other way is made of them only when needed).
#[derive(Clone, Copy, Debug)]
pub(super) struct Hop {
    pub(super) e: u32,
    pub(super) v: u32,
    pub(super) back: bool,
    pub(super) d: f64,
    pub(super) w: f64,
    pub(super) cos: f64,
    pub(super) length: f64,
}

/// A strike's front leaving one end of an edge: reached there at `dist`, with the edge's
/// weight for that strike in that direction.
#[derive(Clone, Copy, Debug)]
struct Front {
    strike: usize,
    dist: f64,
    weight: f64,
}

impl Fracture {
    /// New crack-time candidates for the edge of `hop` now that strike `k` settled its
    /// near end: one for each strike that already reached the other end.
    pub(super) fn crack_candidates(&mut self, k: usize, hop: Hop) {
        let Hop {
            e,
            v,
            back,
            d,
            w,
            cos,
            length,
        } = hop;
        if self.world.cracked.contains(e) {
            return;
        }
        let hits = Hits::new(&self.world.hits, self.world.nodes[v as usize].hits);
        for Hit { strike, dist, .. } in hits {
            let j = strike as usize;
            if j != k && !self.traversable(j, e) {
                continue;
            }
            // Always measured from nodes[0], so the result does not depend on which end
            // happened to settle last.
            let (tau, front) = match self.model {
                Model::Nodes => {
                    let tau = (self.strikes[k].info.time + d).max(self.strikes[j].info.time + dist);
                    (tau, 1.0)
                }
                Model::BreakPoints => {
                    let here = Front {
                        strike: k,
                        dist: d,
                        weight: w,
                    };
                    let there = Front {
                        strike: j,
                        dist,
                        // The same strike runs the edge the other way at minus the cosine
                        // (negation is exact), so its weight needs no second look-up.
                        weight: if j == k {
                            length * self.strikes[k].material.factor(-cos)
                        } else {
                            self.weight_along(j, e, !back)
                        },
                    };
                    let (a, b) = if !back { (here, there) } else { (there, here) };
                    match self.meet(a, b) {
                        Some(m) => m,
                        None => continue,
                    }
                }
            };
            let best = self.world.edges[e as usize].crack;
            // Equal times: the smaller front wins, so the order candidates arrive in (which
            // depends on how time was stepped) never matters.
            if tau < best || (tau == best && front < self.world.edges[e as usize].front) {
                self.world.edges[e as usize].crack = tau;
                self.world.edges[e as usize].front = front;
                if tau < best {
                    self.world.pending.push(Keyed::new(Key::new(tau), e));
                }
            }
        }
    }

    /// When the fronts running along an edge from its two ends, `a` from `nodes[0]` and
    /// `b` from `nodes[1]`, meet (their fractions sum to 1), and the fraction from
    /// `nodes[0]` then.
    fn meet(&self, a: Front, b: Front) -> Option<(f64, f64)> {
        let (sk, sj) = (&self.strikes[a.strike], &self.strikes[b.strike]);
        let (du, wu, dv, wv) = (a.dist, a.weight, b.dist, b.weight);
        let start_u = sk.info.time + du;
        let start_v = sj.info.time + dv;
        let end_u = sk.info.time + (du + wu).min(sk.reach);
        let end_v = sj.info.time + (dv + wv).min(sj.reach);
        // The times where either front starts or stops, when the sum's slope changes.
        let mut kinks = [start_u, start_v, end_u, end_v];
        // A sorting network: the kinks are finite and ≥ 0, where it orders exactly as
        // `total_cmp` does, without a sort call.
        for (i, j) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
            if kinks[j] < kinks[i] {
                kinks.swap(i, j);
            }
        }
        let f = |t: f64| sk.ramp(du, wu, t) + sj.ramp(dv, wv, t);
        let lo = start_u.max(start_v);
        let mut prev = (lo, f(lo));
        if prev.1 >= 1.0 {
            return Some((lo, sk.ramp(du, wu, lo)));
        }
        for &m in kinks.iter().filter(|&&m| m > lo) {
            let fm = f(m);
            if fm >= 1.0 {
                let tau = prev.0 + (1.0 - prev.1) * (m - prev.0) / (fm - prev.1);
                let tau = tau.clamp(prev.0, m);
                let a = sk.ramp(du, wu, tau);
                return Some((tau, a.min(1.0)));
            }
            prev = (m, fm);
        }
        None
    }
}
