//! Regression tests: each pins a bug found by fuzzing or by the hostile-input tests, and is
//! named after what it pins. The input is the minimized one the fuzzer found, written out
//! so the test reads on its own.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

use kiretsu::scenario::{AnchorSpec, Scenario};
use kiretsu::Rng;

/// Found by `scenario_json` (crash-55358cc0…): the anchor `2444444444444444444444444444444400`
/// was read as 2.4444444444444449e33, one ulp from the nearest f64 (…446e33), so the
/// scenario did not round-trip and the CLI read numbers differently from JavaScript's
/// `JSON.parse`. About one 17-digit number in nine was affected. Fixed by serde_json's
/// `float_roundtrip` feature (crate/Cargo.toml).
#[test]
fn scenario_numbers_parse_to_the_nearest_f64() {
    let text = r#"{"outline": [[0, 0], [400, 0], [400, 200], [0, 200]], "cell_size": 12,
        "anchors": [[2444444444444444444444444444444400, 2]]}"#;
    let s = Scenario::from_json(text).unwrap();
    assert_eq!(
        s.anchors[0],
        AnchorSpec::Point([2.4444444444444446e33, 2.0])
    );
    for literal in [
        "123.45678901234567",
        "-214.49131560303334",
        "2.2250738585072011e-308",
        "2444444444444444444444444444444400",
    ] {
        let text = format!(r#"{{"outline": [], "cell_size": {literal}}}"#);
        let s = Scenario::from_json(&text).unwrap();
        assert_eq!(s.cell_size, literal.parse::<f64>().unwrap(), "{literal}");
    }
    // Every f64 the state and scenario formats write reads back as itself.
    let mut rng = Rng::new(1);
    for _ in 0..20_000 {
        let x = f64::from_bits(rng.next_u64());
        let x = if x.is_finite() { x } else { rng.next_f64() };
        let s = Scenario {
            cell_size: x,
            ..Scenario::from_json(r#"{"outline": [], "cell_size": 1}"#).unwrap()
        };
        let back = Scenario::from_json(&serde_json::to_string(&s).unwrap()).unwrap();
        assert_eq!(back.cell_size.to_bits(), x.to_bits(), "{x:e}");
    }
}

/// Found by `actions` (crash-313347ed…): the event log must be in (time, kind, id) order.
/// Since the log is merged rather than sorted, the fragments detached at one time are
/// held back until no other edge cracks then — and were written in the order they broke
/// off. But a crack can leave the split-off side as the main body (it holds the anchor),
/// and then the *older* body is the fragment, so two fragments at one time came out with
/// ids descending. Here: a model-A triangle anchored twice, struck, and propagated by
/// 2.8e238 in one advance, which cracks everything at a handful of distinct times. Fixed
/// by ordering the held-back fragments by body before writing them.
#[test]
fn fragments_detached_at_one_time_are_logged_in_body_order() {
    use kiretsu::{EventKind, Fracture, Material, Model, Options, Sampler};
    // The fuzz target's mapping of its unit numbers onto ranges.
    let within = |u: f64, lo: f64, hi: f64| lo + (hi - lo) * u;
    let u = 0.5843137254901961;
    let outline: Vec<[f64; 2]> = (0..3)
        .map(|i| {
            let r = 20.0 + 80.0 * 128.0 / 255.0;
            let a = (i as f64 + 0.05 + 0.9 * 128.0 / 255.0) / 3.0 * std::f64::consts::TAU;
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let m = within(u, 0.05, 4.0);
    let options = Options {
        cell_size: 200.0 / 24.0,
        seed: 10778586796826924437,
        // The sampler the case was found with.
        sampler: Sampler::Bridson,
        material: Material {
            alpha: m,
            beta: m,
            gamma: m,
        },
        model: Model::Nodes,
        step_size: within(u, 0.0, 20.0),
        anchors: vec![
            [
                within(u, -100.0, 100.0),
                within(0.5844357976653697, -100.0, 100.0),
            ]
            .into(),
            [within(u, -100.0, 100.0), -0.0].into(),
        ],
        refine: None,
    };
    let mut f = Fracture::new(&outline, &options).unwrap();
    f.set_material(Material {
        alpha: 4.0,
        beta: within(0.9960936903944457, 0.05, 4.0),
        gamma: 0.05,
    })
    .unwrap();
    f.seek(within(0.7304798962386511, 0.0, 400.0)).unwrap();
    f.set_step_size(within(u, 0.0, 20.0)).unwrap();
    f.propagate(2.8396262443943004e238).unwrap();
    let p = within(u, -100.0, 100.0);
    f.strike(
        [p, p],
        [within(u, -1.0, 1.0), -1.0756753122091417e-204],
        Some(f64::MAX),
    )
    .unwrap();
    f.propagate(2.8396262443943004e238).unwrap();

    let events = f.events().to_vec();
    let fragments = events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::FragmentDetached { .. }))
        .count();
    assert!(fragments > 10, "it shattered: {fragments} fragments");
    let rank = |k: &EventKind| match k {
        EventKind::NodeReached { node, .. } => (0, *node),
        EventKind::EdgeCracked { edge, .. } => (1, *edge),
        EventKind::FragmentDetached { body, .. } => (2, *body),
    };
    for (i, w) in events.windows(2).enumerate() {
        assert!(
            (w[0].time, rank(&w[0].kind)) < (w[1].time, rank(&w[1].kind)),
            "events {i} and {} out of order: {:?} then {:?}",
            i + 1,
            (w[0].time, rank(&w[0].kind)),
            (w[1].time, rank(&w[1].kind))
        );
    }
}
