//! Propagation over time (SPEC §2–5): the oracle, the two models, exactness, monotonicity,
//! determinism and the paper's Fig. 2 / Fig. 3 behaviour.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use std::collections::BinaryHeap;

use common::*;
use glam::DVec2;
use kiretsu::scenario::state_json;
use kiretsu::{EventKind, Fracture, Material, Model, Options};

fn opts(model: Model, alpha: f64, beta: f64, gamma: f64) -> Options {
    Options {
        cell_size: 20.0,
        seed: 7,
        material: Material { alpha, beta, gamma },
        model,
        step_size: 4.0,
        anchors: vec![],
        ..Options::default()
    }
}

fn struck(outline: &[[f64; 2]], o: &Options, at: [f64; 2], dir: [f64; 2]) -> Fracture {
    let mut f = Fracture::new(outline, o).unwrap();
    f.strike(at, dir, None).unwrap();
    f
}

#[test]
fn a_strike_cracks_progressively_and_detaches_fragments() {
    let mut f = struck(
        &rect(400.0, 200.0),
        &opts(Model::BreakPoints, 1.0, 1.0, 1.0),
        [200.0, 199.0],
        [0.0, -1.0],
    );
    let mut cracked = vec![];
    for _ in 0..200 {
        f.step();
        cracked.push(f.cracked_edges().len());
    }
    assert!(cracked.windows(2).all(|w| w[0] <= w[1]));
    assert!(cracked[5] > 0 && cracked[5] < cracked[60], "{cracked:?}");
    assert!(f.body_count() > 50);
    let frag = f
        .events()
        .iter()
        .filter(|e| matches!(e.kind, EventKind::FragmentDetached { .. }))
        .count();
    assert_eq!(frag + 1, f.body_count());
    assert_eq!(f.bodies().iter().filter(|b| b.main).count(), 1);
}

/// An independent, plain Dijkstra over the same directed weights (SPEC §2 eq. 1–2).
fn oracle(f: &Fracture, root: u32, dir: DVec2, m: Material) -> Vec<f64> {
    let p = f.pattern();
    let n = p.node_count();
    let mut adj: Vec<Vec<(u32, f64)>> = vec![vec![]; n];
    for e in p.edges() {
        for (u, v) in [(e.nodes[0], e.nodes[1]), (e.nodes[1], e.nodes[0])] {
            let d = p.node(v) - p.node(u);
            let s = d.normalize().dot(dir);
            let c = if s >= 0.0 {
                (m.alpha - m.beta) * s + m.beta
            } else {
                (m.beta - m.gamma) * s + m.beta
            };
            adj[u as usize].push((v, d.length() * c));
        }
    }
    let mut dist = vec![f64::INFINITY; n];
    let mut heap = BinaryHeap::new();
    dist[root as usize] = 0.0;
    heap.push(std::cmp::Reverse((ordered(0.0), root)));
    while let Some(std::cmp::Reverse((d, u))) = heap.pop() {
        let d = f64::from_bits(d);
        if d > dist[u as usize] {
            continue;
        }
        for &(v, w) in &adj[u as usize] {
            if d + w < dist[v as usize] {
                dist[v as usize] = d + w;
                heap.push(std::cmp::Reverse((ordered(d + w), v)));
            }
        }
    }
    dist
}

/// Non-negative floats order like their bit patterns.
fn ordered(x: f64) -> u64 {
    x.to_bits()
}

#[test]
fn reached_times_equal_a_plain_dijkstra() {
    for (m, dir) in [
        (
            Material {
                alpha: 1.0,
                beta: 1.0,
                gamma: 1.0,
            },
            DVec2::new(0.0, -1.0),
        ),
        (
            Material {
                alpha: 2.0,
                beta: 0.2,
                gamma: 1.0,
            },
            DVec2::new(0.0, -1.0),
        ),
        (
            Material {
                alpha: 0.7,
                beta: 2.5,
                gamma: 1.0,
            },
            DVec2::new(0.6, -0.8),
        ),
    ] {
        let o = Options {
            material: m,
            ..opts(Model::Nodes, 1.0, 1.0, 1.0)
        };
        let mut f = struck(&l_shape(), &o, [150.0, 60.0], dir.into());
        f.propagate(1e6).unwrap();
        let root = f.strikes()[0].root.unwrap();
        let want = oracle(&f, root, dir, m);
        for n in 0..f.pattern().node_count() as u32 {
            let got = f.node_reached_at(n).unwrap_or(f64::INFINITY);
            let w = want[n as usize];
            assert!(
                (got == w) || (got - w).abs() <= 1e-9 * w.max(1.0),
                "node {n}: engine {got}, oracle {w}"
            );
        }
    }
}

