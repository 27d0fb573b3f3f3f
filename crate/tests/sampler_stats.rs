//! The fast sampler against Bridson's (SPEC §1): at the same cell size, over several
//! seeds and shapes (a square, the U, a disc, a concave star), its points must match
//! Bridson's `k = 30` within the tolerances of [`compare`]. Two deliberately wrong
//! samplers show the comparison can fail: Roberts' ring variant (every candidate at
//! exactly `r(1 + ε)`, crystal-like) and Bridson's with `k = 3` (too sparse, gappy).
//!
//! The sizes here take seconds in a debug build; `KIRETSU_STATS_HEAVY=1` (set by
//! `scripts/test.sh` for its release run) samples ten times as many points.
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use glam::DVec2;
use kiretsu::{Outline, Rng, Sampler};
use spade::{DelaunayTriangulation, Point2, Triangulation};
use std::sync::OnceLock;

/// Points per sampling, and seeds per shape.
fn sizes() -> (f64, u64) {
    if std::env::var_os("KIRETSU_STATS_HEAVY").is_some_and(|v| v != "0" && !v.is_empty()) {
        (50_000.0, 6)
    } else {
        (4_000.0, 4)
    }
}

/// The four shapes, each with the cell size that gives it about `points` points.
fn shapes(points: f64) -> Vec<(&'static str, Outline, f64)> {
    let shapes = [
        ("square", common::rect(300.0, 300.0)),
        ("U", common::u_shape()),
        ("disc", common::disc(96, 150.0)),
        ("star", common::star(5, 190.0, 80.0)),
    ];
    shapes
        .into_iter()
        .map(|(name, pts)| {
            let outline = Outline::new(&pts).unwrap();
            let r = (outline.area() * 0.68 / points).sqrt();
            (name, outline, r)
        })
        .collect()
}

/// What is compared, pooled over the seeds of one shape.
#[derive(Clone, Debug, Default)]
struct Stats {
    count: f64,
    /// Nearest-neighbour distance in units of `r`: mean, coefficient of variation.
    nn_mean: f64,
    nn_cv: f64,
    /// Coefficient of variation of the Voronoi cell areas of sites at least 3r inside.
    area_cv: f64,
    /// The largest empty disk's radius in units of `r`, averaged over the seeds: the
    /// largest circumradius of a Delaunay triangle whose circumcentre lies inside, at
    /// least `r` from the outline.
    empty: f64,
}

/// Running sums for a mean and a coefficient of variation.
#[derive(Default)]
struct Moments {
    n: f64,
    sum: f64,
    sum2: f64,
}

impl Moments {
    fn add(&mut self, x: f64) {
        self.n += 1.0;
        self.sum += x;
        self.sum2 += x * x;
    }
    fn mean(&self) -> f64 {
        self.sum / self.n
    }
    fn cv(&self) -> f64 {
        let m = self.mean();
        (self.sum2 / self.n - m * m).max(0.0).sqrt() / m
    }
}

/// Distance from `p` to the outline's boundary.
fn to_boundary(outline: &Outline, p: DVec2) -> f64 {
    let pts = outline.points();
    (0..pts.len())
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            let t = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
            p.distance(a + (b - a) * t)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Panics unless every point lies inside and every pair is at least `r` apart (checked
/// exactly, with a grid of cells of side `r`).
fn check_points(outline: &Outline, points: &[DVec2], r: f64, what: &str) {
    let (min, max) = outline.bounds();
    let nx = ((max.x - min.x) / r) as usize + 1;
    let ny = ((max.y - min.y) / r) as usize + 1;
    let cell = |p: DVec2| {
        (
            (((p.x - min.x) / r) as usize).min(nx - 1),
            (((p.y - min.y) / r) as usize).min(ny - 1),
        )
    };
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); nx * ny];
    for (i, &p) in points.iter().enumerate() {
        assert!(outline.contains(p), "{what}: point {i} at {p} is outside");
        let (x, y) = cell(p);
        cells[y * nx + x].push(i);
    }
    for (i, &p) in points.iter().enumerate() {
        let (x, y) = cell(p);
        for cy in y.saturating_sub(1)..(y + 2).min(ny) {
            for cx in x.saturating_sub(1)..(x + 2).min(nx) {
                for &j in &cells[cy * nx + cx] {
                    assert!(
                        j == i || p.distance_squared(points[j]) >= r * r,
                        "{what}: points {i} and {j} are {} apart, less than {r}",
                        p.distance(points[j])
                    );
                }
            }
        }
    }
}

