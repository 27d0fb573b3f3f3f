//! The events of a fracture's log as a view that makes each [`Event`] when it is read:
//! the position of a node, the point where an edge's crack closed (its front is final once
//! cracked), a fragment's area and centroid from its cells.

use std::fmt;
use std::ops::Range;

use crate::events::{Event, EventKind, Kind};

use super::{Fracture, Model};

/// Events of a fracture's log, in time order: a view that makes each [`Event`] when it
/// is read (from [`Fracture::events`] and [`Fracture::drain_events`]).
#[derive(Clone)]
pub struct Events<'a> {
    fracture: &'a Fracture,
    range: Range<usize>,
}

impl<'a> Events<'a> {
    fn new(fracture: &'a Fracture, range: Range<usize>) -> Events<'a> {
        Events { fracture, range }
    }
    /// How many events.
    pub fn len(&self) -> usize {
        self.range.len()
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.range.is_empty()
    }
    /// The `i`th event, if there are more than `i`.
    pub fn get(&self, i: usize) -> Option<Event> {
        (i < self.len()).then(|| self.fracture.logged(self.range.start + i))
    }
    /// The last event.
    pub fn last(&self) -> Option<Event> {
        self.len().checked_sub(1).and_then(|i| self.get(i))
    }
    /// The events from the `i`th on (none if there are `i` or fewer).
    pub fn since(&self, i: usize) -> Events<'a> {
        let start = (self.range.start + i).min(self.range.end);
        Events::new(self.fracture, start..self.range.end)
    }
    /// The events in order.
    pub fn iter(&self) -> EventIter<'a> {
        EventIter {
            fracture: self.fracture,
            range: self.range.clone(),
        }
    }
    /// The events collected.
    pub fn to_vec(&self) -> Vec<Event> {
        self.iter().collect()
    }
}

impl fmt::Debug for Events<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl<'a> IntoIterator for Events<'a> {
    type Item = Event;
    type IntoIter = EventIter<'a>;
    fn into_iter(self) -> EventIter<'a> {
        EventIter {
            fracture: self.fracture,
            range: self.range,
        }
    }
}

impl<'a> IntoIterator for &Events<'a> {
    type Item = Event;
    type IntoIter = EventIter<'a>;
    fn into_iter(self) -> EventIter<'a> {
        self.iter()
    }
}

/// An iterator over [`Events`].
#[derive(Clone, Debug)]
pub struct EventIter<'a> {
    fracture: &'a Fracture,
    range: Range<usize>,
}

impl Iterator for EventIter<'_> {
    type Item = Event;
    fn next(&mut self) -> Option<Event> {
        self.range.next().map(|i| self.fracture.logged(i))
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        self.range.size_hint()
    }
    fn nth(&mut self, n: usize) -> Option<Event> {
        self.range.nth(n).map(|i| self.fracture.logged(i))
    }
}

impl DoubleEndedIterator for EventIter<'_> {
    fn next_back(&mut self) -> Option<Event> {
        self.range.next_back().map(|i| self.fracture.logged(i))
    }
}

impl ExactSizeIterator for EventIter<'_> {}

impl Fracture {
    /// How many events have happened by now (a prefix of the log).
    pub(super) fn emitted(&self) -> usize {
        let t = self.time();
        let w = &self.world;
        w.log.records.partition_point(|&r| w.time_of(r) < t)
    }

    /// Every event so far, in time order.
    pub fn events(&self) -> Events<'_> {
        Events::new(self, 0..self.emitted())
    }

    /// The events since the last call (after seeking back, events replay when time
    /// passes them again).
    pub fn drain_events(&mut self) -> Events<'_> {
        let end = self.emitted();
        let start = self.drained.min(end);
        self.drained = end;
        Events::new(self, start..end)
    }

    /// Event `i` of the log, made from its record.
    fn logged(&self, i: usize) -> Event {
        let r = self.world.log.records[i];
        let id = r.id();
        let time = self.world.time_of(r);
        let kind = match r.kind() {
            Kind::Node => EventKind::NodeReached {
                node: id,
                strike: self.world.nodes[id as usize]
                    .strike
                    .expect("a node reached has its strike")
                    .get(),
                pos: self.pattern.node(id),
            },
            Kind::Edge => {
                let [a, b] = self.pattern.edges()[id as usize].nodes;
                let (pa, pb) = (self.pattern.node(a), self.pattern.node(b));
                // The front is final once the edge has cracked.
                let point = match self.model {
                    Model::Nodes => (pa + pb) * 0.5,
                    Model::BreakPoints => pa + (pb - pa) * self.world.edges[id as usize].front,
                };
                EventKind::EdgeCracked { edge: id, point }
            }
            Kind::Fragment => {
                let index = self.world.bodies[id as usize]
                    .fragment
                    .expect("a fragment logged has its index")
                    .get();
                let cells = self.world.log.cells(index).to_vec();
                let (area, centroid) = self.area_centroid(&cells);
                let origin = self.world.log.origin(index);
                EventKind::FragmentDetached {
                    body: id,
                    parent: origin.parent,
                    strike: origin.strike,
                    cells,
                    area,
                    centroid,
                }
            }
        };
        Event { time, kind }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fracture::Options;

    #[test]
    fn the_event_view_reads_the_log_every_way_alike() {
        let square = [[0.0, 0.0], [300.0, 0.0], [300.0, 300.0], [0.0, 300.0]];
        for model in [Model::Nodes, Model::BreakPoints] {
            let options = Options {
                cell_size: 15.0,
                model,
                step_size: 15.0,
                ..Options::default()
            };
            let mut f = Fracture::new(&square, &options).unwrap();
            f.strike([150.0, 290.0], [0.0, -1.0], None).unwrap();
            let mut drained = Vec::new();
            while f.time() < 800.0 {
                f.step();
                drained.extend(f.drain_events());
            }
            let all = f.events().to_vec();
            assert!(all.len() > 1000, "{model:?}: {} events", all.len());
            assert_eq!(drained, all, "{model:?}: drained in steps");
            let view = f.events();
            assert_eq!(view.len(), all.len());
            assert_eq!(view.last().as_ref(), all.last());
            assert_eq!(view.get(all.len()), None);
            for i in [0, 1, all.len() / 3, all.len() - 1] {
                assert_eq!(view.get(i).as_ref(), Some(&all[i]), "{model:?}: event {i}");
                assert_eq!(view.since(i).to_vec(), all[i..], "{model:?}: since {i}");
                assert_eq!(view.iter().nth(i).as_ref(), Some(&all[i]));
            }
            assert!(view.since(all.len() + 5).is_empty());
            let back: Vec<Event> = view.iter().rev().collect();
            assert!(back.iter().rev().eq(all.iter()), "{model:?}: backwards");
            // Every kind is there, and the records make the same events as the queries.
            let mut fragments = 0;
            for ev in &all {
                match &ev.kind {
                    EventKind::NodeReached { node, pos, .. } => {
                        assert_eq!(f.node_reached_at(*node), Some(ev.time));
                        assert_eq!(*pos, f.pattern().node(*node));
                    }
                    EventKind::EdgeCracked { edge, .. } => {
                        assert_eq!(f.edge_cracked_at(*edge), Some(ev.time));
                    }
                    EventKind::FragmentDetached {
                        cells,
                        area,
                        centroid,
                        ..
                    } => {
                        fragments += 1;
                        assert!(cells.is_sorted() && !cells.is_empty());
                        assert_eq!((*area, *centroid), f.area_centroid(cells));
                    }
                }
            }
            assert_eq!(fragments + 1, f.body_count(), "{model:?}");
        }
    }
}
