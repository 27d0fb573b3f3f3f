//! Determinism and long runs under stress (issue 7, native part).
//!
//! - A seeded sequence of ~2000 random calls — strikes (some in the past, some on
//!   fragments, some refused), steps, propagate, seeks both ways, Δd and material changes,
//!   and bad calls of every kind — gives byte-identical `state_json` at every checkpoint on
//!   two runs, the same as the sequence with its refused calls left out, and at the end
//!   the same as a fresh object that replays only the strikes that landed.
//! - Long runs: repeated shatter-and-rewind cycles and many steps do not grow memory.
//!
//! The wasm side of the same checks (byte-identical to native) belongs to tests/wasm.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use kiretsu::scenario::state_json;
use kiretsu::{Fracture, Material, Model, Options, Rng};

/// One call, with its arguments.
#[derive(Clone, Debug)]
enum Act {
    Strike([f64; 2], [f64; 2], Option<f64>),
    Steps(u32),
    Propagate(f64),
    Seek(f64),
    SetStep(f64),
    SetMaterial(Material),
}

/// A strike that landed: when, where, which way, how far, with which material.
type Landed = (f64, [f64; 2], [f64; 2], Option<f64>, Material);

const W: f64 = 240.0;
const H: f64 = 160.0;

fn options(model: Model) -> Options {
    Options {
        cell_size: 11.0,
        seed: 2024,
        material: Material {
            alpha: 2.0,
            beta: 0.2,
            gamma: 1.0,
        },
        model,
        step_size: 3.0,
        anchors: vec![[2.0, 2.0].into()],
        ..Options::default()
    }
}

fn outline() -> Vec<[f64; 2]> {
    // Concave (a notch in the top), so strikes also meet bodies split by the outline.
    vec![
        [0.0, 0.0],
        [W, 0.0],
        [W, H],
        [150.0, H],
        [120.0, 90.0],
        [90.0, H],
        [0.0, H],
    ]
}

/// `n` random calls from `seed`, bad ones included (about one in eight).
fn actions(seed: u64, n: usize) -> Vec<Act> {
    let mut rng = Rng::new(seed);
    let mut u = move || rng.next_f64();
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0, 0.0];
    let mut out = Vec::with_capacity(n);
    let mut horizon = 0.0f64;
    for _ in 0..n {
        let pick = u();
        let any_bad = |u: f64| bad[(u * bad.len() as f64) as usize];
        let act = if pick < 0.25 {
            // Mostly inside, some just outside the outline (refused).
            let p = [u() * (W + 20.0) - 10.0, u() * (H + 20.0) - 10.0];
            let a = u() * std::f64::consts::TAU;
            let reach = if u() < 0.5 {
                None
            } else {
                Some(10.0 + u() * 200.0)
            };
            Act::Strike(p, [a.cos(), a.sin()], reach)
        } else if pick < 0.55 {
            Act::Steps(1 + (u() * 8.0) as u32)
        } else if pick < 0.63 {
            Act::Propagate(u() * 40.0)
        } else if pick < 0.78 {
            // Seeks both ways: most into the past of what has been computed.
            Act::Seek(u() * (horizon + 30.0))
        } else if pick < 0.83 {
            Act::SetStep(0.5 + u() * 6.0)
        } else if pick < 0.875 {
            Act::SetMaterial(Material {
                alpha: 0.2 + u() * 3.0,
                beta: 0.2 + u() * 3.0,
                gamma: 0.2 + u() * 3.0,
            })
        } else {
            // A bad call: every one of these must be refused and change nothing.
            let x = any_bad(u());
            match (u() * 7.0) as u32 {
                0 => Act::Strike([x, 50.0], [0.0, 1.0], None),
                1 => Act::Strike([100.0, 50.0], [x, x], None),
                2 => Act::Strike([100.0, 50.0], [0.0, 1.0], Some(x.min(0.0))),
                3 => Act::Propagate(x.min(-0.0) - 1.0),
                4 => Act::Seek(-1.0 - u()),
                5 => Act::SetStep(x.min(0.0)),
                _ => Act::SetMaterial(Material {
                    alpha: 1.0,
                    beta: x.min(0.0),
                    gamma: 1.0,
                }),
            }
        };
        if let Act::Propagate(d) = act {
            horizon += d;
        }
        if let Act::Steps(k) = act {
            horizon += k as f64 * 6.0;
        }
        out.push(act);
    }
    out
}

/// What a run leaves: `state_json` every [`EVERY`] accepted calls and at the end, the
/// strikes that landed, and which calls were refused.
struct Run {
    checkpoints: Vec<String>,
    landed: Vec<Landed>,
    refused: Vec<bool>,
    fracture: Fracture,
}

/// Accepted calls between checkpoints.
const EVERY: usize = 100;

fn run(model: Model, acts: &[Act]) -> Run {
    let mut f = Fracture::new(&outline(), &options(model)).unwrap();
    let mut material = options(model).material;
    let mut landed: Vec<Landed> = Vec::new();
    let mut refused = Vec::with_capacity(acts.len());
    let mut checkpoints = Vec::new();
    let mut accepted = 0;
    for act in acts {
        let now = f.time();
        let result = match *act {
            Act::Strike(p, d, r) => f.strike(p, d, r).map(|_| {
                landed.retain(|s| s.0 <= now);
                landed.push((now, p, d, r, material));
            }),
            Act::Steps(n) => {
                (0..n).for_each(|_| f.step());
                Ok(())
            }
            Act::Propagate(d) => f.propagate(d),
            Act::Seek(t) => f.seek(t),
            Act::SetStep(s) => f.set_step_size(s),
            Act::SetMaterial(m) => f.set_material(m).map(|_| material = m),
        };
        refused.push(result.is_err());
        if result.is_ok() {
            accepted += 1;
            if accepted % EVERY == 0 {
                checkpoints.push(state_json(&f));
            }
        }
    }
    checkpoints.push(state_json(&f));
    Run {
        checkpoints,
        landed,
        refused,
        fracture: f,
    }
}

