//! The holes moved bodies leave where they were: background, with the broken edges round
//! them as cracks.

use tiny_skia::Pixmap;

use super::scratch::Scratch;
use crate::render::bodies::Placement;
use crate::render::fills::{fill_groups, fill_loops, flat_paint};
use crate::render::frame::Frame;
use crate::render::lines::LineKind;
use crate::render::raster::{composite, Lines};
use crate::render::segments::push_segment;

/// The holes' layers of lines.
#[derive(Debug, Default)]
pub(super) struct Holes {
    /// The cracks round the holes: between a cell in place and a moved one.
    cracks: Lines,
    /// A band along the holes' pieces of the outline, painted background.
    wipe: Lines,
}

impl Holes {
    /// Paints the holes: the moved cells' region in the background colour, then the band
    /// along their outline and the cracks round them (gathered with the cracks into
    /// `scratch.hole_cracks`).
    pub(super) fn draw(&mut self, pixmap: &mut Pixmap, frame: &Frame, scratch: &mut Scratch) {
        let (style, points, clip) = (frame.style, frame.pattern.points(), &frame.clip);
        let boundary = &mut scratch.boundary;
        fill_groups(boundary, frame.fracture, frame.outline, |c| {
            (frame.place(c) != Placement::InPlace).then_some(0)
        });
        let hole_fill = flat_paint(style.background);
        let paints = [&hole_fill; 2];
        fill_loops(pixmap, boundary, &frame.maps[..1], points, clip, paints);
        // The lines in place end in round caps that poke out past the outline: where the
        // holes meet the outline, wipe a band wide enough to take them.
        let fixed = &mut scratch.segments;
        fixed.clear();
        for &[c, a, b] in frame.outline {
            if frame.place(c) != Placement::InPlace {
                let [a, b] = [a, b].map(|n| points[n as usize]);
                push_segment(fixed, clip, &frame.maps[0], a, b);
            }
        }
        let (w, h) = (frame.width, frame.height);
        let caps = style.crack_width.max(style.cell_border_width) / 2.0 + 1.0;
        self.wipe.keep(w, h, caps, fixed);
        self.cracks
            .keep(w, h, style.crack_width / 2.0, &scratch.hole_cracks);
        composite(
            pixmap,
            [
                Some((&self.wipe, style.background)),
                LineKind::Crack.layer(&self.cracks, style),
            ],
            [style.background, style.main_fill],
        );
    }
}
