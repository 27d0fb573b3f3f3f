//! The affine maps from world points to pixels: the view's, and a moved body's (turned
//! about its centre, then moved).

use glam::DVec2;

use super::View;
use crate::sin_cos::sin_cos;

/// An affine map of world points to pixels: `(xx·x + xy·y + tx, yx·x + yy·y + ty)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Affine {
    pub(super) xx: f64,
    pub(super) xy: f64,
    pub(super) yx: f64,
    pub(super) yy: f64,
    pub(super) tx: f64,
    pub(super) ty: f64,
}

impl Affine {
    /// The view's map.
    pub(super) fn view(view: &View) -> Affine {
        Affine {
            xx: view.scale,
            xy: 0.0,
            yx: 0.0,
            yy: -view.scale,
            tx: view.origin.x,
            ty: view.origin.y,
        }
    }

    /// The view after turning by `angle` about `centre` and moving by `offset`.
    pub(super) fn body(view: &View, centre: DVec2, offset: DVec2, angle: f64) -> Affine {
        let (sin, cos) = sin_cos(angle);
        // World: q = R (p − c) + c + o = R p + t.
        let t = DVec2::new(
            centre.x - (cos * centre.x - sin * centre.y) + offset.x,
            centre.y - (sin * centre.x + cos * centre.y) + offset.y,
        );
        let s = view.scale;
        Affine {
            xx: s * cos,
            xy: -(s * sin),
            yx: -(s * sin),
            yy: -(s * cos),
            tx: view.origin.x + s * t.x,
            ty: view.origin.y - s * t.y,
        }
    }

    pub(super) fn map(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            self.xx * p.x + self.xy * p.y + self.tx,
            self.yx * p.x + self.yy * p.y + self.ty,
        )
    }

    /// The inverse map, if this one is invertible.
    pub(super) fn inverse(&self) -> Option<Affine> {
        let det = self.xx * self.yy - self.xy * self.yx;
        if !(det.is_finite() && det != 0.0) {
            return None;
        }
        let (xx, xy, yx, yy) = (self.yy / det, -self.xy / det, -self.yx / det, self.xx / det);
        Some(Affine {
            xx,
            xy,
            yx,
            yy,
            tx: -(xx * self.tx + xy * self.ty),
            ty: -(yx * self.tx + yy * self.ty),
        })
    }

    /// This map after `first`: `p ↦ self(first(p))`.
    pub(super) fn after(&self, first: &Affine) -> Affine {
        Affine {
            xx: self.xx * first.xx + self.xy * first.yx,
            xy: self.xx * first.xy + self.xy * first.yy,
            yx: self.yx * first.xx + self.yy * first.yx,
            yy: self.yx * first.xy + self.yy * first.yy,
            tx: self.xx * first.tx + self.xy * first.ty + self.tx,
            ty: self.yx * first.tx + self.yy * first.ty + self.ty,
        }
    }
}
