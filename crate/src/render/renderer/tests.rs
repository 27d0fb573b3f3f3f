use glam::DVec2;
use tiny_skia::Pixmap;

use super::*;
use crate::render::sprites::NEAREST_TEXELS;

/// No shortcut: every moved body drawn line by line.
const LINE_BY_LINE: Shortcuts = Shortcuts {
    sprites: false,
    specks: false,
};

/// A renderer that takes only some of the shortcuts for moved bodies.
struct Drawer {
    renderer: Renderer,
    shortcuts: Shortcuts,
}

impl Drawer {
    fn new(shortcuts: Shortcuts) -> Drawer {
        Drawer {
            renderer: Renderer::new(),
            shortcuts,
        }
    }

    fn render_into(
        &mut self,
        pixmap: &mut Pixmap,
        f: &Fracture,
        style: &Style,
        view: &View,
        moved: &[BodyTransform],
    ) {
        let shortcuts = self.shortcuts;
        self.renderer.draw(pixmap, f, style, view, moved, shortcuts);
    }

    /// How many sprites it holds.
    fn held(&self) -> usize {
        self.renderer.sprites.by_body.iter().flatten().count()
    }
}

#[test]
fn kept_body_centres_follow_splits_seeks_and_new_branches() {
    // Bodies moved every frame while the cracks keep splitting them, then a seek back
    // and a strike there (a new branch: body ids come back with other cells): a kept
    // renderer, which keeps each body's centre while its cells stay the same, draws
    // what a fresh one draws.
    let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let options = crate::Options {
        cell_size: 9.0,
        ..crate::Options::default()
    };
    let mut f = Fracture::new(&slab, &options).unwrap();
    f.strike([200.0, 195.0], [0.0, -1.0], None).unwrap();
    let (style, view) = (Style::default(), View::of(&f, 200, 100));
    let mut kept = Renderer::new();
    let mut pixmap = Pixmap::new(200, 100).unwrap();
    let mut check = |f: &Fracture, k: f64, what: &str| {
        // Every body moved, the main one too (it loses cells at every split).
        let moved: Vec<BodyTransform> = (0..f.body_count() as u32)
            .map(|b| BodyTransform::new(b, [0.3 * k, -0.2 * k], 0.01 * k * f64::from(1 + b % 5)))
            .collect();
        kept.render_into(&mut pixmap, f, &style, &view, &moved);
        let fresh = render(f, &style, &view, &moved).unwrap();
        assert!(pixmap.data() == fresh.data(), "{what} at t = {}", f.time());
        moved.len()
    };
    let mut most = 0;
    for k in 0..14 {
        f.step();
        most = most.max(check(&f, k as f64, "stepping"));
    }
    assert!(most > 10, "{most} fragments");
    f.seek(f.time() / 2.0).unwrap();
    check(&f, 3.0, "seeking back");
    f.strike([20.0, 100.0], [1.0, 0.0], None).unwrap();
    for k in 0..8 {
        f.step();
        check(&f, k as f64, "a new branch");
    }
}

/// A 400 × 200 slab of `cell_size` cells struck once with unlimited reach and
/// propagated by `distance`, and its fragments.
fn shattered(cell_size: f64, distance: f64) -> (Fracture, Vec<u32>) {
    let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let options = crate::Options {
        cell_size,
        ..crate::Options::default()
    };
    let mut f = Fracture::new(&slab, &options).unwrap();
    f.strike([200.0, 195.0], [0.0, -1.0], None).unwrap();
    f.propagate(distance).unwrap();
    let fragments: Vec<u32> = (0..f.body_count() as u32)
        .filter(|&b| !f.is_main(b))
        .collect();
    assert!(fragments.len() > 20, "{} fragments", fragments.len());
    (f, fragments)
}

/// The shattered slab seen mid-shattering (t = 60) at 640 × 360, a renderer to keep
/// over frames and its pixmap.
fn mid_shattering() -> (Fracture, View, Renderer, Pixmap) {
    let (mut f, _) = shattered(9.0, 120.0);
    f.seek(60.0).unwrap();
    let view = View::of(&f, 640, 360);
    (f, view, Renderer::new(), Pixmap::new(640, 360).unwrap())
}

