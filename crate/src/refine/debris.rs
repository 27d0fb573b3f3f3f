//! Pieces of many sizes: the rule that refines the debris a strike breaks off near where
//! it landed and strikes it again, so debris is fine near the impact and chunks stay whole
//! farther away.

use glam::DVec2;

use crate::error::Error;
use crate::fracture::{nearest_point_on_rings, Fracture};
use crate::geometry::Geometry;

/// The share of a strike's reach within which the fragments it breaks off are refined:
/// a fragment whose nearest point lies within `DEBRIS_RADIUS_PER_REACH × reach` of the
/// strike's point (any distance for an unlimited reach).
pub const DEBRIS_RADIUS_PER_REACH: f64 = 0.5;

impl Fracture {
    /// The rule for pieces of many sizes, for fragment `body` that strike `strike` broke
    /// off (a `fragment_detached` event's `body` and `strike`): if the fragment's nearest
    /// point `q` to the strike's point `p` lies within [`DEBRIS_RADIUS_PER_REACH`] × its
    /// reach of `p` (any distance for an unlimited reach), it is [`refine`](Self::refine)d
    /// and the new object struck at `q` in the strike's direction, with the reach less
    /// `|p − q|`: the blow runs on into the piece, and its own fragments near `q` take the
    /// rule in turn, so pieces get finer towards the impact down to the depth limit.
    ///
    /// `None`, and nothing made, for the main body, a fragment beyond the radius, one whose
    /// boundary pinches (no outline), or an object whose next level would pass `max_depth`
    /// or go below `min_cell_size`: the piece stays whole. Errors for an object made
    /// without [`Options::refine`](crate::Options::refine), or a strike or body it does not
    /// have.
    pub fn refine_debris(&self, body: u32, strike: u32) -> Result<Option<Fracture>, Error> {
        let refine = self.refine_options().ok_or(Error::RefineOff)?;
        let strikes = self.strikes();
        let s = strikes.get(strike as usize).ok_or(Error::NoSuchStrike {
            strike,
            count: strikes.len(),
        })?;
        if body as usize >= self.body_count() {
            return Err(Error::NoSuchBody {
                body,
                count: self.body_count(),
            });
        }
        let finer = self.pattern().cell_size() * refine.factor;
        if self.is_main(body) || self.depth() >= refine.max_depth || finer < refine.min_cell_size {
            return Ok(None);
        }
        let (q, distance) = self.nearest_on_body(body, s.point)?;
        let radius = s
            .reach
            .map_or(f64::INFINITY, |r| DEBRIS_RADIUS_PER_REACH * r);
        if distance > radius {
            return Ok(None);
        }
        let mut child = match self.refine(body) {
            Err(Error::Unrefinable { .. }) => return Ok(None),
            other => other?,
        };
        let reach = s.reach.map(|r| r - distance);
        child.strike(q.into(), s.direction.into(), reach)?;
        Ok(Some(child))
    }

    /// The point of body `body` nearest `p` (`p` itself inside it) and its distance.
    fn nearest_on_body(&self, body: u32, p: DVec2) -> Result<(DVec2, f64), Error> {
        let pattern = self.pattern();
        if pattern
            .cell_at(p)
            .is_some_and(|c| self.cell_body(c) == body)
        {
            return Ok((p, 0.0));
        }
        let points = pattern.points();
        let mut geometry = Geometry::new();
        let polygons: Vec<Vec<DVec2>> = geometry
            .body_cells(self, body)?
            .iter()
            .map(|&c| {
                pattern
                    .polygon(c)
                    .iter()
                    .map(|&k| points[k as usize])
                    .collect()
            })
            .collect();
        let q = nearest_point_on_rings(polygons.iter().map(Vec::as_slice), p).unwrap_or(p);
        Ok((q, (p - q).length()))
    }
}
