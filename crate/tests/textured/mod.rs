//! The textured golden scene: a brick wall made here in code (no image file), laid on the
//! slab of `tests/scenarios/texture.json`, struck and breaking up, each fragment falling
//! and turning from the moment it broke off. Shared by the native golden test
//! (`render_texture.rs`, which writes `tests/golden/texture_*.png`) and the wasm one
//! (`wasm_render.rs`), so both draw the same frames.
#![allow(dead_code)]

use kiretsu::render::{BodyTransform, Pixmap, Renderer, Style, Texture, View};
use kiretsu::scenario::{Action, Scenario};
use kiretsu::Fracture;

/// The scene's scenario.
pub const SCENARIO: &str = include_str!("../../../tests/scenarios/texture.json");

/// The picture's size: the slab and room below it for the falling pieces.
pub const WIDTH: u32 = 480;
pub const HEIGHT: u32 = 360;

/// The brick wall's size in pixels (the slab's 2 : 1).
pub const BRICKS: (u32, u32) = (320, 160);

/// The picture's view: the slab at the top, the floor it falls to below.
pub fn view() -> View {
    View::fit([-20.0, -190.0], [420.0, 210.0], WIDTH, HEIGHT, 0.0)
}

/// A brick wall, straight RGBA, `w × h` pixels: eight rows of eight bricks (each row
/// shifted by half a brick) in mortar a 160th of the width (at least 2 pixels), each brick
/// its own shade of red, darker towards its lower edge, and a pale sun at the upper left,
/// so which way up a piece is shows.
pub fn bricks(w: u32, h: u32) -> Vec<u8> {
    let (bw, bh, mortar) = (w / 8, h / 8, (w / 160).max(2));
    let (sun_x, sun_y, sun_r) = (
        (w * 7 / 32) as i64,
        (h * 9 / 32) as i64,
        (h * 13 / 80) as i64,
    );
    let mut rgba = Vec::with_capacity((4 * w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let row = y / bh;
            let shifted = x + if row % 2 == 1 { bw / 2 } else { 0 };
            let (col, in_x, in_y) = (shifted / bw, shifted % bw, y % bh);
            let (dx, dy) = (x as i64 - sun_x, y as i64 - sun_y);
            let pixel = if dx * dx + dy * dy <= sun_r * sun_r {
                [250, 226, 120, 255]
            } else if in_x < mortar || in_y < mortar {
                [206, 200, 188, 255]
            } else {
                // A shade per brick, from its row and column.
                let k = ((row * 7 + col * 13) % 5) as u8;
                let shade = (in_y * 40 / bh) as u8;
                [
                    150 + 12 * k - shade,
                    62 + 6 * k - shade / 2,
                    44 + 3 * k - shade / 2,
                    255,
                ]
            };
            rgba.extend_from_slice(&pixel);
        }
    }
    rgba
}

/// The brick wall as a texture on the slab's bounds.
pub fn texture() -> Texture {
    let (w, h) = BRICKS;
    Texture::new(&bricks(w, h), w, h).expect("a valid texture")
}

/// Every fragment falling from the moment it broke off: down faster and faster, sideways
/// and turning each by its own amount (from its id).
pub fn falling(f: &Fracture) -> Vec<BodyTransform> {
    f.bodies()
        .iter()
        .enumerate()
        .filter_map(|(b, info)| {
            let dt = (f.time() - info.detached_at?) / 20.0;
            let b = b as u32;
            let side = f64::from(b % 7) - 3.0;
            let spin = (f64::from(b % 5) - 2.0) * 0.35;
            Some(BodyTransform::new(
                b,
                [side * 6.0 * dt, -14.0 * dt * dt],
                spin * dt,
            ))
        })
        .collect()
}

/// The scene's frames, one after every action that moves time: `(time, picture)`,
/// each drawn by a fresh renderer with the brick texture, the fragments falling.
pub fn frames(style: &Style) -> Vec<(f64, Pixmap)> {
    frames_in(style, |_| view())
}

/// The scene's frames as [`frames`] draws them, in the view `view_of` gives for the object
/// (`WIDTH × HEIGHT` pixels).
pub fn frames_in(style: &Style, view_of: impl Fn(&Fracture) -> View) -> Vec<(f64, Pixmap)> {
    let scenario = Scenario::from_json(SCENARIO).expect("the scenario parses");
    let mut f = scenario.build().expect("the scenario builds");
    let (view, texture) = (view_of(&f), texture());
    let mut out = Vec::new();
    for (i, action) in scenario.actions.iter().enumerate() {
        scenario.apply(&mut f, i).expect("the action applies");
        if !matches!(action, Action::Strike(_)) {
            let mut renderer = Renderer::new();
            renderer.set_texture(Some(texture.clone()));
            let mut pixmap = Pixmap::new(WIDTH, HEIGHT).expect("a pixmap");
            renderer.render_into(&mut pixmap, &f, style, &view, &falling(&f));
            out.push((f.time(), pixmap));
        }
    }
    out
}

/// The scene's frames as the JS API's `render(WIDTH, HEIGHT, transforms)` draws them with
/// the brick texture set: the object fitted into the picture (`View::of`). Their goldens,
/// `tests/golden/texture_fitted_*.png`, are what `tests/wasm/texture.test.mjs` compares
/// the wasm package's pictures with.
pub fn fitted_frames() -> Vec<(f64, Pixmap)> {
    frames_in(&Style::textured(), |f| View::of(f, WIDTH, HEIGHT))
}
