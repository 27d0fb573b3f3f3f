//! The image sampled under a piece's map, and painted through the piece's coverage.

use glam::DVec2;
use tiny_skia::Pixmap;

use super::Laid;
use crate::render::affine::Affine;
use crate::render::raster::{over, scaled, Area};
use crate::render::sprites::span;

/// Paints `laid`'s image as a piece drawn by `to_pixel` (world → pixels) shows it, through
/// `area`'s coverage into `pixmap` (source-over, as a flat fill's colour is painted, so the
/// piece's edges are anti-aliased the same either way), and empties the area.
pub(in crate::render) fn paint_texture(
    area: &mut Area,
    pixmap: &mut Pixmap,
    laid: &Laid,
    to_pixel: &Affine,
) {
    let sampler = Sampler::new(laid, to_pixel);
    let mut columns = Vec::new();
    area.paint_rows(pixmap, |x0, y, coverage, pixels| {
        // (A map that cannot be inverted shows nothing of the image.)
        if let Some(sampler) = &sampler {
            sampler.paint_row(x0, y, coverage, pixels, &mut columns);
        }
    });
}

/// The image under a map, sampled at the centres of the picture's pixels: bilinear
/// between the four nearest texels (edge texels standing for what lies beyond the image),
/// with weights in 256ths of a texel, in integers on premultiplied texels. Four equal
/// texels give that texel exactly.
struct Sampler<'a> {
    laid: &'a Laid<'a>,
    /// Where the centre of pixel `(x, y)` falls in the image (texel centres at whole
    /// numbers): `origin + x · along_x + y · along_y`, in texels.
    origin: DVec2,
    along_x: DVec2,
    along_y: DVec2,
    /// The same in 16.16 fixed point, when it fits: positions then step along a row by
    /// integer additions instead of floating point and its conversions.
    fixed: Option<[[i64; 2]; 3]>,
    /// The range positions are clamped to: a texel beyond the image either way (every tap
    /// there is an edge texel), in 16.16 fixed point.
    limit: [i64; 2],
}

/// The largest position and step (texels, 16.16) taken in fixed point, and the largest
/// pixel coordinate: their sums of products stay within `i64`.
const FIXED_POSITION: f64 = (1u64 << 46) as f64;
const FIXED_STEP: f64 = (1u64 << 30) as f64;
const FIXED_PIXELS: usize = 1 << 16;

