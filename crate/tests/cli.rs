//! The `kiretsu` command line: scenarios in, state out; bad input exits non-zero with a
//! message that names the problem.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

fn kiretsu(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_kiretsu"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn scenario_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("kiretsu-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

const GOOD: &str = r#"{"outline": [[0,0],[200,0],[200,100],[0,100]], "cell_size": 20, "seed": 7,
 "material": {"alpha": 2, "beta": 0.2, "gamma": 1}, "model": "breakpoints", "step": 4.0,
 "anchors": [[5,5]],
 "actions": [{"strike": {"point": [100,99], "direction": [0,-1], "reach": null}},
             {"steps": 10}, {"propagate": 35.5}, {"seek": 12.0}]}"#;

#[test]
fn simulate_writes_the_state() {
    let input = scenario_file("good.json", GOOD);
    let (code, stdout, stderr) = kiretsu(&["simulate", &input]);
    assert_eq!(code, 0, "{stderr}");
    let state: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(state["time"], 12.0);
    for key in [
        "cells", "nodes", "edges", "tips", "bodies", "strikes", "events",
    ] {
        assert!(state[key].is_array(), "{key}");
    }
    assert!(!state["events"].as_array().unwrap().is_empty());
    assert_eq!(
        state["strikes"][0]["direction"],
        serde_json::json!([0.0, -1.0])
    );
    let out = scenario_file("state.json", "");
    let (code, stdout, _) = kiretsu(&["simulate", &input, "--out", &out]);
    assert_eq!(code, 0);
    assert!(stdout.is_empty());
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(written, state);
}

#[test]
fn bad_input_names_the_problem() {
    let cases = [
        ("not json", "bad scenario"),
        (
            r#"{"outline": [[0,0],[1,1],[1,0],[0,1]], "cell_size": 1}"#,
            "intersects itself",
        ),
        (
            r#"{"outline": [[0,0],[1,0],[2,0]], "cell_size": 1}"#,
            "no area",
        ),
        (
            r#"{"outline": [[0,0],[1,0]], "cell_size": 1}"#,
            "at least 3 points",
        ),
        (
            r#"{"outline": [[0,0],[10,0],[0,10]], "cell_size": 1, "material": {"alpha": 0, "beta": 1, "gamma": 1}}"#,
            "alpha",
        ),
        (
            r#"{"outline": [[0,0],[10,0],[0,10]], "cell_size": 1, "step": -1}"#,
            "Δd",
        ),
        (
            r#"{"outline": [[0,0],[10,0],[0,10]], "cell_size": 1, "actions": [{"strike": {"point": [1,1], "direction": [0,0]}}]}"#,
            "action 0",
        ),
        (
            r#"{"outline": [[0,0],[10,0],[0,10]], "cell_size": 1, "actions": [{"seek": -2}]}"#,
            "seek time",
        ),
        (
            r#"{"outline": [[0,0],[10,0],[0,10]], "cell_size": 1e-5}"#,
            "cells",
        ),
        (
            r#"{"outline": [[0,0],[10,0],[0,10]], "cell_size": 1, "colour": 3}"#,
            "unknown field",
        ),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let input = scenario_file(&format!("bad{i}.json"), text);
        let (code, stdout, stderr) = kiretsu(&["simulate", &input]);
        assert_eq!(code, 1, "case {i}: {stderr}");
        assert!(stdout.is_empty(), "case {i}");
        assert!(
            stderr.contains(needle),
            "case {i}: {stderr:?} lacks {needle:?}"
        );
    }
    let (code, _, stderr) = kiretsu(&["simulate", "/nonexistent/x.json"]);
    assert_eq!(code, 1);
    assert!(stderr.contains("cannot read"));
    let (code, _, stderr) = kiretsu(&["explode"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("unknown command"));
}
