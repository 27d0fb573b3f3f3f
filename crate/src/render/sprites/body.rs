//! Drawing a body unmoved into a pixmap of its own, as the renderer draws a moved body.

use glam::DVec2;
use tiny_skia::Pixmap;

use crate::render::affine::Affine;
use crate::render::fills::push_loops;
use crate::render::frame::Frame;
use crate::render::lines::{BodyLines, LineKind};
use crate::render::raster::{Area, Clip, Segment};
use crate::render::segments::push_segment;

/// A body whose box on the picture is larger than this (pixels) is drawn directly.
const SPRITE_PIXELS: usize = 192 * 192;

/// Draws bodies into sprites, with the scratch of one.
#[derive(Debug, Default)]
pub(super) struct BodyPainter {
    /// Its fill (the main body's or a fragment's) and its lines.
    areas: [Area; 2],
    lines: BodyLines,
    /// Its segments by kind, and the boundary of its fill.
    segments: [Vec<Segment>; 3],
    boundary: Vec<(u32, u32, u32)>,
}

impl BodyPainter {
    /// Draws a body's `cells` unmoved into a transparent pixmap just large enough (with a
    /// margin for its lines), exactly as the renderer draws a moved body: fill, borders
    /// of the edges that have not cracked, cracks, outline. With the map from the world to
    /// the pixmap; `None` when it is too large.
    #[inline(never)]
    pub(super) fn draw(
        &mut self,
        frame: &Frame,
        cells: &[u32],
        in_body: impl Fn(u32) -> bool,
        cracked: &[bool],
        fragment: bool,
    ) -> Option<(Affine, Pixmap)> {
        let (pattern, style, outline) = (frame.pattern, frame.style, frame.outline);
        let (points, edges) = (pattern.points(), pattern.edges());
        let v = Affine::view(frame.view);
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for &c in cells {
            for &k in pattern.polygon(c) {
                let p = v.map(points[k as usize]);
                (lo, hi) = (lo.min(p), hi.max(p));
            }
        }
        let widest = style
            .cell_border_width
            .max(style.crack_width)
            .max(style.outline_width);
        // A line's coverage reaches half its width and half a pixel past it: the margin
        // leaves the outermost ring of pixels clear.
        let pad = (widest.max(0.0) / 2.0 + 1.0).floor() as f64 + 1.0;
        let (lo, hi) = ((lo - pad).floor(), (hi + pad).ceil());
        let size = hi - lo;
        if !(lo.is_finite() && hi.is_finite()) || size.x * size.y > SPRITE_PIXELS as f64 {
            return None;
        }
        let (w, h) = (size.x as u32, size.y as u32);
        let mut pixmap = Pixmap::new(w, h)?;
        let at = Affine {
            tx: v.tx - lo.x,
            ty: v.ty - lo.y,
            ..v
        };
        let clip = Clip::new(w, h);
        let mine =
            |c: u32| outline.partition_point(|s| s[0] < c)..outline.partition_point(|s| s[0] <= c);
        // The fill: the loops of the body's boundary.
        let g = u32::from(fragment);
        self.boundary.clear();
        for &c in cells {
            for &e in pattern.cell_edges(c) {
                let edge = &edges[e as usize];
                let [c0, c1] = edge.cells;
                let [a, b] = edge.nodes;
                if c0 == c && !in_body(c1) {
                    self.boundary.push((g, a, b));
                } else if c1 == c && !in_body(c0) {
                    self.boundary.push((g, b, a));
                }
            }
            for &[_, a, b] in &outline[mine(c)] {
                self.boundary.push((g, a, b));
            }
        }
        let area = &mut self.areas[g as usize];
        area.size(w, h);
        push_loops(&mut self.boundary, &[at], points, &clip, |_, ring| {
            area.add(ring)
        });
        area.paint(
            &mut pixmap,
            [style.main_fill, style.fragment_fill][g as usize],
        );
        // The lines: each edge once (from its first cell when both are the body's).
        for list in &mut self.segments {
            list.clear();
        }
        for &c in cells {
            for &e in pattern.cell_edges(c) {
                let edge = &edges[e as usize];
                let c0 = edge.cells[0];
                if c0 != c && in_body(c0) {
                    continue;
                }
                let kind = if cracked[e as usize] {
                    LineKind::Crack
                } else {
                    LineKind::Border
                };
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                push_segment(&mut self.segments[kind as usize], &clip, &at, a, b);
            }
            for &[_, a, b] in &outline[mine(c)] {
                let [a, b] = [a, b].map(|n| points[n as usize]);
                let outline = &mut self.segments[LineKind::Outline as usize];
                push_segment(outline, &clip, &at, a, b);
            }
        }
        self.lines.reset(w, h, style);
        for (kind, list) in LineKind::ALL.into_iter().zip(&self.segments) {
            self.lines.add(kind, list);
        }
        self.lines.paint(&mut pixmap, style);
        Some((at, pixmap))
    }
}
