//! Filling closed loops with exact-area anti-aliasing.

use glam::DVec2;
use tiny_skia::Pixmap;

use super::{blend, ceil, floor, spread, Clip};

/// Exact-area coverage of filled loops, for the many small moved pieces: each edge adds
/// the signed area it bounds to the pixels it crosses, and a running sum along each row
/// gives every pixel's coverage (as font rasterisers do).
/// Loops that overlap count once. Rows are `width + 2` wide, so edges on the right border
/// have room.
#[derive(Debug, Default)]
pub(crate) struct Area {
    acc: Vec<f32>,
    width: usize,
    height: usize,
    /// The box written: `x0..x1 × y0..y1`.
    written: Option<[usize; 4]>,
    ring: Vec<DVec2>,
    /// A row's coverage, for `paint_rows`.
    cover: Vec<u8>,
}

impl Area {
    /// Makes the area `width × height` (its sums are zero between uses).
    pub(crate) fn size(&mut self, width: u32, height: u32) {
        let (w, h) = (width as usize, height as usize);
        if (w, h) != (self.width, self.height) {
            self.acc = vec![0.0; (w + 2) * h];
            (self.width, self.height) = (w, h);
            self.written = None;
        }
    }

    /// Adds a closed loop (pixels), clipped to the picture.
    pub(crate) fn add(&mut self, ring: &[DVec2]) {
        let (w, h) = (self.width as f64, self.height as f64);
        let picture = Clip {
            min: DVec2::ZERO,
            max: DVec2::new(w, h),
        };
        let mut clipped = std::mem::take(&mut self.ring);
        clipped.clear();
        clipped.extend_from_slice(ring);
        if !clipped.iter().all(|&p| picture.contains(p)) {
            picture.polygon(&mut clipped);
        }
        for (i, &b) in clipped.iter().enumerate() {
            let a = clipped[(i + clipped.len() - 1) % clipped.len()];
            self.line([a.x as f32, a.y as f32], [b.x as f32, b.y as f32]);
        }
        self.ring = clipped;
    }

    fn line(&mut self, p: [f32; 2], q: [f32; 2]) {
        if p[1] == q[1] || !(p.iter().chain(&q).all(|v| v.is_finite())) {
            return;
        }
        let (dir, [ax, ay], [bx, by]) = if p[1] < q[1] {
            (1.0, p, q)
        } else {
            (-1.0, q, p)
        };
        let dxdy = (bx - ax) / (by - ay);
        let stride = self.width + 2;
        let right = self.width as f32;
        let y0 = floor(ay).max(0) as usize;
        let y1 = (ceil(by).max(0) as usize).min(self.height);
        if y0 >= y1 {
            return;
        }
        let (lo, hi) = if ax < bx { (ax, bx) } else { (bx, ax) };
        let (x0, x1) = (
            floor(lo.clamp(0.0, right)) as usize,
            ceil(hi.clamp(0.0, right)) as usize + 2,
        );
        let b = [x0, y0, x1, y1];
        self.written = Some(self.written.map_or(b, |w| {
            [w[0].min(x0), w[1].min(y0), w[2].max(x1), w[3].max(y1)]
        }));
        let mut x = ax + (y0 as f32 - ay).max(0.0) * dxdy;
        for y in y0..y1 {
            let row = &mut self.acc[y * stride..(y + 1) * stride];
            let dy = ((y + 1) as f32).min(by) - (y as f32).max(ay);
            let next = x + dxdy * dy;
            let d = dy * dir;
            let (l, r) = if x < next { (x, next) } else { (next, x) };
            let (l, r) = (l.clamp(0.0, right), r.clamp(0.0, right));
            let i0 = floor(l) as usize;
            let i1 = ceil(r) as usize;
            if i1 <= i0 + 1 {
                // Within one column: split by where the edge crosses it on average.
                let mid = (0.5 * (l + r) - i0 as f32).clamp(0.0, 1.0);
                row[i0] += d - d * mid;
                row[i0 + 1] += d * mid;
            } else {
                let s = 1.0 / (r - l);
                let f0 = l - i0 as f32;
                let a0 = 0.5 * s * (1.0 - f0) * (1.0 - f0);
                let f1 = r - i1 as f32 + 1.0;
                let am = 0.5 * s * f1 * f1;
                row[i0] += d * a0;
                if i1 == i0 + 2 {
                    row[i0 + 1] += d * (1.0 - a0 - am);
                } else {
                    let a1 = s * (1.5 - f0);
                    row[i0 + 1] += d * (a1 - a0);
                    for v in &mut row[i0 + 2..i1 - 1] {
                        *v += d * s;
                    }
                    let a2 = a1 + (i1 - i0 - 3) as f32 * s;
                    row[i1 - 1] += d * (1.0 - a2 - am);
                }
                row[i1] += d * am;
            }
            x = next;
        }
    }