impl<'a> Sampler<'a> {
    /// The sampler of `laid`'s image drawn by `to_pixel`, if that map can be inverted.
    fn new(laid: &'a Laid<'a>, to_pixel: &Affine) -> Option<Sampler<'a>> {
        let back = to_pixel.after(&laid.to_world).inverse()?;
        let origin = back.map(DVec2::splat(0.5)) - 0.5;
        let (along_x, along_y) = (DVec2::new(back.xx, back.yx), DVec2::new(back.xy, back.yy));
        if !(origin.is_finite() && along_x.is_finite() && along_y.is_finite()) {
            return None;
        }
        const ONE: f64 = 65536.0;
        let fits = |v: DVec2, most: f64| (v * ONE).abs().max_element() < most;
        let fixed = (fits(origin, FIXED_POSITION)
            && fits(along_x, FIXED_STEP)
            && fits(along_y, FIXED_STEP))
        .then(|| [origin, along_x, along_y].map(|v| [v.x, v.y].map(|c| (c * ONE) as i64)));
        let limit = [laid.width, laid.height].map(|n| i64::from(n) << 16);
        Some(Sampler {
            laid,
            origin,
            along_x,
            along_y,
            fixed,
            limit,
        })
    }

    /// Paints a row of pixels (from column `x0` on row `y`) with the samples at their
    /// centres through their `coverage`, source-over. Positions step along the row in
    /// fixed point: each is exactly its own pixel's, as if worked out alone. (`columns`:
    /// scratch.)
    fn paint_row(
        &self,
        x0: usize,
        y: usize,
        coverage: &[u8],
        pixels: &mut [u8],
        columns: &mut Vec<u64>,
    ) {
        let (pixels, _) = pixels.as_chunks_mut::<4>();
        let n = coverage.len();
        match self.fixed {
            Some([o, dx, dy]) if x0 + n <= FIXED_PIXELS && y < FIXED_PIXELS => {
                let (x, y) = (x0 as i64, y as i64);
                let [u, v] = [0, 1].map(|k| o[k] + x * dx[k] + y * dy[k]);
                // The pixels whose four taps all lie in the image, and those either side.
                let [most_u, most_v] = self.limit.map(|l| l - (1 << 16));
                let (k0, k1) = span(n as i64, [(u, dx[0], 0, most_u), (v, dx[1], 0, most_v)]);
                let k0 = (k0.max(0) as usize).min(n);
                let k1 = (k1.max(0) as usize).clamp(k0, n);
                let at = |k: usize| [u + k as i64 * dx[0], v + k as i64 * dx[1]];
                let (pixels, after) = pixels.split_at_mut(k1);
                let (before, inside) = pixels.split_at_mut(k0);
                let [u1, v1] = at(k0);
                if dx[1] == 0 {
                    self.paint_level(u1, v1, dx[0], &coverage[k0..k1], inside, columns);
                } else {
                    self.paint_inside(u1, v1, dx, &coverage[k0..k1], inside);
                }
                for (k, px) in (0..k0).zip(before).chain((k1..n).zip(after)) {
                    if coverage[k] != 0 {
                        let [u, v] = at(k);
                        *px = blend(self.sample(u, v), coverage[k], *px);
                    }
                }
            }
            _ => {
                for (k, (&c, px)) in coverage.iter().zip(pixels).enumerate() {
                    if c != 0 {
                        let p =
                            self.origin + self.along_x * (x0 + k) as f64 + self.along_y * y as f64;
                        // (Clamped first, a far position stays within range of the fixed
                        // point.)
                        let p = p.clamp(DVec2::splat(-2.0), DVec2::splat(2e9)) * 65536.0;
                        *px = blend(self.sample(p.x as i64, p.y as i64), c, *px);
                    }
                }
            }
        }
    }

    /// `paint_inside` along a row of the image (an unturned map): each column of texels
    /// under the row is mixed from top to bottom once, and each pixel from its two columns
    /// — the same arithmetic as `mix`, so the same samples.
    fn paint_level(
        &self,
        u: i64,
        v: i64,
        du: i64,
        coverage: &[u8],
        pixels: &mut [[u8; 4]],
        columns: &mut Vec<u64>,
    ) {
        if coverage.is_empty() {
            return;
        }
        let last = coverage.len() as i64 - 1;
        let (t, w) = (self.laid.texels, self.laid.width as usize);
        let (j, fv) = ((v >> 16) as usize, (v >> 8 & 255) as u32);
        let (top, bottom) = (&t[j * w..(j + 1) * w], &t[(j + 1) * w..(j + 2) * w]);
        let end = u + last * du;
        let first = (u.min(end) >> 16) as usize;
        let columns_under = first..(u.max(end) >> 16) as usize + 2;
        columns.clear();
        columns.extend(columns_under.map(|i| lerp(lanes(top[i]), lanes(bottom[i]), fv)));
        let mut u = u;
        for (&c, px) in coverage.iter().zip(pixels) {
            if c != 0 {
                let i = (u >> 16) as usize - first;
                let fu = (u >> 8 & 255) as u32;
                *px = blend(pack(lerp(columns[i], columns[i + 1], fu)), c, *px);
            }
            u += du;
        }
    }

    /// `paint_row` where every tap lies in the image: no clamping, one bounds check a
    /// sample.
    fn paint_inside(
        &self,
        mut u: i64,
        mut v: i64,
        step: [i64; 2],
        coverage: &[u8],
        pixels: &mut [[u8; 4]],
    ) {
        let t = self.laid.texels;
        let w = self.laid.width as usize;
        for (&c, px) in coverage.iter().zip(pixels) {
            if c != 0 {
                let k = (v >> 16) as usize * w + (u >> 16) as usize;
                let quad = &t[k..k + w + 2];
                let [t00, t10, t01, t11] = [quad[0], quad[1], quad[w], quad[w + 1]];
                let sample = if t00 == t10 && t00 == t01 && t00 == t11 {
                    t00
                } else {
                    let (fu, fv) = ((u >> 8 & 255) as u32, (v >> 8 & 255) as u32);
                    mix([t00, t10, t01, t11], fu, fv)
                };
                *px = blend(sample, c, *px);
            }
            (u, v) = (u + step[0], v + step[1]);
        }
    }

    /// The sample at `(u, v)` (texels, 16.16 fixed point, texel centres at whole numbers),
    /// premultiplied.
    #[inline]
    fn sample(&self, u: i64, v: i64) -> u32 {
        // Moved up by a texel the clamped positions are positive: shifting is flooring.
        let [u, v] = [(u, 0), (v, 1)].map(|(c, k)| c.clamp(-1 << 16, self.limit[k]) + (1 << 16));
        let (i, j) = ((u >> 16) - 1, (v >> 16) - 1);
        let (fu, fv) = ((u >> 8 & 255) as u32, (v >> 8 & 255) as u32);
        let laid = self.laid;
        let (w, h) = (i64::from(laid.width), i64::from(laid.height));
        let [t00, t10, t01, t11] = if i >= 0 && j >= 0 && i + 1 < w && j + 1 < h {
            let (k, w) = ((j * w + i) as usize, w as usize);
            let t = laid.texels;
            [t[k], t[k + 1], t[k + w], t[k + w + 1]]
        } else {
            [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(di, dj)| laid.texel(i + di, j + dj))
        };
        if t00 == t10 && t00 == t01 && t00 == t11 {
            return t00;
        }
        mix([t00, t10, t01, t11], fu, fv)
    }
}

