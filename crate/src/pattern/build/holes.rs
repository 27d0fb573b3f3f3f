//! Holes that no Voronoi segment reaches. Such a hole lies wholly inside one site's cell,
//! which would be a cell with a hole — a polygon that is not simple. That cell is cut in
//! two instead, along the line through the hole's centroid at a fixed slant: from the
//! hole's rim outwards both ways, each cut running to the first thing the line meets (a
//! Voronoi edge of the site's cell, or another ring). The cuts are crack-graph edges
//! between two cells of the one site, so every cell stays a simple polygon and the hole's
//! rim gets surface nodes like any other.
//!
//! A line through a point inside a polygon's convex hull enters the polygon, and a
//! polygon's centroid is inside its convex hull, so the line always meets the hole. The
//! cuts of all holes are parallel, so they never cross each other; the slant, the golden
//! ratio, is the slope that rows and grids of holes line up along least closely (two
//! lines of cuts falling on one another would be a degenerate arrangement).

use std::collections::HashMap;

use glam::DVec2;

use super::arrangement_error;
use super::clip::Graph;
use crate::error::Error;
use crate::outline::{Crossing, Outline};
use crate::pattern::area_centroid;
use crate::sampling::SiteGrid;
use crate::sort::{f64_key, sort_by_key};

/// The direction of the cuts: `(1, φ)` normalised, φ the golden ratio.
const SLANT: DVec2 = DVec2::new(0.525_731_112_119_133_6, 0.850_650_808_352_039_9);

/// Something the line through a hole meets, at parameter `t` along it.
#[derive(Clone, Copy, Debug)]
struct Stop {
    t: f64,
    at: Meets,
}

#[derive(Clone, Copy, Debug)]
enum Meets {
    /// A ring of the outline.
    Ring(Crossing),
    /// Graph edge `edge` at fraction `s` from its first node, at `point`.
    Edge { edge: u32, s: f64, point: DVec2 },
}

/// Cuts the cell around each hole that `graph` does not reach.
pub(super) fn cut_lone_holes(
    graph: &mut Graph,
    outline: &Outline,
    sites: &[DVec2],
    site_grid: &SiteGrid,
) -> Result<(), Error> {
    let lone: Vec<(usize, Option<u32>)> = (1..outline.ring_count())
        .filter(|&r| {
            let corners = outline.ring_corners(r);
            graph.splits[corners.start as usize..corners.end as usize]
                .iter()
                .all(Vec::is_empty)
        })
        .map(|r| (r, site_grid.nearest(sites, outline.ring(r)[0])))
        .collect();
    if lone.is_empty() {
        return Ok(());
    }
    // The edges of the cells around the lone holes, by site (split edges add to them).
    let mut site_edges: HashMap<u32, Vec<u32>> = lone
        .iter()
        .filter_map(|&(_, s)| s)
        .map(|s| (s, Vec::new()))
        .collect();
    for (e, sides) in graph.edge_sites.iter().enumerate() {
        for s in sides {
            if let Some(list) = site_edges.get_mut(s) {
                list.push(e as u32);
            }
        }
    }
    let mut crossings = Vec::new();
    let mut stops = Vec::new();
    for &(hole, site) in &lone {
        let ring = outline.ring(hole);
        let (_, centroid) = area_centroid(ring, &(0..ring.len() as u32).collect::<Vec<_>>());
        let (min, max) = outline.bounds();
        let reach = 2.0 * (max - min).length();
        let (p, q) = (centroid - SLANT * reach, centroid + SLANT * reach);
        outline.crossings(p, q, &mut crossings);
        stops.clear();
        stops.extend(crossings.iter().map(|&x| Stop {
            t: x.t,
            at: Meets::Ring(x),
        }));
        if let Some(edges) = site.and_then(|s| site_edges.get(&s)) {
            stops.extend(edges.iter().filter_map(|&e| meet_edge(graph, e, p, q)));
        }
        sort_by_key(&mut stops, |s| u128::from(f64_key(s.t)));
        let on_hole = |stop: &Stop| match stop.at {
            Meets::Ring(x) if outline.ring_of(x.edge) == hole => Some(x),
            _ => None,
        };
        let (Some(first), Some(last)) = (
            stops.iter().position(|s| on_hole(s).is_some()),
            stops.iter().rposition(|s| on_hole(s).is_some()),
        ) else {
            return Err(arrangement_error("a hole's cut misses the hole"));
        };
        let (Some(before), Some(&after), Some(x0), Some(x1)) = (
            first.checked_sub(1),
            stops.get(last + 1),
            on_hole(&stops[first]),
            on_hole(&stops[last]),
        ) else {
            return Err(arrangement_error("a hole's cut leaves the object"));
        };
        for (x, end) in [(x0, stops[before]), (x1, after)] {
            let far = point(&end);
            if !outline.contains((x.point + far) * 0.5) || x.point == far {
                return Err(arrangement_error("a hole's cut leaves the object"));
            }
            let u = graph.surface_node(&x);
            let v = match end.at {
                Meets::Ring(y) => graph.surface_node(&y),
                Meets::Edge { edge, s, point } => split(graph, &mut site_edges, edge, s, point),
            };
            let site = site.unwrap_or(0);
            graph.push_edge(u, v, [site, site]);
        }
    }
    Ok(())
}

fn point(stop: &Stop) -> DVec2 {
    match stop.at {
        Meets::Ring(x) => x.point,
        Meets::Edge { point, .. } => point,
    }
}

/// Where segment `p`–`q` meets graph edge `e`, if it does.
fn meet_edge(graph: &Graph, e: u32, p: DVec2, q: DVec2) -> Option<Stop> {
    let (u, v) = graph.edges[e as usize];
    let (a, b) = (graph.points[u as usize], graph.points[v as usize]);
    let (d, ab, ap) = (q - p, b - a, a - p);
    let denom = d.perp_dot(ab);
    if denom == 0.0 {
        return None; // parallel: the line runs along the edge, or misses it
    }
    let t = ap.perp_dot(ab) / denom;
    let s = ap.perp_dot(d) / denom;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&s)).then(|| Stop {
        t,
        at: Meets::Edge {
            edge: e,
            s,
            point: a + ab * s,
        },
    })
}

/// The node at fraction `s` along graph edge `e`: one of its ends, or a new node that
/// splits it in two (the second half a new edge, with the same sites).
fn split(
    graph: &mut Graph,
    site_edges: &mut HashMap<u32, Vec<u32>>,
    e: u32,
    s: f64,
    point: DVec2,
) -> u32 {
    let (u, v) = graph.edges[e as usize];
    if s == 0.0 || point == graph.points[u as usize] {
        return u;
    }
    if s == 1.0 || point == graph.points[v as usize] {
        return v;
    }
    let w = graph.add_node(point, false);
    let sides = graph.edge_sites[e as usize];
    graph.edges[e as usize] = (u, w);
    graph.push_edge(w, v, sides);
    let added = graph.edges.len() as u32 - 1;
    for s in sides {
        if let Some(list) = site_edges.get_mut(&s) {
            list.push(added);
        }
    }
    w
}
