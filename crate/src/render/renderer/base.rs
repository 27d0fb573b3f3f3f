//! The bottom of the picture: the background and the fills of the cells in place.

use tiny_skia::Pixmap;

use super::scratch::Scratch;
use crate::render::bodies::Placement;
use crate::render::fills::{color, fill_groups, fill_loops};
use crate::render::frame::{DrawnFor, Frame};
use crate::render::Style;

/// The bottom of a picture with moved bodies (background, fills in place with the moved
/// bodies' cells green, every cell border), kept while the fills and what they are drawn
/// for stay the same.
#[derive(Debug, Default)]
pub(super) struct Base {
    /// What it was drawn for.
    key: Option<DrawnFor<Style>>,
    /// Each cell's fill group.
    groups: Vec<u32>,
    pixels: Vec<u8>,
}

impl Base {
    /// Fills the picture with the background and the cells in place: each colour's region
    /// as the closed loops of its boundary, all green loops in one path and all yellow
    /// ones in another. Once bodies move, their cells are filled green too (the holes are
    /// painted over them later), and the kept base is copied instead when its fills are
    /// the same. Whether it was.
    pub(super) fn fill(
        &mut self,
        pixmap: &mut Pixmap,
        frame: &Frame,
        scratch: &mut Scratch,
    ) -> bool {
        let cells = frame.cell_body.len();
        let kept = frame.moving && {
            let same = self.key == Some(frame.drawn_for(*frame.style))
                && self.groups.len() == cells
                && (0..cells as u32).all(|c| self.groups[c as usize] == group(frame, c));
            if !same {
                self.key = None;
            }
            same
        };
        if kept {
            pixmap.data_mut().copy_from_slice(&self.pixels);
        } else {
            pixmap.fill(color(frame.style.background));
            let boundary = &mut scratch.boundary;
            fill_groups(boundary, frame.fracture, frame.outline, |c| {
                Some(group(frame, c))
            });
            let points = frame.pattern.points();
            fill_loops(
                pixmap,
                boundary,
                &frame.maps,
                points,
                &frame.clip,
                frame.style,
            );
        }
        kept
    }

    /// Keeps the picture as the base of the frames to come (drawn with moved bodies, up to
    /// the cell borders).
    pub(super) fn keep(&mut self, pixmap: &Pixmap, frame: &Frame) {
        self.pixels.clear();
        self.pixels.extend_from_slice(pixmap.data());
        self.groups.clear();
        let cells = frame.cell_body.len() as u32;
        self.groups.extend((0..cells).map(|c| group(frame, c)));
        self.key = Some(frame.drawn_for(*frame.style));
    }
}

/// Cell `c`'s fill group at the bottom: in place, its role (1 for a fragment); moved, the
/// main body's.
fn group(frame: &Frame, c: u32) -> u32 {
    match frame.place(c) {
        Placement::InPlace => frame.fragment(c),
        _ => 0,
    }
}
