//! Strikes: how one lands, and what it may crack.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use glam::DVec2;

use crate::error::{finite, Error};

use super::distances::Distances;
use super::key::{Key, Keyed};
use super::locate::{landing, Landing};
use super::{Fracture, Material};

/// A strike as recorded: where, which way, how far, and when.
#[derive(Clone, Debug, PartialEq)]
pub struct StrikeInfo {
    /// Where it landed, in the object's coordinates: the point given, or for one on the
    /// surface or just outside it the nearest surface point (for
    /// [`Fracture::strike_moved`], the contact mapped back into the object). The root is
    /// the node nearest to it.
    pub point: DVec2,
    /// The force direction, normalised.
    pub direction: DVec2,
    /// The largest propagation distance, `None` for unlimited.
    pub reach: Option<f64>,
    /// The node nearest to the point within the struck body (`None` for a body without
    /// inner edges, which a strike cannot crack).
    pub root: Option<u32>,
    /// The world time at which it landed.
    pub time: f64,
    /// The body it struck.
    pub body: u32,
}

/// One strike with its lazy Dijkstra.
#[derive(Clone, Debug)]
pub(super) struct Strike {
    pub(super) info: StrikeInfo,
    /// The cell it hit and the point there, so a replay lands it the same way.
    pub(super) landing: Landing,
    /// How many bodies existed when it landed.
    pub(super) bodies_then: u32,
    /// The direction as given, so a replay normalises exactly the same numbers.
    pub(super) given_direction: DVec2,
    /// The material when it landed (later changes are for later strikes).
    pub(super) material: Material,
    /// How far it runs: the reach, ∞ for unlimited.
    pub(super) reach: f64,
    /// Empty (and freed) once the strike has nothing left to settle.
    pub(super) distances: Distances,
    /// Its Dijkstra's frontier: (tentative distance, node), nearest first.
    pub(super) heap: BinaryHeap<Reverse<Keyed>>,
}

impl Strike {
    /// Its front from a node it reached at distance `d`, along an edge of weight `w`, at
    /// world time `t`, as a fraction of the edge.
    pub(super) fn ramp(&self, d: f64, w: f64, t: f64) -> f64 {
        let x = (t - self.info.time).min(self.reach) - d;
        (x / w).clamp(0.0, 1.0)
    }
}

/// `d` normalised, also when its length over- or underflows (`[1e300, 1e300]`,
/// `[1e-200, 0]`); `None` for a zero or non-finite vector.
pub(super) fn unit(d: DVec2) -> Option<DVec2> {
    if !d.is_finite() {
        return None;
    }
    let len = d.length();
    if (1e-150..=1e150).contains(&len) {
        return Some(d / len); // the usual case, unchanged
    }
    let m = d.abs().max_element();
    if m == 0.0 {
        return None;
    }
    let d = d / m; // largest component ±1
    Some(d / d.length())
}

/// A strike's point, if both coordinates are finite.
pub(super) fn strike_point(point: [f64; 2]) -> Result<DVec2, Error> {
    Ok(DVec2::new(
        finite(point[0], || "strike x".into())?,
        finite(point[1], || "strike y".into())?,
    ))
}

/// Checks a strike's direction (non-zero, finite) and reach (none, or a positive
/// number); returns the direction normalised.
pub(super) fn check_strike(direction: [f64; 2], reach: Option<f64>) -> Result<DVec2, Error> {
    let unit = unit(DVec2::from(direction)).ok_or(Error::ZeroDirection)?;
    match reach {
        Some(r) if r.is_nan() || r <= 0.0 => Err(Error::BadReach { value: r }),
        _ => Ok(unit),
    }
}

impl Fracture {
    /// Strikes at `point` with force `direction` and an optional `reach` (the largest
    /// propagation distance; `None` for unlimited). The strike lands at the current time
    /// on the body containing the point and cracks only that body. A point on the outline
    /// (a hole's rim included), or at most
    /// [`SURFACE_TOLERANCE`](crate::SURFACE_TOLERANCE) cell sizes (half a cell) outside its
    /// outer ring, lands at the nearest surface point — where physics contacts are.
    ///
    /// Errors (and nothing changes) for a non-finite point, a zero or non-finite
    /// direction, a reach that is NaN or ≤ 0, or a point farther outside the object or
    /// inside a hole.
    pub fn strike(
        &mut self,
        point: [f64; 2],
        direction: [f64; 2],
        reach: Option<f64>,
    ) -> Result<u32, Error> {
        let p = strike_point(point)?;
        let unit = check_strike(direction, reach)?;
        let landing = landing(&self.pattern, p).ok_or(Error::Outside {
            what: "strike".into(),
            x: p.x,
            y: p.y,
        })?;
        Ok(self.land(landing, DVec2::from(direction), unit, reach))
    }

