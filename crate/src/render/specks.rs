//! Specks: moved one-cell bodies a few pixels wide, drawn flat each frame.

use glam::DVec2;
use tiny_skia::Pixmap;

use super::affine::Affine;
use super::raster::{ceil, floor, paint_run};
use super::texture::CellColours;
use crate::Pattern;

/// A moved one-cell body reaching at most this far (pixels) from its centre is a speck,
/// drawn flat (`Specks::draw`): a shattering's pieces, a few pixels wide and thousands
/// at once, where a sprite's texels cost more to fetch and blend than the speck's few
/// rows cost to work out, and anti-aliasing is not seen.
pub(super) const SPECK_RADIUS: f64 = 6.0;

/// Draws specks, with the scratch of one.
#[derive(Debug, Default)]
pub(super) struct Specks {
    /// With a texture, the colour of a speck: the image's mean under its cell.
    pub(super) colours: CellColours,
    /// The speck's points on the picture, and its sides bounding x from above and from
    /// below.
    ring: Vec<DVec2>,
    sides: [Vec<[i64; 3]>; 2],
}

impl Specks {
    /// Draws the speck of `cell` (see `SPECK_RADIUS`) under `to_pixel`, flat: the pixels whose
    /// centre is in its cell widened by `half` a pixel on every side, those within `half`
    /// of a side in `rim` and the others in `fill` (premultiplied, source-over). That is its
    /// sprite's picture — the fill inside its cracks (or outline), lines `2 · half` wide
    /// along its sides — without the anti-aliasing, and with mitred corners (cut at twice
    /// `half` out) instead of round ones. Each row's spans come from the sides' half-planes
    /// moved out and in by `half`: no texels to fetch, no pixel to blend when the colours
    /// are opaque.
    #[inline(never)]
    pub(super) fn draw(
        &mut self,
        pixmap: &mut Pixmap,
        cell: u32,
        to_pixel: &Affine,
        pattern: &Pattern,
        half: f64,
        [fill, rim]: [u32; 2],
    ) {
        let points = pattern.points();
        let polygon = pattern.polygon(cell);
        if polygon.len() < 3 {
            return;
        }
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        let mut area = 0.0;
        let ring = &mut self.ring;
        ring.clear();
        ring.extend(polygon.iter().map(|&k| to_pixel.map(points[k as usize])));
        let mut p = ring[ring.len() - 1];
        for &q in ring.iter() {
            (lo, hi) = (lo.min(q), hi.max(q));
            area += p.perp_dot(q);
            p = q;
        }
        let reach = 2.0 * half.max(0.0);
        if !(lo.is_finite() && hi.is_finite()) || area == 0.0 || half.is_nan() {
            return;
        }
        // Each side as a half-plane n·x ≤ c (n its outward unit normal). On a row through y,
        // one that is not level bounds x on one side by x = a − b·y (less when it bounds x
        // from above, more from below; ± h for the widened and narrowed cell). In 16.16
        // fixed point, stepped row by row: [widened bound, narrowed bound, step], from the
        // first row on. A level one bounds the rows.
        const ONE: f64 = 65536.0;
        let (mut y_lo, mut y_hi) = ([lo.y - reach; 2], [hi.y + reach; 2]);
        let [above, below] = &mut self.sides;
        above.clear();
        below.clear();
        let orient = area.signum();
        let (first, mid_x) = (
            ceil((lo.y - reach - 0.5) as f32).max(0),
            (lo.x + hi.x) / 2.0,
        );
        let y_first = f64::from(first) + 0.5;
        let fixed = |x: f64| (x * ONE) as i64;
        let mut p = ring[ring.len() - 1];
        for &q in ring.iter() {
            let d = q - p;
            let length = d.length();
            if length > 1e-9 {
                // (n times the side's length: a and b do not depend on the scale.)
                let n = DVec2::new(d.y, -d.x) * orient;
                let c = n.dot(p);
                if n.x.abs() > 1e-3 * length {
                    let inv = 1.0 / n.x;
                    let (b, h) = (n.y * inv, half * length * inv);
                    let x = c * inv - b * y_first;
                    let side = [fixed(x + h), fixed(x - h), fixed(b)];
                    if n.x > 0.0 {
                        above.push(side)
                    } else {
                        below.push(side)
                    }
                } else {
                    // n.y·y ≤ c ± half·length − n.x·x, x taken at the speck's middle
                    // (within a hundredth of a pixel across a speck).
                    for (k, off) in [half, -half].map(|h| h * length).into_iter().enumerate() {
                        let y = (c + off - n.x * mid_x) / n.y;
                        if n.y > 0.0 {
                            y_hi[k] = y_hi[k].min(y);
                        } else {
                            y_lo[k] = y_lo[k].max(y);
                        }
                    }
                }
            }
            p = q;
        }
        let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
        // The rows whose centre is in the widened cell's range, and the narrowed one's.
        let rows = |k: usize| {
            (
                ceil((y_lo[k] - 0.5) as f32).max(first),
                floor((y_hi[k] - 0.5) as f32).min(h - 1),
            )
        };
        let ((y0, y1), (inner_y0, inner_y1)) = (rows(0), rows(1));
        for side in above.iter_mut().chain(below.iter_mut()) {
            let skip = i64::from(y0 - first) * side[2];
            (side[0], side[1]) = (side[0] - skip, side[1] - skip);
        }
        let (x_lo, x_hi) = (fixed(lo.x - reach), fixed(hi.x + reach));
        // The pixels whose centre is in [a, b]: from ⌈a − ½⌉ to ⌊b − ½⌋.
        const HALF: i64 = 0x8000;
        let (last_column, data) = (i64::from(w - 1), pixmap.data_mut());
        let first_of = |a: i64| ((a - HALF + 0xFFFF) >> 16).max(0);
        let last_of = |b: i64| ((b - HALF) >> 16).min(last_column);
        for y in y0..=y1 {
            // The row's centre line within the widened cell [o0, o1] and the narrowed one [i0, i1].
            let (mut o0, mut o1, mut i0, mut i1) = (x_lo, x_hi, x_lo, x_hi);
            for side in above.iter_mut() {
                let [o, i, b] = *side;
                (o1, i1) = (o1.min(o), i1.min(i));
                *side = [o - b, i - b, b];
            }
            for side in below.iter_mut() {
                let [o, i, b] = *side;
                (o0, i0) = (o0.max(o), i0.max(i));
                *side = [o - b, i - b, b];
            }
            let (o0, o1) = (first_of(o0), last_of(o1));
            if o0 > o1 {
                continue;
            }
            let row = &mut data[4 * (y * w) as usize..4 * ((y + 1) * w) as usize];
            let (i0, i1) = (first_of(i0).max(o0), last_of(i1).min(o1));
            let inner = i0 <= i1 && (inner_y0..=inner_y1).contains(&y);
            let (o0, o1) = (4 * o0 as usize, 4 * o1 as usize);
            if !inner {
                paint_run(&mut row[o0..o1 + 4], rim);
                continue;
            }
            let (i0, i1) = (4 * i0 as usize, 4 * i1 as usize);
            paint_run(&mut row[o0..i0], rim);
            paint_run(&mut row[i0..i1 + 4], fill);
            paint_run(&mut row[i1 + 4..o1 + 4], rim);
        }
    }
}
