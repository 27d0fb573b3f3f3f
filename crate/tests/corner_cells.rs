//! Corner cells detach (issue 18, item 5): a Voronoi edge that cuts a corner off on its
//! own — or any part of the crack graph joined to the rest only through the outline — is
//! reached by cracks running on along the surface, so a strike that shatters the object
//! breaks such corners off too.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use common::*;
use kiretsu::{Fracture, Model, Options, Pattern};

/// Per node, the part of the crack graph it is in (a label per connected part).
fn parts(p: &Pattern) -> Vec<usize> {
    let mut part = vec![usize::MAX; p.node_count()];
    let mut count = 0;
    for start in 0..p.node_count() as u32 {
        if part[start as usize] != usize::MAX {
            continue;
        }
        let mut stack = vec![start];
        part[start as usize] = count;
        while let Some(n) = stack.pop() {
            for &e in p.node_edges(n) {
                let m = p.other(e, n);
                if part[m as usize] == usize::MAX {
                    part[m as usize] = count;
                    stack.push(m);
                }
            }
        }
        count += 1;
    }
    part
}

/// The cells bounded only by edges outside the graph's main part: corner cells.
fn corner_cells(p: &Pattern) -> Vec<u32> {
    let part = parts(p);
    let mut size = std::collections::HashMap::new();
    for &k in &part {
        *size.entry(k).or_insert(0) += 1;
    }
    let main = (0..p.node_count()).max_by_key(|&n| (size[&part[n]], std::cmp::Reverse(n)));
    let main = main.map(|n| part[n]);
    (0..p.cells().len() as u32)
        .filter(|&c| {
            p.cell_edges(c).iter().all(|&e| {
                let n = p.edges()[e as usize].nodes[0];
                Some(part[n as usize]) != main
            })
        })
        .collect()
}

fn options(model: Model, cell_size: f64, seed: u64) -> Options {
    Options {
        cell_size,
        seed,
        // The slab of seed 6 and the stars of seeds 0–5 were chosen on Bridson's patterns.
        sampler: kiretsu::Sampler::Bridson,
        model,
        step_size: 4.0,
        ..Options::default()
    }
}

/// Shatters `outline` with one unlimited strike and checks that every corner cell broke
/// off on its own; returns how many there were.
fn shatter(outline: &[[f64; 2]], strike: [f64; 2], model: Model, cell: f64, seed: u64) -> usize {
    let mut f = Fracture::new(outline, &options(model, cell, seed)).unwrap();
    let corners = corner_cells(f.pattern());
    f.strike(strike, [0.0, -1.0], None).unwrap();
    f.propagate(1e6).unwrap();
    // Every edge cracks, so every cell is a body of its own.
    assert_eq!(
        f.cracked_edges().len(),
        f.pattern().edges().len(),
        "seed {seed}"
    );
    assert_eq!(f.body_count(), f.pattern().cells().len(), "seed {seed}");
    for &c in &corners {
        let body = &f.bodies()[f.cell_body(c) as usize];
        assert_eq!(
            body.cells,
            vec![c],
            "seed {seed}: corner cell {c} still clings"
        );
    }
    corners.len()
}

#[test]
fn a_corner_cell_of_a_shattered_slab_detaches() {
    // This slab has one cell cut off at a corner by a single Voronoi edge.
    for model in [Model::Nodes, Model::BreakPoints] {
        assert_eq!(
            shatter(&rect(300.0, 160.0), [150.0, 155.0], model, 20.0, 6),
            1
        );
    }
}

#[test]
fn the_tips_of_a_shattered_star_detach() {
    // A star's sharp tips are often cut off by one edge each.
    let mut corners = 0;
    for seed in 0..6 {
        for model in [Model::Nodes, Model::BreakPoints] {
            corners += shatter(&star(5, 150.0, 60.0), [200.0, 200.0], model, 12.0, seed);
        }
    }
    assert!(
        corners >= 10,
        "only {corners} corner cells: the test proves little"
    );
}

#[test]
fn a_strike_that_never_reaches_the_surface_leaves_the_corners_alone() {
    // The links along the surface carry only fronts that reached it: a short strike in
    // the middle of the slab cracks what it reaches, and no corner.
    let mut f = Fracture::new(&rect(300.0, 160.0), &options(Model::BreakPoints, 20.0, 6)).unwrap();
    let corners = corner_cells(f.pattern());
    f.strike([150.0, 80.0], [0.0, -1.0], Some(30.0)).unwrap();
    f.propagate(1e6).unwrap();
    for &c in &corners {
        assert!(f.is_main(f.cell_body(c)), "corner {c} broke off");
    }
}