/// The premultiplied `sample` painted at `coverage` (255ths) over the premultiplied pixel,
/// source-over.
#[inline]
fn blend(sample: u32, coverage: u8, pixel: [u8; 4]) -> [u8; 4] {
    let out = match (coverage, sample >> 24) {
        (255, 255) => sample,
        (255, _) => over(sample, u32::from_le_bytes(pixel)),
        _ => over(
            scaled(sample, u32::from(coverage)),
            u32::from_le_bytes(pixel),
        ),
    };
    out.to_le_bytes()
}

/// The bilinear mix of four premultiplied texels, `fv / 256` of the way from the top
/// ones to the bottom ones and then `fu / 256` from the left to the right, each channel
/// rounded after each step.
#[inline]
fn mix([t00, t10, t01, t11]: [u32; 4], fu: u32, fv: u32) -> u32 {
    let left = lerp(lanes(t00), lanes(t01), fv);
    let right = lerp(lanes(t10), lanes(t11), fv);
    pack(lerp(left, right, fu))
}

/// A premultiplied texel's channels in four 16-bit lanes: red, blue, green, alpha.
#[inline]
fn lanes(t: u32) -> u64 {
    let t = u64::from(t);
    (t & 0x00FF_00FF) | (t & 0xFF00_FF00) << 24
}

/// The inverse of [`lanes`].
#[inline]
fn pack(x: u64) -> u32 {
    (x & 0x00FF_00FF) as u32 | (x >> 24 & 0xFF00_FF00) as u32
}

/// `a` and `b` (channels in 16-bit lanes) mixed `f / 256` of the way to `b`, each rounded:
/// a lane stays within 255 · 256 + 128, below 2¹⁶.
#[inline]
fn lerp(a: u64, b: u64, f: u32) -> u64 {
    const LANES: u64 = 0x00FF_00FF_00FF_00FF;
    let f = u64::from(f);
    ((a * (256 - f) + b * f + 0x0080_0080_0080_0080) >> 8) & LANES
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::texture::Texture;
    use crate::render::View;

    /// A texture of `w × h` pixels in colours from a hash of their position, some of them
    /// see-through.
    fn noisy(w: u32, h: u32) -> Texture {
        let rgba: Vec<u8> = (0..w * h)
            .flat_map(|k| {
                let x = k.wrapping_mul(2_654_435_761);
                [
                    x as u8,
                    (x >> 8) as u8,
                    (x >> 16) as u8,
                    (x >> 24) as u8 | 0x3F,
                ]
            })
            .collect();
        Texture::new(&rgba, w, h).unwrap()
    }

    #[test]
    fn an_unturned_row_samples_what_the_general_path_does() {
        let texture = noisy(37, 23);
        let bounds = (DVec2::ZERO, DVec2::new(37.0, 23.0));
        let laid = Laid::new(&texture, bounds);
        // Magnified, minified and shifted by fractions of a pixel: each row drawn by the
        // shortcut along rows of the image, and by the general path.
        for (scale, shift) in [(3.7, 0.3), (0.61, 0.45), (1.0, 0.0), (11.0, 0.9)] {
            let view = View {
                width: 64,
                height: 32,
                scale,
                origin: DVec2::new(2.0 + shift, 30.0 - shift),
            };
            let sampler = Sampler::new(&laid, &Affine::view(&view)).unwrap();
            let [o, dx, dy] = sampler.fixed.unwrap();
            assert_eq!(dx[1], 0);
            let mut columns = Vec::new();
            let mut checked = 0;
            for y in 0..32i64 {
                let [u, v] = [0, 1].map(|k| o[k] + y * dy[k]);
                let [most_u, most_v] = sampler.limit.map(|l| l - (1 << 16));
                let (k0, k1) = span(64, [(u, dx[0], 0, most_u), (v, 0, 0, most_v)]);
                if k0 >= k1 {
                    continue;
                }
                let n = (k1 - k0) as usize;
                let (u, v) = (u + k0 * dx[0], v);
                let coverage = vec![200u8; n];
                let (mut level, mut general) = (vec![[9u8; 4]; n], vec![[9u8; 4]; n]);
                sampler.paint_level(u, v, dx[0], &coverage, &mut level, &mut columns);
                sampler.paint_inside(u, v, dx, &coverage, &mut general);
                assert_eq!(level, general, "scale {scale}, row {y}");
                checked += n;
            }
            assert!(checked > 100, "{checked} pixels at scale {scale}");
        }
    }

    #[test]
    fn mixing_keeps_equal_texels_and_premultiplied_colours() {
        let texture = noisy(16, 16);
        for (k, &t) in texture.texels.iter().enumerate() {
            let f = (k * 37 % 256) as u32;
            assert_eq!(mix([t; 4], f, 255 - f), t);
            let quad = [k, k + 1, k + 16, k + 17].map(|i| texture.texels[i % 256]);
            let [r, g, b, a] = mix(quad, f, (k * 11 % 256) as u32).to_le_bytes();
            assert!(r <= a && g <= a && b <= a, "{:?}", [r, g, b, a]);
        }
    }
}
