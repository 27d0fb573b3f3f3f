//! Writing the event log in (time, kind, id) order without sorting it: the nodes an
//! advance reached go in before each crack, the fragments after the last crack of their
//! time.

use crate::events::{Kind, Record};
use crate::sort::sort_by_key;

use super::Fracture;

impl Fracture {
    /// Logs the fresh nodes from `from` on that were reached at or before `tau`; returns
    /// where it stopped.
    pub(super) fn emit_reached(&mut self, from: usize, tau: f64) -> usize {
        let w = &mut self.world;
        let mut i = from;
        while let Some(&n) = w.fresh.get(i) {
            let time = w.nodes[n as usize].reached;
            if time > tau {
                break;
            }
            w.log.records.push(Record::new(Kind::Node, n));
            i += 1;
        }
        i
    }

    /// Logs the fragments detached before `tau` (they follow every crack at their time).
    pub(super) fn flush_detached(&mut self, tau: f64) {
        let w = &mut self.world;
        if w.detached.first().is_some_and(|&r| w.time_of(r) < tau) {
            // In body order: a crack that leaves the split-off side as the main body
            // detaches the older body, so ids need not arrive in order.
            sort_by_key(&mut w.detached, |r| u128::from(r.bits()));
            w.log.records.append(&mut w.detached);
        }
    }
}
