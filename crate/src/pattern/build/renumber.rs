//! Renumbering the crack graph so that what is near in the plane is near in memory: a
//! crack front then walks through memory instead of jumping across it.

use super::clip::Graph;
use crate::grid::{for_each_tiled, Grid};
use crate::outline::Outline;
use crate::pattern::csr::csr;

/// Renumbers the nodes tile by tile over a grid of squares of side `cell`, and the edges
/// in the order of their first node (both sorts stable).
pub(super) fn renumber(graph: &mut Graph, outline: &Outline, cell: f64) {
    let (min, max) = outline.bounds();
    let grid = Grid::square(min, max, cell);
    // The rank of each grid cell in tile order, then the nodes sorted by it.
    let mut rank = vec![0u32; grid.len()];
    let mut next = 0u32;
    for_each_tiled(grid.nx, grid.ny, |x, y| {
        rank[y * grid.nx + x] = next;
        next += 1;
    });
    let keys: Vec<u32> = graph
        .points
        .iter()
        .map(|&p| rank[grid.slot_divided(p)])
        .collect();
    let (_, by_tile) = csr(
        grid.len(),
        keys.iter().enumerate().map(|(old, &k)| (k, old as u32)),
    );
    let mut new_id = vec![0u32; by_tile.len()];
    for (new, &old) in by_tile.iter().enumerate() {
        new_id[old as usize] = new as u32;
    }
    graph.points = by_tile
        .iter()
        .map(|&old| graph.points[old as usize])
        .collect();
    graph.surface = by_tile
        .iter()
        .map(|&old| graph.surface[old as usize])
        .collect();
    for splits in &mut graph.splits {
        for s in splits.iter_mut() {
            s.1 = new_id[s.1 as usize];
        }
    }
    let edges: Vec<(u32, u32)> = graph
        .edges
        .iter()
        .map(|&(u, v)| (new_id[u as usize], new_id[v as usize]))
        .collect();
    let (_, order) = csr(
        new_id.len(),
        edges.iter().enumerate().map(|(e, &(u, _))| (u, e as u32)),
    );
    graph.edges = order.iter().map(|&e| edges[e as usize]).collect();
    graph.edge_sites = order
        .iter()
        .map(|&e| graph.edge_sites[e as usize])
        .collect();
}
