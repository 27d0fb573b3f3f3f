//! The kinds of lines, and one body's lines by kind.

use tiny_skia::Pixmap;

use super::raster::{composite, Lines, Segment};
use super::Style;

/// The kinds of lines, each drawn in a layer of its own (as `kind as usize`, the index of
/// its layer, from the bottom).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum LineKind {
    /// A border between cells that has not cracked.
    Border,
    /// A crack, whole or partial.
    Crack,
    /// A piece of the object's outline.
    Outline,
}

impl LineKind {
    /// Every kind, bottom layer first.
    pub(super) const ALL: [LineKind; 3] = [LineKind::Border, LineKind::Crack, LineKind::Outline];

    /// Half the width of these lines in `style`.
    pub(super) fn half_width(self, style: &Style) -> f32 {
        match self {
            LineKind::Border => style.cell_border_width / 2.0,
            LineKind::Crack => style.crack_width / 2.0,
            LineKind::Outline => style.outline_width / 2.0,
        }
    }

    /// The layer `lines` in these lines' colour, to composite, or none when `style` leaves
    /// them out (a width ≤ 0).
    pub(super) fn layer<'a>(self, lines: &'a Lines, style: &Style) -> Option<(&'a Lines, [u8; 4])> {
        let (width, colour) = match self {
            LineKind::Border => (style.cell_border_width, style.cell_border),
            LineKind::Crack => (style.crack_width, style.crack),
            LineKind::Outline => (style.outline_width, style.outline),
        };
        (width > 0.0).then_some((lines, colour))
    }
}

/// One body's lines in a layer a kind, painted over its fill: the borders of the edges that
/// have not cracked and the cracks in one pass, the outline over them.
#[derive(Debug, Default)]
pub(super) struct BodyLines([Lines; 3]);

impl BodyLines {
    /// Empties the layers for a `width × height` picture of lines as wide as `style` says.
    pub(super) fn reset(&mut self, width: u32, height: u32, style: &Style) {
        for (layer, kind) in self.0.iter_mut().zip(LineKind::ALL) {
            layer.reset(width, height, kind.half_width(style));
        }
    }

    /// Adds segments of one kind.
    pub(super) fn add(&mut self, kind: LineKind, segments: &[Segment]) {
        self.0[kind as usize].add(segments);
    }

    /// Paints the lines in their colours over `pixmap`.
    pub(super) fn paint(&self, pixmap: &mut Pixmap, style: &Style) {
        let [borders, cracks, outline] = &self.0;
        let none = [[0; 4]; 2];
        let (border, crack) = (LineKind::Border, LineKind::Crack);
        composite(
            pixmap,
            [border.layer(borders, style), crack.layer(cracks, style)],
            none,
        );
        composite(
            pixmap,
            [LineKind::Outline.layer(outline, style), None],
            none,
        );
    }
}
