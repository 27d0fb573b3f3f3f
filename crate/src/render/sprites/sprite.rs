//! One body drawn once, unmoved: its texels, and compositing them under a transform.

use glam::DVec2;
use tiny_skia::Pixmap;

use crate::render::affine::Affine;
use crate::render::raster::{ceil_div, div255_lanes, floor_i64, gather, over, spread};

/// A sprite whose content box is at most this many texels wide and high is sampled at the
/// nearest texel, a larger one bilinearly.
pub(in crate::render) const NEAREST_TEXELS: i32 = 24;

/// One body drawn unmoved.
#[derive(Debug)]
pub(in crate::render) struct Sprite {
    /// World → the sprite's pixels: the view, moved by whole pixels.
    at: Affine,
    /// Its size in pixels.
    size: (u32, u32),
    /// The box of its pixels that are not clear, `x0..x1 × y0..y1` (empty when all are).
    pub(in crate::render) content: [i32; 4],
    /// Its premultiplied RGBA pixels, a little-endian `u32` each, row by row: all of them,
    /// or for a sprite sampled at the nearest texel only its content box (the sampler reads
    /// nothing else, and a small sprite's clear margin is a good part of its bytes). Each
    /// sprite owns its texels, so a dropped sprite gives its memory back.
    texels: Vec<u32>,
    /// Where `texels` start in the sprite and how long their rows are.
    origin: (i32, i32),
    stride: usize,
}

impl Sprite {
    /// The sprite of `pixmap`.
    pub(super) fn new(at: Affine, pixmap: &Pixmap) -> Sprite {
        let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
        let mut texels: Vec<u32> = pixmap
            .data()
            .chunks_exact(4)
            .map(|p| u32::from_le_bytes([p[0], p[1], p[2], p[3]]))
            .collect();
        let mut content = [i32::MAX, i32::MAX, i32::MIN, i32::MIN];
        for (y, row) in texels.chunks_exact(w.max(1)).enumerate().take(h) {
            if let (Some(first), Some(last)) = (
                row.iter().position(|&t| t != 0),
                row.iter().rposition(|&t| t != 0),
            ) {
                let (first, last, y) = (first as i32, last as i32, y as i32);
                content = [
                    content[0].min(first),
                    content[1].min(y),
                    content[2].max(last + 1),
                    content[3].max(y + 1),
                ];
            }
        }
        if content[0] > content[2] {
            content = [0; 4];
        }
        let (mut origin, mut stride) = ((0, 0), w);
        if nearest(content) {
            let [x0, y0, x1, y1] = content.map(|c| c as usize);
            let cropped: Vec<u32> = (y0..y1)
                .flat_map(|y| texels[y * w + x0..y * w + x1].iter().copied())
                .collect();
            (texels, origin, stride) = (cropped, (content[0], content[1]), x1 - x0);
        }
        Sprite {
            at,
            size: (w as u32, h as u32),
            content,
            texels,
            origin,
            stride,
        }
    }

