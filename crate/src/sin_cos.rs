//! A sine and cosine of our own: the platform's may differ in the last bit between native
//! and wasm, and a moved body's rotation must give the same pixels and the same strikes
//! on both (the renderer turns bodies with it, `Fracture::strike_moved` turns them back).

/// `(sin x, cos x)` computed the same way on every platform (the platform's `sin` and
/// `cos` may differ in the last bit between native and wasm): reduction by π/2 in two
/// parts, then Taylor polynomials on `[−π/4, π/4]` (error below 1e-16 there).
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if !x.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    const PIO2_HI: f64 = std::f64::consts::FRAC_PI_2;
    const PIO2_LO: f64 = 6.123_233_995_736_766e-17;
    let k = (x / PIO2_HI).round();
    let r = (x - k * PIO2_HI) - k * PIO2_LO;
    let r2 = r * r;
    // sin r = r − r³/3! + …, cos r = 1 − r²/2! + …, Horner from the highest term, each
    // step's divisor's inverse a constant: this runs for every moved body every frame, and
    // a division takes several multiplications' time.
    const INVERSES: [[f64; 2]; 9] = {
        let mut out = [[0.0; 2]; 9];
        let mut i = 0;
        while i < 9 {
            let n = (i + 1) as f64;
            out[i] = [
                1.0 / ((2.0 * n) * (2.0 * n + 1.0)),
                1.0 / ((2.0 * n - 1.0) * (2.0 * n)),
            ];
            i += 1;
        }
        out
    };
    let mut s = 0.0;
    let mut c = 0.0;
    for [to_s, to_c] in INVERSES.iter().rev() {
        s = 1.0 - s * r2 * to_s;
        c = 1.0 - c * r2 * to_c;
    }
    let s = r * s;
    match (k.rem_euclid(4.0)) as u8 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_matches_the_platform_closely() {
        for i in -400..=400 {
            let x = i as f64 * 0.0173;
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() < 1e-15, "sin {x}: {s} vs {}", x.sin());
            assert!((c - x.cos()).abs() < 1e-15, "cos {x}: {c} vs {}", x.cos());
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
