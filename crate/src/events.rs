//! What happened, and when: the events a fracture emits for games to sync effects to.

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
        /// Its cells.
        cells: Vec<u32>,
        /// Its area.
        area: f64,
        /// Its centroid.
        centroid: DVec2,
    },
}

impl EventKind {
    /// Sort rank among events at the same time, then the id that orders them.
    pub(crate) fn order_key(&self) -> (u8, u32) {
        match self {
            EventKind::NodeReached { node, .. } => (0, *node),
            EventKind::EdgeCracked { edge, .. } => (1, *edge),
            EventKind::FragmentDetached { body, .. } => (2, *body),
        }
    }

    /// The event's name in the state format.
    pub fn name(&self) -> &'static str {
        match self {
            EventKind::NodeReached { .. } => "node_reached",
            EventKind::EdgeCracked { .. } => "edge_cracked",
            EventKind::FragmentDetached { .. } => "fragment_detached",
        }
    }
}
