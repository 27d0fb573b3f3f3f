//! The planar arrangement "crack graph edges + the outline's rings split at the surface
//! nodes" as half-edges, and its faces: the faces beyond the rings — the outer face
//! around the outer ring, and each hole's inside — are not the object's; every other face
//! is a cell.

use glam::DVec2;

use super::arrangement_error;
use super::clip::Graph;
use super::pieces::flat_map_pieces;
use crate::error::Error;
use crate::outline::Outline;
use crate::pattern::area_centroid;
use crate::pattern::csr::csr;
use crate::pattern::rims::Rims;
use crate::sort::{f64_key, sort_by_key};

/// The arrangement's half-edges in twin pairs (2k, 2k+1): the graph's edges first (2e
/// runs along edge e, 2e + 1 back), then the outline's pieces, each with the object on
/// the left of 2k (rings run with the object on their left) and outside on the left of
/// 2k + 1.
pub(super) struct HalfEdges {
    /// The point each half-edge starts at.
    pub origin: Vec<u32>,
    /// The half-edge after each one around the face on its left.
    pub next: Vec<u32>,
    /// The number of the graph's half-edges (twice its edges): the outline's come after.
    graph_len: u32,
    /// The surface nodes along each ring, in its order (see [`Rims`]), and the half-edge
    /// leaving each along the ring.
    pub rims: Rims,
    pub rim_half: Vec<u32>,
}

/// A face of the arrangement.
#[derive(Clone, Copy)]
pub(super) struct Face {
    /// The site on the left of its first half-edge along the graph; 0 for a face with no
    /// graph edge (the whole outline, the one cell of a single site).
    pub site: u32,
    /// A half-edge of its boundary, where its walk starts.
    pub first: u32,
    pub area: f64,
    pub centroid: DVec2,
    /// Whether it lies beyond a ring (around the outer one or inside a hole): not a cell.
    pub outside: bool,
}

/// The faces, and the face on the left of each half-edge (every half-edge has one once
/// the walk succeeds).
pub(super) struct Faces {
    pub faces: Vec<Face>,
    pub face_of: Vec<Option<u32>>,
}

impl HalfEdges {
    /// The half-edges of `graph`, whose `points` are its `node_count` nodes followed by the
    /// corners of `outline`. Sorts each outline edge's surface nodes along it.
    pub fn new(graph: &mut Graph, outline: &Outline, node_count: u32) -> HalfEdges {
        let nc = graph.splits.len() as u32;
        let ne = graph.edges.len();
        let mut origin: Vec<u32> = Vec::with_capacity(2 * ne + 2 * (nc as usize) + 16);
        for &(u, v) in &graph.edges {
            origin.extend([u, v]);
        }
        let mut rims = Rims {
            starts: vec![0],
            ..Rims::default()
        };
        let mut rim_half = Vec::new();
        for r in 0..outline.ring_count() {
            for i in outline.ring_corners(r) {
                let splits = &mut graph.splits[i as usize];
                sort_by_key(splits, |x| u128::from(f64_key(x.0)) << 32 | u128::from(x.1));
                let mut prev = node_count + i;
                for &(_, n) in splits.iter() {
                    origin.extend([prev, n]);
                    prev = n;
                    rims.nodes.push(n);
                    rim_half.push(origin.len() as u32); // the next piece starts at n
                }
                origin.extend([prev, node_count + outline.edge_end(i)]);
            }
            rims.starts.push(rims.nodes.len() as u32);
        }
        let next = successors(&graph.points, &origin);
        HalfEdges {
            origin,
            next,
            graph_len: 2 * ne as u32,
            rims,
            rim_half,
        }
    }

    /// The number of half-edges.
    pub fn len(&self) -> usize {
        self.origin.len()
    }

    /// Whether half-edge `h` runs along the outline with the object on its right.
    fn faces_outside(&self, h: u32) -> bool {
        h >= self.graph_len && h & 1 == 1
    }
}

