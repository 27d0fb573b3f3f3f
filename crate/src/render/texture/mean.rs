//! The image's mean colour under a cell: what a piece too small to show its part of the
//! image (a speck, a few pixels wide) is drawn in.

use glam::DVec2;

use super::{Laid, TextureKey};
use crate::render::raster::floor_i64;
use crate::Pattern;

/// The most sample rows (and columns) taken across a cell: a cell covering more texels
/// than this squared is sampled on a coarser grid of them.
const SAMPLES_ACROSS: f64 = 64.0;

/// The mean colour of the image under each cell, worked out the first time it is asked
/// for and kept while the pattern (by `Pattern::id`) and the texture stay the same.
#[derive(Debug, Default)]
pub(in crate::render) struct CellColours {
    /// What the colours were worked out for.
    key: Option<(u64, TextureKey)>,
    /// Per cell: its mean colour (premultiplied, a little-endian `u32`), once worked out.
    colours: Vec<Option<u32>>,
    /// Scratch: the cell's points on the image, and where a row crosses its sides.
    ring: Vec<DVec2>,
    crossings: Vec<f64>,
}

impl CellColours {
    /// The mean colour of `laid`'s image under cell `c` of `pattern`.
    pub(in crate::render) fn of(&mut self, laid: &Laid, pattern: &Pattern, c: u32) -> u32 {
        let key = Some((pattern.id(), laid.key));
        if self.key != key || self.colours.len() != pattern.cells().len() {
            self.key = key;
            self.colours.clear();
            self.colours.resize(pattern.cells().len(), None);
        }
        if let Some(colour) = self.colours[c as usize] {
            return colour;
        }
        let colour = self.work_out(laid, pattern, c);
        self.colours[c as usize] = Some(colour);
        colour
    }

    /// The mean of the texels whose centres lie in the cell (on a grid of at most
    /// `SAMPLES_ACROSS` squared of them), each edge texel standing for the image beyond
    /// it as the pattern shader pads it; the texel under the centroid for a cell too small
    /// to hold a texel's centre.
    fn work_out(&mut self, laid: &Laid, pattern: &Pattern, c: u32) -> u32 {
        let Some(to_image) = laid.to_world.inverse() else {
            return 0;
        };
        let points = pattern.points();
        self.ring.clear();
        self.ring.extend(
            pattern
                .polygon(c)
                .iter()
                .map(|&k| to_image.map(points[k as usize])),
        );
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for &p in &self.ring {
            (lo, hi) = (lo.min(p), hi.max(p));
        }
        let texel = |i: i64, j: i64| laid.texel(i, j).to_le_bytes().map(u64::from);
        let centre = || {
            let centre = to_image.map(pattern.cells()[c as usize].centroid);
            texel(floor_i64(centre.x), floor_i64(centre.y))
        };
        // (A cell beyond the image by more than this many texels, as at a far-fetched
        // texture rectangle, takes the texel under its centroid.)
        let far = 1e9;
        let near = lo.abs().max(hi.abs()).max_element() < far;
        if !near {
            return u32::from_le_bytes(centre().map(|v| v as u8));
        }
        // Texel (i, j) has its centre at (i + ½, j + ½); the grid steps by `step` texels.
        let step = floor_i64(((hi - lo).max_element() / SAMPLES_ACROSS).max(0.0)) + 1;
        let (i0, j0) = (floor_i64(lo.x), floor_i64(lo.y));
        let (mut sum, mut count) = ([0u64; 4], 0u64);
        let mut j = j0;
        while (j as f64) + 0.5 <= hi.y {
            let y = j as f64 + 0.5;
            // Where the row crosses the cell's sides, in order: inside between each pair.
            self.crossings.clear();
            let mut p = self.ring[self.ring.len() - 1];
            for &q in &self.ring {
                if (p.y <= y) != (q.y <= y) {
                    self.crossings
                        .push(p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y));
                }
                p = q;
            }
            self.crossings.sort_unstable_by(f64::total_cmp);
            for span in self.crossings.chunks_exact(2) {
                // The columns i0 + k·step whose centres lie in [span[0], span[1]).
                let first = |x: f64| -floor_i64(-((x - 0.5 - i0 as f64) / step as f64));
                for k in first(span[0])..first(span[1]) {
                    let t = texel(i0 + k * step, j);
                    for (s, v) in sum.iter_mut().zip(t) {
                        *s += v;
                    }
                    count += 1;
                }
            }
            j += step;
        }
        let mean = if count == 0 {
            centre()
        } else {
            sum.map(|s| (s + count / 2) / count)
        };
        u32::from_le_bytes(mean.map(|v| v as u8))
    }
}
