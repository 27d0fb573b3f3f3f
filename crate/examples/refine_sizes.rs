//! Pieces of many sizes (issue 19, item 4): the size distribution of the pieces three
//! blows knock off a 400 × 200 wall, for a coarse wall whose debris near each blow is
//! refined (`Fracture::refine_debris`, down to the depth limit) against a fine wall
//! without refinement.
//!
//! ```text
//! cargo run --release --example refine_sizes
//! ```
//!
//! Prints, for each wall, how many pieces broke off and a histogram of their areas in
//! powers of two. (How long refining one cell into about 100 takes is `benches/refine.rs`.)

use std::collections::BTreeMap;

use kiretsu::{EventKind, Fracture, Options, Refine};

const WALL: [[f64; 2]; 4] = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
/// Three blows of reach 110 at the top, downward, as a game developer tried them.
const BLOWS: [[f64; 2]; 3] = [[100.0, 200.0], [200.0, 200.0], [300.0, 200.0]];
const REACH: f64 = 110.0;
/// Far past the end of every crack the blows start.
const SETTLE: f64 = 2000.0;

fn main() {
    let coarse = Options {
        cell_size: 40.0,
        seed: 3,
        refine: Some(Refine {
            factor: 0.4,
            min_cell_size: 2.0,
            max_depth: 3,
        }),
        ..Options::default()
    };
    let fine = Options {
        cell_size: 10.0,
        seed: 3,
        ..Options::default()
    };
    for (name, options) in [
        (
            "coarse (cell size 40) with refinement (0.4, 3 levels)",
            coarse,
        ),
        ("fine (cell size 10) without refinement", fine),
    ] {
        let mut wall = Fracture::new(&WALL, &options).expect("the wall");
        for p in BLOWS {
            wall.strike(p, [0.0, -1.0], Some(REACH))
                .expect("a blow on the wall");
        }
        let mut areas = Vec::new();
        let mut refined = 0;
        debris(&mut wall, false, &mut areas, &mut refined);
        println!("\n{name}: {} pieces, {refined} refinements", areas.len());
        histogram(&areas);
    }
}

/// Runs `f`'s cracks to their end and adds the area of every piece it ends in to `areas`
/// (its main body too if `with_main`), refining each fragment the debris rule picks and
/// taking that object's pieces instead.
fn debris(f: &mut Fracture, with_main: bool, areas: &mut Vec<f64>, refined: &mut usize) {
    f.propagate(SETTLE).expect("time runs on");
    // The strike that split each body off last (a fragment may split again).
    let mut split_by = BTreeMap::new();
    for event in f.drain_events().iter() {
        if let EventKind::FragmentDetached { body, strike, .. } = event.kind {
            split_by.insert(body, strike);
        }
    }
    for (b, info) in f.bodies().into_iter().enumerate() {
        if info.main {
            if with_main {
                areas.push(info.area);
            }
            continue;
        }
        let strike = split_by[&(b as u32)];
        let rule = f
            .refine_options()
            .map(|_| f.refine_debris(b as u32, strike));
        match rule.transpose().expect("the debris rule").flatten() {
            Some(mut child) => {
                *refined += 1;
                debris(&mut child, true, areas, refined);
            }
            None => areas.push(info.area),
        }
    }
}

/// Prints how many of `areas` fall in each power-of-two bin, with a bar.
fn histogram(areas: &[f64]) {
    let mut bins = BTreeMap::new();
    for &a in areas {
        *bins.entry(a.log2().floor() as i32).or_insert(0usize) += 1;
    }
    let most = bins.values().copied().max().unwrap_or(1);
    for (k, n) in bins {
        let lo = 2f64.powi(k);
        let bar = "#".repeat((n * 50).div_ceil(most));
        println!("  area {:>7.1} – {:>7.1}  {n:>5}  {bar}", lo, 2.0 * lo);
    }
}
