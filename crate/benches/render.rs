//! Native benchmark of the renderer: 1280×720 frames of a ~10k-cell object in the middle of
//! its propagation (break-point model: thousands of cracks, partial cracks, tips and
//! fragments on screen):
//!
//! - `cold`: one frame from nothing (a fresh renderer: every border and
//!   crack rasterised);
//! - `frames`: a [`Renderer`] drawing successive states one step apart, as a game loop
//!   does (the borders' coverage kept, the cracks' grown by the new ones);
//! - `frames_fragments_moving`: the same state each frame with every fragment moved and
//!   turned a little more each frame, as a physics engine would (moved bodies' lines are
//!   redrawn every frame).
//!
//! - `shattered_falling`: the playground's hardest phase — its 10k-cell slab (cell 2.2)
//!   struck once with unlimited reach, mid-shattering (thousands of fragments, cracks
//!   still running), every fragment falling and spinning a little more each frame (a
//!   kept renderer draws the one-cell specks flat and composites the other pieces'
//!   sprites; the frames that make them are not timed).
//!
//! Each case runs three times, side by side: with the default style's flat fills;
//! (`_textured`) with a 1024 × 512 brick texture (the golden test's, `tests/textured/`)
//! laid on the object instead; and (`_textured_rims`) with rims 3 pixels wide along the
//! broken edges too — the default style otherwise, so each does all the one before does.
//!
//! `cargo bench -p kiretsu --bench render` (a short run:
//! `cargo bench -p kiretsu --bench render -- --sample-size 10`).
#![allow(missing_docs)] // criterion's macros generate undocumented items

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use kiretsu::render::{BodyTransform, Pixmap, Renderer, Style, Texture, View};
use kiretsu::{Fracture, Model, Options};

#[path = "../tests/textured/mod.rs"]
mod textured;

const CELL: f64 = 10.0;
const WIDTH: u32 = 1280;
const HEIGHT: u32 = 720;
/// Successive states drawn by the `frames` benchmark.
const FRAMES: usize = 12;

/// A 16:9 slab of about 10k cells, struck at the top centre and propagated until a third
/// of its edges have cracked.
fn mid_propagation() -> Fracture {
    let area = 10_000.0 / 0.6495 * CELL * CELL;
    let h = (area * 9.0 / 16.0).sqrt();
    let w = area / h;
    let options = Options {
        cell_size: CELL,
        seed: 1,
        model: Model::BreakPoints,
        step_size: CELL,
        ..Options::default()
    };
    let mut f = Fracture::new(&[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]], &options).unwrap();
    f.strike([w / 2.0, h - 1.0], [0.0, -1.0], None).unwrap();
    let edges = f.pattern().edges().len();
    while f.cracked_edges().len() * 3 < edges {
        f.step();
    }
    f
}

/// Every fragment moved down and turned, more as `frame` grows.
fn moving(f: &Fracture, frame: u32) -> Vec<BodyTransform> {
    (0..f.body_count() as u32)
        .filter(|&b| !f.is_main(b))
        .map(|b| {
            let k = f64::from(frame % 30 + b % 3);
            BodyTransform::new(b, [0.0, -0.5 * k], 0.004 * k)
        })
        .collect()
}

/// The playground's slab (400 × 200, cell 2.2: about 10k cells) struck once at the top
/// with unlimited reach and propagated until `fragments` pieces have broken off.
fn shattering(fragments: usize) -> Fracture {
    let options = Options {
        cell_size: 2.2,
        ..Options::default()
    };
    let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let mut f = Fracture::new(&slab, &options).unwrap();
    f.strike([200.0, 195.0], [0.0, -1.0], None).unwrap();
    for _ in 0..100_000 {
        f.step();
        if f.body_count() >= fragments || f.tips().is_empty() {
            break;
        }
    }
    f
}

/// Every fragment falling: down by more each frame, sideways by its id, spinning.
fn falling(f: &Fracture, frame: u32) -> Vec<BodyTransform> {
    (0..f.body_count() as u32)
        .filter(|&b| !f.is_main(b))
        .map(|b| {
            let t = f64::from(frame) * 0.05 + f64::from(b % 7) * 0.02;
            let side = f64::from(b % 11) - 5.0;
            BodyTransform::new(b, [side * t, -60.0 * t * t], (0.5 + f64::from(b % 5)) * t)
        })
        .collect()
}

