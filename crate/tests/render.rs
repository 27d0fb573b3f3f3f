//! The renderer: golden images of the paper's figures and the other scenes (compared
//! pixel for pixel), the view transform, and moved fragments.
//!
//! `KIRETSU_BLESS=1 cargo test --test render` rewrites `tests/golden/` from the current
//! renderer (and removes goldens no scene draws any more). Look at the pictures before
//! committing them.
//!
//! The comparison is exact: tiny-skia rasterises deterministically and our mapping is
//! plain `f64` arithmetic, so any changed pixel is a changed picture. On a mismatch the
//! frame drawn is written next to the target folder (`target/render-diff/`) for a look.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

mod scenes;
mod textured;

use glam::DVec2;
use kiretsu::render::{render, render_into, BodyTransform, Pixmap, Renderer, Style, View};
use kiretsu::Fracture;
use scenes::{bless, check_goldens, differing_pixels, frames, Scene, SCENES};

/// Renders every moment of `scene` and compares each with its golden image.
fn check_scene(name: &str) {
    let scene = SCENES.iter().find(|s| s.name == name).expect("a scene");
    let frames = frames(scene, &Style::default());
    check_goldens(scene.name, frames.into_iter().map(|(m, _, p)| (m, p)));
}

#[test]
fn golden_fig2_sideways() {
    check_scene("fig2");
}

#[test]
fn golden_fig3_downward() {
    check_scene("fig3");
}

#[test]
fn golden_fig4_break_points() {
    check_scene("fig4");
}

#[test]
fn golden_concave() {
    check_scene("concave");
}

#[test]
fn golden_two_strikes() {
    check_scene("two_strikes");
}

#[test]
fn every_golden_belongs_to_a_scene() {
    let dir = scenes::root().join("tests/golden");
    let mut expected = std::collections::BTreeSet::new();
    for scene in SCENES {
        for (moment, _, _) in frames(scene, &Style::default()) {
            expected.insert(format!("{}_{moment}.png", scene.name));
        }
    }
    for (time, _) in textured::frames(&Style::textured()) {
        expected.insert(format!("texture_{}.png", scenes::moment_name(time)));
    }
    for (time, _) in textured::fitted_frames() {
        expected.insert(format!("texture_fitted_{}.png", scenes::moment_name(time)));
    }
    let mut stale = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("tests/golden") {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".png") && !expected.contains(&name) {
            if bless() {
                std::fs::remove_file(dir.join(&name)).unwrap();
            } else {
                stale.push(name);
            }
        }
    }
    assert!(stale.is_empty(), "goldens no scene draws: {stale:?}");
}

fn is_colour(p: kiretsu::render::tiny_skia::PremultipliedColorU8, rgba: [u8; 4]) -> bool {
    [p.red(), p.green(), p.blue(), p.alpha()] == rgba
}

/// The bounding box (pixels) of the pixels exactly of colour `rgba`.
fn colour_box(pixmap: &Pixmap, rgba: [u8; 4]) -> Option<(u32, u32, u32, u32)> {
    let w = pixmap.width();
    let mut bbox: Option<(u32, u32, u32, u32)> = None;
    for (i, p) in pixmap.pixels().iter().enumerate() {
        if is_colour(*p, rgba) {
            let (x, y) = (i as u32 % w, i as u32 / w);
            bbox = Some(match bbox {
                None => (x, y, x, y),
                Some((x0, y0, x1, y1)) => (x0.min(x), y0.min(y), x1.max(x), y1.max(y)),
            });
        }
    }
    bbox
}

#[test]
fn fig2_spreads_sideways_and_fig3_downward() {
    // Past the first moment (a cell or two) the fragments of Fig. 2 are wider, shallower
    // and far flatter than Fig. 3's, and by the last one Fig. 2's are far wider than deep.
    let style = Style::default();
    let boxes = |name: &str| -> Vec<(f64, f64)> {
        let scene = SCENES.iter().find(|s| s.name == name).unwrap();
        frames(scene, &style)
            .iter()
            .filter_map(|(_, _, p)| colour_box(p, style.fragment_fill))
            .map(|(x0, y0, x1, y1)| ((x1 - x0 + 1) as f64, (y1 - y0 + 1) as f64))
            .collect()
    };
    let (fig2, fig3) = (boxes("fig2"), boxes("fig3"));
    assert_eq!(fig2.len(), fig3.len());
    for (&(w2, d2), &(w3, d3)) in fig2.iter().zip(&fig3).skip(1) {
        assert!(w2 / d2 > 2.0 * (w3 / d3), "fig2 {w2}×{d2}, fig3 {w3}×{d3}");
        assert!(w2 > w3, "widths: fig2 {w2}, fig3 {w3}");
        assert!(d3 > 1.5 * d2, "depths: fig2 {d2}, fig3 {d3}");
    }
    let &(w, d) = fig2.last().unwrap();
    assert!(w > 3.0 * d, "fig2 ends {w} wide, {d} deep");
}