    /// Lands a checked strike where `landing` says, with the direction as `given` and
    /// normalised (`unit`): records it and starts its Dijkstra at the node nearest to the
    /// landing point within the struck body.
    pub(super) fn land(
        &mut self,
        landing: Landing,
        given: DVec2,
        unit: DVec2,
        reach: Option<f64>,
    ) -> u32 {
        let now = self.time();
        // Strikes are recorded in time order, so the last is the latest.
        if self.strikes.last().is_some_and(|s| s.info.time > now) || self.horizon > now {
            self.replay_until(now);
        }
        let body = self.world.body_at(landing.cell, now);
        let info = StrikeInfo {
            point: landing.point,
            direction: unit,
            reach: reach.filter(|r| r.is_finite()),
            root: None,
            time: now,
            body,
        };
        let id = self.strikes.len() as u32;
        let mut strike = Strike {
            landing,
            bodies_then: self.world.bodies.len() as u32,
            given_direction: given,
            material: self.material,
            reach: info.reach.unwrap_or(f64::INFINITY),
            info,
            distances: Distances::default(),
            heap: BinaryHeap::new(),
        };
        let root = {
            let w = &self.world;
            let pat = &self.pattern;
            pat.nearest_node(landing.point, |n| {
                pat.node_edges(n).iter().any(|&e| {
                    let [a, b] = pat.edges()[e as usize].cells;
                    w.body_at(a, now) == body && w.body_at(b, now) == body
                })
            })
        };
        strike.info.root = root;
        if let Some(r) = root {
            // Unlimited reach on a body of an eighth of the object or more: it will touch
            // too many nodes for the sparse table to pay.
            let whole = self.pattern.outline().area();
            if strike.reach == f64::INFINITY && 8.0 * self.world.bodies[body as usize].area >= whole
            {
                strike.distances = Distances::dense(self.pattern.node_count());
                self.world.reserve(&self.pattern);
            }
            strike.distances.set(r, 0.0, self.pattern.node_count());
            strike.heap.push(Reverse(Keyed::new(Key::new(0.0), r)));
            self.world.active.push(id);
        }
        self.strikes.push(strike);
        id
    }

    /// Whether edge `e` lies inside the body strike `k` struck (its cracks stay there).
    pub(super) fn traversable(&self, k: usize, e: u32) -> bool {
        if self.strikes[k].bodies_then == 1 {
            return true; // struck while the object was whole
        }
        let [a, b] = self.pattern.edges()[e as usize].cells;
        self.in_struck_body(k, a) && self.in_struck_body(k, b)
    }

    /// Whether cell `c` was in the body strike `k` struck, when it struck.
    pub(super) fn in_struck_body(&self, k: usize, c: u32) -> bool {
        let s = &self.strikes[k];
        if s.bodies_then == 1 {
            return true; // struck while the object was whole
        }
        // Bodies are numbered in creation order: those from `bodies_then` on were born
        // after the strike, so climb to the one that held the cell then.
        let w = &self.world;
        w.ancestor(w.cell_body[c as usize], |b, _| b >= s.bodies_then) == s.info.body
    }

    /// The directed weight `W_new(u→v)` for strike `k` (paper eq. 1–2).
    pub(super) fn weight(&self, k: usize, e: u32, from: u32) -> f64 {
        let back = self.pattern.edges()[e as usize].nodes[0] != from;
        self.weight_along(k, e, back)
    }

    /// The directed weight for strike `k` along edge `e`, forwards or `back`wards.
    pub(super) fn weight_along(&self, k: usize, e: u32, back: bool) -> f64 {
        let s = &self.strikes[k];
        let (cos, length) = self.graph.slant(e, back, s.info.direction);
        length * s.material.factor(cos)
    }

    /// The front of strike `k` from node `u` (reached at distance `d`) along edge `e`
    /// at world time `t`, as a fraction of the edge.
    pub(super) fn ramp(&self, k: usize, e: u32, u: u32, d: f64, t: f64) -> f64 {
        self.strikes[k].ramp(d, self.weight(k, e, u), t)
    }
}
