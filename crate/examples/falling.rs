//! The playground's falling frames drawn natively, for profiling the renderer on its own:
//!
//! ```text
//! cargo run --release --example falling [FROM] [TO] [REDRAWS] [still]
//! valgrind --tool=callgrind --toggle-collect='falling::measured' \
//!     target/release/examples/falling 30 70 0
//! ```
//!
//! The e2e test's scene (a 400 × 200 slab of 2.2-unit cells, struck at the top centre with
//! unlimited reach, Δd = 4) stepped frame by frame into a 980 × 690 picture, every piece
//! falling and spinning from the frame it breaks off (its own made-up launch, the same
//! every run). Frames FROM..TO (default 30..70: the cracks running, thousands of pieces in
//! the air) are timed; then the last frame is drawn REDRAWS more times (default 40, its
//! sprites all made) and the least of those is printed, the steadier figure on a busy
//! machine. Also printed: a hash of every frame's pixels, to check that a change keeps
//! them. `--toggle-collect` counts only the timed frames. With `still` nothing moves: the
//! playground with gravity off, its fragments resting where they broke off.

use std::time::Instant;

use kiretsu::render::{BodyTransform, Pixmap, Renderer, Style, View};
use kiretsu::{Fracture, Options};

/// A number in `[0, 1)` made from `n`, the same on every run.
fn hash01(n: u32) -> f64 {
    let x = (f64::from(n) * 12.9898 + 78.233).sin() * 43758.5453;
    x - x.floor()
}

#[inline(never)]
fn measured(
    r: &mut Renderer,
    pixmap: &mut Pixmap,
    f: &Fracture,
    style: &Style,
    view: &View,
    t: &[BodyTransform],
) -> u128 {
    let start = Instant::now();
    r.render_into(pixmap, f, style, view, t);
    start.elapsed().as_micros()
}

fn main() {
    let arg = |i: usize, default: usize| {
        std::env::args()
            .nth(i)
            .map_or(default, |s| s.parse().expect("a whole number"))
    };
    let (from, to, redraws) = (arg(1, 30), arg(2, 70).max(1), arg(3, 40));
    let from = from.min(to - 1);
    let still = std::env::args().nth(4).as_deref() == Some("still");
    let options = Options {
        cell_size: 2.2,
        step_size: 4.0,
        ..Options::default()
    };
    let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    let mut f = Fracture::new(&slab, &options).expect("a valid slab");
    f.strike([200.0, 195.0], [0.0, -1.0], None)
        .expect("a point inside");
    let style = Style::default();
    let view = View::of(&f, 980, 690);
    let mut pixmap = Pixmap::new(980, 690).expect("a 980 × 690 picture");
    let mut r = Renderer::new();
    let mut birth: Vec<usize> = vec![];
    let (mut total, mut hash, mut last) = (0, 0xcbf2_9ce4_8422_2325u64, vec![]);
    for frame in 0..to {
        f.step();
        while birth.len() < f.body_count() {
            birth.push(frame);
        }
        last = (0..f.body_count() as u32)
            .filter(|&b| !f.is_main(b) && !still)
            .map(|b| {
                let s = (frame - birth[b as usize]) as f64 / 60.0;
                let (vx, vy) = (80.0 * (hash01(b + 1) - 0.5), -140.0 + 100.0 * hash01(b + 5));
                let offset = [vx * s, vy * s - 600.0 * s * s];
                BodyTransform::new(b, offset, (0.6 + 1.8 * hash01(b + 7)) * s)
            })
            .collect();
        if frame >= from {
            total += measured(&mut r, &mut pixmap, &f, &style, &view, &last);
        } else {
            r.render_into(&mut pixmap, &f, &style, &view, &last);
        }
        for word in pixmap.data().chunks_exact(8) {
            let word = u64::from_le_bytes(word.try_into().expect("8 bytes"));
            hash = (hash ^ word).wrapping_mul(0x100_0000_01b3);
        }
    }
    let mut least = u128::MAX;
    for _ in 0..redraws {
        let start = Instant::now();
        r.render_into(&mut pixmap, &f, &style, &view, &last);
        least = least.min(start.elapsed().as_micros());
    }
    println!(
        "{} bodies, {} moved; frames {from}..{to}: {} µs a frame; redraw of the last: least {} µs; pixels' hash {hash:016x}",
        f.body_count(),
        last.len(),
        total / (to - from) as u128,
        if redraws > 0 { least } else { 0 },
    );
}
