//! Arbitrary bytes as a scenario file: parse, build, run every action, write the state.
//! Nothing may panic; the format round-trips exactly; a successful run keeps the
//! pattern's and the timeline's invariants after every action; a failing action leaves
//! the object exactly as it was before that action, and usable.
//!
//! Sizes are capped (see `kiretsu_fuzz`) so iterations stay fast: larger inputs are
//! skipped, not refused — the core's own limits are tested in `crate/tests/`.
#![no_main]

use kiretsu::scenario::{state_json, Action, Scenario};
use kiretsu_fuzz::{check_fracture, check_pattern, small_enough, MAX_ACTIONS, MAX_STEPS};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let scenario = match Scenario::from_json(text) {
        Ok(s) => s,
        Err(e) => {
            assert!(e.to_string().starts_with("bad scenario: "));
            return;
        }
    };
    if !small_enough(&scenario.outline, scenario.cell_size)
        || scenario.actions.len() > MAX_ACTIONS
        || scenario
            .actions
            .iter()
            .any(|a| matches!(a, Action::Steps(n) if *n > MAX_STEPS))
    {
        return;
    }
    // Anything the parser accepts, the format writes back and reads again the same.
    let round = Scenario::from_json(&serde_json::to_string(&scenario).unwrap()).unwrap();
    assert_eq!(round, scenario, "the scenario format does not round-trip");
    let mut f = match scenario.build() {
        Ok(f) => f,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return;
        }
    };
    check_pattern(&f);
    check_fracture(&f);
    for i in 0..scenario.actions.len() {
        if let Err(e) = scenario.apply(&mut f, i) {
            assert!(e
                .to_string()
                .starts_with(&format!("bad scenario: action {i}: ")));
            // `Scenario::run` stops here. The failed action must have changed nothing:
            // redo the actions before it on a fresh object and compare.
            let mut g = scenario.build().unwrap();
            for j in 0..i {
                scenario.apply(&mut g, j).unwrap();
            }
            let before = state_json(&g);
            assert!(
                state_json(&f) == before,
                "action {i} failed ({e}) and changed the state"
            );
            // And the object stays usable.
            scenario.apply(&mut f, i).unwrap_err();
            f.step();
            check_fracture(&f);
            break;
        }
        check_fracture(&f);
    }
    let state = state_json(&f);
    assert!(state.starts_with("{\"time\":"));
});
