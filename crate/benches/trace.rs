//! Native benchmark of tracing outlines from a sprite's alpha (`outline_from_alpha`) at
//! 512 × 512: a pane with a round window and a star-shaped hole (smooth anti-aliased
//! edges), and a rock with a ragged, noisy edge and specks around it.
//!
//! `cargo bench -p kiretsu --bench trace`

#![allow(missing_docs)] // criterion's macros generate undocumented items

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use kiretsu::{outline_from_alpha, Rng};

const SIDE: usize = 512;

/// A sprite with 4 × 4 samples a pixel.
fn sprite(inside: impl Fn(f64, f64) -> bool) -> Vec<u8> {
    common::sprite(SIDE, SIDE, 4, inside)
}

fn pane() -> Vec<u8> {
    sprite(|x, y| {
        let frame = (16.0..496.0).contains(&x) && (16.0..496.0).contains(&y);
        let window = (x - 256.0).powi(2) + (y - 330.0).powi(2) < 110.0 * 110.0;
        let (dx, dy) = (x - 256.0, y - 130.0);
        let star = (dx * dx + dy * dy).sqrt() < 50.0 + 22.0 * (5.0 * dy.atan2(dx)).cos();
        frame && !window && !star
    })
}

fn rock() -> Vec<u8> {
    let mut rng = Rng::new(5);
    let bumps: Vec<(f64, f64)> = (0..24)
        .map(|k| (1.0 + k as f64, rng.next_f64() * 6.0))
        .collect();
    // The ragged edge's radius by angle, from a table (a sum of 24 sines a sample would
    // make the setup slow).
    let radius: Vec<f64> = (0..4096)
        .map(|i| {
            let a = (i as f64 / 4096.0 - 0.5) * 2.0 * std::f64::consts::PI;
            200.0
                + bumps
                    .iter()
                    .map(|&(k, p)| 30.0 / k * (k * a + p).sin())
                    .sum::<f64>()
        })
        .collect();
    let mut rgba = sprite(|x, y| {
        let (dx, dy) = (x - 256.0, y - 256.0);
        let i = ((dy.atan2(dx) / (2.0 * std::f64::consts::PI) + 0.5) * 4096.0) as usize;
        (dx * dx + dy * dy).sqrt() < radius[i.min(4095)]
    });
    // Noise on the alpha everywhere, and specks.
    for px in rgba.chunks_exact_mut(4) {
        let noise = (rng.next_f64() - 0.5) * 60.0;
        px[3] = (f64::from(px[3]) + noise).clamp(0.0, 255.0) as u8;
        if rng.next_f64() < 0.002 {
            px[3] = 255;
        }
    }
    rgba
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("trace");
    for (name, make) in [("pane", pane as fn() -> Vec<u8>), ("rock", rock)] {
        for tolerance in [0.5, 2.0] {
            // Made once, and only when the benchmark runs (criterion calls this closure
            // once a sample, and not at all for those filtered out).
            let mut sprite: Option<Vec<u8>> = None;
            let side = SIDE as u32;
            group.bench_function(BenchmarkId::new(name, tolerance), |b| {
                let rgba = sprite.get_or_insert_with(|| {
                    let rgba = make();
                    let rings = outline_from_alpha(&rgba, side, side, 128, tolerance).unwrap();
                    println!(
                        "{name}, tolerance {tolerance}: {} rings, {} points",
                        rings.len(),
                        rings.iter().map(Vec::len).sum::<usize>()
                    );
                    rgba
                });
                b.iter(|| outline_from_alpha(rgba, side, side, 128, tolerance).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
