//! The `kiretsu` command line: scenarios in, state out; bad input exits non-zero with a
//! message that names the problem.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::kiretsu;

fn scenario_file(name: &str, text: &str) -> String {
    common::scratch_file("cli", name, text)
}

const GOOD: &str = r#"{"outline": [[0,0],[200,0],[200,100],[0,100]], "cell_size": 20, "seed": 7,
 "material": {"alpha": 2, "beta": 0.2, "gamma": 1}, "model": "breakpoints", "step_size": 4.0,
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

#[test]
fn render_draws_the_final_state_as_a_png_of_the_asked_size() {
    let input = scenario_file("render.json", GOOD);
    let out = scenario_file("render.png", "");
    let (code, _, stderr) = kiretsu(&["render", &input, "--out", &out, "--size", "320x180"]);
    assert_eq!(code, 0, "{stderr}");
    let png = kiretsu::render::Pixmap::load_png(&out).unwrap();
    assert_eq!((png.width(), png.height()), (320, 180));
    // The paper's green is there, and the picture is not one flat colour.
    let px: Vec<&[u8]> = png.data().chunks(4).collect();
    assert!(px.iter().any(|p| p[1] > 150 && p[0] < 120));
    assert!(px.iter().any(|p| p != &px[0]));
    for (args, needle) in [
        (vec!["render", &input], "needs --out"),
        (
            vec!["render", &input, "--out", &out, "--size", "0x5"],
            "--size",
        ),
        (
            vec!["render", &input, "--out", &out, "--size", "big"],
            "--size",
        ),
    ] {
        let (code, _, stderr) = kiretsu(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(stderr.contains(needle), "{stderr}");
    }
}

#[test]
fn simulate_frames_writes_a_png_sequence() {
    let text = r#"{"outline": [[0,0],[200,0],[200,100],[0,100]], "cell_size": 20, "seed": 7,
      "actions": [{"strike": {"point": [100,99], "direction": [0,-1]}},
                  {"steps": 10}, {"seek": 5.0}, {"steps": 3}]}"#;
    let input = scenario_file("frames.json", text);
    let dir = std::env::temp_dir().join(format!("kiretsu-frames-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let dir_s = dir.to_string_lossy().into_owned();
    let out = scenario_file("frames-state.json", "");
    let args = [
        "simulate", &input, "--out", &out, "--frames", &dir_s, "--every", "5", "--size", "100x50",
    ];
    let (code, _, stderr) = kiretsu(&args);
    assert_eq!(code, 0, "{stderr}");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    // The start, steps 5 and 10, the seek, and nothing for 3 steps with --every 5.
    assert_eq!(
        names,
        [
            "frame_00000.png",
            "frame_00001.png",
            "frame_00002.png",
            "frame_00003.png"
        ]
    );
    let first = std::fs::read(dir.join("frame_00000.png")).unwrap();
    let second = std::fs::read(dir.join("frame_00002.png")).unwrap();
    assert_ne!(first, second, "the cracks should have moved");
    // The state is the same as without frames.
    let (_, plain, _) = kiretsu(&["simulate", &input]);
    let written = std::fs::read_to_string(&out).unwrap();
    assert_eq!(written.trim(), plain.trim());
    let (code, _, stderr) = kiretsu(&["simulate", &input, "--every", "2"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("--frames"), "{stderr}");
}
