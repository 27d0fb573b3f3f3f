//! The moved bodies where they are now: from their sprites, as specks, or line by line.

use tiny_skia::Pixmap;

use super::scratch::Scratch;
use crate::render::bodies::distinct;
use crate::render::fills::{fill_groups, push_loops};
use crate::render::frame::Frame;
use crate::render::lines::{BodyLines, LineKind};
use crate::render::raster::{premultiplied, Area};
use crate::render::segments::push_tagged;
use crate::render::specks::Specks;
use crate::render::sprites::Sprites;
use crate::render::texture::paint_texture;

/// What drawing the moved bodies line by line works in.
#[derive(Debug, Default)]
pub(super) struct Moved {
    /// The fills (the main body's, the fragments') and the lines of the body being drawn.
    areas: [Area; 2],
    lines: BodyLines,
}

impl Moved {
    /// Draws the moved bodies one after another in the order of their ids (later over
    /// earlier): fill (or the texture), rims, borders of the edges that have not cracked,
    /// cracks, outline. A body
    /// with no crack running in it is drawn from its sprite (made for this frame if it had
    /// none or it changed) or as a speck; the others line by line.
    pub(super) fn draw(
        &mut self,
        pixmap: &mut Pixmap,
        frame: &Frame,
        scratch: &mut Scratch,
        sprites: &Sprites,
        specks: &mut Specks,
    ) {
        gather(frame, scratch);
        let style = frame.style;
        for area in &mut self.areas {
            area.size(frame.width, frame.height);
        }
        let speck_half = f64::from(style.crack_width.max(0.0)) / 2.0;
        let speck_colours = [style.main_fill, style.fragment_fill]
            .map(|fill| [fill, style.crack].map(premultiplied));
        // The next of the rings and of the tagged lines, both in the order of their maps.
        let (mut r, mut t) = (0, 0);
        for m in 1..frame.maps.len() as u32 {
            let to_pixel = &frame.maps[m as usize];
            if !frame.direct_map(m) {
                if let Some(cell) = sprites.specks[m as usize] {
                    let role = usize::from(!frame.main[sprites.body_of_map[m as usize] as usize]);
                    let colours = match &frame.laid {
                        Some(laid) => {
                            let mean = specks.colours.of(laid, frame.pattern, cell);
                            [mean, speck_colours[role][1]]
                        }
                        None => speck_colours[role],
                    };
                    specks.draw(pixmap, cell, to_pixel, frame.pattern, speck_half, colours);
                } else {
                    sprites.draw(pixmap, m, to_pixel);
                }
                continue;
            }
            while let Some(&(g, start, end)) = scratch.rings.get(r).filter(|x| x.0 / 2 == m) {
                self.areas[(g % 2) as usize].add(&scratch.ring_points[start..end]);
                r += 1;
            }
            let fills = [style.main_fill, style.fragment_fill];
            for (area, fill) in self.areas.iter_mut().zip(fills) {
                match &frame.laid {
                    Some(laid) => paint_texture(area, pixmap, laid, to_pixel),
                    None => area.paint(pixmap, fill),
                }
            }
            self.lines.reset(frame.width, frame.height, style);
            let first = t;
            while scratch.tagged.get(t).is_some_and(|x| x.map == m) {
                t += 1;
            }
            for kind in LineKind::ALL {
                let fixed = &mut scratch.segments;
                fixed.clear();
                fixed.extend(
                    scratch.tagged[first..t]
                        .iter()
                        .filter(|x| x.kind == kind)
                        .map(|x| x.segment),
                );
                self.lines.add(kind, fixed);
            }
            self.lines.paint(pixmap, style);
        }
    }
}

/// Gathers what the moved bodies drawn line by line need besides their cracks and outline
/// (tagged with the lines in place): their fills' loops, by map, and their borders; then
/// sorts their tagged lines by map.
fn gather(frame: &Frame, scratch: &mut Scratch) {
    let Scratch {
        boundary,
        cracked,
        tagged,
        rings,
        ring_points,
        ..
    } = scratch;
    let (points, clip, maps) = (frame.pattern.points(), &frame.clip, &frame.maps[..]);
    let direct_of_cell = |c: u32| frame.direct(frame.place(c));
    let any_direct = (1..maps.len() as u32).any(|m| frame.direct_map(m));
    boundary.clear();
    if any_direct {
        fill_groups(boundary, frame.fracture, frame.outline, |c| {
            direct_of_cell(c).map(|m| 2 * m + frame.fragment(c))
        });
    }
    rings.clear();
    ring_points.clear();
    push_loops(boundary, maps, points, clip, |g, ring| {
        let start = ring_points.len();
        ring_points.extend_from_slice(ring);
        rings.push((g, start, ring_points.len()));
    });
    if frame.style.cell_border_width > 0.0 && any_direct {
        for (e, edge) in frame.pattern.edges().iter().enumerate() {
            if !cracked[e] {
                let [m0, m1] = edge.cells.map(direct_of_cell);
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                for m in distinct(m0, m1) {
                    push_tagged(tagged, m, LineKind::Border, clip, maps, a, b);
                }
            }
        }
    }
    tagged.sort_by_key(|t| t.map);
}
