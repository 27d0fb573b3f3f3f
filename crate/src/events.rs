//! What happened, and when: the events a fracture emits for games to sync effects to.
//!
//! The log keeps one 4-byte [`Record`] per event (a full shattering logs about six per
//! cell), naming what happened, and the fragments' cells in one flat list; an [`Event`] is
//! made from its record only when asked for, through the fracture's
//! [`Events`](crate::Events) view, its time and the rest read from the node, edge or body
//! the record names (all final once logged).

use glam::DVec2;

/// One thing that happened during propagation, at world time `time`.
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    /// World time (weighted distance) at which it happened.
    pub time: f64,
    /// What happened.
    pub kind: EventKind,
}

/// The kinds of [`Event`].
#[derive(Clone, Debug, PartialEq)]
pub enum EventKind {
    /// A node was reached (separated) for the first time.
    NodeReached {
        /// The node.
        node: u32,
        /// The strike whose crack reached it first.
        strike: u32,
        /// Where the node is.
        pos: DVec2,
    },
    /// An edge cracked through.
    EdgeCracked {
        /// The edge.
        edge: u32,
        /// Where its crack closed: the meeting point of two tips (break-point model) or
        /// the edge's midpoint (node-separation model).
        point: DVec2,
    },
    /// A body broke away as a fragment.
    FragmentDetached {
        /// The body that is now a fragment.
        body: u32,
        /// The body it broke away from, which holds the rest of the cells they shared:
        /// its area and centroid now are [`Fracture::body`](crate::Fracture::body)'s.
        /// Usually the older id; when the side that broke off holds the anchors (or, with
        /// none, is the larger), that side stays the main body under the new id and the
        /// fragment keeps the old one.
        parent: u32,
        /// The strike whose crack split it off: of the strikes that reached the cracked
        /// edge's ends, the one that first reached the end reached later (the end whose
        /// arrival completed the crack).
        strike: u32,
        /// Its cells.
        cells: Vec<u32>,
        /// Its area.
        area: f64,
        /// Its centroid.
        centroid: DVec2,
    },
}

impl EventKind {
    /// The event's name in the state format.
    pub fn name(&self) -> &'static str {
        match self {
            EventKind::NodeReached { .. } => "node_reached",
            EventKind::EdgeCracked { .. } => "edge_cracked",
            EventKind::FragmentDetached { .. } => "fragment_detached",
        }
    }
}

/// Ids are below 2³⁰ (a pattern has at most a few million nodes, edges and bodies), so the
/// kind fits in the top two bits of the tag.
const ID_BITS: u32 = 30;

/// What a logged event is, the rank that orders events at the same time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Node = 0,
    Edge = 1,
    Fragment = 2,
}

/// One event as logged: `kind << 30 | id`, so records order as (kind, id), the log's
/// order among events at one time. Its time is the node's reach time, the edge's crack
/// time or the body's detachment time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Record(u32);

impl Record {
    pub fn new(kind: Kind, id: u32) -> Record {
        debug_assert!(id < 1 << ID_BITS, "an id of 30 bits: {id}");
        Record((kind as u32) << ID_BITS | id)
    }
    pub fn kind(self) -> Kind {
        match self.0 >> ID_BITS {
            0 => Kind::Node,
            1 => Kind::Edge,
            _ => Kind::Fragment,
        }
    }
    pub fn id(self) -> u32 {
        self.0 & ((1 << ID_BITS) - 1)
    }
    /// The record as one integer, ordered as the records are.
    pub fn bits(self) -> u32 {
        self.0
    }
}

/// Where a fragment came from: the body it broke away from and the strike that did it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Origin {
    pub parent: u32,
    pub strike: u32,
}

/// The event log: records in (time, kind, id) order and the detached fragments' cells
/// and origins.
#[derive(Clone, Debug)]
pub(crate) struct Log {
    pub records: Vec<Record>,
    /// The cells of every fragment, one list after the other.
    cells: Vec<u32>,
    /// Where each fragment's cells start in `cells`, and where the last one ends.
    starts: Vec<u32>,
    /// Each fragment's origin.
    origins: Vec<Origin>,
}

impl Default for Log {
    fn default() -> Log {
        Log {
            records: Vec::new(),
            cells: Vec::new(),
            starts: vec![0],
            origins: Vec::new(),
        }
    }
}

impl Log {
    /// Files a fragment's cells and origin; returns its index for the record's `aux`.
    pub fn add_fragment(&mut self, cells: impl IntoIterator<Item = u32>, origin: Origin) -> u32 {
        self.cells.extend(cells);
        self.starts.push(self.cells.len() as u32);
        self.origins.push(origin);
        (self.starts.len() - 2) as u32
    }

    /// Room for `fragments` more fragments of `cells` cells in all.
    pub fn reserve_fragments(&mut self, fragments: usize, cells: usize) {
        self.cells.reserve(cells);
        self.starts.reserve(fragments);
        self.origins.reserve(fragments);
    }

    /// The cells of fragment `i`.
    pub fn cells(&self, i: u32) -> &[u32] {
        &self.cells[self.starts[i as usize] as usize..self.starts[i as usize + 1] as usize]
    }

    /// Where fragment `i` came from.
    pub fn origin(&self, i: u32) -> Origin {
        self.origins[i as usize]
    }

    pub fn heap_bytes(&self) -> usize {
        self.records.capacity() * std::mem::size_of::<Record>()
            + (self.cells.capacity() + self.starts.capacity()) * 4
            + self.origins.capacity() * std::mem::size_of::<Origin>()
    }
}
