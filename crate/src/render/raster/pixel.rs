//! Premultiplied RGBA pixels as little-endian `u32`s, and source-over on them in integers:
//! four channels in 16-bit lanes of a `u64`, or two in a `u32`.

/// A straight RGBA colour premultiplied (tiny-skia's rounding), as a little-endian `u32`.
pub(crate) fn premultiplied([r, g, b, a]: [u8; 4]) -> u32 {
    let p = tiny_skia::ColorU8::from_rgba(r, g, b, a).premultiply();
    u32::from_le_bytes([p.red(), p.green(), p.blue(), p.alpha()])
}

/// The premultiplied `src` source-over the premultiplied pixel `p`, without a branch: a
/// clear `src` keeps `p` exactly (`scaled(p, 255)` is `p`), an opaque one replaces it.
pub(crate) fn over(src: u32, p: u32) -> u32 {
    src + scaled(p, 255 - (src >> 24))
}

/// Paints the premultiplied `colour` source-over on every pixel of `run`.
pub(crate) fn paint_run(run: &mut [u8], colour: u32) {
    let (pixels, _) = run.as_chunks_mut::<4>();
    if colour >> 24 == 255 {
        pixels.fill(colour.to_le_bytes());
    } else {
        for px in pixels {
            *px = over(colour, u32::from_le_bytes(*px)).to_le_bytes();
        }
    }
}

/// Source-over of `colour` (opaque, in 16-bit lanes) at alpha `alpha · coverage / 255`
/// on the premultiplied pixel `p`.
pub(crate) fn blend(p: u32, coverage: u8, alpha: u32, colour: u64) -> u32 {
    let s = div255(alpha * coverage as u32) as u64;
    gather(div255_lanes(colour * s + spread(p) * (255 - s)))
}

/// The four bytes of `p` in the low bytes of four 16-bit lanes.
pub(crate) fn spread(p: u32) -> u64 {
    let p = p as u64;
    (p & 0xFF) | (p & 0xFF00) << 8 | (p & 0xFF_0000) << 16 | (p & 0xFF00_0000) << 24
}

/// The inverse of [`spread`].
pub(crate) fn gather(p: u64) -> u32 {
    ((p & 0xFF) | (p >> 8 & 0xFF00) | (p >> 16 & 0xFF_0000) | (p >> 24 & 0xFF00_0000)) as u32
}

/// Each byte of `p` times `k / 255` (`k ≤ 255`), rounded to nearest — [`div255`] of each
/// channel, two channels at a time in 16-bit lanes of a `u32`.
pub(crate) fn scaled(p: u32, k: u32) -> u32 {
    const PAIRS: u32 = 0x00FF_00FF;
    let scale = |lanes: u32| {
        let x = lanes * k + 0x0080_0080;
        ((x + (x >> 8 & PAIRS)) >> 8) & PAIRS
    };
    scale(p & PAIRS) | scale(p >> 8 & PAIRS) << 8
}

/// [`div255`] in each 16-bit lane (each lane at most 255 · 255).
pub(crate) fn div255_lanes(x: u64) -> u64 {
    const LANES: u64 = 0x00FF_00FF_00FF_00FF;
    let x = x + 0x0080_0080_0080_0080;
    ((x + (x >> 8 & LANES)) >> 8) & LANES
}

/// `x / 255` rounded to nearest, exactly, for `x ≤ 255 · 255`.
pub(crate) fn div255(x: u32) -> u32 {
    let x = x + 128;
    (x + (x >> 8)) >> 8
}