/// The largest difference of a channel between two pictures, and how many pixels differ
/// by more than `by`.
fn differ(a: &Pixmap, b: &Pixmap, by: u8) -> (u8, usize) {
    let mut worst = 0u8;
    let mut pixels = 0;
    for (p, q) in a.data().chunks_exact(4).zip(b.data().chunks_exact(4)) {
        let d = p
            .iter()
            .zip(q)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        worst = worst.max(d);
        pixels += usize::from(d > by);
    }
    (worst, pixels)
}

/// Fragment `body`, the `i`th, moved by a few whole pixels (its own, from `i`) and
/// turned by `angle`.
fn scattered(view: &View, body: u32, i: usize, angle: f64) -> BodyTransform {
    let px = [(i % 9) as f64 * 3.0 - 12.0, (i % 4) as f64 * 7.0 + 2.0];
    BodyTransform::new(body, [px[0] / view.scale, -px[1] / view.scale], angle)
}

/// The means of each channel over the picture's blocks of 4 × 4 pixels.
fn block_means(p: &Pixmap) -> Vec<[u32; 4]> {
    let (w, h) = (p.width() as usize / 4, p.height() as usize / 4);
    let mut sums = vec![[0u32; 4]; w * h];
    for (y, row) in p
        .data()
        .chunks_exact(4 * p.width() as usize)
        .take(4 * h)
        .enumerate()
    {
        for (x, px) in row.chunks_exact(4).take(4 * w).enumerate() {
            for (sum, &c) in sums[(y / 4) * w + x / 4].iter_mut().zip(px) {
                *sum += u32::from(c);
            }
        }
    }
    sums.into_iter().map(|s| s.map(|c| c / 16)).collect()
}

/// How dark a picture is: the sum over its pixels of how far each is from white.
fn ink(p: &Pixmap) -> u64 {
    p.data()
        .chunks_exact(4)
        .map(|c| u64::from(765 - u32::from(c[0]) - u32::from(c[1]) - u32::from(c[2])))
        .sum()
}

fn difference(a: &Pixmap, b: &Pixmap) -> (u8, usize) {
    differ(a, b, 0)
}

/// A renderer that draws moved bodies from sprites and one that draws them line by line,
/// with a `width × height` pixmap each.
fn both_ways(width: u32, height: u32) -> (Drawer, Drawer, Pixmap, Pixmap) {
    let pixmap = || Pixmap::new(width, height).unwrap();
    (
        Drawer::new(Shortcuts::ALL),
        Drawer::new(LINE_BY_LINE),
        pixmap(),
        pixmap(),
    )
}

/// Draws `moved` both ways: how many pixels differ between them by more than a quarter
/// of the range, and how many the move changed (the direct drawing against the picture
/// at rest).
fn turned_differences(
    (sprites, direct, a, b): &mut (Drawer, Drawer, Pixmap, Pixmap),
    f: &Fracture,
    view: &View,
    moved: &[BodyTransform],
) -> (usize, usize) {
    let style = Style::default();
    sprites.render_into(a, f, &style, view, moved);
    direct.render_into(b, f, &style, view, moved);
    let still = render(f, &style, view, &[]).unwrap();
    (differ(a, b, 64).1, differ(&still, b, 64).1)
}

