//! Queries: the state at the current time.

use glam::DVec2;

use crate::events::Kind;
use crate::sort::sort_by_key;

use super::world::Hit;
use super::{Fracture, Model, StrikeInfo};

/// A body of cells joined across uncracked edges, as of some time.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyInfo {
    /// Its cells, in increasing order.
    pub cells: Vec<u32>,
    /// Its area.
    pub area: f64,
    /// Its centroid.
    pub centroid: DVec2,
    /// Whether it is the main body (the paper's green object).
    pub main: bool,
    /// When it broke away as a fragment; `None` while it is the main body.
    pub detached_at: Option<f64>,
}

/// A crack tip: the end of a partial crack on an edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tip {
    /// The edge it is on.
    pub edge: u32,
    /// The node it started from.
    pub from: u32,
    /// Its position.
    pub pos: DVec2,
    /// Whether it is still moving (false once it has run out of reach).
    pub moving: bool,
}

impl Fracture {
    // ---- Queries: the state at the current time. ----

    /// When node `n` was first reached, if it has been by now.
    pub fn node_reached_at(&self, n: u32) -> Option<f64> {
        let t = self.world.nodes[n as usize].reached;
        (t < self.time()).then_some(t)
    }

    /// When edge `e` cracked, if it has by now.
    pub fn edge_cracked_at(&self, e: u32) -> Option<f64> {
        let t = self.world.edges[e as usize].crack;
        (t < self.time() && self.world.cracked.contains(e)).then_some(t)
    }

    /// The cracked fraction of edge `e` from each of its ends: `(1, 1)` for a cracked edge
    /// in the node model, fractions summing to 1 once cracked in the break-point model.
    pub fn edge_front(&self, e: u32) -> [f64; 2] {
        if self.edge_cracked_at(e).is_some() {
            return match self.model {
                Model::Nodes => [1.0, 1.0],
                Model::BreakPoints => {
                    let a = self.world.edges[e as usize].front;
                    [a, 1.0 - a]
                }
            };
        }
        match self.model {
            Model::Nodes => [0.0, 0.0],
            Model::BreakPoints => {
                let nodes = self.pattern.edges()[e as usize].nodes;
                nodes.map(|n| self.front_from(e, n))
            }
        }
    }

    /// The largest front over strikes from node `n` along edge `e`, now.
    fn front_from(&self, e: u32, n: u32) -> f64 {
        let t = self.time();
        let mut best: f64 = 0.0;
        for Hit { strike, dist, .. } in self.world.hits_on(n) {
            let k = strike as usize;
            if self.strikes[k].info.time + dist < t && self.traversable(k, e) {
                best = best.max(self.ramp(k, e, n, dist, t));
            }
        }
        best
    }

    /// The crack tips now (break-point model only), ordered by edge then node.
    pub fn tips(&self) -> Vec<Tip> {
        let mut tips: Vec<Tip> = self.unordered_tips().collect();
        sort_by_key(&mut tips, |tip| {
            u128::from(tip.edge) << 32 | u128::from(tip.from)
        });
        tips
    }

