//! Property tests over random outlines, seeds and action sequences: the invariants of
//! the pattern and the timeline hold for all of them.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

use kiretsu::scenario::state_json;
use kiretsu::{Fracture, Material, Model, Options, Sampler};
use proptest::prelude::*;

/// A random star-shaped (hence simple) outline around (0, 0): `n` vertices at increasing
/// angles with radii in [40, 100].
fn outline() -> impl Strategy<Value = Vec<[f64; 2]>> {
    (5usize..14).prop_flat_map(|n| {
        (
            prop::collection::vec(40.0f64..100.0, n),
            prop::collection::vec(0.1f64..0.9, n),
        )
            .prop_map(move |(radii, jitter)| {
                (0..n)
                    .map(|i| {
                        let a = (i as f64 + jitter[i]) / n as f64 * std::f64::consts::TAU;
                        [radii[i] * a.cos(), radii[i] * a.sin()]
                    })
                    .collect()
            })
    })
}

#[derive(Clone, Debug)]
enum Act {
    Strike([f64; 2], [f64; 2], Option<f64>),
    Steps(u8),
    Propagate(f64),
    Seek(f64),
}

fn act() -> impl Strategy<Value = Act> {
    prop_oneof![
        (
            (-60.0f64..60.0, -60.0f64..60.0),
            (-1.0f64..1.0, -1.0f64..1.0),
            prop::option::of(10.0f64..120.0)
        )
            .prop_map(|((x, y), (dx, dy), r)| Act::Strike([x, y], [dx, dy + 1e-3], r)),
        (1u8..12).prop_map(Act::Steps),
        (0.0f64..60.0).prop_map(Act::Propagate),
        (0.0f64..300.0).prop_map(Act::Seek),
    ]
}

fn options(model: Model, seed: u64, m: (f64, f64, f64)) -> Options {
    Options {
        cell_size: 12.0,
        seed,
        // Both samplers, by the seed's parity.
        sampler: Sampler::ALL[(seed % 2) as usize],
        material: Material {
            alpha: m.0,
            beta: m.1,
            gamma: m.2,
        },
        model,
        step_size: 3.0,
        anchors: vec![],
        refine: None,
    }
}

/// A strike that landed: time, point, direction, reach.
type Landed = (f64, [f64; 2], [f64; 2], Option<f64>);

/// Applies `a`; returns the strike as given when one landed.
fn apply(f: &mut Fracture, a: &Act) -> Option<Landed> {
    match *a {
        // Strikes may miss the object: that is a refused input, nothing changes.
        Act::Strike(p, d, r) => {
            let t = f.time();
            return f.strike(p, d, r).ok().map(|_| (t, p, d, r));
        }
        Act::Steps(n) => (0..n).for_each(|_| f.step()),
        Act::Propagate(d) => f.propagate(d).unwrap(),
        Act::Seek(t) => f.seek(t).unwrap(),
    }
    None
}

fn material() -> impl Strategy<Value = (f64, f64, f64)> {
    (0.2f64..3.0, 0.2f64..3.0, 0.2f64..3.0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn patterns_partition_any_outline(o in outline(), seed in 0u64..1000, r in 6.0f64..30.0) {
        let f = Fracture::new(&o, &Options { cell_size: r, seed, ..Options::default() }).unwrap();
        f.pattern().check_invariants().map_err(TestCaseError::fail)?;
    }

    #[test]
    fn timeline_invariants_hold(
        o in outline(), seed in 0u64..1000, m in material(),
        acts in prop::collection::vec(act(), 1..10),
    ) {
        let mut a = Fracture::new(&o, &options(Model::Nodes, seed, m)).unwrap();
        let mut b = Fracture::new(&o, &options(Model::BreakPoints, seed, m)).unwrap();
        let mut cracked_before = vec![None; b.pattern().edges().len()];
        let mut t_before = 0.0;
        let mut landed = Vec::new();
        for act in &acts {
            apply(&mut a, act);
            if let Some(s) = apply(&mut b, act) {
                // A strike in the past discards the strikes after it.
                landed.retain(|x: &Landed| x.0 <= s.0);
                landed.push(s);
            }
            // Both models reach the same nodes at the same times under one strike. (A
            // later strike cracks only the body it hits, and the two models crack edges
            // at different times, so their bodies — and later strikes' reach — differ.)
            if b.strikes().len() <= 1 {
                for n in 0..a.pattern().node_count() as u32 {
                    prop_assert_eq!(a.node_reached_at(n), b.node_reached_at(n));
                }
            }
            // Moving forward, cracks never heal and keep their times.
            if b.time() >= t_before {
                for (e, before) in cracked_before.iter().enumerate() {
                    if let Some(t) = before {
                        prop_assert_eq!(b.edge_cracked_at(e as u32), Some(*t));
                    }
                }
            }
            for (e, slot) in cracked_before.iter_mut().enumerate() {
                *slot = b.edge_cracked_at(e as u32);
            }
            t_before = b.time();
            // Exactly one main body; bodies partition the cells.
            let bodies = b.bodies();
            prop_assert_eq!(bodies.iter().filter(|x| x.main).count(), 1);
            prop_assert_eq!(bodies.iter().map(|x| x.cells.len()).sum::<usize>(), b.pattern().cells().len());
            // A cracked edge in model B has fronts summing to 1.
            for e in b.cracked_edges() {
                let [x, y] = b.edge_front(e);
                prop_assert!((x + y - 1.0).abs() < 1e-9);
            }
        }
        // The state now equals a fresh replay that seeks straight to now.
        let t = b.time();
        let mut c = Fracture::new(&o, &options(Model::BreakPoints, seed, m)).unwrap();
        for &(at, p, d, r) in landed.iter().filter(|s| s.0 <= t) {
            c.seek(at).unwrap();
            c.strike(p, d, r).unwrap();
        }
        c.seek(t).unwrap();
        let later = b.strikes().iter().any(|s| s.time > t);
        if !later {
            let (x, y) = (state_json(&c), state_json(&b));
            if let Some(i) = x.bytes().zip(y.bytes()).position(|(p, q)| p != q).or((x.len() != y.len()).then_some(x.len().min(y.len()))) {
                let lo = i.saturating_sub(200);
                return Err(TestCaseError::fail(format!(
                    "replay differs at byte {i}:\n replay: {}\n  live: {}",
                    &x[lo..(i + 200).min(x.len())],
                    &y[lo..(i + 200).min(y.len())]
                )));
            }
        }
    }
}
