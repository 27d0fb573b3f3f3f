//! The raster code against tiny-skia as the reference, for the operations both have: the
//! area filler against `fill_path` with anti-aliasing, a line layer against a stroked path
//! with round caps, and compositing against tiny-skia's source-over (`fill_rect` through a
//! mask, `draw_pixmap`); and each against the exact value it stands for. Random shapes and
//! pixels from fixed seeds; each test says how far apart they may be, and why.

use glam::DVec2;
use tiny_skia::{
    FillRule, IntSize, LineCap, Mask, Paint, PathBuilder, Pixmap, PixmapPaint, Rect, Stroke,
    Transform,
};

use super::{composite, over, Area, Lines};
use crate::Rng;

const SIZE: u32 = 64;

/// A number in `[lo, hi)`.
fn uniform(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.next_f64()
}

fn byte(rng: &mut Rng) -> u8 {
    rng.next_u64() as u8
}

/// Opaque white, anti-aliased: what it paints on a clear pixmap is the coverage.
fn white() -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color_rgba8(255, 255, 255, 255);
    paint.anti_alias = true;
    paint
}

/// The alpha channel of a pixmap: its coverage, under opaque white.
fn alpha(pixmap: &Pixmap) -> Vec<u8> {
    pixmap.data().chunks_exact(4).map(|p| p[3]).collect()
}

/// A coverage's ink: the area it covers, in pixels.
fn ink(coverage: &[u8]) -> f64 {
    coverage.iter().map(|&v| f64::from(v)).sum::<f64>() / 255.0
}

/// The largest difference of a pixel's coverage.
fn worst_pixel(ours: &[u8], reference: &[u8]) -> u8 {
    let pairs = ours.iter().zip(reference);
    pairs.map(|(a, b)| a.abs_diff(*b)).max().unwrap_or(0)
}

/// A star-shaped polygon (simple; convex or not) of 3 to 10 corners round a random centre,
/// each at its own angle and up to `reach` pixels out.
fn polygon(rng: &mut Rng, reach: f64) -> Vec<DVec2> {
    let n = 3 + (rng.next_u64() % 8) as usize;
    let centre = DVec2::new(uniform(rng, 12.0, 52.0), uniform(rng, 12.0, 52.0));
    let step = std::f64::consts::TAU / n as f64;
    let start = uniform(rng, 0.0, step);
    (0..n)
        .map(|k| {
            // Within its own sector, so that the corners go round the centre in order.
            let a = start + step * (k as f64 + uniform(rng, -0.4, 0.4));
            centre + DVec2::new(a.cos(), a.sin()) * uniform(rng, 0.3 * reach, reach)
        })
        .collect()
}

/// Whether every point lies in the picture.
fn within(points: &[DVec2]) -> bool {
    let size = f64::from(SIZE);
    points
        .iter()
        .all(|p| (0.0..=size).contains(&p.x) && (0.0..=size).contains(&p.y))
}

#[test]
fn the_area_filler_matches_tiny_skias_anti_aliased_fill() {
    // tiny-skia samples a pixel at 4 × 4 points; the area filler takes its exact covered
    // area. A pixel on an edge or at a sharp corner may differ by a few samples' worth (up
    // to a quarter of the range), and the ink by 5 % and half a pixel (a sliver between
    // two rows of samples is missed, or counted whole). The filler's own ink is the
    // polygon's area, within 0.03 pixels and 0.01 % (each pixel's coverage rounded to 8
    // bits).
    let mut rng = Rng::new(16);
    let mut area = Area::default();
    area.size(SIZE, SIZE);
    let mut worst = 0u8;
    for case in 0..300 {
        let ring = polygon(&mut rng, [1.5, 6.0, 20.0][case % 3]);
        let mut ours = Pixmap::new(SIZE, SIZE).unwrap();
        area.add(&ring);
        area.paint(&mut ours, [255; 4]);
        let mut reference = Pixmap::new(SIZE, SIZE).unwrap();
        let mut pb = PathBuilder::new();
        pb.move_to(ring[0].x as f32, ring[0].y as f32);
        for p in &ring[1..] {
            pb.line_to(p.x as f32, p.y as f32);
        }
        pb.close();
        let path = pb.finish().unwrap();
        let identity = Transform::identity();
        reference.fill_path(&path, &white(), FillRule::Winding, identity, None);
        let (ours, reference) = (alpha(&ours), alpha(&reference));
        worst = worst.max(worst_pixel(&ours, &reference));
        let (a, b) = (ink(&ours), ink(&reference));
        assert!(
            (a - b).abs() <= 0.5 + 0.05 * b,
            "case {case}: ink {a} against {b}"
        );
        if within(&ring) {
            let mut exact = 0.0;
            for (i, &q) in ring.iter().enumerate() {
                exact += ring[(i + ring.len() - 1) % ring.len()].perp_dot(q) / 2.0;
            }
            let exact = exact.abs();
            let within = 0.03 + 1e-4 * exact;
            assert!(
                (a - exact).abs() < within,
                "case {case}: ink {a} of area {exact}"
            );
        }
    }
    assert!(worst <= 64, "a pixel's coverage differs by {worst}");
}

