//! Textured pieces: golden images of a textured shattering with its fragments falling
//! (`tests/golden/texture_*.png`, compared pixel for pixel like the other goldens), the
//! image following each piece, the rims along broken edges, and bad textures refused.
//!
//! `KIRETSU_BLESS=1 cargo test --test render_texture` rewrites the texture goldens. Look
//! at the pictures before committing them.
// Native only: the wasm comparison of the same frames is in tests/wasm_render.rs.
#![cfg(not(target_arch = "wasm32"))]

mod scenes;
mod textured;

use glam::DVec2;
use kiretsu::render::{
    render, BodyTransform, Pixmap, Renderer, Style, Texture, View, MAX_TEXTURE_SIDE,
};
use kiretsu::{Error, Fracture, Options};

/// How many pixels differ, and the largest difference of a channel.
fn differ(a: &Pixmap, b: &Pixmap) -> (usize, u8) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let mut pixels = 0;
    let mut worst = 0;
    for (p, q) in a.data().chunks_exact(4).zip(b.data().chunks_exact(4)) {
        let d = p.iter().zip(q).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        pixels += usize::from(d != 0);
        worst = worst.max(d);
    }
    (pixels, worst)
}

#[test]
fn golden_textured_shattering() {
    // (Which goldens there are is checked with the others', in render.rs.)
    let frames = textured::frames(&Style::textured());
    assert!(frames.len() >= 4, "{} moments", frames.len());
    let named = frames
        .into_iter()
        .map(|(time, pixmap)| (scenes::moment_name(time), pixmap));
    scenes::check_goldens("texture", named);
    // Fragments fall in the later moments: the pictures show moved pieces.
    let scenario = kiretsu::scenario::Scenario::from_json(textured::SCENARIO).unwrap();
    let f = scenario.run().unwrap();
    assert!(textured::falling(&f).len() > 20, "fragments falling");
}

#[test]
fn golden_textured_shattering_fitted_as_the_js_api_draws_it() {
    let named = textured::fitted_frames()
        .into_iter()
        .map(|(time, pixmap)| (scenes::moment_name(time), pixmap));
    scenes::check_goldens("texture_fitted", named);
}