    /// Paints `rgba` through the coverage and zeroes the sums for the next use.
    pub(crate) fn paint(&mut self, pixmap: &mut Pixmap, [r, g, b, a]: [u8; 4]) {
        let colour = spread(u32::from_le_bytes([r, g, b, 255]));
        self.paint_with(pixmap, |_, _, p, c| blend(p, c, a as u32, colour));
    }

    /// The box written since the last paint (columns within the rows' sums), taken, when
    /// `pixmap` is the area's size; else none, and the sums zeroed.
    fn take_box(&mut self, pixmap: &Pixmap) -> Option<[usize; 4]> {
        let [x0, y0, x1, y1] = self.written.take()?;
        if (pixmap.width() as usize, pixmap.height() as usize) != (self.width, self.height) {
            self.acc.fill(0.0);
            return None;
        }
        Some([x0, y0, x1.min(self.width + 2), y1])
    }

    /// Paints through the coverage row by row: `row(x0, y, coverage, pixels)` gets each row
    /// of the box written, from column `x0`, its coverage and its pixels (RGBA, as many),
    /// and the sums are zeroed for the next use.
    pub(crate) fn paint_rows(
        &mut self,
        pixmap: &mut Pixmap,
        mut row: impl FnMut(usize, usize, &[u8], &mut [u8]),
    ) {
        let Some([x0, y0, x1, y1]) = self.take_box(pixmap) else {
            return;
        };
        let (w, stride) = (self.width, self.width + 2);
        let columns = x0..x1.min(w).max(x0);
        let data = pixmap.data_mut();
        let cover = &mut self.cover;
        cover.clear();
        cover.resize(x1 - x0, 0);
        for y in y0..y1 {
            let sums = &mut self.acc[y * stride + x0..y * stride + x1];
            let mut sum = 0.0f32;
            for (v, c) in sums.iter_mut().zip(cover.iter_mut()) {
                sum += *v;
                *v = 0.0;
                *c = coverage(sum);
            }
            let pixels = &mut data[4 * (y * w + columns.start)..4 * (y * w + columns.end)];
            row(x0, y, &cover[..columns.len()], pixels);
        }
    }

    /// Paints through the coverage, each covered pixel `p` at `(x, y)` becoming
    /// `colour(x, y, p, coverage)`, and zeroes the sums for the next use.
    fn paint_with(&mut self, pixmap: &mut Pixmap, colour: impl Fn(usize, usize, u32, u8) -> u32) {
        let Some([x0, y0, x1, y1]) = self.take_box(pixmap) else {
            return;
        };
        let (w, stride) = (self.width, self.width + 2);
        let data = pixmap.data_mut();
        for y in y0..y1 {
            let row = &mut self.acc[y * stride..(y + 1) * stride];
            let px = &mut data[4 * y * w..4 * (y + 1) * w];
            let mut sum = 0.0f32;
            for (x, v) in row.iter_mut().enumerate().take(x1).skip(x0) {
                if *v == 0.0 && sum == 0.0 {
                    continue;
                }
                sum += *v;
                *v = 0.0;
                if x >= w {
                    continue;
                }
                let c = coverage(sum);
                if c != 0 {
                    let p = &mut px[4 * x..4 * x + 4];
                    let q = colour(x, y, u32::from_le_bytes([p[0], p[1], p[2], p[3]]), c);
                    p.copy_from_slice(&q.to_le_bytes());
                }
            }
        }
    }
}

/// A pixel's coverage from its running sum of signed areas, in 255ths.
fn coverage(sum: f32) -> u8 {
    let cover = sum.abs();
    let cover = if cover > 1.0 { 1.0 } else { cover };
    (cover * 255.0 + 0.5) as u8
}
