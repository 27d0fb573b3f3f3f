//! The buffers a frame works in, kept between frames only for their memory.

use glam::DVec2;

use crate::render::frame::Frame;
use crate::render::raster::{Area, Segment};
use crate::render::segments::Tagged;

/// A frame's working lists. A stage clears what it fills, except those the frame's start
/// fills for the stages after it (`start`).
#[derive(Debug, Default)]
pub(super) struct Scratch {
    /// The segments of the layer being gathered.
    pub(super) segments: Vec<Segment>,
    /// The cracks round the holes: between a cell in place and a moved one.
    pub(super) hole_cracks: Vec<Segment>,
    /// The directed boundary of a fill, `(group, from, to)`.
    pub(super) boundary: Vec<(u32, u32, u32)>,
    /// The edges cracked by now (none when cracks are not drawn), in the order they
    /// cracked, and once bodies move, whether each edge has.
    pub(super) cracked_edges: Vec<u32>,
    pub(super) cracked: Vec<bool>,
    /// The lines of the moved bodies drawn line by line, tagged with their maps.
    pub(super) tagged: Vec<Tagged>,
    /// Those bodies' fills' loops as `(group, start, end)` in `ring_points`.
    pub(super) rings: Vec<(u32, usize, usize)>,
    pub(super) ring_points: Vec<DVec2>,
    /// Per edge, which of its sides have a rim in place (bit `k` for its cell `k`).
    pub(super) rim_sides: Vec<u8>,
    /// The coverage of the outline, with a texture.
    pub(super) area: Area,
}

impl Scratch {
    /// Starts a frame: finds the cracked edges, and empties the cracks round the holes and
    /// the moved bodies' lines, which the stages fill in turn.
    pub(super) fn start(&mut self, frame: &Frame) {
        self.hole_cracks.clear();
        self.tagged.clear();
        self.cracked_edges.clear();
        if frame.style.crack_width > 0.0 {
            frame.fracture.extend_cracked_edges(&mut self.cracked_edges);
        }
        if frame.moving {
            self.cracked.clear();
            self.cracked.resize(frame.pattern.edges().len(), false);
            for &e in &self.cracked_edges {
                self.cracked[e as usize] = true;
            }
        }
    }
}
