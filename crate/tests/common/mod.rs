//! Shapes and helpers shared by the integration tests.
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

/// A `w × h` RGBA image (rows from the top) of a shape given as "is (x, y) inside?" in
/// pixel coordinates with y up from the bottom-left corner: each pixel's alpha is the
/// covered fraction of `samples × samples` points spread over it (anti-aliased edges).
pub fn sprite(w: usize, h: usize, samples: usize, inside: impl Fn(f64, f64) -> bool) -> Vec<u8> {
    let mut rgba = Vec::with_capacity(4 * w * h);
    let all = (samples * samples) as u32;
    for j in 0..h {
        for i in 0..w {
            let mut n = 0u32;
            for s in 0..samples {
                for t in 0..samples {
                    let x = i as f64 + (s as f64 + 0.5) / samples as f64;
                    let y = (h - j) as f64 - (t as f64 + 0.5) / samples as f64;
                    n += u32::from(inside(x, y));
                }
            }
            rgba.extend([120, 160, 200, ((255 * n + all / 2) / all) as u8]);
        }
    }
    rgba
}

/// Runs the `kiretsu` binary: exit code, stdout, stderr.
pub fn kiretsu(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_kiretsu"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Writes `text` to `name` in a scratch directory of this test process (`kind` tells the
/// test files' directories apart) and returns its path.
pub fn scratch_file(kind: &str, name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("kiretsu-{kind}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}