    /// The crack tips now, in no particular order (counting them allocates nothing).
    pub(crate) fn unordered_tips(&self) -> impl Iterator<Item = Tip> + '_ {
        let t = self.time();
        let edges = (self.model == Model::BreakPoints).then(|| self.uncracked_touched());
        edges.into_iter().flatten().flat_map(move |e| {
            let edge = self.pattern.edges()[e as usize];
            (0..2).filter_map(move |i| {
                let n = edge.nodes[i];
                let f = self.front_from(e, n);
                (f > 0.0 && f < 1.0).then(|| {
                    let other = self.pattern.node(edge.nodes[1 - i]);
                    let p = self.pattern.node(n);
                    Tip {
                        edge: e,
                        from: n,
                        pos: p + (other - p) * f,
                        moving: self.tip_moving(e, n, t),
                    }
                })
            })
        })
    }

    fn tip_moving(&self, e: u32, n: u32, t: f64) -> bool {
        for Hit { strike, .. } in self.world.hits_on(n) {
            let s = &self.strikes[strike as usize];
            if t - s.info.time < s.reach && self.traversable(strike as usize, e) {
                return true;
            }
        }
        false
    }

    /// The edges cracked by now, in the order they cracked.
    pub fn cracked_edges(&self) -> Vec<u32> {
        let mut out = Vec::new();
        self.extend_cracked_edges(&mut out);
        out
    }

    /// Appends [`Fracture::cracked_edges`] to `out` (the renderer keeps one list between
    /// frames instead of a new one each frame).
    pub(crate) fn extend_cracked_edges(&self, out: &mut Vec<u32>) {
        let records = self.world.log.records[..self.emitted()].iter();
        out.extend(records.filter(|r| r.kind() == Kind::Edge).map(|r| r.id()));
    }

    /// The edges a strike has reached an end of and that have not cracked by now: those
    /// still open at the horizon and, after a seek back, those that crack from now on. (So
    /// the queries on the crack front cost the front, not every edge cracked so far.)
    fn uncracked_touched(&self) -> impl Iterator<Item = u32> + '_ {
        let later = self.world.log.records[self.emitted()..]
            .iter()
            .filter(|r| r.kind() == Kind::Edge)
            .map(|r| r.id());
        let open = self.world.open.iter().copied();
        open.chain(later)
            .inspect(|&e| debug_assert!(self.edge_cracked_at(e).is_none()))
    }

    /// The edges some crack has started on by now and not finished, with their fronts.
    pub fn partial_edges(&self) -> Vec<(u32, [f64; 2])> {
        let mut out: Vec<(u32, [f64; 2])> = self
            .uncracked_touched()
            .map(|e| (e, self.edge_front(e)))
            .filter(|(_, f)| f[0] > 0.0 || f[1] > 0.0)
            .collect();
        sort_by_key(&mut out, |x| u128::from(x.0));
        out
    }

    /// The number of bodies that exist now (body ids are `0..body_count()`).
    pub fn body_count(&self) -> usize {
        let t = self.time();
        self.world.bodies.partition_point(|b| b.created < t)
    }

    /// The body of cell `c` now.
    pub fn cell_body(&self, c: u32) -> u32 {
        self.world.body_at(c, self.time())
    }

    /// The body of every cell now.
    pub fn cell_bodies(&self) -> Vec<u32> {
        let t = self.time();
        (0..self.pattern.cells().len() as u32)
            .map(|c| self.world.body_at(c, t))
            .collect()
    }

    /// Whether body `b` is the main body now.
    pub fn is_main(&self, b: u32) -> bool {
        self.world.bodies[b as usize].detached >= self.time()
    }

    /// The cells of body `b` now, in increasing order (none for a body that does not
    /// exist now).
    pub(super) fn cells_of(&self, b: u32) -> Vec<u32> {
        let t = self.time();
        (0..self.pattern.cells().len() as u32)
            .filter(|&c| self.world.body_at(c, t) == b)
            .collect()
    }

    /// Body `b` now, as [`bodies`](Self::bodies) lists it (`None` if there is no such body
    /// now): after a fragment breaks off, its parent's new area and centroid in one call.
    pub fn body(&self, b: u32) -> Option<BodyInfo> {
        if b as usize >= self.body_count() {
            return None;
        }
        Some(self.body_info(b, self.cells_of(b)))
    }

    /// Body `b` now, made of `cells` (its cells in increasing order).
    fn body_info(&self, b: u32, cells: Vec<u32>) -> BodyInfo {
        let (area, centroid) = self.area_centroid(&cells);
        let detached = self.world.bodies[b as usize].detached;
        let t = self.time();
        BodyInfo {
            cells,
            area,
            centroid,
            main: detached >= t,
            detached_at: (detached < t).then_some(detached),
        }
    }

    /// Every body now, by id.
    pub fn bodies(&self) -> Vec<BodyInfo> {
        let n = self.body_count();
        let mut cells: Vec<Vec<u32>> = vec![Vec::new(); n];
        for (c, b) in self.cell_bodies().into_iter().enumerate() {
            cells[b as usize].push(c as u32);
        }
        cells
            .into_iter()
            .enumerate()
            .map(|(b, cells)| self.body_info(b as u32, cells))
            .collect()
    }

    /// The strikes recorded (including any later than now, which replay as time passes).
    pub fn strikes(&self) -> Vec<StrikeInfo> {
        self.strikes.iter().map(|s| s.info.clone()).collect()
    }
}
