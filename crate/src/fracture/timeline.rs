//! The timeline: stepping, seeking and replaying, and advancing the computed horizon.

use glam::DVec2;

use crate::error::Error;

use super::key::{Key, Keyed};
use super::locate::Landing;
use super::options::check_step_size;
use super::world::World;
use super::{Fracture, Material, StrikeInfo};

impl Fracture {
    /// The world time shown. It never passes `f64::MAX`: steps beyond it change nothing.
    pub fn time(&self) -> f64 {
        self.time_at(self.steps)
    }

    /// The time after `steps` steps from the base: exact multiples of Δd, so n steps land
    /// on n·Δd whatever else happened; clamped to the largest finite number.
    fn time_at(&self, steps: u64) -> f64 {
        (self.base + steps as f64 * self.step_size).min(f64::MAX)
    }

    /// Sets Δd for later steps.
    pub fn set_step_size(&mut self, step: f64) -> Result<(), Error> {
        check_step_size(step)?;
        self.base = self.time();
        self.steps = 0;
        self.step_size = step;
        Ok(())
    }

    /// Advances one step of Δd.
    pub fn step(&mut self) {
        self.steps(1);
    }

    /// Advances `n` steps of Δd in one go: the same state as `n` calls of
    /// [`step`](Self::step), for the work of one (however large `n` is, the work is
    /// bounded by what there is to crack).
    pub fn steps(&mut self, n: u64) {
        let steps = self.steps.saturating_add(n);
        self.advance_to(self.time_at(steps));
        self.steps = steps;
    }

    /// Advances by `distance` (weighted distance, ≥ 0).
    pub fn propagate(&mut self, distance: f64) -> Result<(), Error> {
        if !(distance.is_finite() && distance >= 0.0) {
            return Err(Error::BadTime {
                what: "propagation distance",
                value: distance,
            });
        }
        let time = self.time();
        if !(time + distance).is_finite() {
            return Err(Error::TimeOverflow { time, distance });
        }
        self.seek(time + distance)
    }

    /// Moves world time to `time` (≥ 0), forwards or backwards. Looking back is a view:
    /// later strikes stay recorded and replay when time passes them again, unless a new
    /// strike is made first (which discards them, like an editor's undo).
    pub fn seek(&mut self, time: f64) -> Result<(), Error> {
        if !(time.is_finite() && time >= 0.0) {
            return Err(Error::BadTime {
                what: "seek time",
                value: time,
            });
        }
        self.advance_to(time);
        self.base = time;
        self.steps = 0;
        if self.drained > self.emitted() {
            self.drained = self.emitted();
        }
        Ok(())
    }

    /// Resets the derived world and replays the strikes made at or before `t` up to `t`,
    /// discarding later ones (a new branch of history).
    pub(super) fn replay_until(&mut self, t: f64) {
        let kept: Vec<(StrikeInfo, Landing, DVec2, Material)> = self
            .strikes
            .drain(..)
            .filter(|s| s.info.time <= t)
            .map(|s| (s.info, s.landing, s.given_direction, s.material))
            .collect();
        self.world = World::new(&self.pattern, self.anchored_cells);
        self.horizon = 0.0;
        self.drained = 0;
        let (base, steps, step, material) = (self.base, self.steps, self.step_size, self.material);
        for (info, landing, given, m) in kept {
            self.advance_to(info.time);
            self.base = info.time;
            self.steps = 0;
            self.material = m;
            self.land(landing, given, info.direction, info.reach);
        }
        self.advance_to(t);
        (self.base, self.steps, self.step_size, self.material) = (base, steps, step, material);
        self.drained = self.emitted();
    }

    /// Computes everything that happens before `t` (no-op if already computed).
    fn advance_to(&mut self, t: f64) {
        if t <= self.horizon {
            return;
        }
        let first_new = self.world.log.records.len();
        // Only strikes with something left to settle (in strike order, so a node reached
        // by two at once is credited the same way however time was stepped).
        let mut active = std::mem::take(&mut self.world.active);
        active.retain(|&k| self.settle_strike(k as usize, t));
        self.world.active = active;
        // The log stays in (time, kind, id) order without sorting it: the nodes reached
        // (sorted by time and id) are merged with the cracks (due in time and edge order);
        // the fragments a crack detaches wait until no more edges crack at that time.
        let w = &mut self.world;
        // The nodes sorted as (time, id) keys, in the candidates' scratch (empty until
        // below), so one sort of keys serves both.
        let mut due = std::mem::take(&mut w.due);
        let nodes = &w.nodes;
        due.extend(
            w.fresh
                .iter()
                .map(|&a| Keyed::new(Key::new(nodes[a as usize].reached), a)),
        );
        due.sort_unstable();
        for (node, k) in w.fresh.iter_mut().zip(&due) {
            *node = k.id();
        }
        due.clear();
        let mut next_node = 0;
        // Candidates come only from settling, so those due before `t` are all known now:
        // crack them in (time, edge) order; drop superseded ones on the way.
        w.pending.retain(|&c| {
            let (key, e) = (c.key(), c.id());
            if key.get() != w.edges[e as usize].crack || w.cracked.contains(e) {
                false // a better candidate for the edge exists, or it cracked
            } else if key.get() < t {
                due.push(c);
                false
            } else {
                true
            }
        });
        due.sort_unstable();
        for &c in &due {
            let (tau, e) = (c.key().get(), c.id());
            if self.world.cracked.contains(e) {
                continue;
            }
            self.flush_detached(tau);
            next_node = self.emit_reached(next_node, tau);
            self.crack(e, tau);
        }
        due.clear();
        self.world.due = due;
        self.flush_detached(f64::INFINITY);
        self.emit_reached(next_node, f64::INFINITY);
        self.world.fresh.clear();
        let w = &mut self.world;
        w.open.retain(|&e| !w.cracked.contains(e));
        debug_assert!(self.world.log.records[first_new..].is_sorted_by(|&a, &b| {
            let w = &self.world;
            (w.time_of(a), a) < (w.time_of(b), b)
        }));
        self.horizon = t;
    }
}