/// Where two texts first differ, with context, for a readable failure.
fn first_difference(a: &str, b: &str) -> Option<String> {
    let i = a
        .bytes()
        .zip(b.bytes())
        .position(|(x, y)| x != y)
        .or((a.len() != b.len()).then_some(a.len().min(b.len())))?;
    let lo = i.saturating_sub(120);
    Some(format!(
        "byte {i}:\n  {}\n  {}",
        &a[lo..(i + 120).min(a.len())],
        &b[lo..(i + 120).min(b.len())]
    ))
}

fn assert_same(what: &str, a: &[String], b: &[String]) {
    assert_eq!(a.len(), b.len(), "{what}: checkpoint count");
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        if let Some(d) = first_difference(x, y) {
            panic!("{what}: checkpoint {k} differs at {d}");
        }
    }
}

fn stress(model: Model, seed: u64) {
    let acts = actions(seed, 2000);
    let first = run(model, &acts);
    let second = run(model, &acts);
    assert_same("two runs", &first.checkpoints, &second.checkpoints);

    // The sequence did what it was meant to: many strikes landed, some were refused,
    // pieces broke off, and some strikes branched history.
    let refused = first.refused.iter().filter(|&&r| r).count();
    let f = &first.fracture;
    assert!(
        first.landed.len() >= 20,
        "{} strikes kept",
        first.landed.len()
    );
    assert!(refused >= 200, "{refused} calls refused");
    assert!(f.body_count() > 1, "nothing broke off");

    // Refused calls change nothing: leaving them out gives the same state at every
    // checkpoint (checkpoints count accepted calls, so they fall at the same points).
    let kept: Vec<Act> = acts
        .iter()
        .zip(&first.refused)
        .filter(|(_, &r)| !r)
        .map(|(a, _)| a.clone())
        .collect();
    let clean = run(model, &kept);
    assert!(
        clean.refused.iter().all(|&r| !r),
        "an accepted call was refused"
    );
    assert_same(
        "without the refused calls",
        &first.checkpoints,
        &clean.checkpoints,
    );

    // The end state equals a fresh replay of the landed strikes, seeking to each.
    let mut live = first.fracture;
    let last = live
        .strikes()
        .iter()
        .map(|s| s.time)
        .fold(live.time(), f64::max);
    live.seek(last + 50.0).unwrap();
    let mut replay = Fracture::new(&outline(), &options(model)).unwrap();
    for &(at, p, d, r, m) in &first.landed {
        replay.seek(at).unwrap();
        replay.set_material(m).unwrap();
        replay.strike(p, d, r).unwrap();
    }
    replay.seek(live.time()).unwrap();
    if let Some(d) = first_difference(&state_json(&replay), &state_json(&live)) {
        panic!(
            "the replay of {} strikes differs at {d}",
            first.landed.len()
        );
    }
}

#[test]
fn random_sequences_are_deterministic_break_points() {
    stress(Model::BreakPoints, 1);
}

#[test]
fn random_sequences_are_deterministic_nodes() {
    stress(Model::Nodes, 2);
}

#[test]
fn shatter_and_rewind_cycles_do_not_grow_memory() {
    // Each cycle rewinds to a little earlier than the last strike and strikes there, which
    // discards the later strike (a new branch of history), then runs the cracks until the
    // object lies in pieces. After a warm-up, memory is flat. (A strike at exactly the
    // time of an earlier one does not discard it: only strikes later than now are.)
    let cycles = 60;
    let mut f = Fracture::new(&common::rect(200.0, 100.0), &options(Model::BreakPoints)).unwrap();
    let mut rng = Rng::new(5);
    let mut heap = Vec::new();
    for k in 0..cycles {
        f.seek((cycles - k) as f64).unwrap();
        let p = [5.0 + rng.next_f64() * 190.0, 5.0 + rng.next_f64() * 90.0];
        f.strike(p, [0.0, -1.0], None).unwrap();
        f.propagate(600.0).unwrap();
        assert!(f.body_count() > 10, "cycle {k}: shattered");
        let _ = f.drain_events();
        heap.push(f.heap_bytes());
        assert_eq!(f.strikes().len(), 1, "cycle {k}: the old branch is dropped");
    }
    let warm = heap[10..].iter().max().unwrap();
    let late = heap[cycles - 10..].iter().max().unwrap();
    assert!(late <= warm, "memory grew: {heap:?}");
}

#[test]
fn many_steps_after_the_cracks_stop_do_not_grow_memory() {
    // Strikes of limited reach, then steps long after every crack has stopped.
    let steps = if cfg!(debug_assertions) {
        100_000
    } else {
        1_000_000
    };
    let mut f = Fracture::new(&common::rect(200.0, 100.0), &options(Model::BreakPoints)).unwrap();
    for (i, x) in [30.0, 100.0, 170.0].into_iter().enumerate() {
        f.strike([x, 50.0], [0.0, -1.0], Some(40.0 + 10.0 * i as f64))
            .unwrap();
    }
    f.propagate(200.0).unwrap();
    let cracked = f.cracked_edges().len();
    let warm = f.heap_bytes();
    for _ in 0..steps {
        f.step();
    }
    assert!(f.drain_events().len() >= cracked);
    assert_eq!(f.cracked_edges().len(), cracked);
    assert_eq!(f.heap_bytes(), warm, "memory grew over {steps} idle steps");
}
