//! The lines of the bodies in place — rims, cell borders, cracks, the outline — and the
//! tips, each a layer kept between frames while it is drawn the same.

use super::scratch::Scratch;
use crate::render::bodies::{distinct, Placement};
use crate::render::frame::{Frame, LayerKey};
use crate::render::lines::{rim_inward, LineKind};
use crate::render::raster::Lines;
use crate::render::segments::{push_segment, push_tagged};
use crate::render::Style;

/// The layers of lines in place. Coverage is combined by maximum, which does not depend on
/// order, so a kept layer holds exactly the bytes a fresh one would.
#[derive(Debug, Default)]
pub(super) struct InPlace {
    /// Every edge's border in place, and what it was drawn for (so its segments are not
    /// gathered again each frame).
    borders: Lines,
    borders_of: Option<LayerKey>,
    /// Whole cracks in place, in the order they cracked (kept and grown while time moves
    /// forward), moved bodies' too: the holes they leave are painted over.
    cracks: Lines,
    /// At rest: what `cracks` was drawn for, and the cracked edges it holds, in order.
    cracks_of: Option<LayerKey>,
    cracks_held: Vec<u32>,
    /// `cracks` plus this frame's partial cracks in place.
    cracks_now: Lines,
    /// The outline's pieces of the cells in place.
    outline: Lines,
    /// The tips' dots.
    tips: Lines,
    /// The rims of the pieces in place along their broken edges, what they were drawn for,
    /// and per edge which of its sides they hold (bit `k` for its cell `k`).
    rims: Lines,
    rims_of: Option<LayerKey>,
    rims_held: Vec<u8>,
}

impl InPlace {
    /// Gathers every edge in place into the borders' layer, unless it holds them for this
    /// frame already or the base kept from the last frame shows them (`kept`).
    pub(super) fn gather_borders(&mut self, frame: &Frame, kept: bool, scratch: &mut Scratch) {
        let width = frame.style.cell_border_width;
        let key = frame.drawn_for(width);
        if width > 0.0 && !kept && self.borders_of != Some(key) {
            let (points, fixed) = (frame.pattern.points(), &mut scratch.segments);
            fixed.clear();
            for edge in frame.pattern.edges() {
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                push_segment(fixed, &frame.clip, &frame.maps[0], a, b);
            }
            let (w, h) = (frame.width, frame.height);
            self.borders.keep(w, h, width / 2.0, fixed);
            self.borders_of = Some(key);
        }
    }

    /// Gathers the cracks: whole ones in the order they cracked, then this frame's partial
    /// ones from each end node to its front. Those in place go to the cracks' layer, those
    /// between a cell in place and a moved one to the cracks round the holes too, and those of moved
    /// bodies drawn line by line to the tagged lines.
    pub(super) fn gather_cracks(&mut self, frame: &Frame, scratch: &mut Scratch) {
        let drawn = frame.style.crack_width > 0.0;
        if !drawn {
            return;
        }
        let Scratch {
            segments: fixed,
            hole_cracks,
            cracked_edges,
            tagged,
            ..
        } = scratch;
        let (points, edges) = (frame.pattern.points(), frame.pattern.edges());
        let (clip, maps, moving) = (&frame.clip, &frame.maps[..], frame.moving);
        // At rest the layer holds every cracked edge in order: when those it holds begin
        // the list now (time only moved forward), only the rest are gathered.
        let key = frame.drawn_for(frame.style.crack_width);
        let from = match self.cracks_of {
            Some(held)
                if !moving && held == key && cracked_edges.starts_with(&self.cracks_held) =>
            {
                self.cracks_held.len()
            }
            _ => 0,
        };
        fixed.clear();
        for &e in &cracked_edges[from..] {
            let edge = &edges[e as usize];
            let [a, b] = edge.nodes.map(|n| points[n as usize]);
            if !moving {
                push_segment(fixed, clip, &maps[0], a, b);
                continue;
            }
            let [p0, p1] = edge.cells.map(|c| frame.place(c));
            let [in0, in1] = [p0, p1].map(|p| p == Placement::InPlace);
            // A crack between two moved cells is inside a hole: left out.
            if in0 || in1 {
                push_segment(fixed, clip, &maps[0], a, b);
            }
            if in0 != in1 {
                push_segment(hole_cracks, clip, &maps[0], a, b);
            }
            for m in distinct(frame.direct(p0), frame.direct(p1)) {
                push_tagged(tagged, m, LineKind::Crack, clip, maps, a, b);
            }
        }
        if from > 0 {
            self.cracks.add(fixed);
        } else {
            let half = frame.style.crack_width / 2.0;
            self.cracks.keep(frame.width, frame.height, half, fixed);
        }
        self.cracks_of = (!moving).then_some(key);
        self.cracks_held.truncate(from);
        if !moving {
            self.cracks_held.extend_from_slice(&cracked_edges[from..]);
        }
        self.cracks_now.copy_from(&self.cracks);
        fixed.clear();
        for &(e, front) in &frame.partial {
            let edge = &edges[e as usize];
            // In place (none), or the map of a moved body drawn line by line.
            let moved = match frame.place(edge.cells[0]) {
                Placement::InPlace => None,
                p => match frame.direct(p) {
                    Some(m) => Some(m),
                    None => continue,
                },
            };
            let [a, b] = edge.nodes.map(|n| points[n as usize]);
            for (from, to, t) in [(a, b, front[0]), (b, a, front[1])] {
                if t > 0.0 {
                    let to = from + (to - from) * t;
                    match moved {
                        Some(m) => push_tagged(tagged, m, LineKind::Crack, clip, maps, from, to),
                        None => push_segment(fixed, clip, &maps[0], from, to),
                    }
                }
            }
        }
        self.cracks_now.add(fixed);
    }

