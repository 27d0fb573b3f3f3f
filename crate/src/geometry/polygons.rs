//! A list of polygons in flat arrays, the form a wasm binding hands out without copying.

use glam::DVec2;

/// Polygons in one flat array: polygon `i` is `points[offsets[i]..offsets[i + 1]]`. The
/// last point of a polygon joins its first; none is repeated. [`coords`](Self::coords)
/// gives the same memory as `x0, y0, x1, y1, …` (a `Float64Array` without copying).
///
/// The geometry methods replace what a `Polygons` holds, reusing its allocations, so one
/// kept across calls (or frames) costs no allocation once it has grown.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Polygons {
    /// The points of all polygons, one after another.
    pub points: Vec<[f64; 2]>,
    /// Where each polygon starts in `points`, and one past the end: `len() + 1` entries,
    /// the first 0 (empty before the first call fills it).
    pub offsets: Vec<u32>,
}

impl Polygons {
    /// No polygons.
    pub fn new() -> Polygons {
        Polygons::default()
    }

    /// The number of polygons.
    pub fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Whether there are no polygons.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Every point's coordinates, `x0, y0, x1, y1, …` (offsets count points, so polygon
    /// `i` is `coords()[2 * offsets[i]..2 * offsets[i + 1]]`).
    pub fn coords(&self) -> &[f64] {
        self.points.as_flattened()
    }

    /// Polygon `i`'s points.
    ///
    /// # Panics
    /// If `i >= len()`.
    pub fn polygon(&self, i: usize) -> &[[f64; 2]] {
        &self.points[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// Every polygon's points, in order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[[f64; 2]]> + '_ {
        (0..self.len()).map(|i| self.polygon(i))
    }

    /// Empties the list, keeping its allocations.
    pub(super) fn clear(&mut self) {
        self.points.clear();
        self.offsets.clear();
        self.offsets.push(0);
    }

    /// Appends every polygon of `other`.
    pub(super) fn append(&mut self, other: &Polygons) {
        let base = self.points.len() as u32;
        self.points.extend_from_slice(&other.points);
        self.offsets
            .extend(other.offsets.iter().skip(1).map(|&o| base + o));
    }

    /// Appends the polygon of point indices `poly`, shifted by `-origin`.
    #[inline]
    pub(super) fn push(&mut self, points: &[DVec2], poly: &[u32], origin: DVec2) {
        self.points.extend(poly.iter().map(|&k| {
            let p = points[k as usize];
            [p.x - origin.x, p.y - origin.y]
        }));
        self.offsets.push(self.points.len() as u32);
    }
}
