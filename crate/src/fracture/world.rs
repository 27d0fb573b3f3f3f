//! Everything derived from the strikes: what each node, edge and cell has come to.

use crate::events::{Kind, Log, Record};
use crate::nonmax::NonMax;
use crate::pattern::Pattern;
use crate::union_find::UnionFind;

use super::bit_set::BitSet;
use super::bodies::Body;
use super::key::Keyed;

/// A node reached by a strike at a distance (a linked list per node).
#[derive(Clone, Copy, Debug)]
pub(super) struct Hit {
    pub(super) strike: u32,
    pub(super) dist: f64,
    /// The node's hit before this one.
    pub(super) next: Option<NonMax>,
}

/// The hits on one node, latest first.
pub(super) struct Hits<'a> {
    hits: &'a [Hit],
    next: Option<NonMax>,
}

impl<'a> Hits<'a> {
    /// The list in `hits` that starts at `head` (a node's [`NodeState::hits`]).
    pub(super) fn new(hits: &'a [Hit], head: Option<NonMax>) -> Hits<'a> {
        Hits { hits, next: head }
    }
}

impl Iterator for Hits<'_> {
    type Item = Hit;
    fn next(&mut self) -> Option<Hit> {
        let hit = self.hits[self.next?.get() as usize];
        self.next = hit.next;
        Some(hit)
    }
}

/// What the Dijkstra and the queries read of a node, side by side (one cache line).
#[derive(Clone, Copy, Debug)]
pub(super) struct NodeState {
    /// When it was first reached (∞ until then).
    pub(super) reached: f64,
    /// The strike that reached it first, once one has.
    pub(super) strike: Option<NonMax>,
    /// Its latest hit (the head of its list in `World::hits`).
    pub(super) hits: Option<NonMax>,
}

/// An edge's crack state, side by side.
#[derive(Clone, Copy, Debug)]
pub(super) struct EdgeState {
    /// Best known crack time (final once below the horizon).
    pub(super) crack: f64,
    /// Cracked fraction from `nodes[0]` at the moment of cracking.
    pub(super) front: f64,
}

/// Everything derived from the strikes: reset and replayed when history branches.
#[derive(Clone, Debug)]
pub(super) struct World {
    /// Per node: when it was first reached, by which strike, and its hits.
    pub(super) nodes: Vec<NodeState>,
    pub(super) hits: Vec<Hit>,
    /// Nodes first reached during the current advance.
    pub(super) fresh: Vec<u32>,
    /// Per edge: its best known crack time and front.
    pub(super) edges: Vec<EdgeState>,
    pub(super) cracked: BitSet,
    /// Crack-time candidates not yet due (the crack front's width, give or take).
    pub(super) pending: Vec<Keyed>,
    /// Scratch: the candidates due in the current advance.
    pub(super) due: Vec<Keyed>,
    /// Fragments detached at the time of the latest crack, not yet logged.
    pub(super) detached: Vec<Record>,
    /// Edges some strike has reached an end of and that had not cracked by the horizon (at
    /// the end of each advance the ones that cracked leave; `touched` keeps every edge
    /// ever reached, so none comes back).
    pub(super) open: Vec<u32>,
    pub(super) touched: BitSet,
    /// Which nodes cracked edges join, over the nodes plus one vertex per ring of the
    /// outline that the surface nodes on that ring start joined to (a ring, the beyond of
    /// it, is one face of the planar dual: a crack joining the outer rim to a hole's rim
    /// closes no loop until another crack joins them again).
    pub(super) joined: UnionFind,
    pub(super) bodies: Vec<Body>,
    pub(super) cell_body: Vec<u32>,
    pub(super) log: Log,
    pub(super) stamp: Vec<u32>,
    pub(super) stamp_gen: u32,
    /// Scratch queues of the split search, kept to avoid allocating per split.
    pub(super) queues: [Vec<u32>; 2],
    /// Strikes with nodes left to settle, in strike order.
    pub(super) active: Vec<u32>,
}

impl World {
    pub(super) fn new(p: &Pattern, anchored_cells: u32) -> World {
        let nn = p.node_count();
        let ne = p.edges().len();
        let rings = p.outline().ring_count();
        let mut joined = UnionFind::new(nn + rings);
        for r in 0..rings {
            for &n in p.rim(r) {
                joined.union(n, (nn + r) as u32);
            }
        }
        World {
            nodes: vec![
                NodeState {
                    reached: f64::INFINITY,
                    strike: None,
                    hits: None,
                };
                nn
            ],
            hits: Vec::new(),
            fresh: Vec::new(),
            edges: vec![
                EdgeState {
                    crack: f64::INFINITY,
                    front: 0.0,
                };
                ne
            ],
            cracked: BitSet::new(ne),
            pending: Vec::new(),
            due: Vec::new(),
            detached: Vec::new(),
            open: Vec::new(),
            touched: BitSet::new(ne),
            joined,
            bodies: vec![Body {
                parent: None,
                created: f64::NEG_INFINITY,
                detached: f64::INFINITY,
                area: p.cells().iter().map(|c| c.area).sum(),
                anchored: anchored_cells,
                fragment: None,
            }],
            cell_body: vec![0; p.cells().len()],
            log: Log::default(),
            stamp: vec![0; p.cells().len()],
            stamp_gen: 0,
            queues: [Vec::new(), Vec::new()],
            active: Vec::new(),
        }
    }

    /// Room for what a shattering of the whole object logs and records (every node
    /// reached, every edge cracked, every cell a fragment), so the logs grow without
    /// being copied: a strike of unlimited reach on a large body is heading there.
    pub(super) fn reserve(&mut self, p: &Pattern) {
        fn room<T>(v: &mut Vec<T>, bound: usize) {
            v.reserve(bound.saturating_sub(v.len()));
        }
        let (nodes, edges, cells) = (p.node_count(), p.edges().len(), p.cells().len());
        room(&mut self.log.records, nodes + edges + cells);
        self.log.reserve_fragments(cells, cells);
        room(&mut self.hits, nodes);
        room(&mut self.open, edges);
        room(&mut self.bodies, cells + 1);
    }

    /// When the event `r` names happened: the node's reach time, the edge's crack time,
    /// the body's detachment (each final once logged).
    pub(super) fn time_of(&self, r: Record) -> f64 {
        let id = r.id() as usize;
        match r.kind() {
            Kind::Node => self.nodes[id].reached,
            Kind::Edge => self.edges[id].crack,
            Kind::Fragment => self.bodies[id].detached,
        }
    }

    /// The hits on node `n`, latest first.
    pub(super) fn hits_on(&self, n: u32) -> Hits<'_> {
        Hits::new(&self.hits, self.nodes[n as usize].hits)
    }

    /// The body cell `c` belonged to at time `t`.
    pub(super) fn body_at(&self, c: u32, t: f64) -> u32 {
        self.ancestor(self.cell_body[c as usize], |_, body| body.created >= t)
    }

    /// Climbs from body `b` to its parent while `up(body, its record)` holds, and stops at
    /// the first body, which has no parent.
    pub(super) fn ancestor(&self, mut b: u32, up: impl Fn(u32, &Body) -> bool) -> u32 {
        loop {
            let body = &self.bodies[b as usize];
            match body.parent {
                Some(parent) if up(b, body) => b = parent.get(),
                _ => return b,
            }
        }
    }
}