#[test]
fn a_line_layer_matches_tiny_skias_round_capped_stroke() {
    // A line layer's coverage is a one-pixel ramp of the distance from the segment, from
    // 1 at `half − ½` to 0 at `half + ½`, taken at the pixel's centre: across a side it
    // adds up to about the line's width, and round a cap (or a dot) to about the disk's
    // area plus π/12. tiny-skia strokes the segment into a path (its caps a polygon) and
    // samples it at 4 × 4 points. A pixel may differ by up to a quarter of the range where
    // the ramp meets a slanted side or a cap, and the ink by π/12 plus half a pixel and
    // 12 %: a thin line at 45° meets the pixels' centres at one phase all along, so the
    // ramp taken there holds up to a tenth more or less than the capsule.
    let mut rng = Rng::new(17);
    let mut lines = Lines::default();
    let mut worst = 0u8;
    for case in 0..300 {
        let a = DVec2::new(uniform(&mut rng, 8.0, 56.0), uniform(&mut rng, 8.0, 56.0));
        let b = if case % 10 == 0 {
            a // a dot
        } else {
            a + DVec2::new(
                uniform(&mut rng, -24.0, 24.0),
                uniform(&mut rng, -24.0, 24.0),
            )
        };
        let half = uniform(&mut rng, 0.5, 3.0) as f32;
        lines.reset(SIZE, SIZE, half);
        lines.add(&[[a.x as f32, a.y as f32, b.x as f32, b.y as f32]]);
        let ours = lines.mask.as_ref().unwrap().data().to_vec();
        let mut reference = Pixmap::new(SIZE, SIZE).unwrap();
        let mut pb = PathBuilder::new();
        pb.move_to(a.x as f32, a.y as f32);
        pb.line_to(b.x as f32, b.y as f32);
        let path = pb.finish().unwrap();
        let stroke = Stroke {
            width: 2.0 * half,
            line_cap: LineCap::Round,
            ..Stroke::default()
        };
        reference.stroke_path(&path, &white(), &stroke, Transform::identity(), None);
        let reference = alpha(&reference);
        worst = worst.max(worst_pixel(&ours, &reference));
        let (ink_ours, ink_ref) = (ink(&ours), ink(&reference));
        let caps = std::f64::consts::PI / 12.0;
        assert!(
            (ink_ours - ink_ref).abs() <= caps + 0.5 + 0.12 * ink_ref,
            "case {case}: ink {ink_ours} against {ink_ref}"
        );
    }
    assert!(worst <= 64, "a pixel's coverage differs by {worst}");
}

/// A picture of random premultiplied pixels, and in its middle rows runs of `flat`.
fn background(rng: &mut Rng, flat: [u8; 4]) -> Pixmap {
    let mut pixmap = Pixmap::new(SIZE, SIZE).unwrap();
    for (i, px) in pixmap.data_mut().chunks_exact_mut(4).enumerate() {
        let (x, y) = (i as u32 % SIZE, i as u32 / SIZE);
        if (24..40).contains(&y) && x % 16 < 11 {
            px.copy_from_slice(&flat);
            continue;
        }
        let a = if i % 3 == 0 { 255 } else { byte(rng) };
        for c in &mut px[..3] {
            *c = (u32::from(byte(rng)) * u32::from(a) / 255) as u8;
        }
        px[3] = a;
    }
    pixmap
}

/// A layer whose coverage is random, with runs of nothing and of everything, over the
/// picture but its first and last rows and columns; and its mask, for tiny-skia.
fn random_layer(rng: &mut Rng) -> (Lines, Mask) {
    let mut mask = Mask::new(SIZE, SIZE).unwrap();
    for (i, c) in mask.data_mut().iter_mut().enumerate() {
        let (x, y) = (i as u32 % SIZE, i as u32 / SIZE);
        let inside = (1..SIZE - 1).contains(&x) && (1..SIZE - 1).contains(&y);
        *c = match (inside, x / 8 % 4) {
            (false, _) | (_, 0) => 0,
            (_, 1) => 255,
            _ => byte(rng),
        };
    }
    let mut lines = Lines::default();
    let data = mask.data().to_vec();
    lines.mask = Mask::from_vec(data, IntSize::from_wh(SIZE, SIZE).unwrap());
    lines.dirty = Some([1, 1, SIZE as i32 - 1, SIZE as i32 - 1]);
    (lines, mask)
}