fn reached(f: &Fracture) -> Vec<bool> {
    (0..f.pattern().node_count() as u32)
        .map(|n| f.node_reached_at(n).is_some())
        .collect()
}

#[test]
fn both_models_reach_the_same_nodes_at_every_time() {
    let outline = u_shape();
    let mut a = struck(
        &outline,
        &opts(Model::Nodes, 2.0, 0.2, 1.0),
        [150.0, 20.0],
        [0.0, 1.0],
    );
    let mut b = struck(
        &outline,
        &opts(Model::BreakPoints, 2.0, 0.2, 1.0),
        [150.0, 20.0],
        [0.0, 1.0],
    );
    for _ in 0..150 {
        a.step();
        b.step();
        assert_eq!(reached(&a), reached(&b), "at t = {}", a.time());
        for n in 0..a.pattern().node_count() as u32 {
            assert_eq!(a.node_reached_at(n), b.node_reached_at(n));
        }
    }
}

#[test]
fn the_state_does_not_depend_on_how_time_was_reached() {
    for model in [Model::Nodes, Model::BreakPoints] {
        let o = Options {
            step_size: 2.5,
            ..opts(model, 1.3, 0.6, 1.8)
        };
        let outline = star(5, 180.0, 80.0);
        let n = 37u64;
        let t = n as f64 * o.step_size;
        let mut steps = struck(&outline, &o, [200.0, 300.0], [0.2, -1.0]);
        for _ in 0..n {
            steps.step();
        }
        let mut prop = struck(&outline, &o, [200.0, 300.0], [0.2, -1.0]);
        prop.propagate(t).unwrap();
        let mut seek = struck(&outline, &o, [200.0, 300.0], [0.2, -1.0]);
        seek.seek(t).unwrap();
        let mut back = struck(&outline, &o, [200.0, 300.0], [0.2, -1.0]);
        back.seek(3.0 * t).unwrap();
        back.seek(t).unwrap();
        let mut odd = struck(&outline, &o, [200.0, 300.0], [0.2, -1.0]);
        for d in [0.1, 7.3, 0.0, 19.4] {
            odd.propagate(d).unwrap();
        }
        odd.seek(t).unwrap();
        let want = state_json(&steps);
        assert_eq!(state_json(&prop), want, "{model:?}: propagate");
        assert_eq!(state_json(&seek), want, "{model:?}: seek");
        assert_eq!(state_json(&back), want, "{model:?}: seek back from later");
        assert_eq!(state_json(&odd), want, "{model:?}: uneven steps");
    }
}

/// The crack front from every edge: those not cracked by now with some front.
fn partial_by_brute_force(f: &Fracture) -> Vec<(u32, [f64; 2])> {
    (0..f.pattern().edges().len() as u32)
        .filter(|&e| f.edge_cracked_at(e).is_none())
        .map(|e| (e, f.edge_front(e)))
        .filter(|(_, fr)| fr[0] > 0.0 || fr[1] > 0.0)
        .collect()
}