#[test]
fn moved_bodies_drawn_from_sprites_match_the_direct_drawing_at_whole_pixels() {
    let (f, fragments) = shattered(9.0, 120.0);
    let style = Style::default();
    let view = View::of(&f, 640, 360);
    // Every fragment moved by whole pixels (some far, over the main body and each other).
    let transforms: Vec<BodyTransform> = fragments
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            let px = [(i % 7) as f64 * 5.0 - 15.0, (i % 5) as f64 * 9.0 + 3.0];
            BodyTransform::new(b, [px[0] / view.scale, -px[1] / view.scale], 0.0)
        })
        .collect();
    let mut ways = both_ways(640, 360);
    let (sprites, direct, a, b) = &mut ways;
    for _ in 0..2 {
        // The first frame makes the sprites, the second only composites them.
        sprites.render_into(a, &f, &style, &view, &transforms);
        direct.render_into(b, &f, &style, &view, &transforms);
        let (worst, pixels) = difference(a, b);
        assert!(
            worst <= 2,
            "a channel differs by {worst} ({pixels} pixels differ)"
        );
    }
    let held = sprites.held();
    assert_eq!(held, fragments.len(), "a sprite per moved fragment");
    // Turned, they land where the direct drawing puts them: resampled, a pixel differs
    // by more than a quarter of the range only at a few lines' edges.
    let turned: Vec<BodyTransform> = transforms
        .iter()
        .map(|t| BodyTransform { angle: 0.4, ..*t })
        .collect();
    let (pixels, moved) = turned_differences(&mut ways, &f, &view, &turned);
    assert!(
        pixels < moved / 10,
        "{pixels} pixels differ of {moved} the turn changed"
    );
    // Back at rest, the sprites are dropped.
    let (sprites, _, a, _) = &mut ways;
    sprites.render_into(a, &f, &style, &view, &[]);
    assert_eq!(sprites.held(), 0);
    let still = render(&f, &style, &view, &[]).unwrap();
    assert_eq!(difference(a, &still).1, 0);
}

#[test]
fn small_sprites_sampled_at_the_nearest_texel_match_the_direct_drawing() {
    // The playground's scene: a slab of small cells shattered, thousands of pieces a
    // few pixels wide, every one of them moved (and the main body left in place).
    let (f, fragments) = shattered(2.2, 150.0);
    let style = Style::default();
    let view = View::of(&f, 980, 690);
    let shift = |i: usize, angle: f64| scattered(&view, fragments[i], i, angle);
    let moved: Vec<BodyTransform> = (0..fragments.len()).map(|i| shift(i, 0.0)).collect();
    let mut ways = both_ways(980, 690);
    let (sprites, direct, a, b) = &mut ways;
    // Sprites but no specks (or most pieces would be drawn flat, as specks).
    sprites.shortcuts.specks = false;
    for _ in 0..3 {
        sprites.render_into(a, &f, &style, &view, &moved);
    }
    direct.render_into(b, &f, &style, &view, &moved);
    let sprites = &sprites.renderer.sprites;
    let small = sprites.by_body.iter().flatten().filter(|s| {
        let [x0, y0, x1, y1] = s.content;
        (x1 - x0).max(y1 - y0) <= NEAREST_TEXELS
    });
    assert!(small.count() > 1000, "most pieces have small sprites");
    // By whole pixels every pixel is the sprite's own, nearest or bilinear.
    let (worst, pixels) = difference(a, b);
    assert!(worst <= 2, "a channel differs by {worst} ({pixels} pixels)");
    // Turned, a pixel takes its nearest texel: they differ from the direct drawing by
    // more than a quarter of the range only along the pieces' edges.
    let turned: Vec<BodyTransform> = (0..fragments.len())
        .map(|i| shift(i, 0.3 + 0.1 * (i % 7) as f64))
        .collect();
    let (pixels, moved) = turned_differences(&mut ways, &f, &view, &turned);
    assert!(
        pixels < moved / 8,
        "{pixels} pixels differ of {moved} the move changed"
    );
}