    /// Gathers the outline: each cell's pieces of the object's outline, so they move with
    /// it (those of moved bodies drawn line by line to the tagged lines).
    pub(super) fn gather_outline(&mut self, frame: &Frame, scratch: &mut Scratch) {
        let width = frame.style.outline_width;
        let drawn = width > 0.0;
        if !drawn {
            return;
        }
        let (fixed, tagged) = (&mut scratch.segments, &mut scratch.tagged);
        let (points, clip, maps) = (frame.pattern.points(), &frame.clip, &frame.maps[..]);
        fixed.clear();
        for &[c, a, b] in frame.outline {
            let [a, b] = [a, b].map(|n| points[n as usize]);
            match frame.place(c) {
                Placement::InPlace => push_segment(fixed, clip, &maps[0], a, b),
                p => {
                    if let Some(m) = frame.direct(p) {
                        push_tagged(tagged, m, LineKind::Outline, clip, maps, a, b);
                    }
                }
            }
        }
        self.outline
            .keep(frame.width, frame.height, width / 2.0, fixed);
    }

    /// Gathers the rims along the broken edges (those between two bodies), each side's
    /// offset into its cell: the sides in place to the rims' layer, which only grows while
    /// the sides it holds stay broken and in place (time moving forward, no piece starting
    /// to move); those of moved bodies drawn line by line to the tagged lines. (Bodies drawn
    /// from sprites have their rims in the sprites.)
    pub(super) fn gather_rims(&mut self, frame: &Frame, scratch: &mut Scratch) {
        let width = frame.style.rim_width;
        let drawn = width > 0.0;
        if !drawn {
            return;
        }
        let Scratch {
            segments: fixed,
            tagged,
            rim_sides: sides,
            ..
        } = scratch;
        let (points, edges) = (frame.pattern.points(), frame.pattern.edges());
        let (clip, maps, body) = (&frame.clip, &frame.maps[..], &frame.cell_body);
        let broken = |cells: [u32; 2]| body[cells[0] as usize] != body[cells[1] as usize];
        sides.clear();
        sides.extend(edges.iter().map(|edge| {
            let in_place = edge.cells.map(|c| frame.place(c) == Placement::InPlace);
            if broken(edge.cells) {
                u8::from(in_place[0]) | u8::from(in_place[1]) << 1
            } else {
                0
            }
        }));
        let key = frame.drawn_for(width);
        let held = &self.rims_held;
        let grow = self.rims_of == Some(key)
            && held.len() == sides.len()
            && held.iter().zip(sides.iter()).all(|(&h, &s)| h & !s == 0);
        if !grow {
            self.rims.reset(frame.width, frame.height, width / 2.0);
        }
        fixed.clear();
        for (e, edge) in edges.iter().enumerate() {
            if !broken(edge.cells) {
                continue;
            }
            let [a, b] = edge.nodes.map(|n| points[n as usize]);
            let left = rim_inward(a, b, frame.style, frame.view);
            let new = if grow { sides[e] & !held[e] } else { sides[e] };
            for (k, (c, off)) in [(edge.cells[0], left), (edge.cells[1], -left)]
                .into_iter()
                .enumerate()
            {
                if new >> k & 1 == 1 {
                    push_segment(fixed, clip, &maps[0], a + off, b + off);
                } else if let Some(m) = frame.direct(frame.place(c)) {
                    push_tagged(tagged, m, LineKind::Rim, clip, maps, a + off, b + off);
                }
            }
        }
        self.rims.add(fixed);
        std::mem::swap(&mut self.rims_held, sides);
        self.rims_of = Some(key);
    }

    /// Gathers the tips, as dots (segments of no length), where their bodies are drawn.
    pub(super) fn gather_tips(&mut self, frame: &Frame, scratch: &mut Scratch) {
        let radius = frame.style.tip_radius;
        let drawn = radius > 0.0;
        if !drawn {
            return;
        }
        let (fixed, edges) = (&mut scratch.segments, frame.pattern.edges());
        fixed.clear();
        for tip in frame.fracture.tips() {
            if let Some(m) = frame.place(edges[tip.edge as usize].cells[0]).map() {
                let to_pixel = &frame.maps[m as usize];
                push_segment(fixed, &frame.clip, to_pixel, tip.pos, tip.pos);
            }
        }
        self.tips.keep(frame.width, frame.height, radius, fixed);
    }

    /// The borders' layer to composite (none when `style` leaves them out).
    pub(super) fn borders(&self, style: &Style) -> Option<(&Lines, [u8; 4])> {
        LineKind::Border.layer(&self.borders, style)
    }

    /// The cracks' layer, whole and partial.
    pub(super) fn cracks(&self, style: &Style) -> Option<(&Lines, [u8; 4])> {
        LineKind::Crack.layer(&self.cracks_now, style)
    }

    /// The outline's layer.
    pub(super) fn outline(&self, style: &Style) -> Option<(&Lines, [u8; 4])> {
        LineKind::Outline.layer(&self.outline, style)
    }

    /// The rims' layer.
    pub(super) fn rims(&self, style: &Style) -> Option<(&Lines, [u8; 4])> {
        LineKind::Rim.layer(&self.rims, style)
    }

    /// The tips' layer.
    pub(super) fn tips(&self, style: &Style) -> Option<(&Lines, [u8; 4])> {
        (style.tip_radius > 0.0).then_some((&self.tips, style.tip))
    }
}