#[test]
fn the_crack_front_queries_equal_a_scan_of_every_edge_forwards_and_back() {
    // partial_edges() and tips() look only at the edges still open (and, after a seek
    // back, those cracked later): the same answer as asking every edge.
    for model in [Model::Nodes, Model::BreakPoints] {
        let mut f = Fracture::new(&rect(400.0, 200.0), &opts(model, 1.0, 1.0, 1.0)).unwrap();
        f.strike([120.0, 199.0], [0.3, -1.0], None).unwrap();
        let check = |f: &Fracture, when: &str| {
            let want = partial_by_brute_force(f);
            assert_eq!(
                f.partial_edges(),
                want,
                "{model:?} {when}, t = {}",
                f.time()
            );
            for tip in f.tips() {
                let (_, fr) = want
                    .iter()
                    .find(|(e, _)| *e == tip.edge)
                    .expect("a tip on a partial edge");
                let i = usize::from(f.pattern().edges()[tip.edge as usize].nodes[1] == tip.from);
                assert!(
                    fr[i] > 0.0 && fr[i] < 1.0,
                    "{model:?} {when}: tip front {fr:?}"
                );
            }
            want.len()
        };
        let mut seen = 0;
        for i in 0..60 {
            f.step();
            seen += check(&f, "stepping");
            if i == 20 {
                f.strike([300.0, 1.0], [0.0, 1.0], Some(80.0)).unwrap();
            }
        }
        // (The node model has no partial edges: an edge cracks whole.)
        assert!(
            model == Model::Nodes || seen > 100,
            "{model:?}: the front was never wide ({seen})"
        );
        for t in [150.0, 3.0, 90.0, 0.0, 400.0, 60.0] {
            f.seek(t).unwrap();
            check(&f, "after a seek");
        }
        // A new branch from the past rebuilds the world: still the same answers.
        f.seek(40.0).unwrap();
        f.strike([200.0, 100.0], [1.0, 0.0], Some(50.0)).unwrap();
        for _ in 0..20 {
            f.step();
            check(&f, "on a new branch");
        }
    }
}

#[test]
fn several_strikes_accumulate_and_replay_after_seeking_back() {
    let o = opts(Model::BreakPoints, 1.0, 1.0, 1.0);
    let mut f = Fracture::new(&rect(400.0, 200.0), &o).unwrap();
    f.strike([100.0, 199.0], [0.0, -1.0], Some(60.0)).unwrap();
    f.propagate(30.0).unwrap();
    f.strike([300.0, 1.0], [0.0, 1.0], Some(60.0)).unwrap();
    f.propagate(100.0).unwrap();
    let late = state_json(&f);
    assert_eq!(f.strikes().len(), 2);
    // Both strikes' cracks are there, the second started at t = 30.
    let by: Vec<u32> = f
        .events()
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::NodeReached { strike, .. } => Some(strike),
            _ => None,
        })
        .collect();
    assert!(by.contains(&0) && by.contains(&1));
    // Seek back before the second strike: it stays recorded and replays.
    f.seek(10.0).unwrap();
    assert!(f.events().iter().all(|e| e.time < 10.0));
    f.seek(130.0).unwrap();
    assert_eq!(state_json(&f), late);
    // A new strike in the past discards the later one (a new branch).
    f.seek(10.0).unwrap();
    f.strike([200.0, 100.0], [1.0, 0.0], Some(40.0)).unwrap();
    assert_eq!(f.strikes().len(), 2);
    assert_eq!(f.strikes()[1].time, 10.0);
    // Reach limits partial cracks: tips stop, and stay.
    f.propagate(500.0).unwrap();
    assert!(f.tips().iter().all(|t| !t.moving));
    assert!(!f.tips().is_empty());
}

#[test]
fn cracks_never_heal_and_fragments_never_reattach() {
    let o = opts(Model::BreakPoints, 1.0, 0.5, 1.5);
    let mut f = Fracture::new(&l_shape(), &o).unwrap();
    f.strike([50.0, 250.0], [1.0, -1.0], None).unwrap();
    let mut prev_cracked = vec![false; f.pattern().edges().len()];
    let mut prev_bodies = f.cell_bodies();
    for i in 0..120 {
        if i == 40 {
            f.strike([250.0, 50.0], [-1.0, 0.0], None).unwrap();
        }
        f.step();
        let bodies = f.cell_bodies();
        for (e, prev) in prev_cracked.iter_mut().enumerate() {
            let now = f.edge_cracked_at(e as u32).is_some();
            assert!(now || !*prev, "edge {e} healed");
            *prev = now;
        }
        // Two cells apart before are apart now.
        for e in f.pattern().edges() {
            let [c, d] = e.cells.map(|c| c as usize);
            if prev_bodies[c] != prev_bodies[d] {
                assert_ne!(bodies[c], bodies[d], "cells {c} and {d} re-attached");
            }
        }
        prev_bodies = bodies;
    }
}

