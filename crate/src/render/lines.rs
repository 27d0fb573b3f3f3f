//! The kinds of lines, and one body's lines by kind.

use glam::DVec2;
use tiny_skia::Pixmap;

use super::raster::{composite, Lines, Segment};
use super::{Style, View};

/// The kinds of lines, each drawn in a layer of its own (as `kind as usize`, the index of
/// its layer, from the bottom).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum LineKind {
    /// A rim inside a piece along an edge where it broke off (a line offset inward by half
    /// its width from the edge).
    Rim,
    /// A border between cells that has not cracked.
    Border,
    /// A crack, whole or partial.
    Crack,
    /// A piece of the object's outline.
    Outline,
}

impl LineKind {
    /// Every kind, bottom layer first.
    pub(super) const ALL: [LineKind; 4] = [
        LineKind::Rim,
        LineKind::Border,
        LineKind::Crack,
        LineKind::Outline,
    ];

    /// Half the width of these lines in `style`.
    pub(super) fn half_width(self, style: &Style) -> f32 {
        match self {
            LineKind::Rim => style.rim_width / 2.0,
            LineKind::Border => style.cell_border_width / 2.0,
            LineKind::Crack => style.crack_width / 2.0,
            LineKind::Outline => style.outline_width / 2.0,
        }
    }

    /// The layer `lines` in these lines' colour, to composite, or none when `style` leaves
    /// them out (a width ≤ 0).
    pub(super) fn layer<'a>(self, lines: &'a Lines, style: &Style) -> Option<(&'a Lines, [u8; 4])> {
        let (width, colour) = match self {
            LineKind::Rim => (style.rim_width, style.rim),
            LineKind::Border => (style.cell_border_width, style.cell_border),
            LineKind::Crack => (style.crack_width, style.crack),
            LineKind::Outline => (style.outline_width, style.outline),
        };
        (width > 0.0).then_some((lines, colour))
    }
}

/// The offset (world units) that moves the edge `a → b` half a rim's width into the
/// cell on its left (the edge's cell 0); its negation moves it into the one on its right.
/// (Every map draws with the view's scale.)
pub(super) fn rim_inward(a: DVec2, b: DVec2, style: &Style, view: &View) -> DVec2 {
    (b - a).perp().normalize_or_zero() * (f64::from(style.rim_width) / 2.0 / view.scale)
}

/// One body's lines in a layer a kind, painted over its fill: the rims and the borders of
/// the edges that have not cracked in one pass, the cracks and the outline in another.
#[derive(Debug, Default)]
pub(super) struct BodyLines([Lines; 4]);

impl BodyLines {
    /// Empties the layers for a `width × height` picture of lines as wide as `style` says.
    /// A layer that `style` leaves out holds no mask (and takes no segments).
    pub(super) fn reset(&mut self, width: u32, height: u32, style: &Style) {
        for (layer, kind) in self.0.iter_mut().zip(LineKind::ALL) {
            let half = kind.half_width(style);
            if half > 0.0 {
                layer.reset(width, height, half);
            } else {
                *layer = Lines::default();
            }
        }
    }

    /// Adds segments of one kind.
    pub(super) fn add(&mut self, kind: LineKind, segments: &[Segment]) {
        self.0[kind as usize].add(segments);
    }

    /// Paints the lines in their colours over `pixmap`, bottom layer first, two layers a
    /// pass.
    pub(super) fn paint(&self, pixmap: &mut Pixmap, style: &Style) {
        let [rims, borders, cracks, outline] = &self.0;
        let none = [[0; 4]; 2];
        let (rim, border) = (LineKind::Rim, LineKind::Border);
        composite(
            pixmap,
            [rim.layer(rims, style), border.layer(borders, style)],
            none,
        );
        let (crack, outline_kind) = (LineKind::Crack, LineKind::Outline);
        composite(
            pixmap,
            [
                crack.layer(cracks, style),
                outline_kind.layer(outline, style),
            ],
            none,
        );
    }
}
