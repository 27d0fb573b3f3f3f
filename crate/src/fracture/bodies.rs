//! Bodies: a crack that closes a loop splits off the smaller side as a body of its own.

use glam::DVec2;

use crate::events::{Kind, Origin, Record};
use crate::nonmax::NonMax;

use super::world::Hit;
use super::Fracture;

/// A body as recorded: where it came from, when, and what it holds.
#[derive(Clone, Debug)]
pub(super) struct Body {
    /// The body it split off from (`None` for the first body, the whole object).
    pub(super) parent: Option<NonMax>,
    /// When it split off.
    pub(super) created: f64,
    /// When it stopped being the main body (or was born a fragment); ∞ while main.
    pub(super) detached: f64,
    pub(super) area: f64,
    /// How many anchored cells it holds.
    pub(super) anchored: u32,
    /// Its index among the log's fragments, once it is one.
    pub(super) fragment: Option<NonMax>,
}

impl Fracture {
    /// Cracks edge `e` at time `tau` and splits its body if the crack closed a loop.
    pub(super) fn crack(&mut self, e: u32, tau: f64) {
        self.world.cracked.insert(e);
        let edge = self.pattern.edges()[e as usize];
        let [a, b] = edge.nodes;
        self.world.log.records.push(Record::new(Kind::Edge, e));
        // Planar duality: the crack closes a loop, and so separates its two cells, exactly
        // when its ends were already joined.
        if !self.world.joined.union(a, b) {
            self.split(e, tau);
        }
    }

    /// Whether every edge of cell `c` has cracked (it is a body of one cell).
    fn isolated(&self, c: u32) -> bool {
        let cracked = &self.world.cracked;
        self.pattern
            .cell_edges(c)
            .iter()
            .all(|&e| cracked.contains(e))
    }

    /// The crack just made in edge `e` separates its cells `c0` and `c1` (planar duality):
    /// finds the smaller side and makes it a body of its own.
    fn split(&mut self, e: u32, tau: f64) {
        let [c0, c1] = self.pattern.edges()[e as usize].cells;
        // The common case, a cell that lost its last edge, without a search: the search
        // would find the same side (side 0 first when both are alone).
        let side = match [c0, c1].into_iter().find(|&c| self.isolated(c)) {
            Some(c) => {
                let q = &mut self.world.queues[0];
                q.clear();
                q.push(c);
                0
            }
            None => match self.smaller_side(c0, c1) {
                Some(side) => side,
                None => return, // still connected: nothing split
            },
        };
        let strike = self.splitting_strike(e, tau);
        // The side's cells, in the search queue they were found in (given back below).
        let mut cells = std::mem::take(&mut self.world.queues[side]);
        let w = &mut self.world;
        let parent = w.cell_body[c0 as usize];
        let new = w.bodies.len() as u32;
        let area: f64 = cells
            .iter()
            .map(|&c| self.pattern.cells()[c as usize].area)
            .sum();
        let anchored = cells.iter().filter(|&&c| self.anchored[c as usize]).count() as u32;
        for &c in &cells {
            w.cell_body[c as usize] = new;
        }
        let pb = &mut w.bodies[parent as usize];
        let rest_area = pb.area - area;
        let rest_anchored = pb.anchored - anchored;
        pb.area = rest_area;
        pb.anchored = rest_anchored;
        let was_main = pb.detached == f64::INFINITY;
        let new_is_main = was_main
            && if self.anchored_cells > 0 {
                anchored > 0 && (rest_anchored == 0 || area > rest_area)
            } else {
                area > rest_area
            };
        w.bodies.push(Body {
            parent: NonMax::new(parent),
            created: tau,
            detached: if new_is_main { f64::INFINITY } else { tau },
            area,
            anchored,
            fragment: None,
        });
        let detached_body = if new_is_main {
            w.bodies[parent as usize].detached = tau;
            parent
        } else {
            new
        };
        let origin = Origin {
            parent: if detached_body == new { parent } else { new },
            strike,
        };
        let index = if detached_body == new {
            cells.sort_unstable();
            w.log.add_fragment(cells.iter().copied(), origin)
        } else {
            let cell_body = &w.cell_body;
            let rest = (0..cell_body.len() as u32).filter(|&c| cell_body[c as usize] == parent);
            w.log.add_fragment(rest, origin)
        };
        w.bodies[detached_body as usize].fragment = NonMax::new(index);
        w.detached.push(Record::new(Kind::Fragment, detached_body));
        w.queues[side] = cells;
    }

