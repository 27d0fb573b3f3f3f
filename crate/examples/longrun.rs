//! Long runs natively (issue 7): thousands of strikes and a million steps on one object,
//! then the same on objects rebuilt again and again.
//!
//! ```text
//! cargo run --release --example longrun [STRIKES] [STEPS_BETWEEN]
//! ```
//!
//! Prints, every tenth of the run, the object's `heap_bytes()`, what it holds (strikes,
//! hits, events, bodies) and the mean time of a step in that stretch, so growth and
//! slow-down show as trends. The wasm twin, which reports linear memory, is
//! `tests/wasm/longrun.mjs`.

use std::time::Instant;

use kiretsu::{Fracture, Material, Model, Options, Rng};

const W: f64 = 1000.0;
const H: f64 = 560.0;

fn options(model: Model) -> Options {
    Options {
        cell_size: 6.5, // about 10k cells
        seed: 11,
        material: Material {
            alpha: 2.0,
            beta: 0.2,
            gamma: 1.0,
        },
        model,
        step_size: 6.5,
        anchors: vec![[W * 0.5, 1.0].into()],
        ..Options::default()
    }
}

fn outline() -> Vec<[f64; 2]> {
    vec![[0.0, 0.0], [W, 0.0], [W, H], [0.0, H]]
}

/// A random strike somewhere on the object (refused when the point misses every cell).
fn strike(f: &mut Fracture, rng: &mut Rng) -> bool {
    let p = [rng.next_f64() * W, rng.next_f64() * H];
    let a = rng.next_f64() * std::f64::consts::TAU;
    let reach = 20.0 + rng.next_f64() * 160.0;
    f.strike(p, [a.cos(), a.sin()], Some(reach)).is_ok()
}

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<usize>());
    let strikes = args.next().and_then(Result::ok).unwrap_or(3000);
    let between = args.next().and_then(Result::ok).unwrap_or(333);
    for model in [Model::BreakPoints, Model::Nodes] {
        println!("# one object, {model:?}: {strikes} strikes, {between} steps after each");
        println!("strikes  steps      heap_MiB  bodies  events   mean_step_us");
        let t0 = Instant::now();
        let mut f = Fracture::new(&outline(), &options(model)).unwrap();
        let mut rng = Rng::new(7);
        let build = t0.elapsed().as_secs_f64();
        let mut steps = 0u64;
        let block = (strikes / 10).max(1);
        let mut block_time = 0.0;
        let mut block_steps = 0u64;
        for k in 1..=strikes {
            strike(&mut f, &mut rng);
            let t = Instant::now();
            for _ in 0..between {
                f.step();
            }
            block_time += t.elapsed().as_secs_f64();
            block_steps += between as u64;
            steps += between as u64;
            let _ = f.drain_events();
            if k % block == 0 {
                println!(
                    "{k:>7}  {steps:>9}  {:>8.2}  {:>6}  {:>7}  {:>8.2}",
                    f.heap_bytes() as f64 / (1 << 20) as f64,
                    f.body_count(),
                    f.events().len(),
                    1e6 * block_time / block_steps as f64
                );
                (block_time, block_steps) = (0.0, 0);
            }
        }
        println!(
            "built {:.1} ms, {} cells; total {:.2} s",
            build * 1e3,
            f.pattern().cells().len(),
            t0.elapsed().as_secs_f64()
        );

        let rebuilds = 100;
        println!(
            "# rebuilt objects, {model:?}: {rebuilds} × (30 strikes, {between} steps after each)"
        );
        println!("object  heap_MiB  mean_step_us");
        for k in 1..=rebuilds {
            let mut f = Fracture::new(&outline(), &options(model)).unwrap();
            let mut time = 0.0;
            for _ in 0..30 {
                strike(&mut f, &mut rng);
                let t = Instant::now();
                for _ in 0..between {
                    f.step();
                }
                time += t.elapsed().as_secs_f64();
            }
            if k % (rebuilds / 10) == 0 {
                println!(
                    "{k:>6}  {:>8.2}  {:>8.2}",
                    f.heap_bytes() as f64 / (1 << 20) as f64,
                    1e6 * time / (30 * between) as f64
                );
            }
        }
    }
}