#[test]
fn specks_are_drawn_flat_where_the_direct_drawing_puts_them() {
    // The playground's scene again: most pieces are one cell a few pixels wide, specks.
    let (f, fragments) = shattered(2.2, 150.0);
    let view = View::of(&f, 980, 690);
    let shift = |i: usize, angle: f64| scattered(&view, fragments[i], i, angle);
    // Opaque colours (stored), and translucent ones (blended).
    let see_through = Style {
        fragment_fill: [244, 204, 52, 160],
        crack: [24, 20, 18, 200],
        ..Style::default()
    };
    for style in [Style::default(), see_through] {
        let mut ways = both_ways(980, 690);
        for angle in [0.0, 0.35] {
            let moved: Vec<BodyTransform> = (0..fragments.len())
                .map(|i| shift(i, angle * (i % 3) as f64))
                .collect();
            let (sprites, direct, a, b) = &mut ways;
            sprites.render_into(a, &f, &style, &view, &moved);
            direct.render_into(b, &f, &style, &view, &moved);
            let specks = sprites
                .renderer
                .sprites
                .specks
                .iter()
                .filter(|c| c.is_some())
                .count();
            assert!(
                specks > fragments.len() / 2,
                "{specks} specks of {}",
                fragments.len()
            );
            let held = sprites.held();
            assert!(
                held + specks <= fragments.len(),
                "{held} sprites held besides"
            );
            let still = render(&f, &style, &view, &[]).unwrap();
            // Without anti-aliasing, a quarter of the pixels the move changed differ
            // from the direct drawing by more than a quarter of the range (along every
            // edge); seen from a little farther away, as means of 4 × 4 pixels, the two
            // pictures agree, and they hold the same ink.
            let (pixels, changed) = (differ(a, b, 64).1, differ(&still, b, 64).1);
            assert!(
                pixels < changed / 3,
                "{pixels} pixels differ of {changed} (turned {angle})"
            );
            let (near, far) = (block_means(a), block_means(b));
            let apart: Vec<u32> = near
                .iter()
                .zip(&far)
                .map(|(p, q)| (0..4).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0))
                .collect();
            let worst = apart.iter().max().copied().unwrap_or(0);
            let over = apart.iter().filter(|&&d| d > 32).count();
            assert!(
                worst <= 64,
                "a block's mean differs by {worst} (turned {angle})"
            );
            assert!(
                over < apart.len() / 400,
                "{over} blocks differ by more than 32"
            );
            let (ink_a, ink_b) = (ink(a) as f64, ink(b) as f64);
            assert!(
                (ink_a / ink_b - 1.0).abs() < 0.005,
                "ink {ink_a} against {ink_b}"
            );
        }
    }
}

#[test]
fn moving_fragments_away_leaves_the_rest_of_the_picture_as_it_was() {
    // Frame after frame while the cracks run, every fragment moved off the picture: a
    // kept renderer (its base and its in-place cracks kept, the cracks inside holes
    // left out) draws every pixel farther than 4 pixels from a fragment's cell exactly
    // as the picture at rest does.
    let (mut f, view, mut kept, mut pixmap) = mid_shattering();
    let style = Style::default();
    let mut compared = 0;
    for _ in 0..8 {
        let fragments: Vec<u32> = (0..f.body_count() as u32)
            .filter(|&b| !f.is_main(b))
            .collect();
        let away: Vec<BodyTransform> = fragments
            .iter()
            .map(|&b| BodyTransform::new(b, [1e5, 0.0], 0.0))
            .collect();
        kept.render_into(&mut pixmap, &f, &style, &view, &away);
        let still = render(&f, &style, &view, &[]).unwrap();
        let mut near = vec![false; 640 * 360];
        let pattern = f.pattern();
        for c in 0..pattern.cells().len() as u32 {
            if f.is_main(f.cell_body(c)) {
                continue;
            }
            let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
            for &k in pattern.polygon(c) {
                let p = view.to_pixel(pattern.points()[k as usize]);
                (lo, hi) = (lo.min(p), hi.max(p));
            }
            let [x0, y0] = [lo.x, lo.y].map(|v| (v.floor() as i64 - 4).max(0) as usize);
            let [x1, y1] =
                [(hi.x, 640), (hi.y, 360)].map(|(v, n)| (v.ceil() as i64 + 5).min(n) as usize);
            for y in y0..y1 {
                near[y * 640 + x0..y * 640 + x1.max(x0)].fill(true);
            }
        }
        let pixels = |p: &Pixmap| {
            p.data()
                .chunks_exact(4)
                .map(|q| q.to_vec())
                .collect::<Vec<_>>()
        };
        let (a, b) = (pixels(&pixmap), pixels(&still));
        let differing = (0..a.len()).filter(|&i| !near[i] && a[i] != b[i]).count();
        assert_eq!(differing, 0, "at t = {}", f.time());
        compared += near.iter().filter(|&&n| !n).count();
        f.propagate(5.0).unwrap();
    }
    assert!(compared > 8 * 640 * 360 / 4, "{compared} pixels compared");
}