/// The ways a case is drawn: its name's suffix, the style and the texture.
fn looks() -> [(&'static str, Style, Option<Texture>); 3] {
    let (w, h) = (1024, 512);
    let bricks = Texture::new(&textured::bricks(w, h), w, h).unwrap();
    let rims = Style {
        rim_width: 3.0,
        ..Style::default()
    };
    [
        ("", Style::default(), None),
        ("_textured", Style::default(), Some(bricks.clone())),
        ("_textured_rims", rims, Some(bricks)),
    ]
}

/// A renderer drawing with `texture`.
fn renderer(texture: &Option<Texture>) -> Renderer {
    let mut r = Renderer::new();
    r.set_texture(texture.clone());
    r
}

fn bench(c: &mut Criterion) {
    let f = mid_propagation();
    let view = View::of(&f, WIDTH, HEIGHT);
    println!(
        "render: {WIDTH}×{HEIGHT}, {} cells, {} edges, {} cracked, {} partial, {} tips, {} bodies, t = {}",
        f.pattern().cells().len(),
        f.pattern().edges().len(),
        f.cracked_edges().len(),
        f.partial_edges().len(),
        f.tips().len(),
        f.body_count(),
        f.time(),
    );
    let mut states = vec![f.clone()];
    for _ in 1..FRAMES {
        let mut next = states.last().unwrap().clone();
        next.step();
        states.push(next);
    }
    let mut pixmap = Pixmap::new(WIDTH, HEIGHT).unwrap();
    let mut group = c.benchmark_group("render_1280x720_10k_cells");
    let shattered = shattering(4000);
    let shattered_view = View::of(&shattered, WIDTH, HEIGHT);
    println!(
        "shattered_falling: {} cells, {} bodies, {} partial edges, {} tips",
        shattered.pattern().cells().len(),
        shattered.body_count(),
        shattered.partial_edges().len(),
        shattered.tips().len(),
    );
    for (suffix, style, texture) in looks() {
        group.bench_function(format!("cold{suffix}"), |b| {
            b.iter(|| renderer(&texture).render_into(&mut pixmap, &f, &style, &view, &[]))
        });
        group.bench_function(format!("frames{suffix}"), |b| {
            b.iter_custom(|iters| {
                let mut r = renderer(&texture);
                let mut total = Duration::ZERO;
                let mut k = FRAMES;
                for _ in 0..iters {
                    if k == FRAMES {
                        // Start the sequence again from a renderer that drew its first state.
                        r.render_into(&mut pixmap, &states[0], &style, &view, &[]);
                        k = 1;
                    }
                    let start = Instant::now();
                    r.render_into(&mut pixmap, &states[k], &style, &view, &[]);
                    total += start.elapsed();
                    k += 1;
                }
                total
            })
        });
        group.bench_function(format!("frames_fragments_moving{suffix}"), |b| {
            b.iter_custom(|iters| {
                let mut r = renderer(&texture);
                r.render_into(&mut pixmap, &f, &style, &view, &moving(&f, 0));
                let mut total = Duration::ZERO;
                for i in 0..iters {
                    let transforms = moving(&f, i as u32 + 1);
                    let start = Instant::now();
                    r.render_into(&mut pixmap, &f, &style, &view, &transforms);
                    total += start.elapsed();
                }
                total
            })
        });
        // The renderer is kept over all samples, and the frames that make its sprites (and,
        // textured, work out its specks' colours) are not timed (it makes a few hundred a
        // frame; the playground's pieces break off a few dozen a frame, so it keeps up
        // there).
        let mut r = renderer(&texture);
        let (s, sv) = (&shattered, &shattered_view);
        for i in 0..20 {
            r.render_into(&mut pixmap, s, &style, sv, &falling(s, i));
        }
        group.bench_function(format!("shattered_falling{suffix}"), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for i in 0..iters {
                    let transforms = falling(s, i as u32 % 20 + 1);
                    let start = Instant::now();
                    r.render_into(&mut pixmap, s, &style, sv, &transforms);
                    total += start.elapsed();
                }
                total
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
