//! Writes the golden scenes' frames and one side-by-side strip per scene — the paper's
//! figures reproduced, for the README. Never drawn by hand:
//!
//! ```text
//! cargo run --release --example figures -- [OUT] [--frames]
//! ```
//!
//! writes `OUT/<scene>_strip.png`, the scene's frames left to right with a thin gap
//! (default `OUT`: `docs/figures`), and with `--frames` also `OUT/<scene>_<moment>.png` for
//! every frame — the same pictures as the golden images under `tests/golden/`.

#[path = "../tests/scenes/mod.rs"]
mod scenes;

use kiretsu::render::{Pixmap, Style};

/// Gap between frames in a strip, in pixels.
const GAP: u32 = 6;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let with_frames = args.iter().any(|a| a == "--frames");
    let out = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .map_or_else(|| scenes::root().join("docs/figures"), Into::into);
    std::fs::create_dir_all(&out).expect("creating the output folder");
    let style = Style::default();
    for scene in scenes::SCENES {
        let frames = scenes::frames(scene, &style);
        if with_frames {
            for (moment, _, pixmap) in &frames {
                let path = out.join(format!("{}_{moment}.png", scene.name));
                pixmap.save_png(&path).expect("writing a frame");
            }
        }
        let strip = strip(frames.iter().map(|(_, _, p)| p), style.background);
        let path = out.join(format!("{}_strip.png", scene.name));
        strip.save_png(&path).expect("writing a strip");
        let times: Vec<String> = frames.iter().map(|(_, t, _)| format!("{t}")).collect();
        println!(
            "{}: {} frames at t = {} -> {}",
            scene.name,
            frames.len(),
            times.join(", "),
            path.display()
        );
    }
}

/// The pixmaps side by side, top-aligned, `GAP` pixels apart, on `background`.
fn strip<'a>(frames: impl Iterator<Item = &'a Pixmap> + Clone, background: [u8; 4]) -> Pixmap {
    let count = frames.clone().count() as u32;
    let width = frames.clone().map(Pixmap::width).sum::<u32>() + GAP * count.saturating_sub(1);
    let height = frames.clone().map(Pixmap::height).max().unwrap_or(1);
    let mut strip = Pixmap::new(width.max(1), height).expect("strip size");
    let [r, g, b, a] = background;
    strip.fill(kiretsu::render::tiny_skia::Color::from_rgba8(r, g, b, a));
    let mut x = 0;
    for frame in frames {
        strip.draw_pixmap(
            x as i32,
            0,
            frame.as_ref(),
            &Default::default(),
            Default::default(),
            None,
        );
        x += frame.width() + GAP;
    }
    strip
}