#[test]
fn the_same_scenario_gives_byte_identical_state() {
    let run = || {
        let mut f = struck(
            &star(7, 190.0, 90.0),
            &opts(Model::BreakPoints, 2.0, 0.2, 1.0),
            [200.0, 280.0],
            [0.0, -1.0],
        );
        f.propagate(77.7).unwrap();
        state_json(&f)
    };
    assert_eq!(run(), run());
}

/// Sideways spread and downward depth of the nodes reached by `t`, measured from the
/// root: the largest |x − x_root| and the largest y_root − y.
fn spread(f: &Fracture) -> (f64, f64) {
    let root = f.pattern().node(f.strikes()[0].root.unwrap());
    let mut side: f64 = 0.0;
    let mut down: f64 = 0.0;
    for n in 0..f.pattern().node_count() as u32 {
        if f.node_reached_at(n).is_some() {
            let p = f.pattern().node(n);
            side = side.max((p.x - root.x).abs());
            down = down.max(root.y - p.y);
        }
    }
    (side, down)
}

#[test]
fn paper_fig2_spreads_sideways_and_fig3_downward() {
    // A large slab struck downward at the top centre, looked at (t = 200) before cracks
    // reach a side. Measure over four patterns (seeds): sideways = mean over seeds of the
    // largest |x − x_root| of a reached node, depth = mean of the largest y_root − y.
    let outline = rect(1200.0, 800.0);
    let fig = |m: Material| {
        let (mut side, mut down) = (0.0, 0.0);
        for seed in 1..=4 {
            let o = Options {
                cell_size: 15.0,
                seed,
                material: m,
                ..opts(Model::Nodes, 1.0, 1.0, 1.0)
            };
            let mut f = struck(&outline, &o, [600.0, 799.0], [0.0, -1.0]);
            f.seek(200.0).unwrap();
            let (s, d) = spread(&f);
            side += s / 4.0;
            down += d / 4.0;
        }
        (side, down)
    };
    let (side2, down2) = fig(Material {
        alpha: 2.0,
        beta: 0.2,
        gamma: 1.0,
    });
    let (side3, down3) = fig(Material {
        alpha: 0.7,
        beta: 2.5,
        gamma: 1.0,
    });
    assert!(
        side2 > 1.6 * down2,
        "Fig. 2: sideways {side2} vs down {down2}"
    );
    assert!(
        down3 > 1.5 * side3,
        "Fig. 3: down {down3} vs sideways {side3}"
    );
    assert!(side2 / down2 > 3.0 * (side3 / down3));
}

#[test]
fn a_strike_on_a_fragment_cracks_only_that_fragment() {
    // At the rim of a reach-limited strike, cells can break away together while the
    // edge between them is only partly cracked (its tips ran out of reach). Find such a
    // fragment on one of a few patterns.
    let found = (0..20).find_map(|seed| {
        let o = Options {
            cell_size: 10.0,
            seed,
            // On Bridson's patterns. (The first found on darts' patterns, seed 2, has an
            // inner edge whose surface node the second strike never reaches.)
            sampler: kiretsu::Sampler::Bridson,
            ..opts(Model::BreakPoints, 0.3, 3.0, 1.0)
        };
        let mut f = Fracture::new(&rect(400.0, 200.0), &o).unwrap();
        f.strike([1.0, 70.0], [1.0, 0.0], Some(160.0)).unwrap();
        f.propagate(600.0).unwrap();
        let bodies = f.bodies();
        let frag = bodies.iter().position(|b| !b.main && b.cells.len() >= 2)?;
        Some((f, bodies, frag))
    });
    let Some((mut f, bodies, frag)) = found else {
        panic!("no multi-cell fragment on 20 patterns");
    };
    let cell = bodies[frag].cells[0];
    let at = f.pattern().cells()[cell as usize].centroid;
    let before: Vec<_> = (0..f.pattern().edges().len() as u32)
        .map(|e| f.edge_cracked_at(e))
        .collect();
    f.strike(at.into(), [1.0, 0.0], None).unwrap();
    f.propagate(1000.0).unwrap();
    let mut inner = 0;
    for (e, edge) in f.pattern().edges().iter().enumerate() {
        let inside = edge.cells.iter().all(|&c| bodies[frag].cells.contains(&c));
        if inside {
            inner += 1;
            assert!(
                f.edge_cracked_at(e as u32).is_some(),
                "inner edge {e} of the fragment"
            );
        } else {
            assert_eq!(
                f.edge_cracked_at(e as u32),
                before[e],
                "edge {e} outside the fragment changed"
            );
        }
    }
    assert!(inner > 0);
}

