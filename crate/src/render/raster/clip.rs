//! Clipping segments and polygons to the picture's area.

use glam::DVec2;

/// The picture's area widened by a margin (pixels): geometry reaching beyond it is clipped
/// to it before rasterising, so a view zoomed far in neither loses precision in `f32` nor
/// hands tiny-skia coordinates beyond its anti-aliasing range. What lies inside it —
/// everything, in an ordinary view — is drawn exactly as given.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Clip {
    pub(crate) min: DVec2,
    pub(crate) max: DVec2,
}

impl Clip {
    /// Far wider than any line or tip is drawn.
    const MARGIN: f64 = 64.0;

    pub(crate) fn new(width: u32, height: u32) -> Clip {
        Clip {
            min: DVec2::splat(-Clip::MARGIN),
            max: DVec2::new(width as f64, height as f64) + Clip::MARGIN,
        }
    }

    pub(crate) fn contains(&self, p: DVec2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }

    /// The part of segment `a → b` inside (Liang–Barsky), if any.
    pub(crate) fn segment(&self, a: DVec2, b: DVec2) -> Option<(DVec2, DVec2)> {
        if self.contains(a) && self.contains(b) {
            return Some((a, b));
        }
        let d = b - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-d.x, a.x - self.min.x),
            (d.x, self.max.x - a.x),
            (-d.y, a.y - self.min.y),
            (d.y, self.max.y - a.y),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        (t0 <= t1).then(|| (a + d * t0, a + d * t1))
    }

    /// Clips a closed polygon to the area (Sutherland–Hodgman, one side at a time).
    pub(crate) fn polygon(&self, polygon: &mut Vec<DVec2>) {
        let mut out = Vec::with_capacity(polygon.len() + 4);
        for side in 0..4 {
            let inside = |p: DVec2| match side {
                0 => p.x >= self.min.x,
                1 => p.x <= self.max.x,
                2 => p.y >= self.min.y,
                _ => p.y <= self.max.y,
            };
            let cross = |a: DVec2, b: DVec2| {
                let t = match side {
                    0 => (self.min.x - a.x) / (b.x - a.x),
                    1 => (self.max.x - a.x) / (b.x - a.x),
                    2 => (self.min.y - a.y) / (b.y - a.y),
                    _ => (self.max.y - a.y) / (b.y - a.y),
                };
                a + (b - a) * t
            };
            out.clear();
            for (i, &b) in polygon.iter().enumerate() {
                let a = polygon[(i + polygon.len() - 1) % polygon.len()];
                match (inside(a), inside(b)) {
                    (true, true) => out.push(b),
                    (true, false) => out.push(cross(a, b)),
                    (false, true) => {
                        out.push(cross(a, b));
                        out.push(b);
                    }
                    (false, false) => {}
                }
            }
            std::mem::swap(polygon, &mut out);
        }
    }
}
