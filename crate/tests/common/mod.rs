//! Shapes shared by the integration tests.
#![allow(dead_code)]

pub fn rect(w: f64, h: f64) -> Vec<[f64; 2]> {
    vec![[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
}

pub fn l_shape() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [300.0, 0.0],
        [300.0, 100.0],
        [100.0, 100.0],
        [100.0, 300.0],
        [0.0, 300.0],
    ]
}

pub fn u_shape() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [300.0, 0.0],
        [300.0, 300.0],
        [200.0, 300.0],
        [200.0, 100.0],
        [100.0, 100.0],
        [100.0, 300.0],
        [0.0, 300.0],
    ]
}

pub fn star(points: usize, outer: f64, inner: f64) -> Vec<[f64; 2]> {
    (0..2 * points)
        .map(|i| {
            let a = std::f64::consts::PI * i as f64 / points as f64;
            let r = if i % 2 == 0 { outer } else { inner };
            [200.0 + r * a.cos(), 200.0 + r * a.sin()]
        })
        .collect()
}

pub fn disc(n: usize, r: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}
