//! The mapping from world coordinates to a picture's pixels.

use glam::DVec2;

use crate::Fracture;

/// The mapping from world coordinates (y up) to pixels (y down) of a `width × height`
/// picture: `pixel = origin + scale · (x, −y)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Width of the picture in pixels.
    pub width: u32,
    /// Height of the picture in pixels.
    pub height: u32,
    /// Pixels per world unit.
    pub scale: f64,
    /// Where the world's origin lands, in pixels.
    pub origin: DVec2,
}

impl View {
    /// The view that fits the box `min..max` (world units) into `width × height` pixels,
    /// keeping `margin` pixels free on the tighter side and centring the other. A box
    /// without extent in one direction is fitted by the other (by nothing: scale 1).
    pub fn fit(
        min: impl Into<DVec2>,
        max: impl Into<DVec2>,
        width: u32,
        height: u32,
        margin: f64,
    ) -> View {
        let (min, max) = (min.into(), max.into());
        let size = max - min;
        let room_x = (width as f64 - 2.0 * margin).max(1.0);
        let room_y = (height as f64 - 2.0 * margin).max(1.0);
        let sx = if size.x > 0.0 {
            room_x / size.x
        } else {
            f64::INFINITY
        };
        let sy = if size.y > 0.0 {
            room_y / size.y
        } else {
            f64::INFINITY
        };
        let mut scale = sx.min(sy);
        if !scale.is_finite() || scale <= 0.0 {
            scale = 1.0;
        }
        let origin = DVec2::new(
            (width as f64 - scale * size.x) / 2.0 - scale * min.x,
            (height as f64 + scale * size.y) / 2.0 + scale * min.y,
        );
        View {
            width,
            height,
            scale,
            origin,
        }
    }

    /// The view that fits the fracture object's outline into `width × height` pixels with
    /// a margin of 4% of the smaller side (at least 2 pixels).
    pub fn of(fracture: &Fracture, width: u32, height: u32) -> View {
        let (min, max) = fracture.pattern().outline().bounds();
        let margin = (0.04 * width.min(height) as f64).max(2.0);
        View::fit(min, max, width, height, margin)
    }

    /// The pixel position of world point `p` (pixel `(i, j)` covers `[i, i+1] × [j, j+1]`).
    pub fn to_pixel(&self, p: impl Into<DVec2>) -> DVec2 {
        let p = p.into();
        DVec2::new(
            self.origin.x + self.scale * p.x,
            self.origin.y - self.scale * p.y,
        )
    }

    /// The world point at pixel position `px` (the inverse of [`to_pixel`](Self::to_pixel);
    /// turns a click into a strike point).
    pub fn to_world(&self, px: impl Into<DVec2>) -> DVec2 {
        let px = px.into();
        DVec2::new(
            (px.x - self.origin.x) / self.scale,
            (self.origin.y - px.y) / self.scale,
        )
    }
}
