//! A random outline and a random sequence of calls — strike, step, propagate, seek,
//! set_step_size, set_material, refine — with arbitrary numbers, NaN and ∞ included. A
//! refinement leaves its parent as it was and is a sound object of its own covering the
//! body it was made from. Nothing may panic;
//! every refused call leaves `state_json` unchanged; the invariants hold after every call;
//! cracks never heal as time moves forward; and the final state equals a fresh object
//! that replays only the strikes that landed (SPEC §4: the world at T is a function of
//! the pattern and the strikes with T_k ≤ T).
#![no_main]

use arbitrary::{Arbitrary, Unstructured};
use kiretsu::scenario::{state_json, OutlineSpec};
use kiretsu::{Fracture, Material, Model, Options, Refine, Sampler};
use kiretsu_fuzz::{
    check_fracture, check_pattern, cracked_set, refused_changes_nothing, small_enough, MAX_ACTIONS,
    MAX_POINTS,
};
use libfuzzer_sys::fuzz_target;

/// A number: mostly one in a useful range, sometimes a special value or any f64 at all.
#[derive(Clone, Copy, Debug)]
struct Num(f64);

impl<'a> Arbitrary<'a> for Num {
    fn arbitrary(u: &mut Unstructured<'a>) -> arbitrary::Result<Num> {
        const SPECIAL: [f64; 12] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            1e300,
            1e-300,
        ];
        Ok(Num(match u.int_in_range(0u8..=15)? {
            0 => SPECIAL[u.choose_index(SPECIAL.len())?],
            1 => f64::from_bits(u.arbitrary()?),
            // A "unit" number in [0, 1] with 16 bits of resolution.
            _ => u.arbitrary::<u16>()? as f64 / 65535.0,
        }))
    }
}

impl Num {
    /// Maps a unit number to `[lo, hi]`; other values pass through.
    fn within(self, lo: f64, hi: f64) -> f64 {
        if (0.0..=1.0).contains(&self.0) && self.0.to_bits() != (-0.0f64).to_bits() {
            lo + (hi - lo) * self.0
        } else {
            self.0
        }
    }
}

#[derive(Debug, Arbitrary)]
enum Shape {
    /// Star-shaped around the origin (simple by construction, concave allowed): radii and
    /// angular jitter per vertex.
    Star { rays: Vec<(u8, u8)> },
    /// Any points at all.
    Raw { points: Vec<(Num, Num)> },
}

#[derive(Debug, Arbitrary)]
enum Act {
    Strike {
        x: Num,
        y: Num,
        dx: Num,
        dy: Num,
        reach: Option<Num>,
    },
    Steps(u8),
    Propagate(Num),
    Seek(Num),
    SetStep(Num),
    SetMaterial(Num, Num, Num),
    /// `refine` (or `refine_struck` at a point, in a direction, with a reach) of a body.
    Refine {
        body: u16,
        struck: Option<(Num, Num, Num, Num)>,
    },
}

#[derive(Debug, Arbitrary)]
struct Input {
    shape: Shape,
    /// log2 of the outline's scale (star shapes are ~100 units across at 0).
    scale: i8,
    /// The cell size as a fraction of the outline's size (unit numbers: 1/3 .. 1/24, at
    /// most a few hundred cells: coverage needs variety more than size, and every call
    /// compares `state_json` before and after).
    cell: Num,
    seed: u64,
    nodes_model: bool,
    step: Num,
    material: (Num, Num, Num),
    anchors: Vec<(Num, Num)>,
    /// The refine option: factor (unit numbers: 0.25 .. 0.9), floor (a fraction of the
    /// cell size) and depth.
    refine: Option<(Num, Num, u8)>,
    actions: Vec<Act>,
}

/// A refinement of `body` of `f` (struck as `struck` asks): the parent unchanged, and a
/// child that is a sound object whose cells cover the body.
fn refine(f: &Fracture, body: u32, struck: Option<(Num, Num, Num, Num)>, scale: f64) {
    let before = state_json(f);
    let child = match struck {
        None => f.refine(body),
        Some((x, y, dx, dy)) => {
            let p = [
                x.within(-100.0, 100.0) * scale,
                y.within(-100.0, 100.0) * scale,
            ];
            f.refine_struck(body, p, [dx.within(-1.0, 1.0), dy.within(-1.0, 1.0)], None)
        }
    };
    assert!(state_json(f) == before, "refining changed the parent");
    let Ok(child) = child else {
        return;
    };
    check_pattern(&child);
    check_fracture(&child);
    assert_eq!(child.depth(), f.depth() + 1);
    let want = f.bodies()[body as usize].area;
    let got: f64 = child.pattern().cells().iter().map(|c| c.area).sum();
    assert!(
        (got - want).abs() <= 1e-9 * want.max(1e-300),
        "the refined cells cover {got}, the body {want}"
    );
}

fn outline(shape: &Shape, scale: f64) -> Vec<[f64; 2]> {
    match shape {
        Shape::Star { rays } => {
            let n = rays.len().clamp(3, MAX_POINTS);
            (0..n)
                .map(|i| {
                    let (r, j) = rays.get(i).copied().unwrap_or((128, 128));
                    let radius = (20.0 + 80.0 * r as f64 / 255.0) * scale;
                    let a = (i as f64 + 0.05 + 0.9 * j as f64 / 255.0) / n as f64
                        * std::f64::consts::TAU;
                    [radius * a.cos(), radius * a.sin()]
                })
                .collect()
        }
        Shape::Raw { points } => points
            .iter()
            .take(MAX_POINTS + 1)
            .map(|&(x, y)| {
                [
                    x.within(-100.0, 100.0) * scale,
                    y.within(-100.0, 100.0) * scale,
                ]
            })
            .collect(),
    }
}