/// The successor of each half-edge around the face on its left. The outgoing half-edges
/// of each point are sorted counter-clockwise by (pseudo-angle, half-edge): a point has
/// ~3, so an insertion sort. The face on the left of a half-edge then continues with the
/// one just clockwise of its twin around its end: for the sorted half-edges `s` of a
/// point, `next(twin(s[k])) = s[k - 1]`.
fn successors(points: &[DVec2], origin: &[u32]) -> Vec<u32> {
    let np = points.len();
    let (out_starts, out) = csr(np, origin.iter().enumerate().map(|(h, &o)| (o, h as u32)));
    // The points in pieces, each giving (half-edge, its successor) pairs.
    let pairs = flat_map_pieces(np, |range| {
        let mut pairs =
            Vec::with_capacity(out_starts[range.end] as usize - out_starts[range.start] as usize);
        let mut keys: Vec<(f64, u32)> = Vec::new();
        for p in range {
            sorted_around(
                points,
                origin,
                &out[out_starts[p] as usize..out_starts[p + 1] as usize],
                p,
                &mut keys,
            );
            let deg = keys.len();
            for (k, &(_, h)) in keys.iter().enumerate() {
                pairs.push((h ^ 1, keys[if k == 0 { deg - 1 } else { k - 1 }].1));
            }
        }
        pairs
    });
    let mut next = vec![0u32; origin.len()];
    for (h, n) in pairs {
        next[h as usize] = n;
    }
    next
}

/// The half-edges `slice` leaving point `p`, sorted counter-clockwise by (pseudo-angle,
/// half-edge) into `keys`.
fn sorted_around(
    points: &[DVec2],
    origin: &[u32],
    slice: &[u32],
    p: usize,
    keys: &mut Vec<(f64, u32)>,
) {
    let o = points[p];
    keys.clear();
    keys.extend(
        slice
            .iter()
            .map(|&h| (pseudo_angle(points[origin[h as usize ^ 1] as usize] - o), h)),
    );
    for i in 1..keys.len() {
        let key = keys[i];
        let mut j = i;
        while j > 0
            && key
                .0
                .total_cmp(&keys[j - 1].0)
                .then(key.1.cmp(&keys[j - 1].1))
                .is_lt()
        {
            keys[j] = keys[j - 1];
            j -= 1;
        }
        keys[j] = key;
    }
}

/// A pseudo-angle of `d` in `[0, 4)`, increasing counter-clockwise from +x; no trigonometry.
fn pseudo_angle(d: DVec2) -> f64 {
    let p = d.y / (d.x.abs() + d.y.abs());
    if d.x < 0.0 {
        2.0 - p
    } else if d.y < 0.0 {
        4.0 + p
    } else {
        p
    }
}

impl Faces {
    /// Walks every face of the arrangement of `graph` once. Errors if the walks do not
    /// close up, there is not one face beyond each of the outline's `rings`, or a face
    /// inside has no area (rounding in a degenerate arrangement).
    pub fn walk(half: &HalfEdges, graph: &Graph, rings: usize) -> Result<Faces, Error> {
        let nh = half.len();
        // Half-edges 2e and 2e + 1 run along graph edge e; the rest along the outline.
        let left_site = |h: u32| {
            graph
                .edge_sites
                .get(h as usize / 2)
                .map(|s| s[h as usize & 1])
        };
        let mut face_of = vec![None; nh];
        let mut faces: Vec<Face> = Vec::new();
        let mut walk: Vec<u32> = Vec::new();
        let mut beyond = 0;
        for start in 0..nh as u32 {
            if face_of[start as usize].is_some() {
                continue;
            }
            walk.clear();
            let mut h = start;
            let mut site = None;
            let mut outside = false;
            loop {
                if walk.len() > nh || face_of[h as usize].is_some() {
                    return Err(arrangement_error("the Voronoi arrangement is inconsistent"));
                }
                face_of[h as usize] = Some(faces.len() as u32);
                walk.push(half.origin[h as usize]);
                site = site.or_else(|| left_site(h));
                outside |= half.faces_outside(h);
                h = half.next[h as usize];
                if h == start {
                    break;
                }
            }
            let (area, centroid) = area_centroid(&graph.points, &walk);
            if outside {
                beyond += 1;
            } else if area <= 0.0 {
                return Err(arrangement_error(
                    "the Voronoi arrangement has a face of no area",
                ));
            }
            faces.push(Face {
                site: site.unwrap_or(0),
                first: start,
                area,
                centroid,
                outside,
            });
        }
        if beyond > rings {
            return Err(arrangement_error(
                "the Voronoi arrangement has more than one outer face",
            ));
        }
        if beyond < rings {
            return Err(arrangement_error(
                "a face of the Voronoi arrangement runs both inside and outside the outline",
            ));
        }
        Ok(Faces { faces, face_of })
    }
}
