//! What is known of each cell of one pattern, worked out on first use and kept: most cells
//! are strictly convex without flat vertices, and such a cell is its own ring and (within
//! the vertex limit) its own convex part, so a one-cell body needs no turn tested again;
//! and each cell's polar moment about its own centroid, which a body's inertia sums.

use super::mass::polar_moment;
use super::turn::{Points, Tolerance, Turn};
use crate::Pattern;

/// Not worked out yet.
const UNKNOWN: u8 = 0;
/// Flat or concave somewhere, or too many corners to count here.
const OTHER: u8 = u8::MAX;

/// Per cell of one pattern: its corner count if it is strictly convex (else [`OTHER`]) and
/// its polar moment (NaN until asked for).
#[derive(Clone, Debug, Default)]
pub(super) struct CellShapes {
    /// The pattern they describe (`Pattern::id`, never 0; 0 before the first).
    pattern: u64,
    tolerance: Tolerance,
    shapes: Vec<u8>,
    moments: Vec<f64>,
}

impl CellShapes {
    /// Switches to `pattern` (forgetting another pattern's cells) and returns its points.
    #[inline]
    pub(super) fn for_pattern<'p>(&mut self, pattern: &'p Pattern) -> Points<'p> {
        if self.pattern != pattern.id() {
            self.switch(pattern);
        }
        Points {
            at: pattern.points(),
            tolerance: self.tolerance,
        }
    }

    fn switch(&mut self, pattern: &Pattern) {
        self.pattern = pattern.id();
        self.tolerance = Tolerance::of(pattern);
        self.shapes.clear();
        self.shapes.resize(pattern.cells().len(), UNKNOWN);
        self.moments.clear();
        self.moments.resize(pattern.cells().len(), f64::NAN);
    }

    /// The number of corners of cell `c` (of the pattern of the last
    /// [`for_pattern`](Self::for_pattern)) if every one of them turns left: no flat
    /// vertex, no concave corner.
    #[inline]
    pub(super) fn convex_corners(
        &mut self,
        pattern: &Pattern,
        points: Points,
        c: u32,
    ) -> Option<usize> {
        let mut shape = self.shapes[c as usize];
        if shape == UNKNOWN {
            shape = self.work_out(pattern, points, c);
        }
        (shape != OTHER).then_some(shape as usize)
    }

    #[cold]
    fn work_out(&mut self, pattern: &Pattern, points: Points, c: u32) -> u8 {
        let poly = pattern.polygon(c);
        let convex = poly.len() < OTHER as usize
            && (0..poly.len()).all(|k| points.turn_at(poly, k) == Turn::Left);
        let shape = if convex { poly.len() as u8 } else { OTHER };
        self.shapes[c as usize] = shape;
        shape
    }

    /// `∫ |p − centroid|² dA` over cell `c` of the pattern of the last
    /// [`for_pattern`](Self::for_pattern).
    #[inline]
    pub(super) fn moment(&mut self, pattern: &Pattern, c: u32) -> f64 {
        let m = self.moments[c as usize];
        if m.is_nan() {
            self.work_out_moment(pattern, c)
        } else {
            m
        }
    }

    #[cold]
    fn work_out_moment(&mut self, pattern: &Pattern, c: u32) -> f64 {
        let cell = &pattern.cells()[c as usize];
        let m = polar_moment(pattern.points(), pattern.polygon(c), cell.centroid);
        self.moments[c as usize] = m;
        m
    }
}
