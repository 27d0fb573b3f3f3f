//! Moved bodies: where the app puts each one, and the map that draws it there.

use glam::DVec2;

use super::affine::Affine;
use super::View;
use crate::Fracture;

/// Where to draw one body: turned by `angle` (radians, counter-clockwise in the y-up
/// world) about its centroid, then moved by `offset` (world units). Cells, borders,
/// outline, cracks and tips of the body all move together, so an app or a physics engine
/// can fly fragments around while the crack picture stays right.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyTransform {
    /// The body (an id of [`Fracture::cell_body`]; ids are stable once a body exists).
    pub body: u32,
    /// Translation in world units, applied after the rotation.
    pub offset: [f64; 2],
    /// Rotation in radians about the body's centroid, counter-clockwise (y up).
    pub angle: f64,
}

impl BodyTransform {
    /// A transform of body `body`.
    pub fn new(body: u32, offset: [f64; 2], angle: f64) -> BodyTransform {
        BodyTransform {
            body,
            offset,
            angle,
        }
    }
}

/// Each transformed body's centre (of its cells' area) and how far its points reach from
/// it, kept while its cells stay the same: recomputed only for a body whose cells changed
/// since the last update (a cell of it went to another body or came from one), or all of
/// them for another pattern. A body's cells change only when a crack splits it, or after a
/// seek.
#[derive(Debug, Default)]
pub(super) struct BodyShapes {
    /// The pattern's identity they were computed for.
    key: Option<u64>,
    /// Each cell's body at the last update.
    cell_body: Vec<u32>,
    /// Per body: its cells' count, centre and squared radius, and whether they are those
    /// of its cells now.
    pub(super) shapes: Vec<BodyShape>,
    /// Scratch: the area moments.
    moments: Vec<(f64, DVec2)>,
}

#[derive(Clone, Copy, Debug, Default)]
pub(super) struct BodyShape {
    valid: bool,
    pub(super) cells: u32,
    centre: DVec2,
    pub(super) radius2: f64,
}

impl BodyShapes {
    /// Brings the shapes of the bodies with `chosen[b]` up to date.
    pub(super) fn update(
        &mut self,
        fracture: &Fracture,
        pattern_key: u64,
        cell_body: &[u32],
        chosen: &[bool],
    ) {
        let body_count = chosen.len();
        if self.key != Some(pattern_key) || self.cell_body.len() != cell_body.len() {
            self.shapes.clear();
            self.key = Some(pattern_key);
        } else {
            for (&was, &now) in self.cell_body.iter().zip(cell_body) {
                if was != now {
                    for b in [was, now] {
                        if let Some(shape) = self.shapes.get_mut(b as usize) {
                            shape.valid = false;
                        }
                    }
                }
            }
        }
        self.cell_body.clear();
        self.cell_body.extend_from_slice(cell_body);
        self.shapes.resize(body_count, BodyShape::default());
        let stale = |shapes: &[BodyShape], b: usize| chosen[b] && !shapes[b].valid;
        if !(0..body_count).any(|b| stale(&self.shapes, b)) {
            return;
        }
        // The stale bodies' centroids, then how far their points reach from them (summed
        // over the cells in order).
        let cells = fracture.pattern().cells();
        self.moments.clear();
        self.moments.resize(body_count, (0.0, DVec2::ZERO));
        for (b, shape) in self.shapes.iter_mut().enumerate() {
            if chosen[b] && !shape.valid {
                shape.cells = 0;
            }
        }
        for (cell, &b) in cells.iter().zip(cell_body) {
            if stale(&self.shapes, b as usize) {
                let m = &mut self.moments[b as usize];
                m.0 += cell.area;
                m.1 += cell.centroid * cell.area;
                self.shapes[b as usize].cells += 1;
            }
        }
        for b in 0..body_count {
            if stale(&self.shapes, b) {
                let (area, moment) = self.moments[b];
                self.shapes[b].centre = if area > 0.0 {
                    moment / area
                } else {
                    DVec2::ZERO
                };
                self.shapes[b].radius2 = 0.0;
            }
        }
        let points = fracture.pattern().points();
        for (c, &b) in cell_body.iter().enumerate() {
            if stale(&self.shapes, b as usize) {
                let shape = &mut self.shapes[b as usize];
                for &k in fracture.pattern().polygon(c as u32) {
                    shape.radius2 = shape
                        .radius2
                        .max((points[k as usize] - shape.centre).length_squared());
                }
            }
        }
        for (b, shape) in self.shapes.iter_mut().enumerate() {
            if chosen[b] {
                shape.valid = true;
            }
        }
    }
}

/// Where a body is drawn this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Placement {
    /// In place, by the plain view (`maps[0]`).
    InPlace,
    /// Moved, by `maps[m]` (`m ≥ 1`).
    Moved(u32),
    /// Moved with nothing left on the picture: drawn nowhere.
    Hidden,
}

impl Placement {
    /// The map that draws the body, if it is drawn.
    pub(super) fn map(self) -> Option<u32> {
        match self {
            Placement::InPlace => Some(0),
            Placement::Moved(m) => Some(m),
            Placement::Hidden => None,
        }
    }

    /// The map of a moved body drawn on the picture.
    pub(super) fn moved(self) -> Option<u32> {
        match self {
            Placement::Moved(m) => Some(m),
            _ => None,
        }
    }
}

/// The maps to draw with (the plain view first) and each body's placement (hidden when a
/// moved body has nothing within `reach` pixels of a `size` picture).
#[allow(clippy::too_many_arguments)]
#[inline(never)]
pub(super) fn body_maps(
    shapes: &mut BodyShapes,
    fracture: &Fracture,
    pattern_key: u64,
    cell_body: &[u32],
    view: &View,
    transforms: &[BodyTransform],
    size: (u32, u32),
    reach: f64,
) -> (Vec<Affine>, Vec<Placement>) {
    let body_count = fracture.body_count();
    let mut maps = vec![Affine::view(view)];
    let mut placement = vec![Placement::InPlace; body_count];
    if transforms.is_empty() {
        return (maps, placement);
    }
    // Which transform each body has (the last one given).
    let mut chosen: Vec<Option<&BodyTransform>> = vec![None; body_count];
    for t in transforms {
        if (t.body as usize) < body_count {
            chosen[t.body as usize] = Some(t);
        }
    }
    let transformed: Vec<bool> = chosen.iter().map(Option::is_some).collect();
    shapes.update(fracture, pattern_key, cell_body, &transformed);
    let (w, h) = (f64::from(size.0), f64::from(size.1));
    for b in 0..body_count {
        let Some(t) = chosen[b] else {
            continue;
        };
        let offset = DVec2::from(t.offset);
        let shape = &shapes.shapes[b];
        // Turning about the centre keeps the body within its radius of the moved centre.
        let p = view.to_pixel(shape.centre + offset);
        let r = shape.radius2.sqrt() * view.scale + reach + 1.0;
        if p.x + r < 0.0 || p.y + r < 0.0 || p.x - r > w || p.y - r > h || !p.is_finite() {
            placement[b] = Placement::Hidden;
            continue;
        }
        placement[b] = Placement::Moved(maps.len() as u32);
        maps.push(Affine::body(view, shape.centre, offset, t.angle));
    }
    (maps, placement)
}

/// The maps `m0` and `m1` that are there, each once.
pub(super) fn distinct(m0: Option<u32>, m1: Option<u32>) -> impl Iterator<Item = u32> {
    m0.into_iter().chain(m1.filter(|&m| Some(m) != m0))
}