    /// The strike whose crack in edge `e` at `tau` completed it: at each end, the first
    /// strike there that may crack `e`; of the two ends, the one reached later (ties: the
    /// later strike). Both ends have one, as a crack starts only from strikes reaching its
    /// ends.
    fn splitting_strike(&self, e: u32, tau: f64) -> u32 {
        if self.strikes.len() == 1 {
            return 0; // every hit is the one strike's: no need to walk them
        }
        let first_at = |n: u32| {
            self.world
                .hits_on(n)
                .filter(|&Hit { strike, .. }| self.traversable(strike as usize, e))
                .map(|Hit { strike, dist, .. }| {
                    (self.strikes[strike as usize].info.time + dist, strike)
                })
                .filter(|&(at, _)| at <= tau)
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        };
        let [a, b] = self.pattern.edges()[e as usize].nodes;
        let ends = [first_at(a), first_at(b)];
        debug_assert!(
            ends.iter().all(Option::is_some),
            "edge {e}: an end no strike reached"
        );
        ends.into_iter()
            .flatten()
            .max_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
            .map_or(self.strikes.len() as u32 - 1, |(_, k)| k)
    }

    /// Two interleaved breadth-first searches from `c0` and `c1` over uncracked edges: the
    /// side that runs out first (its cells left in `World::queues`), `None` if they meet
    /// (nothing split).
    fn smaller_side(&mut self, c0: u32, c1: u32) -> Option<usize> {
        let w = &mut self.world;
        w.stamp_gen = w.stamp_gen.wrapping_add(2);
        if w.stamp_gen == 0 {
            w.stamp.iter_mut().for_each(|s| *s = 0);
            w.stamp_gen = 2;
        }
        let g = w.stamp_gen;
        let mut queues = std::mem::take(&mut w.queues);
        for q in &mut queues {
            q.clear();
        }
        queues[0].push(c0);
        queues[1].push(c1);
        let mut heads = [0usize, 0usize];
        w.stamp[c0 as usize] = g;
        w.stamp[c1 as usize] = g + 1;
        let side = loop {
            let mut done = None;
            for s in 0..2 {
                if heads[s] == queues[s].len() {
                    done = Some(s);
                    break;
                }
                let c = queues[s][heads[s]];
                heads[s] += 1;
                for &e in self.pattern.cell_edges(c) {
                    if w.cracked.contains(e) {
                        continue;
                    }
                    let [x, y] = self.pattern.edges()[e as usize].cells;
                    let n = if x == c { y } else { x };
                    let st = w.stamp[n as usize];
                    if st == g + s as u32 {
                        continue;
                    }
                    if st == g + 1 - s as u32 {
                        w.queues = queues;
                        return None;
                    }
                    w.stamp[n as usize] = g + s as u32;
                    queues[s].push(n);
                }
            }
            if let Some(s) = done {
                break s;
            }
        };
        w.queues = queues;
        Some(side)
    }

    pub(super) fn area_centroid(&self, cells: &[u32]) -> (f64, DVec2) {
        let mut area = 0.0;
        let mut moment = DVec2::ZERO;
        for &c in cells {
            let cell = &self.pattern.cells()[c as usize];
            area += cell.area;
            moment += cell.centroid * cell.area;
        }
        (
            area,
            if area > 0.0 {
                moment / area
            } else {
                DVec2::ZERO
            },
        )
    }
}
