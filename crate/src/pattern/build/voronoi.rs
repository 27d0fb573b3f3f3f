//! The Voronoi diagram of the sites as the dual of spade's Delaunay triangulation: one
//! segment per Delaunay edge, its ends Voronoi vertices (circumcentres) or points far
//! outside the object for the unbounded edges.

use glam::DVec2;
use spade::{DelaunayTriangulation, HasPosition, Point2, Triangulation};

use super::pieces::flat_map_pieces;

use crate::error::Error;
use crate::outline::Outline;

/// A Voronoi segment before clipping.
pub(super) struct Seg {
    /// The sites on its left and on its right.
    pub sites: [u32; 2],
    pub p: DVec2,
    pub q: DVec2,
    pub ends: [End; 2],
}

/// One end of a Voronoi segment, or a stop along it while clipping.
#[derive(Clone, Copy)]
pub(super) enum End {
    /// The circumcentre of a Delaunay face (a Voronoi vertex), by face index.
    Vertex(u32),
    /// A point far outside the object, ending an unbounded Voronoi edge.
    Far,
    /// The `i`-th crossing with the outline.
    Crossing(usize),
}

/// A Delaunay edge a→b and the faces on either side of it. Its Voronoi segment runs
/// along the edge's left normal, from the right face's circumcentre to the left face's,
/// so site a is on the segment's left.
#[derive(Clone, Copy)]
struct DelaunayEdge {
    sites: [u32; 2],
    /// The faces on the right and on the left, by spade's index; `None` outside the hull
    /// (the segment is unbounded on that side).
    right: Option<u32>,
    left: Option<u32>,
}

/// The Voronoi diagram of at least two sites.
pub(super) struct Voronoi<'a> {
    sites: &'a [DVec2],
    /// The circumcentre of each Delaunay face, by spade's face index.
    circumcentres: Vec<DVec2>,
    /// Each face's representative: near-coincident Voronoi vertices (cocircular sites) are
    /// merged into the lowest face index among them.
    merged: Vec<u32>,
    /// The Delaunay edges whose segments are kept.
    edges: Vec<DelaunayEdge>,
    /// An unbounded segment ends `far` plus its finite end's distance from `centre` (the
    /// outline box's centre) away from that end: well outside the object.
    centre: DVec2,
    far: f64,
}

impl<'a> Voronoi<'a> {
    /// Triangulates `sites` (at least two) and takes the dual of every Delaunay edge;
    /// `r` is the cell size. Segments of near-zero length merge their two ends.
    pub fn new(sites: &'a [DVec2], outline: &Outline, r: f64) -> Result<Voronoi<'a>, Error> {
        let verts = spade_order(sites);
        let tri: DelaunayTriangulation<SiteVertex> = DelaunayTriangulation::bulk_load(verts)
            .map_err(|e| Error::NotFinite {
                what: format!("an outline coordinate (too large to triangulate: {e:?})"),
            })?;
        let nf = tri.num_all_faces();
        // The outer face has none (zero in its place).
        let circumcentres = flat_map_pieces(nf, |faces| {
            tri.fixed_all_faces()
                .skip(faces.start)
                .take(faces.len())
                .map(|f| match tri.face(f).as_inner() {
                    Some(f) => {
                        let c = f.circumcenter();
                        DVec2::new(c.x, c.y)
                    }
                    None => DVec2::ZERO,
                })
                .collect()
        });
        let (min, max) = outline.bounds();
        let mut v = Voronoi {
            sites,
            circumcentres,
            merged: (0..nf as u32).collect(),
            edges: Vec::with_capacity(tri.num_undirected_edges()),
            centre: (min + max) * 0.5,
            far: 2.0 * (max - min).length() + r,
        };
        for e in tri.undirected_edges() {
            let d = e.as_directed();
            let (a, b) = (d.from().data().id, d.to().data().id);
            let face = |f: Option<spade::handles::FaceHandle<'_, _, _, _, _, _>>| {
                f.map(|f| f.fix().index() as u32)
            };
            let left = face(d.face().as_inner());
            let right = face(d.rev().face().as_inner());
            if let (Some(right), Some(left)) = (right, left) {
                let (p, q) = (
                    v.circumcentres[right as usize],
                    v.circumcentres[left as usize],
                );
                if (q - p).dot(v.normal(a, b)) <= 1e-9 * r {
                    let (x, y) = (find(&mut v.merged, right), find(&mut v.merged, left));
                    v.merged[x.max(y) as usize] = x.min(y);
                    continue;
                }
            }
            v.edges.push(DelaunayEdge {
                sites: [a, b],
                right,
                left,
            });
        }
        drop(tri);
        // Merged Voronoi vertices sit at their representative's circumcentre.
        for f in 0..nf as u32 {
            v.merged[f as usize] = find(&mut v.merged, f);
        }
        Ok(v)
    }

    /// The number of Delaunay faces (Voronoi vertices before merging).
    pub fn face_count(&self) -> usize {
        self.circumcentres.len()
    }

    /// The position of Voronoi vertex `f`.
    pub fn vertex(&self, f: u32) -> DVec2 {
        self.circumcentres[f as usize]
    }

    /// The number of segments.
    pub fn segment_count(&self) -> usize {
        self.edges.len()
    }

    /// Segment `i`, cut far outside the object if unbounded.
    pub fn segment_at(&self, i: usize) -> Seg {
        self.segment(self.edges[i])
    }

