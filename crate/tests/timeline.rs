//! Propagation over time (SPEC §2–5).
mod common;

use common::*;
use kiretsu::{Fracture, Model, Options};

fn opts(model: Model, alpha: f64, beta: f64, gamma: f64) -> Options {
    Options {
        cell_size: 20.0,
        seed: 7,
        material: kiretsu::Material { alpha, beta, gamma },
        model,
        step: 4.0,
        anchors: vec![],
    }
}

#[test]
fn a_strike_cracks_progressively_and_detaches_fragments() {
    let mut f = Fracture::new(
        &rect(400.0, 200.0),
        &opts(Model::BreakPoints, 1.0, 1.0, 1.0),
    )
    .unwrap();
    f.strike([200.0, 199.0], [0.0, -1.0], None).unwrap();
    let mut cracked = vec![];
    for _ in 0..200 {
        f.step();
        cracked.push(f.cracked_edges().len());
    }
    assert!(cracked.windows(2).all(|w| w[0] <= w[1]));
    assert!(cracked[5] > 0 && cracked[5] < cracked[60]);
    assert_eq!(*cracked.last().unwrap(), f.pattern().edges().len());
    assert!(f.body_count() > 50);
    let frag = f
        .events()
        .iter()
        .filter(|e| e.kind.name() == "fragment_detached")
        .count();
    assert_eq!(frag + 1, f.body_count());
}
