//! Native benchmarks of the core: the samplers at 10k and 100k sites, pattern building,
//! the first step after a strike, a full shattering, the body geometry of every fragment
//! it leaves, and heap bytes per cell, at 1k, 10k and 100k cells (square outlines).
//!
//! `cargo bench -p kiretsu --bench core` (criterion prints the times; the memory figures
//! are printed first).

#![allow(missing_docs)] // criterion's macros generate undocumented items

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use kiretsu::{
    Fracture, Frame, Geometry, Model, Options, Outline, Pattern, Polygons, Sampler,
    DEFAULT_MAX_VERTICES,
};

const CELL: f64 = 10.0;

/// The side of a square holding about `cells` cells of size `CELL`.
fn side(cells: f64) -> f64 {
    (cells / 0.6495).sqrt() * CELL
}

fn square(cells: f64) -> Vec<[f64; 2]> {
    let s = side(cells);
    vec![[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]]
}

fn options(model: Model) -> Options {
    Options {
        cell_size: CELL,
        seed: 1,
        model,
        step_size: CELL,
        ..Options::default()
    }
}

fn top_centre(cells: f64) -> [f64; 2] {
    [side(cells) / 2.0, side(cells) - 1.0]
}

/// Both samplers side by side: a square holding about `sites` sites (Bridson's density,
/// 0.62 per `r²`), throughput in sites per second.
fn samplers(c: &mut Criterion) {
    let mut group = c.benchmark_group("sampler");
    group.sample_size(20);
    for sites in [10_000.0, 100_000.0] {
        let s = (sites / 0.623f64).sqrt() * CELL;
        let outline = Outline::new(&[[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]]).unwrap();
        for (name, sampler) in [("bridson", Sampler::Bridson), ("darts", Sampler::Darts)] {
            let n = sampler.sites(&outline, CELL, 1).unwrap().len();
            group.throughput(Throughput::Elements(n as u64));
            let id = BenchmarkId::new(name, sites as u64);
            group.bench_with_input(id, &outline, |b, o| {
                b.iter(|| sampler.sites(o, CELL, 1).unwrap())
            });
        }
    }
    group.finish();
}

fn bench(c: &mut Criterion) {
    let sizes = [1_000.0, 10_000.0, 100_000.0];
    for &n in &sizes {
        let f = Fracture::new(&square(n), &options(Model::BreakPoints)).unwrap();
        let cells = f.pattern().cells().len();
        let mut g = f.clone();
        g.strike(top_centre(n), [0.0, -1.0], None).unwrap();
        while !g.tips().is_empty() || g.time() < CELL * 2.0 {
            g.step();
        }
        println!(
            "memory: {cells} cells: pattern {:.0} B/cell after building; {:.0} B/cell after a full shattering",
            f.heap_bytes() as f64 / cells as f64,
            g.heap_bytes() as f64 / cells as f64,
        );
    }
    let mut group = c.benchmark_group("pattern");
    group.sample_size(10);
    for &n in &sizes {
        let outline = Outline::new(&square(n)).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(n as u64), &n, |b, _| {
            b.iter(|| Pattern::new(outline.clone(), CELL, 1).unwrap())
        });
    }
    group.finish();

    for model in [Model::Nodes, Model::BreakPoints] {
        let name = match model {
            Model::Nodes => "nodes",
            Model::BreakPoints => "breakpoints",
        };
        let mut group = c.benchmark_group(format!("first_step/{name}"));
        for &n in &sizes {
            let f = Fracture::new(&square(n), &options(model)).unwrap();
            group.bench_with_input(BenchmarkId::from_parameter(n as u64), &n, |b, _| {
                b.iter_batched_ref(
                    || f.clone(),
                    |f| {
                        f.strike(top_centre(n), [0.0, -1.0], None).unwrap();
                        f.step();
                    },
                    criterion::BatchSize::LargeInput,
                )
            });
        }
        group.finish();
        let mut group = c.benchmark_group(format!("shatter/{name}"));
        group.sample_size(10);
        for &n in &sizes {
            let f = Fracture::new(&square(n), &options(model)).unwrap();
            let diag = side(n) * 2.0;
            group.bench_with_input(BenchmarkId::from_parameter(n as u64), &n, |b, _| {
                b.iter_batched_ref(
                    || f.clone(),
                    |f| {
                        f.strike(top_centre(n), [0.0, -1.0], None).unwrap();
                        while f.time() < diag {
                            f.step();
                        }
                    },
                    criterion::BatchSize::LargeInput,
                )
            });
        }
        group.finish();
    }
}

/// Outline rings, convex parts (at the default limit, relative to the centroid) and mass
/// properties of every fragment of a full shattering, with the buffers kept across
/// bodies as a game keeps them across frames.
fn geometry(c: &mut Criterion) {
    let mut group = c.benchmark_group("geometry/fragments");
    for &n in &[1_000.0, 10_000.0, 100_000.0] {
        let mut f = Fracture::new(&square(n), &options(Model::BreakPoints)).unwrap();
        f.strike(top_centre(n), [0.0, -1.0], None).unwrap();
        while !f.tips().is_empty() || f.time() < CELL * 2.0 {
            f.step();
        }
        let fragments: Vec<Vec<u32>> = f
            .bodies()
            .into_iter()
            .filter(|b| !b.main)
            .map(|b| b.cells)
            .collect();
        let cells: usize = fragments.iter().map(Vec::len).sum();
        println!(
            "geometry: {} cells: {} fragments holding {cells} cells",
            f.pattern().cells().len(),
            fragments.len()
        );
        let mut geometry = Geometry::new();
        let (mut rings, mut parts) = (Polygons::new(), Polygons::new());
        group.bench_with_input(BenchmarkId::from_parameter(n as u64), &n, |b, _| {
            b.iter(|| {
                let mut inertia = 0.0;
                for body in &fragments {
                    let p = f.pattern();
                    inertia += geometry.mass_properties(p, body).unwrap().inertia;
                    geometry.outline(p, body, &mut rings).unwrap();
                    geometry
                        .convex_parts(p, body, DEFAULT_MAX_VERTICES, Frame::Centroid, &mut parts)
                        .unwrap();
                }
                inertia
            })
        });
    }
    group.finish();
}

criterion_group!(benches, samplers, bench, geometry);
criterion_main!(benches);