fn scene_fracture(name: &str) -> (Fracture, &'static Scene) {
    let scene = SCENES.iter().find(|s| s.name == name).unwrap();
    (scenes::last_state(name), scene)
}

#[test]
fn view_fits_the_box_with_the_margin_and_flips_y() {
    // A 400 × 200 box into 500 × 300 with a 10 px margin: the width is the tighter side.
    let v = View::fit([0.0, 0.0], [400.0, 200.0], 500, 300, 10.0);
    assert_eq!(v.scale, 480.0 / 400.0);
    assert_eq!(v.to_pixel([0.0, 0.0]), DVec2::new(10.0, 270.0));
    assert_eq!(v.to_pixel([400.0, 200.0]), DVec2::new(490.0, 30.0));
    // y up in the world is y down in the picture.
    assert!(v.to_pixel([0.0, 1.0]).y < v.to_pixel([0.0, 0.0]).y);
    for p in [[13.0, 7.5], [400.0, 0.0], [-20.0, 250.0]] {
        let back = v.to_world(v.to_pixel(p));
        assert!((back - DVec2::from(p)).length() < 1e-12, "{p:?} -> {back}");
    }
    // A tall box: the height is tighter and the width is centred.
    let v = View::fit([-50.0, 100.0], [50.0, 300.0], 400, 220, 10.0);
    assert_eq!(v.scale, 1.0);
    assert_eq!(v.to_pixel([-50.0, 300.0]), DVec2::new(150.0, 10.0));
    assert_eq!(v.to_pixel([50.0, 100.0]), DVec2::new(250.0, 210.0));
    // A degenerate box still gives a usable view.
    let v = View::fit([5.0, 5.0], [5.0, 5.0], 100, 100, 10.0);
    assert!(v.scale.is_finite() && v.scale > 0.0);
}

#[test]
fn the_view_of_a_fracture_fits_its_outline() {
    let (f, scene) = scene_fracture("concave");
    let v = View::of(&f, scene.width, scene.height);
    for &p in f.pattern().outline().points() {
        let px = v.to_pixel(p);
        assert!(
            px.x >= 2.0 && px.x <= scene.width as f64 - 2.0,
            "{p} -> {px}"
        );
        assert!(
            px.y >= 2.0 && px.y <= scene.height as f64 - 2.0,
            "{p} -> {px}"
        );
    }
}

#[test]
fn pixels_are_opaque_rgba_rows_and_render_into_reuses_a_pixmap() {
    let (f, scene) = scene_fracture("fig4");
    let style = Style::default();
    let view = View::of(&f, scene.width, scene.height);
    let fresh = render(&f, &style, &view, &[]).unwrap();
    assert_eq!(
        fresh.data().len(),
        (scene.width * scene.height * 4) as usize
    );
    assert!(fresh.data().chunks(4).all(|px| px[3] == 255));
    // The corner is background; drawing over a pixmap holding another picture gives
    // the same bytes as a fresh one.
    assert_eq!(&fresh.data()[..4], &style.background);
    let mut reused = Pixmap::new(scene.width, scene.height).unwrap();
    let (other, _) = scene_fracture("fig2");
    render_into(&mut reused, &other, &style, &view, &[]);
    render_into(&mut reused, &f, &style, &view, &[]);
    assert_eq!(reused.data(), fresh.data());
    assert!(render(&f, &style, &View { width: 0, ..view }, &[]).is_none());
}