    /// The unit left normal of the Delaunay edge a→b: the direction of its segment.
    fn normal(&self, a: u32, b: u32) -> DVec2 {
        let (pa, pb) = (self.sites[a as usize], self.sites[b as usize]);
        (pb - pa).perp() / (pb - pa).length()
    }

    fn segment(&self, edge: DelaunayEdge) -> Seg {
        let [a, b] = edge.sites;
        let cc = &self.circumcentres;
        let n = self.normal(a, b);
        let start_far = |from: DVec2| from - n * (self.far + from.distance(self.centre));
        let end_far = |from: DVec2| from + n * (self.far + from.distance(self.centre));
        let vertex = |f: u32| {
            let m = self.merged[f as usize];
            (cc[m as usize], End::Vertex(m))
        };
        let (p, q, ends) = match (edge.right, edge.left) {
            (None, None) => {
                let m = (self.sites[a as usize] + self.sites[b as usize]) * 0.5;
                (start_far(m), end_far(m), [End::Far, End::Far])
            }
            (None, Some(lf)) => {
                let (q, end) = vertex(lf);
                (start_far(cc[lf as usize]), q, [End::Far, end])
            }
            (Some(rf), None) => {
                let (p, end) = vertex(rf);
                (p, end_far(cc[rf as usize]), [end, End::Far])
            }
            (Some(rf), Some(lf)) => {
                let ((p, e0), (q, e1)) = (vertex(rf), vertex(lf));
                (p, q, [e0, e1])
            }
        };
        Seg {
            sites: edge.sites,
            p,
            q,
            ends,
        }
    }
}

/// The representative of `x` in the union-find forest `parent`, halving the path.
fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[x as usize];
        parent[x as usize] = parent[p as usize];
        x = p;
    }
    x
}

/// A site as spade stores it: its position and its index among the sites.
#[derive(Clone, Copy, Debug)]
struct SiteVertex {
    pos: Point2<f64>,
    id: u32,
}

impl HasPosition for SiteVertex {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.pos
    }
}

/// The sites as spade vertices, in the order spade's bulk load sorts them into first: by
/// distance from their mean, farthest first, ties by x then y (spade 2.15's
/// `bulk_load_distance_fn`, with the mean summed in the same order). Spade recomputes that
/// key in each comparison, a sixth of the triangulation's instructions at 100k sites;
/// computed once here, its own sort finds the input sorted and only checks it. Should a
/// later spade order differently, it sorts as before: the triangulation cannot change.
fn spade_order(sites: &[DVec2]) -> Vec<SiteVertex> {
    let sum = sites
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p.x, y + p.y));
    let inv = 1.0 / sites.len() as f64;
    let centre = DVec2::new(sum.0 * inv, sum.1 * inv);
    // Distances are not negative, so their bits order them; inverted, farthest first.
    let mut keyed: Vec<(u64, u32)> = sites
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let d = centre - p;
            (!(d.x * d.x + d.y * d.y).to_bits(), i as u32)
        })
        .collect();
    keyed.sort_unstable_by(|a, b| {
        a.0.cmp(&b.0).then_with(|| {
            let (p, q) = (sites[a.1 as usize], sites[b.1 as usize]);
            p.x.total_cmp(&q.x).then(p.y.total_cmp(&q.y))
        })
    });
    keyed
        .into_iter()
        .map(|(_, i)| SiteVertex {
            pos: Point2::new(sites[i as usize].x, sites[i as usize].y),
            id: i,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sites_reach_spade_in_its_own_order() {
        // Sampled sites, then a whole-number grid centred on 0 whose mean is exactly 0:
        // there distances tie ((3, 4), (4, 3), (5, 0), ...) and the x/y tie-break decides.
        let o = Outline::new(&[[0.0, 0.0], [80.0, 0.0], [80.0, 50.0], [0.0, 50.0]]).unwrap();
        let (sampled, _) = crate::sampling::sample(&o, 4.0, 11, crate::Sampler::default());
        let grid: Vec<DVec2> = (-6..=6)
            .flat_map(|x| (-6..=6).map(move |y| DVec2::new(x as f64, y as f64)))
            .collect();
        check_spade_order(&sampled, 0);
        check_spade_order(&grid, 50);
    }

    fn check_spade_order(sites: &[DVec2], min_ties: usize) {
        let order = spade_order(sites);
        let mut seen = vec![false; sites.len()];
        for v in &order {
            assert!(!std::mem::replace(&mut seen[v.id as usize], true));
            assert_eq!(
                (v.pos.x, v.pos.y),
                (sites[v.id as usize].x, sites[v.id as usize].y)
            );
        }
        assert!(seen.iter().all(|&s| s));
        // The key spade's bulk load sorts by, written out independently.
        let n = sites.len() as f64;
        let mean = sites.iter().fold(DVec2::ZERO, |s, &p| s + p) * (1.0 / n);
        let key = |v: &SiteVertex| {
            let d = DVec2::new(mean.x - v.pos.x, mean.y - v.pos.y);
            (-(d.x * d.x + d.y * d.y), v.pos.x, v.pos.y)
        };
        let mut ties = 0;
        for w in order.windows(2) {
            assert!(
                key(&w[0]) < key(&w[1]),
                "{:?} before {:?}",
                key(&w[0]),
                key(&w[1])
            );
            ties += usize::from(key(&w[0]).0 == key(&w[1]).0);
        }
        assert!(ties >= min_ties, "only {ties} ties");
    }
}
