//! How a fracture object is made: the propagation model, the material and the options,
//! and their checks.

use glam::DVec2;

use crate::error::{finite, Error};
use crate::sampling::Sampler;

/// Which of the paper's two propagation models drives the cracks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Model {
    /// Model A, node separation: a node separates once its distance is below the time; an
    /// edge cracks once both of its nodes have separated.
    Nodes,
    /// Model B, break points: crack tips run along edges, branch at nodes and meet.
    BreakPoints,
}

/// Directional material parameters (paper eq. 2): the weight factor along the force
/// (`alpha`), across it (`beta`) and against it (`gamma`). All must be positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Factor for edges along the force.
    pub alpha: f64,
    /// Factor for edges across the force.
    pub beta: f64,
    /// Factor for edges against the force.
    pub gamma: f64,
}

impl Default for Material {
    fn default() -> Material {
        Material {
            alpha: 1.0,
            beta: 1.0,
            gamma: 1.0,
        }
    }
}

impl Material {
    /// Checks that every parameter is a positive finite number.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, value) in [
            ("alpha", self.alpha),
            ("beta", self.beta),
            ("gamma", self.gamma),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(Error::BadMaterial { name, value });
            }
        }
        Ok(())
    }

    /// The weight factor `C` (paper eq. 2) of an edge whose direction `e` (normalised)
    /// makes `s = e·f` with the normalised force `f`.
    pub fn factor(&self, s: f64) -> f64 {
        if s >= 0.0 {
            (self.alpha - self.beta) * s + self.beta
        } else {
            (self.beta - self.gamma) * s + self.beta
        }
    }
}

/// How a fracture object is made: everything but the outline.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Poisson-disk minimum distance between sites.
    pub cell_size: f64,
    /// Seed of the site sampler.
    pub seed: u64,
    /// Which Poisson-disk sampler draws the sites ([`Sampler::Darts`] by default;
    /// [`Sampler::Bridson`] makes the paper's patterns).
    pub sampler: Sampler,
    /// Directional material parameters.
    pub material: Material,
    /// Propagation model.
    pub model: Model,
    /// Δd, the step size: how far (in weighted distance) one
    /// [`Fracture::step`](crate::Fracture::step) advances.
    pub step_size: f64,
    /// The cells these anchors touch are anchored: the main body is the one holding them
    /// (a wall's foot: one [`Anchor::Polyline`] along it).
    pub anchors: Vec<Anchor>,
    /// Whether and how far a body of the object may be refined into an object of its own
    /// with finer cells ([`Fracture::refine`](crate::Fracture::refine)); `None` (the
    /// default) keeps every piece final.
    pub refine: Option<Refine>,
}

/// The deepest refinement [`Refine::max_depth`] may ask for: a piece of a piece, eight
/// times over, is far finer than any game shows (at factor 0.4, 1/1500 of the cell size).
pub const MAX_REFINE_DEPTH: u32 = 8;

/// How a body is refined into a fracture object of its own (SPEC §4b): finer cells, down
/// to a floor, a limited number of times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refine {
    /// The refined object's cell size is its parent's times this, in (0, 1).
    pub factor: f64,
    /// No refined object gets a cell size below this (world units, finite and positive):
    /// a refinement that would is refused.
    pub min_cell_size: f64,
    /// How many times over an object may be refined: the object built from an outline is
    /// at depth 0, each refinement one deeper, and none goes past `max_depth` (at most
    /// [`MAX_REFINE_DEPTH`]).
    pub max_depth: u32,
}

impl Refine {
    /// Checks the factor (in (0, 1)), the floor (finite, positive) and the depth (at most
    /// [`MAX_REFINE_DEPTH`]).
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.factor > 0.0 && self.factor < 1.0) {
            return Err(Error::BadRefineFactor { value: self.factor });
        }
        if !(self.min_cell_size.is_finite() && self.min_cell_size > 0.0) {
            return Err(Error::BadRefineFloor {
                value: self.min_cell_size,
            });
        }
        if self.max_depth > MAX_REFINE_DEPTH {
            return Err(Error::RefineDepthLimit {
                value: self.max_depth,
                limit: MAX_REFINE_DEPTH,
            });
        }
        Ok(())
    }
}

/// What holds the main body in place: every cell it touches is anchored.
#[derive(Clone, Debug, PartialEq)]
pub enum Anchor {
    /// The cell a strike at this point would hit: the cell containing it, or for a point on
    /// the outline or at most [`SURFACE_TOLERANCE`](crate::SURFACE_TOLERANCE) cell sizes
    /// outside it, the cell at the nearest surface point.
    Point([f64; 2]),
    /// Every cell that one of its segments touches (crosses, or meets at a point, the
    /// outline included): two points for a segment, more for a polyline. Parts of it
    /// outside the object anchor nothing, but it must touch some cell.
    Polyline(Vec<[f64; 2]>),
}

impl From<[f64; 2]> for Anchor {
    fn from(point: [f64; 2]) -> Anchor {
        Anchor::Point(point)
    }
}

impl Default for Options {
    fn default() -> Options {
        Options {
            cell_size: 20.0,
            seed: 0,
            sampler: Sampler::default(),
            material: Material::default(),
            model: Model::BreakPoints,
            step_size: 4.0,
            anchors: Vec::new(),
            refine: None,
        }
    }
}

impl Options {
    /// Checks everything that needs no pattern: the material, the step size, the
    /// refinement and that each anchor is made of finite points, a polyline of two at
    /// least (whether it touches the object needs the pattern).
    pub(super) fn validate(&self) -> Result<(), Error> {
        self.material.validate()?;
        check_step_size(self.step_size)?;
        if let Some(refine) = &self.refine {
            refine.validate()?;
        }
        for (i, a) in self.anchors.iter().enumerate() {
            a.points(i)?;
        }
        Ok(())
    }
}

impl Anchor {
    /// Anchor `i`'s points, if they are finite and enough.
    pub(super) fn points(&self, i: usize) -> Result<Vec<DVec2>, Error> {
        match self {
            Anchor::Point(p) => Ok(vec![DVec2::new(
                finite(p[0], || format!("anchor {i} x"))?,
                finite(p[1], || format!("anchor {i} y"))?,
            )]),
            Anchor::Polyline(points) if points.len() < 2 => Err(Error::ShortAnchor {
                index: i,
                count: points.len(),
            }),
            Anchor::Polyline(points) => points
                .iter()
                .enumerate()
                .map(|(j, p)| {
                    Ok(DVec2::new(
                        finite(p[0], || format!("anchor {i} point {j} x"))?,
                        finite(p[1], || format!("anchor {i} point {j} y"))?,
                    ))
                })
                .collect(),
        }
    }
}

/// Checks that Δd, the step size, is a positive finite number.
pub(super) fn check_step_size(step: f64) -> Result<(), Error> {
    if step.is_finite() && step > 0.0 {
        Ok(())
    } else {
        Err(Error::BadStepSize { value: step })
    }
}
