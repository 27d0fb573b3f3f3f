//! Building a pattern from an outline, a cell size and a seed.

mod clip; // the Voronoi segments cut against the outline: the crack graph
mod renumber; // nodes tile by tile, edges by their first node
mod voronoi; // the Delaunay triangulation's dual: Voronoi segments and their ends

use glam::DVec2;

use super::csr::{csr, row_starts};
use super::node_grid::NodeGrid;
use super::{area_centroid, Cell, Edge, Pattern};
use crate::error::Error;
use crate::outline::Outline;
use crate::sampling::{poisson_disk, SiteGrid};

use clip::Graph;
use renumber::renumber;
use voronoi::Voronoi;

const NONE: u32 = u32::MAX;

/// Hands out pattern identities: every built pattern gets a number no other pattern of
/// this process has, so caches keyed on it cannot mistake one pattern for another.
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Samples the sites and builds the pattern over them (the cell size already checked).
pub(super) fn build(outline: Outline, cell_size: f64, seed: u64) -> Result<Pattern, Error> {
    let r = cell_size;
    let (sites, site_grid) = poisson_disk(&outline, r, seed);
    let graph = if sites.len() < 2 {
        Graph::empty(&outline)
    } else {
        Graph::clip(&outline, &Voronoi::new(&sites, &outline, r)?)
    };
    finish(graph, outline, cell_size, seed, sites, site_grid)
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

/// Walks the faces of the arrangement and assembles the pattern.
fn finish(
    mut graph: Graph,
    outline: Outline,
    cell_size: f64,
    seed: u64,
    sites: Vec<DVec2>,
    site_grid: SiteGrid,
) -> Result<Pattern, Error> {
    renumber(&mut graph, &outline, cell_size);
    let node_count = graph.points.len() as u32;
    let corners = outline.points();
    let nc = corners.len() as u32;
    graph.points.extend_from_slice(corners);
    let ne = graph.edges.len();

    // Half-edges in twin pairs (2k, 2k+1): graph edges first, then outline pieces.
    let mut origin: Vec<u32> = Vec::with_capacity(2 * ne + 2 * (nc as usize) + 16);
    let mut left_site: Vec<u32> = Vec::with_capacity(origin.capacity());
    for (&(u, v), &[a, b]) in graph.edges.iter().zip(&graph.edge_sites) {
        origin.extend([u, v]);
        left_site.extend([a, b]);
    }
    for (i, splits) in graph.splits.iter_mut().enumerate() {
        splits.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        let mut prev = node_count + i as u32;
        for &(_, n) in splits.iter() {
            origin.extend([prev, n]);
            left_site.extend([NONE, NONE]);
            prev = n;
        }
        origin.extend([prev, node_count + (i as u32 + 1) % nc]);
        left_site.extend([NONE, NONE]);
    }
    let nh = origin.len();
    let np = graph.points.len();
    let pts = &graph.points;

    // Outgoing half-edges of each point, sorted counter-clockwise by (pseudo-angle,
    // half-edge): a point has ~3, so an insertion sort. The face on the left of a
    // half-edge then continues with the one just clockwise of its twin around its
    // end: for the sorted half-edges `s` of a point, next(twin(s[k])) = s[k - 1].
    let (out_starts, out) = csr(np, origin.iter().enumerate().map(|(h, &o)| (o, h as u32)));
    let mut next = vec![0u32; nh];
    let mut keys: Vec<(f64, u32)> = Vec::new();
    for p in 0..np {
        let slice = &out[out_starts[p] as usize..out_starts[p + 1] as usize];
        let o = pts[p];
        keys.clear();
        keys.extend(
            slice
                .iter()
                .map(|&h| (pseudo_angle(pts[origin[h as usize ^ 1] as usize] - o), h)),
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
        let deg = keys.len();
        for (k, &(_, h)) in keys.iter().enumerate() {
            next[h as usize ^ 1] = keys[if k == 0 { deg - 1 } else { k - 1 }].1;
        }
    }
    let next = |h: u32| next[h as usize];

    // Faces: positive area ones are cells; the one outer face runs clockwise.
    let mut face_of = vec![NONE; nh];
    let mut faces: Vec<(u32, u32, f64, DVec2)> = Vec::new(); // (site, first he, area, centroid)
    let mut walk: Vec<u32> = Vec::new();
    let mut outer = 0;
    let bad = |what: &str| Error::Pattern {
        message: format!("{what}; another seed or cell size avoids it"),
    };
    for start in 0..nh as u32 {
        if face_of[start as usize] != NONE {
            continue;
        }
        walk.clear();
        let mut h = start;
        let mut site = NONE;
        loop {
            if walk.len() > nh || face_of[h as usize] != NONE {
                return Err(bad("the Voronoi arrangement is inconsistent"));
            }
            face_of[h as usize] = faces.len() as u32;
            walk.push(origin[h as usize]);
            if site == NONE {
                site = left_site[h as usize];
            }
            h = next(h);
            if h == start {
                break;
            }
        }
        let (area, centroid) = area_centroid(pts, &walk);
        if area <= 0.0 {
            outer += 1;
        }
        faces.push((if site == NONE { 0 } else { site }, start, area, centroid));
    }
    if outer != 1 {
        return Err(bad("the Voronoi arrangement has more than one outer face"));
    }

    // Cells in site order; the outer face gets no cell.
    let (_, order) = csr(
        sites.len().max(1),
        (0..faces.len() as u32)
            .filter(|&f| faces[f as usize].2 > 0.0)
            .map(|f| (faces[f as usize].0, f)),
    );
    let mut cell_of_face = vec![NONE; faces.len()];
    let mut cells = Vec::with_capacity(order.len());
    let mut poly_starts = Vec::with_capacity(order.len() + 1);
    let mut poly = Vec::with_capacity(nh / 2 + nc as usize);
    poly_starts.push(0);
    for (c, &f) in order.iter().enumerate() {
        let (site, first, area, centroid) = faces[f as usize];
        cell_of_face[f as usize] = c as u32;
        let mut h = first;
        loop {
            poly.push(origin[h as usize]);
            h = next(h);
            if h == first {
                break;
            }
        }
        poly_starts.push(poly.len() as u32);
        cells.push(Cell {
            site,
            area,
            centroid,
        });
    }
    let mut edges = Vec::with_capacity(ne);
    for (e, &(u, v)) in graph.edges.iter().enumerate() {
        let cl = cell_of_face[face_of[2 * e] as usize];
        let cr = cell_of_face[face_of[2 * e + 1] as usize];
        if cl == NONE || cr == NONE {
            return Err(bad("a Voronoi edge lies on the outer face"));
        }
        edges.push(Edge {
            nodes: [u, v],
            cells: [cl, cr],
            length: pts[u as usize].distance(pts[v as usize]),
        });
    }
    let (node_edge_starts, node_edges) = csr(
        node_count as usize,
        edges
            .iter()
            .enumerate()
            .flat_map(|(e, ed)| ed.nodes.map(|n| (n, e as u32))),
    );
    let (cell_edge_starts, cell_edges) = csr(
        cells.len(),
        edges
            .iter()
            .enumerate()
            .flat_map(|(e, ed)| ed.cells.map(|c| (c, e as u32))),
    );
    let site_cell_starts = row_starts(sites.len(), cells.iter().map(|c| c.site));
    let (min, max) = outline.bounds();
    let node_grid = NodeGrid::new(&graph.points[..node_count as usize], min, max, cell_size);
    let mut surface = graph.surface;
    surface.shrink_to_fit();
    let mut points = graph.points;
    points.shrink_to_fit();
    poly.shrink_to_fit();
    Ok(Pattern {
        id: NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        outline,
        cell_size,
        seed,
        sites,
        site_grid,
        site_cell_starts,
        points,
        node_count,
        surface,
        edges,
        cells,
        poly_starts,
        poly,
        node_edge_starts,
        node_edges,
        cell_edge_starts,
        cell_edges,
        node_grid,
    })
}
