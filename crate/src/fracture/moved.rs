//! Strikes on a body that the app has moved: a contact in world coordinates mapped back
//! through the body's transform into the object's, then an ordinary strike on that body.

use glam::DVec2;

use crate::error::{finite, Error};
use crate::sin_cos::sin_cos;

use super::strike::{check_strike, strike_point};
use super::Fracture;

impl Fracture {
    /// Strikes body `body` where the app shows it moved — by the transform the renderer
    /// takes ([`render::BodyTransform`](crate::render::BodyTransform): turned by `angle`
    /// radians counter-clockwise about the body's centroid, then moved by `offset`) — at
    /// `point` with force `direction`, both in world coordinates, as a physics engine
    /// reports a contact on the moved piece. They are mapped back into the object's
    /// coordinates and the strike lands there, on that body only: inside it, on its rim,
    /// or at most [`SURFACE_TOLERANCE`](crate::SURFACE_TOLERANCE) cell sizes off it.
    /// A body left in place is struck with a zero offset and angle.
    ///
    /// Errors (and nothing changes) for a body that does not exist now, a non-finite
    /// offset or angle, anything [`strike`](Self::strike) refuses, or a point that maps
    /// farther off the body.
    pub fn strike_moved(
        &mut self,
        body: u32,
        offset: [f64; 2],
        angle: f64,
        point: [f64; 2],
        direction: [f64; 2],
        reach: Option<f64>,
    ) -> Result<u32, Error> {
        let count = self.body_count();
        if body as usize >= count {
            return Err(Error::NoSuchBody { body, count });
        }
        let offset = DVec2::new(
            finite(offset[0], || "transform dx".into())?,
            finite(offset[1], || "transform dy".into())?,
        );
        let angle = finite(angle, || "transform angle".into())?;
        let world = strike_point(point)?;
        check_strike(direction, reach)?;
        let cells = self.cells_of(body);
        let (_, centre) = self.area_centroid(&cells);
        // The renderer draws q = R(p − c) + c + o; so p = Rᵀ(q − o − c) + c, written as
        // (q − o) + (Rᵀv − v) with v = q − o − c, which is exactly q − o when unturned:
        // a body left in place is struck exactly where an ordinary strike lands.
        let (sin, cos) = sin_cos(angle);
        let back = |v: DVec2| DVec2::new(cos * v.x + sin * v.y, cos * v.y - sin * v.x);
        let unmoved = world - offset;
        let v = unmoved - centre;
        let p = unmoved + (back(v) - v);
        let given = back(DVec2::from(direction));
        let unit = check_strike(given.into(), reach)?;
        let landing = self.landing_on_cells(&cells, p).ok_or(Error::NotOnBody {
            body,
            x: world.x,
            y: world.y,
        })?;
        Ok(self.land(landing, given, unit, reach))
    }
}