#[test]
fn layers_with_no_width_are_left_out() {
    let (f, scene) = scene_fracture("fig4");
    let style = Style {
        cell_border_width: 0.0,
        outline_width: 0.0,
        crack_width: 0.0,
        tip_radius: 0.0,
        ..Style::default()
    };
    let view = View::of(&f, scene.width, scene.height);
    let p = render(&f, &style, &view, &[]).unwrap();
    // Only the fills and their anti-aliased rims: nothing darker than the green.
    let darkest = p
        .pixels()
        .iter()
        .map(|c| c.red() as u32 + c.green() as u32 + c.blue() as u32)
        .min()
        .unwrap();
    let green = style
        .main_fill
        .iter()
        .take(3)
        .map(|&c| c as u32)
        .sum::<u32>();
    assert!(darkest >= green - 40, "darkest {darkest}, green {green}");
}

/// The pixel under world point `p`.
fn pixel_at(pixmap: &Pixmap, view: &View, p: DVec2) -> [u8; 4] {
    let px = view.to_pixel(p);
    let c = pixmap.pixel(px.x as u32, px.y as u32).unwrap();
    [c.red(), c.green(), c.blue(), c.alpha()]
}

fn luminance([r, g, b, _]: [u8; 4]) -> u32 {
    r as u32 + g as u32 + b as u32
}

#[test]
fn a_body_transform_moves_the_fragment_and_its_cracks() {
    let (f, scene) = scene_fracture("fig3");
    let style = Style::default();
    let view = View::of(&f, scene.width, scene.height);
    // A fragment of one cell, away from the edges.
    let bodies = f.bodies();
    let (body, info) = bodies
        .iter()
        .enumerate()
        .find(|(_, b)| !b.main && b.cells.len() == 1 && b.centroid.y < 150.0)
        .expect("a one-cell fragment");
    let body = body as u32;
    let c = info.cells[0];
    let centre = f.pattern().cells()[c as usize].centroid;
    let still = render(&f, &style, &view, &[]).unwrap();
    assert_eq!(pixel_at(&still, &view, centre), style.fragment_fill);

    // Moved right by 150 world units, onto the green: yellow there, a hole where it was.
    let offset = DVec2::new(150.0, 0.0);
    let moved = render(
        &f,
        &style,
        &view,
        &[BodyTransform::new(body, offset.into(), 0.0)],
    )
    .unwrap();
    assert_eq!(pixel_at(&still, &view, centre + offset), style.main_fill);
    assert_eq!(
        pixel_at(&moved, &view, centre + offset),
        style.fragment_fill
    );
    assert_eq!(pixel_at(&moved, &view, centre), style.background);
    // Its cracked border went with it (dark on the moved piece), and stays drawn on the
    // neighbours' side too.
    let e = f.pattern().cell_edges(c)[0];
    assert!(f.edge_cracked_at(e).is_some());
    let [a, b] = f.pattern().edges()[e as usize]
        .nodes
        .map(|n| f.pattern().node(n));
    let mid = (a + b) / 2.0;
    assert!(luminance(pixel_at(&moved, &view, mid + offset)) < 200);
    assert!(luminance(pixel_at(&moved, &view, mid)) < 200);
    // Nothing else changed: outside both places the pixels are the same.
    let differing = differing_pixels(&still, &moved);
    let cell_px = f.pattern().cells()[c as usize].area * view.scale * view.scale;
    assert!(
        (differing as f64) < 4.0 * cell_px,
        "{differing} pixels changed for a cell of {cell_px:.0}"
    );

    // Turned about its centroid: the centroid stays yellow, the picture changes.
    let turned = render(
        &f,
        &style,
        &view,
        &[BodyTransform::new(body, [0.0, 0.0], 0.7)],
    )
    .unwrap();
    assert_eq!(pixel_at(&turned, &view, centre), style.fragment_fill);
    assert_ne!(differing_pixels(&still, &turned), 0);
    // A transform of a body that does not exist is ignored.
    let ignored = render(
        &f,
        &style,
        &view,
        &[BodyTransform::new(u32::MAX, [50.0, 0.0], 1.0)],
    )
    .unwrap();
    assert_eq!(ignored.data(), still.data());
}