#[test]
fn a_sprite_is_redrawn_when_its_body_cracks_further_and_dropped_when_it_leaves() {
    let (mut f, view, mut kept, mut pixmap) = mid_shattering();
    let style = Style::default();
    // Every body (the main one too) moved by whole pixels, frame after frame while the
    // cracks run: the kept renderer's sprites must follow the bodies' changes.
    for k in 0..12 {
        let transforms: Vec<BodyTransform> = (0..f.body_count() as u32)
            .map(|b| BodyTransform::new(b, [2.0 * k as f64 / view.scale, 0.0], 0.0))
            .collect();
        kept.render_into(&mut pixmap, &f, &style, &view, &transforms);
        let mut direct = Drawer::new(LINE_BY_LINE);
        let mut fresh = Pixmap::new(640, 360).unwrap();
        direct.render_into(&mut fresh, &f, &style, &view, &transforms);
        let (worst, pixels) = difference(&pixmap, &fresh);
        assert!(
            worst <= 2,
            "frame {k}: a channel differs by {worst} ({pixels} pixels)"
        );
        f.propagate(5.0).unwrap();
    }
    // Moved off the picture: nothing held.
    let away: Vec<BodyTransform> = (0..f.body_count() as u32)
        .map(|b| BodyTransform::new(b, [1e5, 0.0], 0.0))
        .collect();
    kept.render_into(&mut pixmap, &f, &style, &view, &away);
    assert_eq!(kept.sprites.by_body.iter().flatten().count(), 0);
}

#[test]
fn textured_pieces_from_sprites_and_specks_match_the_direct_drawing() {
    // A smooth image (a ramp each way) on the shattered slab, rims along the broken
    // edges, every fragment moved by whole pixels: drawn from sprites (and specks) and
    // line by line, the pictures agree.
    let (f, fragments) = shattered(9.0, 120.0);
    let style = Style::textured();
    let view = View::of(&f, 640, 360);
    let (w, h) = (96, 48);
    let rgba: Vec<u8> = (0..w * h)
        .flat_map(|k| [(k % w * 2) as u8, (k / w * 5) as u8, 90, 255])
        .collect();
    let texture = crate::render::Texture::new(&rgba, w, h).unwrap();
    let moved: Vec<BodyTransform> = fragments
        .iter()
        .enumerate()
        .map(|(i, &b)| scattered(&view, b, i, 0.0))
        .collect();
    let mut ways = both_ways(640, 360);
    let (sprites, direct, a, b) = &mut ways;
    for drawer in [&mut *sprites, &mut *direct] {
        drawer.renderer.set_texture(Some(texture.clone()));
    }
    for _ in 0..2 {
        sprites.render_into(a, &f, &style, &view, &moved);
        direct.render_into(b, &f, &style, &view, &moved);
        let (worst, pixels) = difference(a, b);
        assert!(worst <= 2, "a channel differs by {worst} ({pixels} pixels)");
    }
    assert_eq!(
        sprites.held(),
        fragments.len(),
        "a sprite per moved fragment"
    );
    // Turned, resampled: a pixel differs by more than a quarter of the range only along
    // the pieces' edges.
    let turned: Vec<BodyTransform> = moved
        .iter()
        .map(|t| BodyTransform { angle: 0.4, ..*t })
        .collect();
    sprites.render_into(a, &f, &style, &view, &turned);
    direct.render_into(b, &f, &style, &view, &turned);
    let mut still = Pixmap::new(640, 360).unwrap();
    let mut fresh = Renderer::new();
    fresh.set_texture(Some(texture));
    fresh.render_into(&mut still, &f, &style, &view, &[]);
    let (pixels, changed) = (differ(a, b, 64).1, differ(&still, b, 64).1);
    assert!(pixels < changed / 10, "{pixels} pixels differ of {changed}");
}
