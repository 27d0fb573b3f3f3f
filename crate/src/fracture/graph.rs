//! The crack graph laid out for the strikes' Dijkstra.

use std::ops::Range;

use glam::DVec2;

use crate::pattern::Pattern;

/// One end of an edge seen from a node: the node at the other end and the edge, packed as
/// `edge << 1 | back` where `back` says the link runs from `nodes[1]` to `nodes[0]`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Link {
    /// The node at the other end.
    pub(super) to: u32,
    tag: u32,
}

impl Link {
    /// The edge.
    pub(super) fn edge(self) -> u32 {
        self.tag >> 1
    }
    /// Whether the link runs from the edge's `nodes[1]` to its `nodes[0]`.
    pub(super) fn back(self) -> bool {
        self.tag & 1 == 1
    }
}

/// The crack graph laid out for the Dijkstra: each node's links side by side, and each
/// edge's vector `nodes[1] − nodes[0]` with its length, so relaxing an edge reads one
/// link and one edge record instead of the edge, both end points and the edge list.
/// Running an edge backwards negates the vector, which IEEE arithmetic does exactly, so
/// the weights are bit for bit those computed from the points.
#[derive(Clone, Debug)]
pub(super) struct Graph {
    starts: Vec<u32>,
    links: Vec<Link>,
    /// Per edge: `[dx, dy, length]`.
    geometry: Vec<[f64; 3]>,
}

impl Graph {
    pub(super) fn new(p: &Pattern) -> Graph {
        let nn = p.node_count();
        let mut starts = Vec::with_capacity(nn + 1);
        let mut links = Vec::with_capacity(2 * p.edges().len());
        starts.push(0);
        for n in 0..nn as u32 {
            for &e in p.node_edges(n) {
                let [a, b] = p.edges()[e as usize].nodes;
                let back = a != n;
                links.push(Link {
                    to: if back { a } else { b },
                    tag: e << 1 | back as u32,
                });
            }
            starts.push(links.len() as u32);
        }
        let geometry = p
            .edges()
            .iter()
            .map(|e| {
                let d = p.node(e.nodes[1]) - p.node(e.nodes[0]);
                [d.x, d.y, e.length]
            })
            .collect();
        Graph {
            starts,
            links,
            geometry,
        }
    }

    /// Where node `n`'s links are in [`Graph::link`]'s numbering.
    pub(super) fn link_range(&self, n: u32) -> Range<usize> {
        self.starts[n as usize] as usize..self.starts[n as usize + 1] as usize
    }

    /// Link `i`.
    pub(super) fn link(&self, i: usize) -> Link {
        self.links[i]
    }

    /// The cosine between edge `e` run forwards (or `back`wards) and `direction`, and the
    /// edge's length.
    pub(super) fn slant(&self, e: u32, back: bool, direction: DVec2) -> (f64, f64) {
        let [x, y, length] = self.geometry[e as usize];
        let d = if back {
            DVec2::new(-x, -y)
        } else {
            DVec2::new(x, y)
        };
        ((d.dot(direction) / length).clamp(-1.0, 1.0), length)
    }

    pub(super) fn heap_bytes(&self) -> usize {
        self.starts.capacity() * 4
            + self.links.capacity() * std::mem::size_of::<Link>()
            + self.geometry.capacity() * 24
    }
}
