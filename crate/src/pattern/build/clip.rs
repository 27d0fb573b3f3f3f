//! The Voronoi segments cut against the outline: the pieces inside are the crack graph's
//! edges, their ends its nodes — Voronoi vertices inside, and surface nodes where a
//! segment crosses the outline.

use glam::DVec2;

use super::pieces::flat_map_pieces;
use super::voronoi::{End, Seg, Voronoi};
use crate::outline::{Crossing, Outline};
use crate::sort::{f64_key, sort_by_key};

/// The crack graph as clipping leaves it, numbered in the order it was found.
pub(super) struct Graph {
    pub points: Vec<DVec2>,
    pub surface: Vec<bool>,
    /// Edges, and the sites on the left of each direction.
    pub edges: Vec<(u32, u32)>,
    pub edge_sites: Vec<[u32; 2]>,
    /// Per outline edge: (parameter, node) of the surface nodes on it.
    pub splits: Vec<Vec<(f64, u32)>>,
}

/// Where a Voronoi segment lies against the outline.
#[derive(Clone, Copy)]
enum Place {
    /// Wholly inside, between two Voronoi vertices (by face index): an edge as it is.
    Inside(u32, u32),
    /// Wholly outside (or unbounded and away from the outline): nothing of it is kept.
    Outside,
    /// Near the outline: cut against it.
    Across,
}

/// What clipping reuses from one segment to the next.
struct Scratch {
    /// The node made at each Voronoi vertex, once made.
    vertex_node: Vec<Option<u32>>,
    /// The segment's crossings with the outline, in order along it, and the node made at
    /// each, once made.
    crossings: Vec<Crossing>,
    crossing_node: Vec<Option<u32>>,
    /// The segment's ends and crossings, with their parameters along it.
    stops: Vec<(f64, End)>,
}

impl Graph {
    /// No nodes, no edges: the graph of a pattern with a single site.
    pub fn empty(outline: &Outline) -> Graph {
        Graph {
            points: Vec::new(),
            surface: Vec::new(),
            edges: Vec::new(),
            edge_sites: Vec::new(),
            splits: vec![Vec::new(); outline.corners().len()],
        }
    }

    /// The pieces of `voronoi`'s segments inside `outline`.
    pub fn clip(outline: &Outline, voronoi: &Voronoi) -> Graph {
        let mut graph = Graph::empty(outline);
        let mut scratch = Scratch {
            vertex_node: vec![None; voronoi.face_count()],
            crossings: Vec::new(),
            crossing_node: Vec::new(),
            stops: Vec::new(),
        };
        // Where each segment lies, found in pieces; the graph is then made in order.
        let places = flat_map_pieces(voronoi.segment_count(), |segments| {
            segments
                .map(|i| {
                    let s = voronoi.segment_at(i);
                    match s.ends {
                        _ if outline.near_boundary(s.p, s.q) => Place::Across,
                        [End::Vertex(f), End::Vertex(g)] if outline.contains((s.p + s.q) * 0.5) => {
                            Place::Inside(f, g)
                        }
                        _ => Place::Outside,
                    }
                })
                .collect()
        });
        for (i, place) in places.into_iter().enumerate() {
            match place {
                Place::Outside => {}
                Place::Inside(f, g) => {
                    let u = graph.vertex_node(&mut scratch.vertex_node, voronoi, f);
                    let v = graph.vertex_node(&mut scratch.vertex_node, voronoi, g);
                    graph.push_edge(u, v, voronoi.segment_at(i).sites);
                }
                Place::Across => graph.cut(outline, voronoi, &voronoi.segment_at(i), &mut scratch),
            }
        }
        graph
    }

    /// Adds the pieces of `s` inside `outline`, between its crossings with it.
    fn cut(&mut self, outline: &Outline, voronoi: &Voronoi, s: &Seg, scratch: &mut Scratch) {
        let Scratch {
            vertex_node,
            crossings: xs,
            crossing_node,
            stops,
        } = scratch;
        outline.crossings(s.p, s.q, xs);
        sort_by_key(xs, |x| u128::from(f64_key(x.t)) << 32 | u128::from(x.edge));
        crossing_node.clear();
        crossing_node.resize(xs.len(), None);
        stops.clear();
        stops.push((0.0, s.ends[0]));
        stops.extend(xs.iter().enumerate().map(|(i, x)| (x.t, End::Crossing(i))));
        stops.push((1.0, s.ends[1]));
        let at = |end: End, t: f64| match end {
            End::Crossing(i) => xs[i].point,
            _ => s.p + (s.q - s.p) * t,
        };
        for w in stops.windows(2) {
            let ((t0, e0), (t1, e1)) = (w[0], w[1]);
            let (p0, p1) = (at(e0, t0), at(e1, t1));
            if p0 == p1 || !outline.contains(s.p + (s.q - s.p) * ((t0 + t1) * 0.5)) {
                continue;
            }
            let mut node = |end: End, g: &mut Graph| match end {
                End::Vertex(f) => Some(g.vertex_node(vertex_node, voronoi, f)),
                End::Far => None,
                End::Crossing(i) => Some(g.crossing_node(crossing_node, xs, i)),
            };
            if let (Some(u), Some(v)) = (node(e0, self), node(e1, self)) {
                self.push_edge(u, v, s.sites);
            }
        }
    }

    pub(super) fn add_node(&mut self, p: DVec2, surface: bool) -> u32 {
        self.points.push(p);
        self.surface.push(surface);
        (self.points.len() - 1) as u32
    }

    /// The node at Voronoi vertex `f`, made on first use.
    fn vertex_node(&mut self, made: &mut [Option<u32>], voronoi: &Voronoi, f: u32) -> u32 {
        *made[f as usize].get_or_insert_with(|| self.add_node(voronoi.vertex(f), false))
    }

    /// The surface node at crossing `i`, made on first use.
    fn crossing_node(&mut self, made: &mut [Option<u32>], crossings: &[Crossing], i: usize) -> u32 {
        *made[i].get_or_insert_with(|| self.surface_node(&crossings[i]))
    }

    /// A new surface node at crossing `x`, noted on its outline edge.
    pub(super) fn surface_node(&mut self, x: &Crossing) -> u32 {
        let id = self.add_node(x.point, true);
        self.splits[x.edge as usize].push((x.s, id));
        id
    }

    pub(super) fn push_edge(&mut self, u: u32, v: u32, sites: [u32; 2]) {
        self.edges.push((u, v));
        self.edge_sites.push(sites);
    }
}