/// The statistics of several samplings of one shape (one per seed), in units of `r`.
fn stats(outline: &Outline, r: f64, runs: &[Vec<DVec2>]) -> Stats {
    let (mut nn, mut area) = (Moments::default(), Moments::default());
    let (mut count, mut empty) = (0.0, 0.0);
    for points in runs {
        count += points.len() as f64;
        let t = DelaunayTriangulation::<Point2<f64>>::bulk_load(
            points.iter().map(|p| Point2::new(p.x, p.y)).collect(),
        )
        .unwrap();
        for v in t.vertices() {
            let nearest = v.out_edges().map(|e| e.length_2()).fold(f64::MAX, f64::min);
            nn.add(nearest.sqrt() / r);
            let p = DVec2::new(v.position().x, v.position().y);
            if to_boundary(outline, p) < 3.0 * r {
                continue;
            }
            let corners: Vec<DVec2> = v
                .out_edges()
                .map(|e| {
                    let c = e.face().as_inner().expect("inside, so not on the hull");
                    let c = c.circumcenter();
                    DVec2::new(c.x, c.y)
                })
                .collect();
            let twice: f64 = (0..corners.len())
                .map(|i| corners[i].perp_dot(corners[(i + 1) % corners.len()]))
                .sum();
            area.add(twice.abs() / 2.0 / (r * r));
        }
        let mut largest: f64 = 0.0;
        for f in t.inner_faces() {
            let c = f.circumcenter();
            let c = DVec2::new(c.x, c.y);
            let a = f.vertices()[0].position();
            let radius = c.distance(DVec2::new(a.x, a.y)) / r;
            if radius > largest && outline.contains(c) && to_boundary(outline, c) >= r {
                largest = radius;
            }
        }
        empty += largest;
    }
    Stats {
        count,
        nn_mean: nn.mean(),
        nn_cv: nn.cv(),
        area_cv: area.cv(),
        empty: empty / runs.len() as f64,
    }
}

/// The tolerances of SPEC §1: what `got` fails against `bridson`, one line each.
fn compare(got: &Stats, bridson: &Stats) -> Vec<String> {
    let mut failed = Vec::new();
    let mut within = |what: &str, ratio: f64, lo: f64, hi: f64| {
        if !(lo..=hi).contains(&ratio) {
            failed.push(format!(
                "{what}: {ratio:.4} of Bridson's, not in {lo}..{hi}"
            ));
        }
    };
    within("site count", got.count / bridson.count, 0.99, 1.01);
    within(
        "nearest-neighbour mean",
        got.nn_mean / bridson.nn_mean,
        0.95,
        1.05,
    );
    within(
        "nearest-neighbour CV",
        got.nn_cv / bridson.nn_cv,
        0.75,
        1.33,
    );
    within("cell-area CV", got.area_cv / bridson.area_cv, 0.75, 1.33);
    within("largest empty disk", got.empty / bridson.empty, 0.0, 1.10);
    failed
}

/// Bridson's statistics for every shape, sampled once for all tests.
fn reference() -> &'static [(&'static str, Stats)] {
    static REFERENCE: OnceLock<Vec<(&'static str, Stats)>> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        let (points, seeds) = sizes();
        shapes(points)
            .into_iter()
            .map(|(shape, outline, r)| {
                let runs: Vec<Vec<DVec2>> = (1..=seeds)
                    .map(|seed| Sampler::Bridson.sites(&outline, r, seed).unwrap())
                    .collect();
                (shape, stats(&outline, r, &runs))
            })
            .collect()
    })
}

/// Samples the named shapes at every seed with `sampler`, checking each sampling's
/// points, and returns each shape's statistics next to Bridson's.
fn against_bridson(
    name: &str,
    only: &[&str],
    sampler: impl Fn(&Outline, f64, u64) -> Vec<DVec2>,
) -> Vec<(&'static str, Stats, Stats)> {
    let (points, seeds) = sizes();
    let mut out = Vec::new();
    for ((shape, outline, r), (_, bridson)) in shapes(points).into_iter().zip(reference()) {
        if !only.contains(&shape) {
            continue;
        }
        let runs: Vec<Vec<DVec2>> = (1..=seeds)
            .map(|seed| {
                let got = sampler(&outline, r, seed);
                check_points(
                    &outline,
                    &got,
                    r,
                    &format!("{name} on the {shape}, seed {seed}"),
                );
                got
            })
            .collect();
        let got = stats(&outline, r, &runs);
        println!("{name} on the {shape}: {got:.4?}\n  Bridson's: {bridson:.4?}");
        out.push((shape, got, bridson.clone()));
    }
    out
}

