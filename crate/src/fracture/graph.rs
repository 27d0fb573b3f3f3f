//! The crack graph laid out for the strikes' Dijkstra, with the links along the surface
//! that reach the corners (see [`surface_links`]).

use std::ops::Range;

use glam::DVec2;

use crate::pattern::Pattern;
use crate::sort::sort_by_key;
use crate::union_find::UnionFind;

/// One end of an edge seen from a node: the node at the other end and the edge, packed as
/// `edge << 1 | back` where `back` says the link runs from `nodes[1]` to `nodes[0]`.
/// Edges from the pattern's edge count on are surface links (see [`Graph::along_surface`]).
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
    /// Per edge, then per surface link: `[dx, dy, length]`.
    geometry: Vec<[f64; 3]>,
    /// The pattern's edge count: link edges from here on are surface links.
    edge_count: u32,
    /// Per surface link: the cell whose side the outline it runs along is.
    surface_cells: Vec<u32>,
}

/// A link along the outline from one surface node to the next on its ring.
struct SurfaceLink {
    from: u32,
    to: u32,
    cell: u32,
}

/// The links along the surface that make every part of the crack graph reachable.
///
/// The outline is not a crack path, so a part of the graph that touches no other part —
/// a Voronoi edge that cuts a corner off on its own, edges across a neck — would be
/// reached by no strike from elsewhere, and the cells it bounds could never break off.
/// So a crack that reaches the surface runs on along it into such a part: where two
/// surface nodes next to each other on a ring lie in different parts of the graph, a
/// link runs from each to the other if that other is not in the main part (the one with
/// the most nodes), along the chord between them, weighted as an edge of that length.
/// A link never leads into the main part, so strikes that start there reach its nodes
/// as they would without links; a link carries a strike's front but never cracks, and
/// a strike takes it only if the cell along that stretch of outline is in the struck
/// body.
fn surface_links(p: &Pattern) -> Vec<SurfaceLink> {
    let nn = p.node_count();
    let mut parts = UnionFind::new(nn);
    for e in p.edges() {
        parts.union(e.nodes[0], e.nodes[1]);
    }
    // The main part: the most nodes, ties to the one with the lowest node.
    let mut size = vec![0u32; nn];
    for n in 0..nn as u32 {
        size[parts.find(n) as usize] += 1;
    }
    let main = (0..nn as u32).max_by_key(|&n| (size[n as usize], std::cmp::Reverse(n)));
    let mut links = Vec::new();
    for r in 0..p.outline().ring_count() {
        let (rim, cells) = (p.rim(r), p.rim_cells(r));
        for i in 0..rim.len() {
            let (a, b, cell) = (rim[i], rim[(i + 1) % rim.len()], cells[i]);
            let (pa, pb) = (parts.find(a), parts.find(b));
            if pa == pb {
                continue;
            }
            for (from, to, part) in [(a, b, pb), (b, a, pa)] {
                if Some(part) != main {
                    links.push(SurfaceLink { from, to, cell });
                }
            }
        }
    }
    links
}

impl Graph {
    pub(super) fn new(p: &Pattern) -> Graph {
        let nn = p.node_count();
        let edge_count = p.edges().len() as u32;
        let mut surface = surface_links(p);
        sort_by_key(&mut surface, |l| u128::from(l.from));
        let mut starts = Vec::with_capacity(nn + 1);
        let mut links = Vec::with_capacity(2 * p.edges().len() + surface.len());
        starts.push(0);
        let mut next_surface = 0;
        for n in 0..nn as u32 {
            for &e in p.node_edges(n) {
                let [a, b] = p.edges()[e as usize].nodes;
                let back = a != n;
                links.push(Link {
                    to: if back { a } else { b },
                    tag: e << 1 | back as u32,
                });
            }
            while surface.get(next_surface).is_some_and(|l| l.from == n) {
                let e = edge_count + next_surface as u32;
                links.push(Link {
                    to: surface[next_surface].to,
                    tag: e << 1,
                });
                next_surface += 1;
            }
            starts.push(links.len() as u32);
        }
        let chord = |from: u32, to: u32| {
            let d = p.node(to) - p.node(from);
            [d.x, d.y, p.node(from).distance(p.node(to))]
        };
        let geometry = p
            .edges()
            .iter()
            .map(|e| {
                let d = p.node(e.nodes[1]) - p.node(e.nodes[0]);
                [d.x, d.y, e.length]
            })
            .chain(surface.iter().map(|l| chord(l.from, l.to)))
            .collect();
        Graph {
            starts,
            links,
            geometry,
            edge_count,
            surface_cells: surface.iter().map(|l| l.cell).collect(),
        }
    }

    /// For a surface link, the cell along the stretch of outline it runs by; `None` for
    /// an edge of the pattern.
    pub(super) fn along_surface(&self, e: u32) -> Option<u32> {
        let i = e.checked_sub(self.edge_count)?;
        Some(self.surface_cells[i as usize])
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
            + self.surface_cells.capacity() * 4
    }
}
