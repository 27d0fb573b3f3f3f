//! Refinement (issue 19): the largest one-cell piece a blow knocks off a wall of cell size
//! 40 made a fracture object of its own with about 100 cells (factor 0.12), as
//! `npm run bench:wasm` measures it in wasm (goal ≤ 0.3 ms there).
#![allow(missing_docs)] // criterion's macros generate undocumented items

use criterion::{criterion_group, criterion_main, Criterion};
use kiretsu::{Fracture, Options, Refine};

fn refine(c: &mut Criterion) {
    let options = Options {
        cell_size: 40.0,
        seed: 3,
        refine: Some(Refine {
            factor: 0.12,
            min_cell_size: 1.0,
            max_depth: 1,
        }),
        ..Options::default()
    };
    let wall = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let mut f = Fracture::new(&wall, &options).expect("the wall");
    f.strike([200.0, 200.0], [0.0, -1.0], Some(150.0))
        .expect("a blow");
    f.propagate(2000.0).expect("time runs on");
    let bodies = f.bodies();
    let body = (0..bodies.len())
        .filter(|&b| !bodies[b].main && bodies[b].cells.len() == 1)
        .max_by(|&a, &b| bodies[a].area.total_cmp(&bodies[b].area))
        .expect("a one-cell piece") as u32;
    let cells = f.refine(body).expect("refined").pattern().cells().len();
    c.bench_function(&format!("refine one cell into {cells} cells"), |b| {
        b.iter(|| f.refine(body).expect("refined"))
    });
}

criterion_group!(benches, refine);
criterion_main!(benches);
