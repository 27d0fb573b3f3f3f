//! Layers of anti-aliased lines, rasterised into 8-bit coverage masks.

use tiny_skia::Mask;

use super::{ceil, floor};

/// A line segment in pixels: `[x0, y0, x1, y1]`.
pub(crate) type Segment = [f32; 4];

/// A layer of anti-aliased lines: an 8-bit coverage mask, the segments it holds and the
/// box of pixels they touched.
///
/// A pixel's coverage is that of a box filter one pixel wide, at the pixel's centre,
/// across the edge of a capsule of radius `half` round the segment (a one-pixel ramp of
/// the centre's distance from it), and segments combine by maximum, so round ends join
/// cleanly, meeting lines darken no more than one line, and the result does not depend on
/// the order segments come in. Only the pixels within reach of each segment are visited.
#[derive(Debug, Default)]
pub(crate) struct Lines {
    pub(super) mask: Option<Mask>,
    half: f32,
    /// The segments whose coverage the mask holds, in the order they were added.
    drawn: Vec<Segment>,
    /// The box of pixels written: `x0..x1 × y0..y1`.
    pub(super) dirty: Option<[i32; 4]>,
}

impl Lines {
    /// Makes the layer hold exactly `segments` at `half` on a `width × height` mask,
    /// rasterising only what it does not hold yet: nothing when it holds them all, the
    /// tail when what it holds is a prefix, everything otherwise.
    pub(crate) fn keep(&mut self, width: u32, height: u32, half: f32, segments: &[Segment]) {
        let n = self.drawn.len();
        let fits = self
            .mask
            .as_ref()
            .is_some_and(|m| (m.width(), m.height()) == (width, height));
        if !(fits && self.half == half && segments.len() >= n && segments[..n] == self.drawn[..]) {
            self.reset(width, height, half);
        }
        let n = self.drawn.len();
        self.add(&segments[n..]);
    }

    /// Empties the layer (keeping the mask's memory when the size fits).
    pub(crate) fn reset(&mut self, width: u32, height: u32, half: f32) {
        match self.mask.as_mut() {
            Some(m) if (m.width(), m.height()) == (width, height) => {
                if let Some(dirty) = self.dirty {
                    clear(m, dirty);
                }
            }
            _ => self.mask = Mask::new(width, height),
        }
        self.half = half;
        self.drawn.clear();
        self.dirty = None;
    }

    /// Makes this layer a copy of `other`.
    pub(crate) fn copy_from(&mut self, other: &Lines) {
        let Some(src) = other.mask.as_ref() else {
            self.mask = None;
            return;
        };
        self.reset(src.width(), src.height(), other.half);
        if let (Some(dst), Some([x0, y0, x1, y1])) = (self.mask.as_mut(), other.dirty) {
            let w = src.width() as usize;
            for y in y0 as usize..y1 as usize {
                let row = y * w + x0 as usize..y * w + x1 as usize;
                dst.data_mut()[row.clone()].copy_from_slice(&src.data()[row]);
            }
        }
        self.drawn.extend_from_slice(&other.drawn);
        self.dirty = other.dirty;
    }

    /// Adds segments.
    pub(crate) fn add(&mut self, segments: &[Segment]) {
        let Some(mask) = self.mask.as_mut() else {
            return;
        };
        for s in segments {
            if let Some(b) = rasterise(mask, *s, self.half) {
                self.dirty = Some(match self.dirty {
                    None => b,
                    Some(d) => [
                        d[0].min(b[0]),
                        d[1].min(b[1]),
                        d[2].max(b[2]),
                        d[3].max(b[3]),
                    ],
                });
            }
        }
        self.drawn.extend_from_slice(segments);
    }
}

/// Zeroes the box `x0..x1 × y0..y1` of a mask.
fn clear(mask: &mut Mask, [x0, y0, x1, y1]: [i32; 4]) {
    let w = mask.width() as usize;
    let data = mask.data_mut();
    for y in y0 as usize..y1 as usize {
        data[y * w + x0 as usize..y * w + x1 as usize].fill(0);
    }
}

/// Adds the coverage of segment `[x0, y0, x1, y1]` of half-width `half` to the mask
/// (by maximum) and returns a box holding every pixel it may have written.
fn rasterise(mask: &mut Mask, [ax, ay, bx, by]: Segment, half: f32) -> Option<[i32; 4]> {
    let (w, h) = (mask.width() as i32, mask.height() as i32);
    let reach = half + 0.5;
    let full = (2.0 * half).min(1.0);
    // Walk along the major axis u and across the minor axis v.
    let x_major = (bx - ax).abs() >= (by - ay).abs();
    let (au, av, bu, bv, nu, nv) = if x_major {
        (ax, ay, bx, by, w, h)
    } else {
        (ay, ax, by, bx, h, w)
    };
    let (du, dv) = (bu - au, bv - av);
    let len2 = du * du + dv * dv;
    let inv_len2 = if len2 > 0.0 { 1.0 / len2 } else { 0.0 };
    // At column u the pixels within reach of the line lie within `extent` of it.
    let (slope, extent) = if du != 0.0 {
        (dv / du, reach * (len2.sqrt() / du.abs()))
    } else {
        (0.0, reach)
    };
    // The capsule's box: what the walk may touch (and the box returned).
    let (v_min, v_max) = if av < bv {
        (av - reach, bv + reach)
    } else {
        (bv - reach, av + reach)
    };
    let (u_lo, u_hi) = if au < bu { (au, bu) } else { (bu, au) };
    let u0 = floor(u_lo - reach).max(0);
    let u1 = ceil(u_hi + reach).min(nu);
    let vb0 = ceil(v_min - 0.5).max(0);
    let vb1 = floor(v_max - 0.5).min(nv - 1);
    if u0 >= u1 || vb0 > vb1 {
        return None;
    }
    let data = mask.data_mut();
    for u in u0..u1 {
        let pu = u as f32 + 0.5 - au;
        let line_v = av + pu * slope;
        let v0 = ceil(line_v - extent - 0.5).max(vb0);
        let v1 = floor(line_v + extent - 0.5).min(vb1);
        // Pixel (u, v) is data[base + v · stride].
        let (base, stride) = if x_major { (u, w) } else { (u * w, 1) };
        let mut v = v0;
        while v <= v1 {
            let pv = v as f32 + 0.5 - av;
            // The nearest point of the segment; a comparison rather than `min` below, as no
            // NaN can arise here and it compiles to a plain instruction.
            let t = ((pu * du + pv * dv) * inv_len2).clamp(0.0, 1.0);
            let (eu, ev) = (pu - t * du, pv - t * dv);
            let coverage = reach - (eu * eu + ev * ev).sqrt();
            let coverage = if coverage > full { full } else { coverage };
            // Out of reach the coverage is negative and the cast saturates to 0.
            let c = (coverage * 255.0 + 0.5) as u8;
            let px = &mut data[(base + v * stride) as usize];
            if c > *px {
                *px = c;
            }
            v += 1;
        }
    }
    Some(if x_major {
        [u0, vb0, u1, vb1 + 1]
    } else {
        [vb0, u0, vb1 + 1, u1]
    })
}