    /// Composites the sprite into `pixmap` under `to_pixel` (world → pixels of the body
    /// where it is now), source-over: bilinear (sixteenth-pixel weights), or for a small
    /// sprite the nearest texel (see `NEAREST_TEXELS`; without a branch on the texel, so
    /// the loads of a row overlap instead of waiting on each other). At a move by whole
    /// pixels every pixel is the sprite's own either way. Only the samples that can reach a
    /// texel of the sprite's content box are taken, as one run per row.
    #[inline(never)]
    pub(super) fn draw(&self, pixmap: &mut Pixmap, to_pixel: &Affine) {
        let sprite = self;
        let (Some(back), Some(from_sprite)) = (to_pixel.inverse(), sprite.at.inverse()) else {
            return;
        };
        let [cx0, cy0, cx1, cy1] = sprite.content;
        if cx0 >= cx1 || cy0 >= cy1 {
            return;
        }
        // Picture pixel → sprite pixel, and the box the content lands in.
        let t = sprite.at.after(&back);
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        let (ex0, ey0, ex1, ey1) = (
            cx0 as f64 - 0.5,
            cy0 as f64 - 0.5,
            cx1 as f64 + 0.5,
            cy1 as f64 + 0.5,
        );
        for corner in [[ex0, ey0], [ex1, ey0], [ex0, ey1], [ex1, ey1]] {
            let p = to_pixel.map(from_sprite.map(DVec2::from(corner)));
            (lo, hi) = (lo.min(p), hi.max(p));
        }
        let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
        if !(lo.is_finite() && hi.is_finite()) {
            return;
        }
        let x0 = (lo.x.floor() as i32 - 1).clamp(0, w);
        let x1 = (hi.x.ceil() as i32 + 1).clamp(0, w);
        let y0 = (lo.y.floor() as i32 - 1).clamp(0, h);
        let y1 = (hi.y.ceil() as i32 + 1).clamp(0, h);
        // Sprite coordinates in 16.16 fixed point (texel centres at whole numbers), stepped
        // along each row, and the range [lo, hi) of each that can reach the content.
        const ONE: f64 = 65536.0;
        let (sw, sh) = (sprite.size.0 as i64, sprite.size.1 as i64);
        let nearest = nearest(sprite.content);
        let (bias, [ulo, vlo, uhi, vhi]) = if nearest {
            // The nearest texel, floor(u + ½), lies in the content box.
            (0x8000, [cx0, cy0, cx1, cy1].map(|c| i64::from(c) << 16))
        } else {
            // All four texels, floor(u) and floor(u) + 1, lie in the sprite and one of them
            // in the content box; a weight rounded up to a whole texel stays inside (less a
            // 32nd at the top: all four texels of such a sample would be clear).
            let top = |c: i32, size: i64| ((i64::from(c) - 1).min(size - 2) << 16) + 0xF800;
            (
                0,
                [
                    (i64::from(cx0) - 1).max(0) << 16,
                    (i64::from(cy0) - 1).max(0) << 16,
                    top(cx1, sw),
                    top(cy1, sh),
                ],
            )
        };
        // Positions from here on are in the stored texels (moved by their origin).
        let [ox, oy] = [sprite.origin.0, sprite.origin.1].map(|o| i64::from(o) << 16);
        let [ulo, vlo, uhi, vhi] = [ulo - ox, vlo - oy, uhi - ox, vhi - oy];
        let texels = &sprite.texels[..];
        let (du, dv) = ((t.xx * ONE).round() as i64, (t.yx * ONE).round() as i64);
        let data = pixmap.data_mut();
        let stride = sprite.stride;
        for y in y0..y1 {
            let first = t.map(DVec2::new(x0 as f64 + 0.5, y as f64 + 0.5)) - 0.5;
            // (Rounded as ⌊x + ½⌋, in integers: no call into libm natively, unlike `round`.)
            let (u0, v0) = (
                floor_i64(first.x * ONE + 0.5) + bias - ox,
                floor_i64(first.y * ONE + 0.5) + bias - oy,
            );
            let (k0, k1) = span(i64::from(x1 - x0), [(u0, du, ulo, uhi), (v0, dv, vlo, vhi)]);
            if k0 >= k1 {
                continue;
            }
            let row = &mut data[4 * (y * w + x0) as usize..4 * (y * w + x1) as usize];
            let (mut u, mut v) = (u0 + k0 * du - du, v0 + k0 * dv - dv);
            if nearest {
                let (pixels, _) = row[4 * k0 as usize..4 * k1 as usize].as_chunks_mut::<4>();
                for px in pixels {
                    (u, v) = (u + du, v + dv);
                    debug_assert!(u >= ulo && v >= vlo && u < uhi && v < vhi);
                    let texel = texels[(v >> 16) as usize * stride + (u >> 16) as usize];
                    *px = over(texel, u32::from_le_bytes(*px)).to_le_bytes();
                }
                continue;
            }
            for k in k0 as usize..k1 as usize {
                (u, v) = (u + du, v + dv);
                debug_assert!(u >= ulo && v >= vlo && u < uhi && v < vhi);
                let src = bilinear(texels, stride, u, v);
                let alpha = src >> 48;
                if alpha == 0 {
                    continue;
                }
                let px: &mut [u8; 4] = (&mut row[4 * k..4 * k + 4]).try_into().unwrap();
                let out = if alpha == 255 {
                    src
                } else {
                    src + div255_lanes(spread(u32::from_le_bytes(*px)) * (255 - alpha))
                };
                *px = gather(out).to_le_bytes();
            }
        }
    }
}

/// Whether a sprite with this content box is sampled at the nearest texel.
fn nearest([cx0, cy0, cx1, cy1]: [i32; 4]) -> bool {
    (cx1 - cx0).max(cy1 - cy0) <= NEAREST_TEXELS
}

/// The pixels `k0..k1` of a row of `n` whose sample lands inside: for each of the two
/// coordinates `(start, step, lo, hi)`, `lo ≤ start + k·step < hi`.
pub(in crate::render) fn span(n: i64, coordinates: [(i64, i64, i64, i64); 2]) -> (i64, i64) {
    let (mut k0, mut k1) = (0i64, n);
    for (start, step, lo, hi) in coordinates {
        let (first, last) = match step.signum() {
            0 if (lo..hi).contains(&start) => continue,
            0 => (0, -1),
            1 => (
                ceil_div(lo - start, step),
                (hi - 1 - start).div_euclid(step),
            ),
            _ => (
                ceil_div(start - (hi - 1), -step),
                (start - lo).div_euclid(-step),
            ),
        };
        k0 = k0.max(first);
        k1 = k1.min(last + 1);
    }
    (k0, k1)
}

/// The texels' bilinear sample at `(u, v)` (16.16 fixed point, texel centres at whole
/// numbers), in 16-bit lanes: sixteenth-pixel weights, rounded, so a whole-pixel position
/// is exact.
fn bilinear(texels: &[u32], stride: usize, u: i64, v: i64) -> u64 {
    let (mut i, mut j) = ((u >> 16) as usize, (v >> 16) as usize);
    let (mut fu, mut fv) = (((u & 0xFFFF) + 0x800) >> 12, ((v & 0xFFFF) + 0x800) >> 12);
    if fu == 16 {
        (i, fu) = (i + 1, 0);
    }
    if fv == 16 {
        (j, fv) = (j + 1, 0);
    }
    let q = j * stride + i;
    let t00 = texels[q];
    if fu == 0 && fv == 0 {
        return spread(t00);
    }
    let (t10, t01, t11) = (texels[q + 1], texels[q + stride], texels[q + stride + 1]);
    if t00 == t10 && t00 == t01 && t00 == t11 {
        return spread(t00);
    }
    let (fu, fv) = (fu as u64, fv as u64);
    let sum = spread(t00) * ((16 - fu) * (16 - fv))
        + spread(t10) * (fu * (16 - fv))
        + spread(t01) * ((16 - fu) * fv)
        + spread(t11) * (fu * fv);
    const LANES: u64 = 0x00FF_00FF_00FF_00FF;
    ((sum + 0x0080_0080_0080_0080) >> 8) & LANES
}
