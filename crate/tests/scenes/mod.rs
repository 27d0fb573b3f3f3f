//! The golden scenes: scenario files under `tests/scenarios/` (the CLI's scenario format),
//! the picture size of each, and the moments at which each is drawn — one frame after every
//! action that moves time (`steps`, `propagate`, `seek`), named by the time reached.
//!
//! Shared by `crate/tests/render.rs` (golden images) and `crate/examples/figures.rs`
//! (the README's figure strips), so both always draw the same frames. The scenarios are
//! read by `kiretsu::scenario`, as the CLI reads them.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use kiretsu::render::{render, Pixmap, Style, View};
use kiretsu::scenario::{Action, Scenario};
use kiretsu::Fracture;

/// A scene: `tests/scenarios/<name>.json`, drawn at `width × height`.
pub struct Scene {
    /// The scenario's file stem; golden frames are `tests/golden/<name>_<moment>.png`.
    pub name: &'static str,
    /// What it shows (a caption for the README).
    pub caption: &'static str,
    /// Picture width in pixels.
    pub width: u32,
    /// Picture height in pixels.
    pub height: u32,
}

/// Every golden scene.
pub const SCENES: &[Scene] = &[
    Scene {
        name: "fig2",
        caption: "Fig. 2 — node model, (α, β, γ) = (2.0, 0.2, 1.0): struck downward at the top centre, cracks spread sideways",
        width: 480,
        height: 260,
    },
    Scene {
        name: "fig3",
        caption: "Fig. 3 — node model, (α, β, γ) = (0.7, 2.5, 1.0), same pattern and strike: cracks run downward",
        width: 480,
        height: 260,
    },
    Scene {
        name: "fig4",
        caption: "Fig. 4 — break-point model with a limited reach: tips (red) run along edges; partial cracks stay where they stopped",
        width: 480,
        height: 260,
    },
    Scene {
        name: "concave",
        caption: "A concave outline (U): a strike on the left prong travels down, through the base and up the right prong",
        width: 360,
        height: 360,
    },
    Scene {
        name: "two_strikes",
        caption: "Two strikes, the wall anchored at its foot: a hit from above, then one from the right with a limited reach",
        width: 480,
        height: 260,
    },
];

/// The repository's root (the crate lives in `crate/`).
pub fn root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

/// The scenario file of scene `name`.
pub fn scenario_path(name: &str) -> PathBuf {
    root().join("tests/scenarios").join(format!("{name}.json"))
}

/// The golden image of scene `name` at `moment`.
pub fn golden_path(name: &str, moment: &str) -> PathBuf {
    root()
        .join("tests/golden")
        .join(format!("{name}_{moment}.png"))
}

/// A moment's name: `t` and the time (`t040`, or `t12p5` for 12.5).
pub fn moment_name(time: f64) -> String {
    if time.fract() == 0.0 && (0.0..1000.0).contains(&time) {
        format!("t{:03}", time as u64)
    } else {
        format!("t{time}").replace('.', "p")
    }
}

/// Runs the scene's scenario and renders a frame after every action that moves time:
/// `(moment, time, pixmap)` in order.
pub fn frames(scene: &Scene, style: &Style) -> Vec<(String, f64, Pixmap)> {
    let scenario = scenario(scene.name);
    let mut f = scenario.build().expect("the scenario builds");
    let view = View::of(&f, scene.width, scene.height);
    let mut out = Vec::new();
    for (i, action) in scenario.actions.iter().enumerate() {
        scenario.apply(&mut f, i).expect("the action applies");
        if !matches!(action, Action::Strike(_)) {
            let pixmap = render(&f, style, &view, &[]).expect("pixmap");
            out.push((moment_name(f.time()), f.time(), pixmap));
        }
    }
    out
}

/// The scenario of scene `name`.
pub fn scenario(name: &str) -> Scenario {
    let path = scenario_path(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    Scenario::from_json(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Whether the goldens are to be rewritten from the pictures drawn (`KIRETSU_BLESS=1`).
pub fn bless() -> bool {
    std::env::var_os("KIRETSU_BLESS").is_some_and(|v| v != "0" && !v.is_empty())
}

/// How many pixels differ between two pictures (all of them when their sizes differ).
pub fn differing_pixels(a: &Pixmap, b: &Pixmap) -> usize {
    if (a.width(), a.height()) != (b.width(), b.height()) {
        return (a.width() * a.height()).max(b.width() * b.height()) as usize;
    }
    a.pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(p, q)| p != q)
        .count()
}

/// Compares each `(moment, picture)` of scene `name` with its golden image, pixel for
/// pixel, or with [`bless`] writes it there. A picture that differs is written to
/// `target/render-diff/` for a look; panics naming every golden missing or differing.
pub fn check_goldens(name: &str, frames: impl IntoIterator<Item = (String, Pixmap)>) {
    let mut failures = Vec::new();
    for (moment, pixmap) in frames {
        let path = golden_path(name, &moment);
        if bless() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            pixmap.save_png(&path).expect("writing a golden");
            continue;
        }
        let Ok(golden) = Pixmap::load_png(&path) else {
            failures.push(format!(
                "{}: missing (run with KIRETSU_BLESS=1 to create it)",
                path.display()
            ));
            continue;
        };
        let differing = differing_pixels(&golden, &pixmap);
        if differing != 0 {
            let out = root().join("target/render-diff");
            std::fs::create_dir_all(&out).unwrap();
            let drawn = out.join(format!("{name}_{moment}.png"));
            pixmap.save_png(&drawn).unwrap();
            failures.push(format!(
                "{}: {differing} pixels differ (drawn: {})",
                path.display(),
                drawn.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The object of scene `name` after all its actions.
pub fn last_state(name: &str) -> Fracture {
    scenario(name).run().expect("the scenario runs")
}