const ALL: [&str; 4] = ["square", "U", "disc", "star"];

#[test]
fn darts_match_bridson_within_the_tolerances() {
    let results = against_bridson("darts", &ALL, |o, r, seed| {
        Sampler::Darts.sites(o, r, seed).unwrap()
    });
    let failed: Vec<String> = results
        .iter()
        .flat_map(|(shape, got, bridson)| {
            compare(got, bridson)
                .into_iter()
                .map(move |f| format!("{shape}: {f}"))
        })
        .collect();
    assert!(failed.is_empty(), "{failed:#?}");
}

/// A sampler growing from active points like Bridson's, with its own candidates:
/// `candidate(rng, centre, attempt)`, `attempts` per active point.
fn grow(
    outline: &Outline,
    r: f64,
    seed: u64,
    attempts: u32,
    candidate: impl Fn(&mut Rng, DVec2, u32, f64) -> DVec2,
) -> Vec<DVec2> {
    let (min, max) = outline.bounds();
    let side = r / std::f64::consts::SQRT_2;
    let nx = ((max.x - min.x) / side) as usize + 1;
    let ny = ((max.y - min.y) / side) as usize + 1;
    let cell = |p: DVec2| {
        (
            ((p.x - min.x) / side) as usize,
            ((p.y - min.y) / side) as usize,
        )
    };
    let mut grid: Vec<Option<DVec2>> = vec![None; nx * ny];
    let mut rng = Rng::new(seed);
    let (mut points, mut active) = (Vec::new(), Vec::new());
    let free = |grid: &[Option<DVec2>], p: DVec2| {
        let inside = p.x >= min.x && p.y >= min.y && p.x <= max.x && p.y <= max.y;
        if !inside || !outline.contains(p) {
            return false;
        }
        let (x, y) = cell(p);
        (y.saturating_sub(2)..(y + 3).min(ny)).all(|cy| {
            (x.saturating_sub(2)..(x + 3).min(nx))
                .all(|cx| grid[cy * nx + cx].is_none_or(|q| q.distance_squared(p) >= r * r))
        })
    };
    // Seeds from a scan of the grid, so every region fills.
    for scan in 0..nx * ny {
        let p = min + (DVec2::new((scan % nx) as f64, (scan / nx) as f64) + 0.5) * side;
        if !free(&grid, p) {
            continue;
        }
        let (x, y) = cell(p);
        grid[y * nx + x] = Some(p);
        points.push(p);
        active.push(p);
        while let Some(&centre) = active.last() {
            let slot = (rng.next_f64() * active.len() as f64) as usize;
            let last = active.len() - 1;
            active.swap(slot, last);
            let phase = rng.next_f64();
            let placed = (0..attempts)
                .map(|k| candidate(&mut rng, centre, k, phase))
                .find(|&c| free(&grid, c));
            match placed {
                Some(c) => {
                    let (x, y) = cell(c);
                    grid[y * nx + x] = Some(c);
                    points.push(c);
                    active.push(c);
                }
                None => {
                    active.pop();
                }
            }
        }
    }
    points
}

#[test]
fn the_ring_variant_and_a_sparse_sampler_are_rejected() {
    // Roberts: candidates at exactly r(1 + ε), at angles evenly spaced from a random
    // phase; every nearest neighbour is then at the same distance.
    let ring = against_bridson("ring", &["square", "star"], |o, r, seed| {
        grow(o, r, seed, 18, |_, centre, k, phase| {
            let a = std::f64::consts::TAU * (phase + k as f64 / 18.0);
            centre + DVec2::new(a.cos(), a.sin()) * r * (1.0 + 1e-7)
        })
    });
    // Bridson's own candidates (uniform in the annulus [r, 2r]), but only three.
    let sparse = against_bridson("k = 3", &["square", "star"], |o, r, seed| {
        grow(o, r, seed, 3, |rng, centre, _, _| loop {
            let d = DVec2::new(rng.next_f64(), rng.next_f64()) * 4.0 - 2.0;
            if (1.0..=4.0).contains(&d.length_squared()) {
                break centre + d * r;
            }
        })
    });
    for (shape, got, bridson) in &ring {
        let failed = compare(got, bridson);
        assert!(
            failed.iter().any(|f| f.starts_with("nearest-neighbour CV")),
            "the ring variant passes on the {shape}: {failed:?}"
        );
    }
    for (shape, got, bridson) in &sparse {
        let failed = compare(got, bridson);
        assert!(
            failed.iter().any(|f| f.starts_with("site count")),
            "k = 3 passes on the {shape}: {failed:?}"
        );
    }
}