/// A strike that landed: when, where, which way, how far, with which material.
type Landed = (f64, [f64; 2], [f64; 2], Option<f64>, Material);

fuzz_target!(|input: Input| {
    let scale = 2f64.powi(input.scale as i32 / 4);
    let points = outline(&input.shape, scale);
    let size = 200.0 * scale;
    let cell_size = input.cell.within(size / 24.0, size / 3.0);
    if !small_enough(&OutlineSpec::Ring(points.clone()), cell_size)
        || input.actions.len() > MAX_ACTIONS
    {
        return;
    }
    let material = |(a, b, c): (Num, Num, Num)| Material {
        alpha: a.within(0.05, 4.0),
        beta: b.within(0.05, 4.0),
        gamma: c.within(0.05, 4.0),
    };
    let options = Options {
        cell_size,
        seed: input.seed,
        // Both samplers, without another input field (the corpus keeps its meaning).
        sampler: Sampler::ALL[(input.seed % 2) as usize],
        material: material(input.material),
        model: if input.nodes_model {
            Model::Nodes
        } else {
            Model::BreakPoints
        },
        step_size: input.step.within(0.0, 20.0 * scale),
        anchors: input
            .anchors
            .iter()
            .take(3)
            .map(|&(x, y)| {
                [
                    x.within(-100.0, 100.0) * scale,
                    y.within(-100.0, 100.0) * scale,
                ]
                .into()
            })
            .collect(),
        refine: input.refine.map(|(factor, floor, depth)| Refine {
            factor: factor.within(0.25, 0.9),
            min_cell_size: floor.within(0.05, 1.0) * cell_size,
            max_depth: u32::from(depth % 4),
        }),
    };
    let Ok(mut f) = Fracture::new(&points, &options) else {
        return;
    };
    check_pattern(&f);
    check_fracture(&f);
    let mut landed: Vec<Landed> = Vec::new();
    let mut cracked = cracked_set(&f);
    let mut current_material = options.material;
    for act in &input.actions {
        let t_before = f.time();
        match *act {
            Act::Strike {
                x,
                y,
                dx,
                dy,
                reach,
            } => {
                let p = [
                    x.within(-100.0, 100.0) * scale,
                    y.within(-100.0, 100.0) * scale,
                ];
                let d = [dx.within(-1.0, 1.0), dy.within(-1.0, 1.0)];
                let r = reach.map(|r| r.within(0.0, 300.0 * scale));
                if refused_changes_nothing(&mut f, |f| f.strike(p, d, r)).is_some() {
                    // A strike in the past discards the strikes after it.
                    landed.retain(|s| s.0 <= t_before);
                    landed.push((t_before, p, d, r, current_material));
                }
            }
            Act::Steps(n) => (0..n).for_each(|_| f.step()),
            Act::Propagate(d) => {
                let d = d.within(0.0, 100.0 * scale);
                refused_changes_nothing(&mut f, |f| f.propagate(d));
            }
            Act::Seek(t) => {
                let t = t.within(0.0, 400.0 * scale);
                refused_changes_nothing(&mut f, |f| f.seek(t));
            }
            Act::SetStep(s) => {
                let s = s.within(0.0, 20.0 * scale);
                refused_changes_nothing(&mut f, |f| f.set_step_size(s));
            }
            Act::SetMaterial(a, b, c) => {
                let m = material((a, b, c));
                if refused_changes_nothing(&mut f, |f| f.set_material(m)).is_some() {
                    current_material = m;
                }
            }
            Act::Refine { body, struck } => {
                // Mostly a body the object has, sometimes one past them.
                let body = u32::from(body) % (f.body_count() as u32 + 1);
                refine(&f, body, struck, scale);
            }
        }
        check_fracture(&f);
        let now = cracked_set(&f);
        if f.time() >= t_before {
            assert!(cracked.is_subset(&now), "a crack healed moving forward");
        }
        cracked = now;
    }
    // Known and reported (docs/hostile-input.md, "open"): `step` can carry world time past
    // f64::MAX to ∞, where `seek` cannot follow, so such a history cannot be replayed.
    if !f.time().is_finite() || f.strikes().iter().any(|s| !s.time.is_finite()) {
        return;
    }
    // Replay the strikes that landed on a fresh object, seeking straight to each.
    let t = f.time();
    if f.strikes().iter().any(|s| s.time > t) {
        f.seek(f.strikes().iter().map(|s| s.time).fold(t, f64::max))
            .unwrap();
    }
    let t = f.time();
    let mut replay = Fracture::new(&points, &options).unwrap();
    for &(at, p, d, r, m) in &landed {
        replay.seek(at).unwrap();
        replay.set_material(m).unwrap();
        replay.strike(p, d, r).unwrap();
    }
    replay.seek(t).unwrap();
    assert!(
        state_json(&replay) == state_json(&f),
        "the state differs from a replay of its {} landed strikes",
        landed.len()
    );
});
