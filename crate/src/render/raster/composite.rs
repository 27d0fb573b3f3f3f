//! Painting colours through line layers onto a picture.

use tiny_skia::Pixmap;

use super::{blend, div255, gather, spread, Lines};

/// Paints each layer's colour through its coverage, the first layer then the second, in
/// one pass over the pixels they touched: source-over with the colour's alpha times the
/// coverage, in integers (one rounding per channel), on premultiplied pixels. A layer
/// that is `None` or whose mask does not fit the pixmap is left out.
///
/// Eight pixels at a time where any is covered, without a branch in vector lanes
/// (`blend8`); a row's last few one by one, where `flat` are pixel values common under the
/// first layer (the opaque fills): for those the first layer's result is looked up in a
/// table made by the same arithmetic.
pub(crate) fn composite(
    pixmap: &mut Pixmap,
    layers: [Option<(&Lines, [u8; 4])>; 2],
    flat: [[u8; 4]; 2],
) {
    let (w, h) = (pixmap.width(), pixmap.height());
    let mut area: Option<[i32; 4]> = None;
    // Per layer: its coverage (or none), its alpha, its colour opaque in 16-bit lanes.
    let mut masks: [(Option<&[u8]>, u32, u64); 2] = [(None, 0, 0); 2];
    for (slot, layer) in masks.iter_mut().zip(layers) {
        let Some((lines, [r, g, b, a])) = layer else {
            continue;
        };
        if let (Some(m), Some(d)) = (lines.mask.as_ref(), lines.dirty) {
            if (m.width(), m.height()) == (w, h) {
                area = Some(area.map_or(d, |e| union(e, d)));
                *slot = (
                    Some(m.data()),
                    a as u32,
                    spread(u32::from_le_bytes([r, g, b, 255])),
                );
            }
        }
    }
    let Some([x0, y0, x1, y1]) = area else {
        return;
    };
    let [(_, a0, k0), (_, a1, k1)] = masks;
    let flat = flat.map(|[r, g, b, a]| {
        let pixel = u32::from_le_bytes([r, g, b, a]);
        (a == 255).then(|| {
            let table: Vec<u32> = (0..=255u8).map(|c| blend(pixel, c, a0, k0)).collect();
            (pixel, table)
        })
    });
    // Each layer's colour, its whole coverage when that colour is opaque (else none: 256),
    // and the colour in a lane per byte of eight pixels (`blend8`).
    let top = [k0, k1].map(|k| gather(k).to_le_bytes());
    let full = [a0, a1].map(|a| if a == 255 { 255u16 } else { 256 });
    let colours = top.map(|bytes| std::array::from_fn::<u16, 32, _>(|j| u16::from(bytes[j % 4])));
    let (w, x0, x1) = (w as usize, x0 as usize, x1 as usize);
    let zeros = vec![0u8; x1 - x0];
    let data = pixmap.data_mut();
    for y in y0 as usize..y1 as usize {
        let span = y * w + x0..y * w + x1;
        let [c0, c1] = masks.map(|(m, _, _)| m.map_or(&zeros[..], |m| &m[span.clone()]));
        let row = &mut data[4 * span.start..4 * span.end];
        let n = span.len();
        let mut i = 0;
        while i < n {
            // Eight pixels at a time: skipped when none is covered.
            if i + 8 <= n {
                let word = |c: &[u8]| u64::from_le_bytes(c[i..i + 8].try_into().unwrap());
                if word(c0) | word(c1) == 0 {
                    i += 8;
                    continue;
                }
                // Else all eight in vector lanes.
                let pixels: &mut [u8; 32] = (&mut row[4 * i..4 * i + 32]).try_into().unwrap();
                let covers = |c: &[u8]| -> [u8; 8] { c[i..i + 8].try_into().unwrap() };
                blend8(pixels, [covers(c0), covers(c1)], [a0, a1], &colours);
                i += 8;
                continue;
            }
            // The last few pixels of the row one by one.
            let (b0, b1) = (c0[i], c1[i]);
            if b0 | b1 == 0 {
                // (Nothing here: a clear pixel among covered ones.)
            } else if u16::from(b1) == full[1] {
                // Wholly under an opaque layer (and nothing over it): its colour, whatever
                // is below.
                row[4 * i..4 * i + 4].copy_from_slice(&top[1]);
            } else if b1 == 0 && u16::from(b0) == full[0] {
                row[4 * i..4 * i + 4].copy_from_slice(&top[0]);
            } else {
                let px = &mut row[4 * i..4 * i + 4];
                let mut p = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
                if b0 != 0 {
                    p = match &flat {
                        [Some((f, table)), _] | [_, Some((f, table))] if *f == p => {
                            table[b0 as usize]
                        }
                        _ => blend(p, b0, a0, k0),
                    };
                }
                if b1 != 0 {
                    p = blend(p, b1, a1, k1);
                }
                px.copy_from_slice(&p.to_le_bytes());
            }
            i += 1;
        }
    }
}

/// Eight pixels at once, without a branch (so that the compiler can use vector lanes):
/// each layer's colour (opaque; `colours`, one lane a byte of the eight pixels) at alpha
/// `alpha · coverage / 255` over them, the first layer then the second, exactly as
/// [`blend`] (a coverage of 0 keeps the pixel).
fn blend8(pixels: &mut [u8; 32], covers: [[u8; 8]; 2], alpha: [u32; 2], colours: &[[u16; 32]; 2]) {
    let lanes = |k: usize| {
        let s = covers[k].map(|c| div255(alpha[k] * u32::from(c)) as u16);
        std::array::from_fn::<u16, 32, _>(|j| s[j / 4])
    };
    let (s, t) = (lanes(0), lanes(1));
    let div = |x: u16| {
        let x = x + 128;
        (x + (x >> 8)) >> 8
    };
    let mut x = [0u16; 32];
    for j in 0..32 {
        x[j] = div(colours[0][j] * s[j] + u16::from(pixels[j]) * (255 - s[j]));
    }
    for j in 0..32 {
        pixels[j] = div(colours[1][j] * t[j] + x[j] * (255 - t[j])) as u8;
    }
}

fn union(a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
    [
        a[0].min(b[0]),
        a[1].min(b[1]),
        a[2].max(b[2]),
        a[3].max(b[3]),
    ]
}
