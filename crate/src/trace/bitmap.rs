//! The thresholded alpha channel as rows of bits, framed by one empty sample on every
//! side, so that contours of pixels on the image's border close; and the number of
//! contour crossings on each row, found by counting bit changes.

/// The samples of marching squares: sample `(px, py)` is pixel `(px − 1, py − 1)` of the
/// image (rows from the top), or the empty frame when `px` is `0` or `width + 1`, or `py`
/// is `0` or `height + 1`.
pub(super) struct Solid {
    /// u64 words per row of samples.
    pub stride: usize,
    /// `(height + 2) × stride` words; bit `px` of row `py` is whether sample `(px, py)` is
    /// solid. Bits past the frame are 0.
    pub bits: Vec<u64>,
    /// For each sample row, how many crossings lie on the horizontal edges (between
    /// neighbouring samples of one row) of the rows above it; `height + 3` entries, the
    /// last being the total.
    pub h_starts: Vec<u32>,
    /// How many crossings lie on vertical edges (between a sample and the one below).
    pub vertical: u32,
}

impl Solid {
    /// Thresholds the alpha bytes of `rgba` (4 bytes a pixel, rows from the top): a pixel
    /// is solid when its alpha is at least `threshold`. The caller has checked the sizes.
    pub fn new(rgba: &[u8], width: usize, height: usize, threshold: u8) -> Solid {
        let stride = (width + 2).div_ceil(64);
        let mut bits = vec![0u64; (height + 2) * stride];
        for (row, out) in rgba
            .chunks_exact(4 * width)
            .zip(bits.chunks_exact_mut(stride).skip(1))
        {
            // 64 pixels at a time into a word (bit k: pixel 64m + k), stored one sample
            // to the right for the frame.
            let mut chunks = row.chunks_exact(4 * 64);
            for (m, chunk) in chunks.by_ref().enumerate() {
                let mut word = 0u64;
                for k in 0..64 {
                    word |= u64::from(chunk[4 * k + 3] >= threshold) << k;
                }
                out[m] |= word << 1;
                out[m + 1] |= word >> 63;
            }
            let m = width / 64;
            let mut word = 0u64;
            for (k, pixel) in chunks.remainder().chunks_exact(4).enumerate() {
                word |= u64::from(pixel[3] >= threshold) << k;
            }
            // Fewer than 64 pixels: bit 63 is clear and the next word is not needed.
            out[m] |= word << 1;
        }
        let mut h_starts = Vec::with_capacity(height + 3);
        let mut total = 0u32;
        h_starts.push(0);
        for row in bits.chunks_exact(stride) {
            total += row_changes(row);
            h_starts.push(total);
        }
        let vertical = bits
            .chunks_exact(stride)
            .zip(bits.chunks_exact(stride).skip(1))
            .map(|(a, b)| {
                a.iter()
                    .zip(b)
                    .map(|(x, y)| (x ^ y).count_ones())
                    .sum::<u32>()
            })
            .sum();
        Solid {
            stride,
            bits,
            h_starts,
            vertical,
        }
    }

    /// Row `py` of samples.
    pub fn row(&self, py: usize) -> &[u64] {
        &self.bits[py * self.stride..(py + 1) * self.stride]
    }

    /// How many crossings there are in all.
    pub fn crossings(&self) -> u64 {
        u64::from(self.h_starts[self.h_starts.len() - 1]) + u64::from(self.vertical)
    }
}

/// Word `w` of `row` moved one sample left: bit `k` is sample `64w + k + 1`.
pub(super) fn shifted(row: &[u64], w: usize) -> u64 {
    (row[w] >> 1) | (row.get(w + 1).copied().unwrap_or(0) << 63)
}

/// How many neighbouring samples of a row differ.
fn row_changes(row: &[u64]) -> u32 {
    (0..row.len())
        .map(|w| (row[w] ^ shifted(row, w)).count_ones())
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(alphas: &[u8]) -> Vec<u8> {
        alphas.iter().flat_map(|&a| [9, 9, 9, a]).collect()
    }

    #[test]
    fn thresholds_and_counts() {
        // 3×2: a solid pixel at (0, 0) and (2, 1); alpha exactly at the threshold is solid.
        let rgba = image(&[128, 127, 0, 0, 5, 200]);
        let s = Solid::new(&rgba, 3, 2, 128);
        assert_eq!(s.row(0), &[0]);
        assert_eq!(s.row(1), &[0b10]);
        assert_eq!(s.row(2), &[0b1000]);
        assert_eq!(s.row(3), &[0]);
        // Two changes on each of the two image rows; two vertical changes per pixel.
        assert_eq!(s.h_starts, vec![0, 0, 2, 4, 4]);
        assert_eq!(s.vertical, 4);
        assert_eq!(s.crossings(), 8);
    }

    #[test]
    fn rows_wider_than_a_word() {
        // 130 pixels: samples 0..=131 take three words; every pixel solid.
        let rgba = image(&[255; 130]);
        let s = Solid::new(&rgba, 130, 1, 1);
        assert_eq!(s.stride, 3);
        assert_eq!(s.row(1), &[!1, u64::MAX, 0b111]);
        assert_eq!(s.h_starts, vec![0, 0, 2, 2]);
        assert_eq!(s.vertical, 260);
    }
}
