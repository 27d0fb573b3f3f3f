//! Regression tests: each pins a bug found by fuzzing or by the hostile-input tests, and is
//! named after what it pins. The input is the minimized one the fuzzer found, written out
//! so the test reads on its own.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

use kiretsu::scenario::Scenario;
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
    assert_eq!(s.anchors[0][0], 2.4444444444444446e33);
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