#[test]
fn anchors_choose_the_main_body() {
    // Anchor the bottom-left corner: the main body is whichever part holds it.
    let o = Options {
        anchors: vec![[5.0, 5.0].into()],
        ..opts(Model::BreakPoints, 1.0, 1.0, 1.0)
    };
    let mut f = Fracture::new(&rect(400.0, 200.0), &o).unwrap();
    f.strike([300.0, 199.0], [0.0, -1.0], None).unwrap();
    f.propagate(2000.0).unwrap();
    let anchored_cell = f.pattern().cell_at(DVec2::new(5.0, 5.0)).unwrap();
    let b = f.cell_body(anchored_cell);
    assert!(f.is_main(b));
    assert!(f.bodies()[b as usize].main);
}

#[test]
fn bad_input_is_refused_and_changes_nothing() {
    let mut f = Fracture::new(
        &rect(400.0, 200.0),
        &opts(Model::BreakPoints, 1.0, 1.0, 1.0),
    )
    .unwrap();
    f.strike([200.0, 100.0], [0.0, -1.0], None).unwrap();
    f.propagate(20.0).unwrap();
    let before = state_json(&f);
    let errors = [
        f.strike([f64::NAN, 1.0], [0.0, 1.0], None).unwrap_err(),
        f.strike([1.0, 1.0], [0.0, 0.0], None).unwrap_err(),
        f.strike([1.0, 1.0], [f64::NAN, 1.0], None).unwrap_err(),
        f.strike([1.0, 1.0], [0.0, 1.0], Some(f64::NAN))
            .unwrap_err(),
        f.strike([1.0, 1.0], [0.0, 1.0], Some(-2.0)).unwrap_err(),
        f.strike([900.0, 1.0], [0.0, 1.0], None).unwrap_err(),
        f.seek(-1.0).unwrap_err(),
        f.seek(f64::NAN).unwrap_err(),
        f.propagate(-3.0).unwrap_err(),
        f.set_step_size(0.0).unwrap_err(),
        f.set_material(Material {
            alpha: 0.0,
            beta: 1.0,
            gamma: 1.0,
        })
        .unwrap_err(),
    ];
    for e in &errors {
        assert!(!e.to_string().is_empty());
    }
    assert!(errors[5].to_string().contains("outside"), "{}", errors[5]);
    assert!(errors[9].to_string().contains("Δd"), "{}", errors[9]);
    assert!(errors[10].to_string().contains("alpha"), "{}", errors[10]);
    assert_eq!(state_json(&f), before);
    for (o, what) in [
        (
            Options {
                step_size: 0.0,
                ..Options::default()
            },
            "Δd",
        ),
        (
            Options {
                cell_size: -1.0,
                ..Options::default()
            },
            "cell size",
        ),
        (
            Options {
                cell_size: 0.001,
                ..Options::default()
            },
            "limit",
        ),
        (
            Options {
                material: Material {
                    alpha: 1.0,
                    beta: f64::NAN,
                    gamma: 1.0,
                },
                ..Options::default()
            },
            "beta",
        ),
        (
            Options {
                anchors: vec![[-25.0, 0.0].into()],
                ..Options::default()
            },
            "anchor 0",
        ),
    ] {
        let e = Fracture::new(&rect(400.0, 200.0), &o)
            .unwrap_err()
            .to_string();
        assert!(e.contains(what), "{e}");
    }
}
