//! The same picture in wasm: golden scenes rendered in headless Chromium
//! (`wasm-pack test --headless --chrome crate`) must equal the native golden PNGs
//! (`tests/golden/`, written by `crate/tests/render.rs` and, for the textured scene,
//! `crate/tests/render_texture.rs`) pixel for pixel.
#![cfg(target_arch = "wasm32")]

mod scenes;
mod textured;

use kiretsu::render::{render, Pixmap, Style, View};
use kiretsu::scenario::{Action, Scenario};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Runs `scenario` and compares the frame after each time-moving action with `goldens`
/// (in order), drawn at `width × height` as the native golden test draws them.
fn check(scenario: &str, width: u32, height: u32, goldens: &[(&str, &[u8])]) {
    let scenario = Scenario::from_json(scenario).expect("the scenario parses");
    let mut f = scenario.build().expect("the scenario builds");
    let view = View::of(&f, width, height);
    let mut frames = Vec::new();
    for (i, action) in scenario.actions.iter().enumerate() {
        scenario.apply(&mut f, i).expect("the action applies");
        if !matches!(action, Action::Strike(_)) {
            frames.push(render(&f, &Style::default(), &view, &[]).expect("pixmap"));
        }
    }
    compare(&frames, width, height, goldens);
}

/// Compares `frames` (in order) with `goldens`, each `width × height`.
fn compare(frames: &[Pixmap], width: u32, height: u32, goldens: &[(&str, &[u8])]) {
    assert_eq!(frames.len(), goldens.len());
    for (pixmap, (name, png)) in frames.iter().zip(goldens) {
        let golden = Pixmap::decode_png(png).expect("a golden PNG");
        assert_eq!((golden.width(), golden.height()), (width, height), "{name}");
        let differing = golden
            .data()
            .chunks(4)
            .zip(pixmap.data().chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differing, 0,
            "{name}: {differing} pixels differ from the native golden"
        );
    }
}

#[wasm_bindgen_test]
fn fig4_break_points_renders_as_natively() {
    check(
        include_str!("../../tests/scenarios/fig4.json"),
        480,
        260,
        &[
            (
                "fig4_t030",
                include_bytes!("../../tests/golden/fig4_t030.png"),
            ),
            (
                "fig4_t060",
                include_bytes!("../../tests/golden/fig4_t060.png"),
            ),
            (
                "fig4_t090",
                include_bytes!("../../tests/golden/fig4_t090.png"),
            ),
            (
                "fig4_t120",
                include_bytes!("../../tests/golden/fig4_t120.png"),
            ),
        ],
    );
}

#[wasm_bindgen_test]
fn two_strikes_render_as_natively() {
    check(
        include_str!("../../tests/scenarios/two_strikes.json"),
        480,
        260,
        &[
            (
                "two_strikes_t032",
                include_bytes!("../../tests/golden/two_strikes_t032.png"),
            ),
            (
                "two_strikes_t064",
                include_bytes!("../../tests/golden/two_strikes_t064.png"),
            ),
            (
                "two_strikes_t096",
                include_bytes!("../../tests/golden/two_strikes_t096.png"),
            ),
            (
                "two_strikes_t160",
                include_bytes!("../../tests/golden/two_strikes_t160.png"),
            ),
        ],
    );
}

#[wasm_bindgen_test]
fn the_textured_shattering_renders_as_natively() {
    let goldens: [(&str, &[u8]); 4] = [
        (
            "texture_t040",
            include_bytes!("../../tests/golden/texture_t040.png"),
        ),
        (
            "texture_t080",
            include_bytes!("../../tests/golden/texture_t080.png"),
        ),
        (
            "texture_t140",
            include_bytes!("../../tests/golden/texture_t140.png"),
        ),
        (
            "texture_t240",
            include_bytes!("../../tests/golden/texture_t240.png"),
        ),
    ];
    let (moments, frames): (Vec<String>, Vec<Pixmap>) = textured::frames(&Style::textured())
        .into_iter()
        .map(|(time, pixmap)| (format!("texture_{}", scenes::moment_name(time)), pixmap))
        .unzip();
    let names: Vec<&str> = goldens.iter().map(|(name, _)| *name).collect();
    assert_eq!(moments, names, "the goldens of the scene's moments");
    compare(&frames, textured::WIDTH, textured::HEIGHT, &goldens);
}
