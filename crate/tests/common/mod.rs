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