/// The largest difference of a channel between two pictures.
fn worst_channel(a: &[u8], b: &[u8]) -> f64 {
    let pairs = a.iter().zip(b);
    pairs
        .map(|(x, y)| f64::from(x.abs_diff(*y)))
        .fold(0.0, f64::max)
}

#[test]
fn compositing_matches_tiny_skias_source_over_through_a_mask() {
    // Both blend in integers, with the colour's alpha times the coverage as the source's
    // alpha. Here each channel is rounded to nearest once a layer; tiny-skia's low-precision
    // pipeline divides by 256 and rounds up, a step at a time: a channel may differ by up
    // to 4 levels. Against the exact blend, here a channel is within a level a layer. Two
    // layers are one pass here and two fills there.
    let mut rng = Rng::new(18);
    let (mut from_reference, mut from_exact) = (0.0f64, [0.0f64; 2]);
    let rect = Rect::from_xywh(0.0, 0.0, SIZE as f32, SIZE as f32).unwrap();
    for case in 0..60 {
        let flat = [byte(&mut rng), byte(&mut rng), byte(&mut rng), 255];
        let under = background(&mut rng, flat);
        let colours = [0, 1].map(|k| {
            let a = match (case + k) % 3 {
                0 => 255,
                _ => byte(&mut rng),
            };
            [byte(&mut rng), byte(&mut rng), byte(&mut rng), a]
        });
        let layers = [random_layer(&mut rng), random_layer(&mut rng)];
        let count = 1 + case % 2;
        let mut ours = under.clone();
        let second = (count == 2).then_some((&layers[1].0, colours[1]));
        composite(
            &mut ours,
            [Some((&layers[0].0, colours[0])), second],
            [flat; 2],
        );
        let mut reference = under.clone();
        let mut exact: Vec<f64> = under.data().iter().map(|&c| f64::from(c)).collect();
        for (colour, (_, mask)) in colours.iter().zip(&layers).take(count) {
            let [r, g, b, a] = *colour;
            let mut paint = Paint::default();
            paint.set_color_rgba8(r, g, b, a);
            reference.fill_rect(rect, &paint, Transform::identity(), Some(mask));
            for (px, &coverage) in exact.chunks_exact_mut(4).zip(mask.data()) {
                let s = f64::from(a) * f64::from(coverage) / (255.0 * 255.0);
                for (c, top) in px.iter_mut().zip([r, g, b, 255]) {
                    *c = f64::from(top) * s + *c * (1.0 - s);
                }
            }
        }
        let ours = ours.data();
        from_reference = from_reference.max(worst_channel(ours, reference.data()));
        let off = ours
            .iter()
            .zip(&exact)
            .map(|(&o, e)| (f64::from(o) - e).abs());
        let off = off.fold(0.0, f64::max);
        from_exact[count - 1] = from_exact[count - 1].max(off);
    }
    assert!(
        from_reference <= 4.0,
        "a channel differs by {from_reference}"
    );
    assert!(
        from_exact[0] <= 1.0,
        "one layer: {} from exact",
        from_exact[0]
    );
    assert!(
        from_exact[1] <= 2.0,
        "two layers: {} from exact",
        from_exact[1]
    );
}

#[test]
fn source_over_of_premultiplied_pixels_matches_tiny_skias() {
    // `over` (a sprite's texel on the picture) against tiny-skia drawing one pixmap on
    // another: the same to the level.
    let mut rng = Rng::new(19);
    for _ in 0..20 {
        let under = background(&mut rng, [0; 4]);
        let top = background(&mut rng, [0; 4]);
        let mut ours = under.clone();
        for (p, t) in ours
            .data_mut()
            .chunks_exact_mut(4)
            .zip(top.data().chunks_exact(4))
        {
            let [p0, t0] = [&*p, t].map(|q| u32::from_le_bytes([q[0], q[1], q[2], q[3]]));
            p.copy_from_slice(&over(t0, p0).to_le_bytes());
        }
        let mut reference = under.clone();
        let paint = PixmapPaint::default();
        reference.draw_pixmap(0, 0, top.as_ref(), &paint, Transform::identity(), None);
        assert!(ours.data() == reference.data());
    }
}