/// A straight RGBA image of `w × h` pixels, each from `colour(x, y)`.
fn image(w: u32, h: u32, colour: impl Fn(u32, u32) -> [u8; 4]) -> Vec<u8> {
    (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .flat_map(|(x, y)| colour(x, y))
        .collect()
}

fn rgba(p: kiretsu::render::tiny_skia::PremultipliedColorU8) -> [u8; 4] {
    [p.red(), p.green(), p.blue(), p.alpha()]
}

/// The pixel under world point `p`.
fn at(pixmap: &Pixmap, view: &View, p: DVec2) -> [u8; 4] {
    let px = view.to_pixel(p);
    rgba(pixmap.pixel(px.x as u32, px.y as u32).unwrap())
}

fn textured_renderer(texture: &Texture) -> Renderer {
    let mut r = Renderer::new();
    r.set_texture(Some(texture.clone()));
    r
}

fn draw(
    texture: &Texture,
    f: &Fracture,
    style: &Style,
    view: &View,
    moved: &[BodyTransform],
) -> Pixmap {
    let mut pixmap = Pixmap::new(view.width, view.height).unwrap();
    textured_renderer(texture).render_into(&mut pixmap, f, style, view, moved);
    pixmap
}

#[test]
fn the_image_is_laid_upright_on_its_rectangle() {
    // Four quadrants of colour on an unbroken slab: row 0 of the image along the top.
    let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let f = Fracture::new(&slab, &Options::default()).unwrap();
    let quadrants = [
        [230, 20, 20, 255],
        [20, 200, 20, 255],
        [20, 20, 230, 255],
        [240, 240, 20, 255],
    ];
    let rgba = image(2, 2, |x, y| quadrants[(2 * y + x) as usize]);
    let texture = Texture::new(&rgba, 2, 2).unwrap();
    let style = Style::textured();
    let view = View::of(&f, 320, 180);
    let p = draw(&texture, &f, &style, &view, &[]);
    let corners = [[50.0, 170.0], [350.0, 170.0], [50.0, 30.0], [350.0, 30.0]];
    for (corner, colour) in corners.iter().zip(quadrants) {
        assert_eq!(at(&p, &view, DVec2::from(*corner)), colour, "{corner:?}");
    }
    // On a rectangle of its own (the left half of the slab), the right half of the slab
    // takes the image's right edge.
    let half = texture.with_rect([0.0, 0.0], [200.0, 200.0]).unwrap();
    let p = draw(&half, &f, &style, &view, &[]);
    assert_eq!(at(&p, &view, DVec2::new(190.0, 170.0)), quadrants[1]);
    assert_eq!(at(&p, &view, DVec2::new(350.0, 170.0)), quadrants[1]);
    assert_eq!(at(&p, &view, DVec2::new(350.0, 30.0)), quadrants[3]);
    assert_eq!(half.rect(), Some((DVec2::ZERO, DVec2::splat(200.0))));
    assert_eq!((half.width(), half.height()), (2, 2));
}

#[test]
fn a_moved_piece_carries_its_part_of_the_image() {
    // A shattered slab under an image one texel a world unit, steep ramps of red and green
    // across the largest fragment: moved and turned, it shows at each of its points' new
    // places the colour that point had at rest.
    let f = scenes::last_state("fig3");
    let bodies = f.bodies();
    let (body, info) = bodies
        .iter()
        .enumerate()
        .filter(|(_, b)| !b.main)
        .max_by(|a, b| a.1.area.total_cmp(&b.1.area))
        .expect("a fragment");
    let centre = info.centroid;
    let ramp = |v: f64| (128.0 + 20.0 * v).clamp(0.0, 255.0) as u8;
    let (top, left) = (200.0, 0.0);
    let ramps = image(400, 200, |x, y| {
        let p = DVec2::new(left + x as f64 + 0.5, top - y as f64 - 0.5) - centre;
        [ramp(p.x), ramp(p.y), 120, 255]
    });
    let texture = Texture::new(&ramps, 400, 200).unwrap();
    let style = Style {
        crack_width: 0.0,
        tip_radius: 0.0,
        rim_width: 0.0,
        ..Style::textured()
    };
    let view = View::of(&f, 480, 260);
    for (offset, angle) in [
        ([0.0, 0.0], 0.0),
        ([120.0, -40.0], 0.0),
        ([0.0, 0.0], 0.9),
        ([-60.0, -30.0], 2.5),
    ] {
        let t = BodyTransform::new(body as u32, offset, angle);
        let (sin, cos) = angle.sin_cos();
        let offset = DVec2::from(offset);
        let fresh = draw(&texture, &f, &style, &view, &[t]);
        // A kept renderer's second frame draws the piece from its sprite.
        let mut kept = textured_renderer(&texture);
        let mut from_sprite = Pixmap::new(view.width, view.height).unwrap();
        for _ in 0..2 {
            kept.render_into(&mut from_sprite, &f, &style, &view, &[t]);
        }
        for (what, moved) in [("fresh", &fresh), ("from its sprite", &from_sprite)] {
            for k in 0..25 {
                // A pixel near the piece's centre where it is now, and the point of the
                // piece it shows: the colour the image has there.
                let v = DVec2::new((k % 5) as f64 - 2.0, (k / 5) as f64 - 2.0);
                let turned = DVec2::new(cos * v.x - sin * v.y, sin * v.x + cos * v.y);
                let px = view.to_pixel(centre + offset + turned).floor() + 0.5;
                let q = view.to_world(px) - centre - offset;
                let p = DVec2::new(cos * q.x + sin * q.y, -sin * q.x + cos * q.y);
                let expected = [ramp(p.x), ramp(p.y), 120];
                let now = rgba(moved.pixel(px.x as u32, px.y as u32).unwrap());
                let apart = (0..3).map(|i| expected[i].abs_diff(now[i])).max().unwrap();
                assert!(
                    apart <= 3,
                    "{what}, moved {offset} turned {angle}: {now:?}, the image {expected:?}"
                );
            }
        }
    }
}

#[test]
fn a_uniform_texture_draws_what_flat_fills_of_its_colour_draw() {
    // Everything textured — the pieces in place, the sprites and specks of moved ones,
    // those drawn line by line — takes the one colour, as flat fills of it would.
    let colour = [60, 120, 200, 255];
    let texture = Texture::new(&image(8, 8, |_, _| colour), 8, 8).unwrap();
    let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let options = Options {
        cell_size: 2.2,
        ..Options::default()
    };
    let mut f = Fracture::new(&slab, &options).unwrap();
    f.strike([200.0, 195.0], [0.0, -1.0], None).unwrap();
    f.propagate(100.0).unwrap();
    let view = View::of(&f, 640, 340);
    let flat = Style {
        main_fill: colour,
        fragment_fill: colour,
        ..Style::default()
    };
    let moved: Vec<BodyTransform> = (0..f.body_count() as u32)
        .filter(|&b| !f.is_main(b))
        .map(|b| BodyTransform::new(b, [f64::from(b % 9) - 4.0, -20.0], 0.1 * f64::from(b % 4)))
        .collect();
    assert!(moved.len() > 500, "{} fragments", moved.len());
    for transforms in [&[][..], &moved[..]] {
        let expected = render(&f, &flat, &view, transforms).unwrap();
        let mut r = textured_renderer(&texture);
        let mut drawn = Pixmap::new(640, 340).unwrap();
        for _ in 0..2 {
            r.render_into(&mut drawn, &f, &flat, &view, transforms);
            let (pixels, worst) = differ(&expected, &drawn);
            // The fills' anti-aliased edges round a level apart (tiny-skia fills a shader
            // in its f32 pipeline, a colour in its 16-bit one).
            assert!(
                worst <= 2,
                "{} moved: {pixels} pixels, by up to {worst}",
                transforms.len()
            );
        }
    }
}

#[test]
fn a_kept_textured_renderer_draws_what_a_fresh_one_draws() {
    let scenario = kiretsu::scenario::Scenario::from_json(textured::SCENARIO).unwrap();
    let mut f = scenario.build().unwrap();
    let (style, view, texture) = (
        Style::textured(),
        View::of(&f, 240, 130),
        textured::texture(),
    );
    let mut kept = textured_renderer(&texture);
    let mut pixmap = Pixmap::new(240, 130).unwrap();
    let mut check = |kept: &mut Renderer, f: &Fracture, moved: &[BodyTransform], what: &str| {
        kept.render_into(&mut pixmap, f, &style, &view, moved);
        let mut fresh = Renderer::new();
        fresh.set_texture(kept.texture().cloned());
        let mut expected = Pixmap::new(240, 130).unwrap();
        fresh.render_into(&mut expected, f, &style, &view, moved);
        assert_eq!(
            differ(&pixmap, &expected).0,
            0,
            "{what} at t = {}",
            f.time()
        );
    };
    f.strike([200.0, 199.0], [0.0, -1.0], Some(150.0)).unwrap();
    for _ in 0..30 {
        f.step();
        check(&mut kept, &f, &[], "stepping");
    }
    for _ in 0..20 {
        f.step();
        check(&mut kept, &f, &textured::falling(&f), "falling");
    }
    f.seek(60.0).unwrap();
    check(&mut kept, &f, &textured::falling(&f), "seeking back");
    check(&mut kept, &f, &[], "at rest again");
    let elsewhere = texture.with_rect([100.0, 0.0], [300.0, 100.0]).unwrap();
    kept.set_texture(Some(elsewhere));
    check(&mut kept, &f, &textured::falling(&f), "another rectangle");
    kept.set_texture(Some(
        Texture::new(
            &image(4, 4, |x, y| [(x * 60) as u8, (y * 60) as u8, 90, 255]),
            4,
            4,
        )
        .unwrap(),
    ));
    check(&mut kept, &f, &textured::falling(&f), "another image");
    kept.set_texture(None);
    check(&mut kept, &f, &textured::falling(&f), "no texture");
    let flat = render(&f, &style, &view, &textured::falling(&f)).unwrap();
    assert_eq!(
        differ(&pixmap, &flat).0,
        0,
        "without a texture, what render draws"
    );
}

#[test]
fn rims_darken_the_pieces_inside_their_broken_edges_only() {
    let f = scenes::last_state("fig3");
    let view = View::of(&f, 960, 520);
    let plain = Style {
        cell_border_width: 0.0,
        crack_width: 0.0,
        outline_width: 0.0,
        tip_radius: 0.0,
        ..Style::default()
    };
    let rimmed = Style {
        rim: [0, 0, 0, 255],
        rim_width: 4.0,
        ..plain
    };
    let (a, b) = (
        render(&f, &plain, &view, &[]).unwrap(),
        render(&f, &rimmed, &view, &[]).unwrap(),
    );
    let pattern = f.pattern();
    let split = |cells: [u32; 2]| f.cell_body(cells[0]) != f.cell_body(cells[1]);
    // The nodes on a broken edge: an edge that did not break is looked at only away from
    // them (another edge's rim may reach past its node).
    let mut on_broken = vec![false; pattern.node_count()];
    for edge in pattern.edges().iter().filter(|e| split(e.cells)) {
        for n in edge.nodes {
            on_broken[n as usize] = true;
        }
    }
    let (mut broken, mut whole) = (0, 0);
    for edge in pattern.edges() {
        let [p, q] = edge.nodes.map(|n| pattern.node(n));
        let split = split(edge.cells);
        let near_broken = edge.nodes.iter().any(|&n| on_broken[n as usize]);
        if (q - p).length() * view.scale < 12.0 || (!split && near_broken) {
            continue;
        }
        let mid = (p + q) / 2.0;
        let left = (q - p).perp().normalize() * (2.0 / view.scale);
        // Two pixels into each side: black along a broken edge, untouched elsewhere.
        for side in [left, -left] {
            let (before, after) = (at(&a, &view, mid + side), at(&b, &view, mid + side));
            if split {
                assert!(
                    after[..3].iter().all(|&c| c < 40),
                    "{after:?} inside a broken edge"
                );
                broken += 1;
            } else {
                assert_eq!(before, after, "a rim along an edge that did not break");
                whole += 1;
            }
        }
    }
    assert!(
        broken > 40 && whole > 400,
        "{broken} broken sides, {whole} whole"
    );
    // The outline gets no rim, and the default style draws none.
    let corner = DVec2::new(2.0 / view.scale, 100.0);
    assert_eq!(at(&a, &view, corner), at(&b, &view, corner));
    assert_eq!(Style::default().rim_width, 0.0);
}

#[test]
fn bad_textures_are_refused_with_words() {
    let cases: [(Result<Texture, Error>, &str); 6] = [
        (Texture::new(&[], 0, 4), "0×4"),
        (Texture::new(&[0; 16], 4, 0), "4×0"),
        (
            Texture::new(&[], MAX_TEXTURE_SIDE + 1, 1),
            "each side must be 1 to 8192",
        ),
        (Texture::new(&[0; 15], 2, 2), "has 15 bytes"),
        (Texture::new(&[0; 20], 2, 2), "4 × 2 × 2 = 16"),
        (
            Texture::new(&[0; 16], 2, 2).and_then(|t| t.with_rect([0.0, 0.0], [0.0, 5.0])),
            "texture rectangle must be finite with a positive width and height",
        ),
    ];
    for (result, words) in cases {
        let message = result.expect_err(words).to_string();
        assert!(message.contains(words), "{message:?} should say {words:?}");
    }
    let t = Texture::new(&[0; 16], 2, 2).unwrap();
    for (min, max) in [
        ([0.0, 0.0], [f64::NAN, 1.0]),
        ([5.0, 0.0], [1.0, 1.0]),
        ([0.0, f64::NEG_INFINITY], [1.0, 1.0]),
    ] {
        assert!(matches!(
            t.with_rect(min, max),
            Err(Error::BadTextureRect { .. })
        ));
    }
    // The texture asked is as it was.
    assert_eq!((t.rect(), t.width(), t.height()), (None, 2, 2));
    // A texture the size of the limit on one side is taken.
    assert!(Texture::new(&[0; 4 * 8192], MAX_TEXTURE_SIDE, 1).is_ok());
}