#[test]
fn a_kept_renderer_draws_what_a_fresh_one_draws() {
    // One renderer through a whole history — forward step by step, a second strike, a
    // seek back, fragments moved and moved again, another size — against fresh renders.
    let scenario = scenes::scenario("two_strikes");
    let mut f = scenario.build().unwrap();
    let style = Style::default();
    let view = View::of(&f, 240, 130);
    let mut kept = Renderer::new();
    let mut pixmap = Pixmap::new(240, 130).unwrap();
    let mut check = |f: &Fracture, view: &View, transforms: &[BodyTransform], what: &str| {
        if (pixmap.width(), pixmap.height()) != (view.width, view.height) {
            pixmap = Pixmap::new(view.width, view.height).unwrap();
        }
        kept.render_into(&mut pixmap, f, &style, view, transforms);
        let fresh = render(f, &style, view, transforms).unwrap();
        assert_eq!(
            differing_pixels(&pixmap, &fresh),
            0,
            "{what} at t = {}",
            f.time()
        );
    };
    f.strike([110.0, 199.0], [0.0, -1.0], Some(70.0)).unwrap();
    for _ in 0..20 {
        f.step();
        check(&f, &view, &[], "stepping");
    }
    f.strike([399.0, 90.0], [-1.0, 0.0], Some(90.0)).unwrap();
    for _ in 0..10 {
        f.propagate(3.0).unwrap();
        check(&f, &view, &[], "after a second strike");
    }
    f.seek(30.0).unwrap();
    check(&f, &view, &[], "seeking back");
    f.seek(120.0).unwrap();
    check(&f, &view, &[], "seeking forward again");
    let fragments: Vec<u32> = (0..f.body_count() as u32)
        .filter(|&b| !f.is_main(b))
        .collect();
    assert!(!fragments.is_empty());
    for k in 0..4 {
        let moved: Vec<BodyTransform> = fragments
            .iter()
            .map(|&b| BodyTransform::new(b, [3.0 * k as f64, -2.0 * k as f64], 0.1 * k as f64))
            .collect();
        check(&f, &view, &moved, "moving fragments");
    }
    let one = [BodyTransform::new(fragments[0], [10.0, 0.0], 0.0)];
    check(&f, &view, &one, "one fragment moved");
    check(&f, &view, &[], "none moved");
    let big = View::of(&f, 320, 170);
    check(&f, &big, &[], "another size");
    let thick = Style {
        cell_border_width: 1.5,
        crack_width: 3.0,
        ..style
    };
    kept.render_into(&mut pixmap, &f, &thick, &big, &[]);
    let fresh = render(&f, &thick, &big, &[]).unwrap();
    assert_eq!(differing_pixels(&pixmap, &fresh), 0, "another style");
}

#[test]
fn views_that_cut_the_object_or_miss_it_draw_without_trouble() {
    let (f, _) = scene_fracture("fig4");
    let style = Style::default();
    // Zoomed in on the crack front (much of the object off the picture), far away, and
    // huge: pictures come out, and the far one is background only.
    let zoom = View::fit([170.0, 150.0], [230.0, 200.0], 300, 250, 0.0);
    let p = render(&f, &style, &zoom, &[]).unwrap();
    assert!(p
        .pixels()
        .iter()
        .any(|c| is_colour(*c, style.fragment_fill)));
    let away = View::fit([5000.0, 5000.0], [5100.0, 5100.0], 64, 64, 0.0);
    let p = render(&f, &style, &away, &[]).unwrap();
    assert!(p.pixels().iter().all(|c| is_colour(*c, style.background)));
    // Zoomed in a millionfold on the strike (coordinates far beyond f32's and tiny-skia's
    // comfort, clipped first), and a huge scale about the origin.
    for scale in [1e3, 1e6, 1e9] {
        let v = View::fit([199.0, 199.0], [201.0, 201.0], 64, 64, 0.0);
        let centre = v.to_pixel([200.0, 200.0]);
        let v = View {
            scale,
            origin: centre - DVec2::new(200.0, -200.0) * scale,
            ..v
        };
        assert!((v.to_pixel([200.0, 200.0]) - centre).length() < 1e-3 * scale);
        render(&f, &style, &v, &[]).unwrap();
        let far = View {
            scale,
            ..View::of(&f, 64, 64)
        };
        render(&f, &style, &far, &[]).unwrap();
    }
    // A pixmap of another size than the view's: drawn as far as it goes.
    let mut small = Pixmap::new(50, 30).unwrap();
    render_into(&mut small, &f, &style, &View::of(&f, 480, 260), &[]);
}
