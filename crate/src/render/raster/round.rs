//! Integer floors and ceilings of floats without a call into the platform's libm (which
//! `floor` and `ceil` make natively).

/// `a / b` rounded up, for `b > 0`.
pub(crate) fn ceil_div(a: i64, b: i64) -> i64 {
    -(-a).div_euclid(b)
}

/// `⌊x⌋` of a finite `x` as an integer, without a call into the platform's libm.
pub(crate) fn floor_i64(x: f64) -> i64 {
    let i = x as i64;
    if (i as f64) > x {
        i - 1
    } else {
        i
    }
}

/// `⌊x⌋` as an integer (saturating), without a call into the platform's libm.
pub(crate) fn floor(x: f32) -> i32 {
    let i = x as i32;
    if (i as f32) > x {
        i.saturating_sub(1)
    } else {
        i
    }
}

/// `⌈x⌉` as an integer (saturating).
pub(crate) fn ceil(x: f32) -> i32 {
    let i = x as i32;
    if (i as f32) < x {
        i.saturating_add(1)
    } else {
        i
    }
}
