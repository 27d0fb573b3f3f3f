//! The bottom of the picture: the background and the fills of the cells in place.

use tiny_skia::Pixmap;

use super::scratch::Scratch;
use crate::render::bodies::Placement;
use crate::render::fills::{color, fill_groups, fill_loops, flat_paint, push_loops};
use crate::render::frame::{DrawnFor, Frame, Look};
use crate::render::texture::paint_texture;

/// The bottom of a picture (background, fills in place with the moved bodies' cells
/// filled too, and once bodies move every cell border), kept while it would be drawn the
/// same: with the flat fills once bodies move (at rest their colours change as pieces
/// break off, and two paths are quickly filled), with a texture at rest too (the image
/// does not depend on the bodies: it is the object's outline filled with it, and costs
/// a bilinear sample a pixel).
#[derive(Debug, Default)]
pub(super) struct Base {
    /// What it was drawn for, and whether it holds the cell borders.
    key: Option<(DrawnFor<Look>, bool)>,
    /// Each cell's fill group.
    groups: Vec<u32>,
    pixels: Vec<u8>,
}

impl Base {
    /// Fills the picture with the background and the cells in place: each colour's region
    /// as the closed loops of its boundary, all green loops in one tiny-skia path and all
    /// yellow ones in another, or with a texture the image through the outline's coverage
    /// (the area filler's, as a moved piece's).
    /// Once bodies move, their cells are filled too (the holes are painted over them
    /// later), and the kept base is copied instead when it would be drawn the same.
    /// Whether the picture shows the cell borders too (a kept base of moved bodies).
    pub(super) fn fill(
        &mut self,
        pixmap: &mut Pixmap,
        frame: &Frame,
        scratch: &mut Scratch,
    ) -> bool {
        let cells = frame.cell_body.len();
        let textured = frame.laid.is_some();
        let kept = (frame.moving || textured) && {
            let same = self.key == Some(key(frame))
                && (textured
                    || self.groups.len() == cells
                        && (0..cells as u32).all(|c| self.groups[c as usize] == group(frame, c)));
            if !same {
                self.key = None;
            }
            same
        };
        if kept {
            pixmap.data_mut().copy_from_slice(&self.pixels);
            return frame.moving;
        }
        let style = frame.style;
        pixmap.fill(color(style.background));
        let boundary = &mut scratch.boundary;
        fill_groups(boundary, frame.fracture, frame.outline, |c| {
            Some(group(frame, c))
        });
        let points = frame.pattern.points();
        let (clip, maps) = (&frame.clip, &frame.maps);
        match frame.laid {
            Some(laid) => {
                // The outline (every cell in one group) as the image's coverage.
                let area = &mut scratch.area;
                area.size(frame.width, frame.height);
                push_loops(boundary, maps, points, clip, |_, ring| area.add(ring));
                paint_texture(area, pixmap, &laid, &maps[0]);
                if !frame.moving {
                    self.keep(pixmap, frame);
                }
            }
            None => {
                let flat = [style.main_fill, style.fragment_fill].map(flat_paint);
                let [main, fragment] = &flat;
                fill_loops(pixmap, boundary, maps, points, clip, [main, fragment]);
            }
        }
        false
    }

    /// Keeps the picture as the base of the frames to come (drawn up to the cell borders
    /// when bodies move, else up to the fills).
    pub(super) fn keep(&mut self, pixmap: &Pixmap, frame: &Frame) {
        self.pixels.clear();
        self.pixels.extend_from_slice(pixmap.data());
        self.groups.clear();
        let cells = frame.cell_body.len() as u32;
        self.groups.extend((0..cells).map(|c| group(frame, c)));
        self.key = Some(key(frame));
    }
}

/// What the base of `frame` is drawn for, and whether it holds the cell borders.
fn key(frame: &Frame) -> (DrawnFor<Look>, bool) {
    (frame.drawn_for(frame.look()), frame.moving)
}

/// Cell `c`'s fill group at the bottom: in place, its role (1 for a fragment); moved, the
/// main body's; with a texture, one for all (the image does not tell them apart).
fn group(frame: &Frame, c: u32) -> u32 {
    match frame.place(c) {
        Placement::InPlace if frame.laid.is_none() => frame.fragment(c),
        _ => 0,
    }
}
