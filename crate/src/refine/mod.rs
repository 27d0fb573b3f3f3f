//! Refinement (SPEC §4b) as an object of its own: a body of a fracture object becomes a
//! new [`Fracture`] whose outline is the body's boundary and whose cells are finer.
//!
//! The parent is not changed, so its pattern stays immutable and every id, time and event
//! of it stays what it was; a game that gives each piece a rigid body swaps the piece for
//! the new object. The new object is a pure function of the parent's pattern, the body's
//! cells now and the lineage (the depth-0 object's seed and the cell-id path), so the same
//! history refines to the same bytes natively and in wasm.

/// The rule that refines debris near a strike and strikes it again.
mod debris;

use glam::DVec2;

use crate::error::{finite, Error};
use crate::fracture::{nearest_point_on_rings, Fracture, Options};
use crate::geometry::{Geometry, Polygons};
use crate::outline::Outline;
use crate::pattern::Pattern;

pub use debris::DEBRIS_RADIUS_PER_REACH;

impl Fracture {
    /// Body `body` as it is now, as a fracture object of its own: its outline is the
    /// body's boundary rings, its cell size this object's times the refine factor, its
    /// depth this object's plus one. Material, model, step size and refine options are
    /// this object's; it has no anchors, no strikes, and its time is 0. Its sites are
    /// drawn by this object's sampler, seeded from the depth-0 object's seed and the
    /// cell-id path (this object's path and the body's smallest cell id), so the same
    /// history gives the same object.
    ///
    /// Errors (and nothing is made) when the object was made without
    /// [`Options::refine`], is at its `max_depth` already
    /// ([`Error::RefineTooDeep`]), would get cells below `min_cell_size`
    /// ([`Error::RefineBelowFloor`]), has no body `body` now, or when the body's boundary
    /// pinches at a point, which no outline takes ([`Error::Unrefinable`]).
    pub fn refine(&self, body: u32) -> Result<Fracture, Error> {
        let (outline, first_cell, cell_size) = self.refinable(body)?;
        let lineage = self.lineage().child(first_cell);
        let sampler = self.pattern().sampler();
        let pattern = Pattern::with_sampler(outline, cell_size, lineage.seed(), sampler)?;
        let options = Options {
            material: self.material(),
            model: self.model(),
            step_size: self.step_size(),
            refine: self.refine_options(),
            ..Options::default()
        };
        Ok(Fracture::from_pattern(pattern, &options)?.with_lineage(lineage))
    }

    /// [`refine`](Self::refine) body `body`, then strikes the new object where a blow at
    /// `point` lands on it: the point itself if it lies inside the body, else the nearest
    /// point of the body's boundary (a blow that hit the piece from outside meets its
    /// surface there), with `direction` and `reach` as [`strike`](Self::strike) takes
    /// them. Errors for what either refuses.
    pub fn refine_struck(
        &self,
        body: u32,
        point: [f64; 2],
        direction: [f64; 2],
        reach: Option<f64>,
    ) -> Result<Fracture, Error> {
        let p = DVec2::new(
            finite(point[0], || "strike x".into())?,
            finite(point[1], || "strike y".into())?,
        );
        let mut child = self.refine(body)?;
        let landing = child.nearest_point(p);
        child.strike(landing.into(), direction, reach)?;
        Ok(child)
    }

    /// The nearest point of the object to `p`: `p` itself inside it, else the nearest
    /// point of its rings.
    fn nearest_point(&self, p: DVec2) -> DVec2 {
        let outline = self.pattern().outline();
        if outline.contains(p) {
            return p;
        }
        nearest_point_on_rings(outline.rings(), p).unwrap_or(p)
    }

    /// Checks that body `body` may be refined now, and returns its boundary as an outline,
    /// its smallest cell id and the refined cell size.
    fn refinable(&self, body: u32) -> Result<(Outline, u32, f64), Error> {
        let refine = self.refine_options().ok_or(Error::RefineOff)?;
        if self.depth() >= refine.max_depth {
            return Err(Error::RefineTooDeep {
                depth: self.depth(),
                max_depth: refine.max_depth,
            });
        }
        let cell_size = self.pattern().cell_size() * refine.factor;
        if cell_size < refine.min_cell_size {
            return Err(Error::RefineBelowFloor {
                cell_size,
                min_cell_size: refine.min_cell_size,
            });
        }
        let mut geometry = Geometry::new();
        let first_cell = *geometry
            .body_cells(self, body)?
            .first()
            .ok_or(Error::EmptyBody)?;
        let mut rings = Polygons::new();
        geometry.body_outline(self, body, &mut rings)?;
        let rings: Vec<&[[f64; 2]]> = rings.iter().collect();
        let outline = Outline::from_rings(&rings).map_err(|error| Error::Unrefinable {
            body,
            error: Box::new(error),
        })?;
        Ok((outline, first_cell, cell_size))
    }
}
