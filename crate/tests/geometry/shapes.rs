//! The playground's shapes (web/src/shapes.ts), in the same coordinates, and one of our
//! own with flat corners.

pub fn slab() -> Vec<[f64; 2]> {
    super::common::rect(400.0, 200.0)
}

/// The slab with a point in the middle of each side: corners of 180° the cells there
/// must not keep.
pub fn slab_with_midpoints() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [200.0, 0.0],
        [400.0, 0.0],
        [400.0, 100.0],
        [400.0, 200.0],
        [200.0, 200.0],
        [0.0, 200.0],
        [0.0, 100.0],
    ]
}

pub fn lbeam() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [400.0, 0.0],
        [400.0, 90.0],
        [110.0, 90.0],
        [110.0, 320.0],
        [0.0, 320.0],
    ]
}

pub fn u() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [360.0, 0.0],
        [360.0, 280.0],
        [260.0, 280.0],
        [260.0, 100.0],
        [100.0, 100.0],
        [100.0, 280.0],
        [0.0, 280.0],
    ]
}

/// The ten-pointed star, rounded to thousandths as shapes.ts rounds it.
pub fn star() -> Vec<[f64; 2]> {
    (0..10)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2 + 2.0 * std::f64::consts::PI * i as f64 / 10.0;
            let r = if i % 2 == 0 { 180.0 } else { 74.0 };
            let round = |v: f64| (v * 1000.0).round() / 1000.0;
            [round(180.0 + r * a.cos()), round(180.0 + r * a.sin())]
        })
        .collect()
}
