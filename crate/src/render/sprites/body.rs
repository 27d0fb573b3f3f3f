//! Drawing a body unmoved into a pixmap of its own, as the renderer draws a moved body.

use glam::DVec2;
use tiny_skia::Pixmap;

use crate::render::affine::Affine;
use crate::render::fills::push_loops;
use crate::render::frame::Frame;
use crate::render::lines::{rim_inward, BodyLines, LineKind};
use crate::render::raster::{Area, Clip, Segment};
use crate::render::segments::push_segment;
use crate::render::texture::paint_texture;

/// A body whose box on the picture is larger than this (pixels) is drawn directly.
const SPRITE_PIXELS: usize = 192 * 192;

/// Draws bodies into sprites, with the scratch of one.
#[derive(Debug, Default)]
pub(super) struct BodyPainter {
    /// Its fill (the main body's or a fragment's) and its lines.
    areas: [Area; 2],
    lines: BodyLines,
    /// Its segments by kind, and the boundary of its fill.
    segments: [Vec<Segment>; 4],
    boundary: Vec<(u32, u32, u32)>,
}

impl BodyPainter {
    /// Draws a body's `cells` unmoved into a transparent pixmap just large enough (with a
    /// margin for its lines), exactly as the renderer draws a moved body: fill (or the
    /// texture), rims, borders of the edges that have not cracked, cracks, outline. With the map from the world to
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
            .max(style.outline_width)
            .max(style.rim_width);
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
        self.fill(frame, cells, &in_body, fragment, (&at, &clip), &mut pixmap);
        // The lines: each edge once (from its first cell when both are the body's), and a
        // rim on the body's side of each edge it broke off along.
        for list in &mut self.segments {
            list.clear();
        }
        let rims = style.rim_width > 0.0;
        for &c in cells {
            for &e in pattern.cell_edges(c) {
                let edge = &edges[e as usize];
                let [c0, c1] = edge.cells;
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                let other = if c0 == c { c1 } else { c0 };
                if rims && !in_body(other) {
                    let inward = rim_inward(a, b, style, frame.view);
                    let off = if c0 == c { inward } else { -inward };
                    let rim = &mut self.segments[LineKind::Rim as usize];
                    push_segment(rim, &clip, &at, a + off, b + off);
                }
                if c0 != c && in_body(c0) {
                    continue;
                }
                let kind = if cracked[e as usize] {
                    LineKind::Crack
                } else {
                    LineKind::Border
                };
                push_segment(&mut self.segments[kind as usize], &clip, &at, a, b);
            }
            for &[_, a, b] in &outline[mine(outline, c)] {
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

    /// Fills the body's cells into `pixmap` under `at` (clipped to `clip`): the loops of
    /// its boundary in its role's colour, or in the texture's image.
    fn fill(
        &mut self,
        frame: &Frame,
        cells: &[u32],
        in_body: impl Fn(u32) -> bool,
        fragment: bool,
        (at, clip): (&Affine, &Clip),
        pixmap: &mut Pixmap,
    ) {
        let (pattern, style, outline) = (frame.pattern, frame.style, frame.outline);
        let edges = pattern.edges();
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
            for &[_, a, b] in &outline[mine(outline, c)] {
                self.boundary.push((g, a, b));
            }
        }
        let area = &mut self.areas[g as usize];
        area.size(pixmap.width(), pixmap.height());
        let points = pattern.points();
        push_loops(&mut self.boundary, &[*at], points, clip, |_, ring| {
            area.add(ring)
        });
        match &frame.laid {
            Some(laid) => paint_texture(area, pixmap, laid, at),
            None => area.paint(pixmap, [style.main_fill, style.fragment_fill][g as usize]),
        }
    }
}

/// The range of cell `c`'s pieces in the outline's pieces (sorted by cell).
fn mine(outline: &[[u32; 3]], c: u32) -> std::ops::Range<usize> {
    outline.partition_point(|s| s[0] < c)..outline.partition_point(|s| s[0] <= c)
}
