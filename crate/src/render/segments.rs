//! The picture's segments: pieces of the world mapped to pixels and clipped, a moved body's
//! tagged with its map and their kind.

use glam::DVec2;

use super::affine::Affine;
use super::lines::LineKind;
use super::raster::{Clip, Segment};

/// A moved body's segment: the map that draws it, its kind and where it lands.
#[derive(Clone, Copy, Debug)]
pub(super) struct Tagged {
    pub(super) map: u32,
    pub(super) kind: LineKind,
    pub(super) segment: Segment,
}

/// Pushes segment `a → b` of a moved body, drawn by `maps[m]`, tagged.
pub(super) fn push_tagged(
    tagged: &mut Vec<Tagged>,
    m: u32,
    kind: LineKind,
    clip: &Clip,
    maps: &[Affine],
    a: DVec2,
    b: DVec2,
) {
    if let Some(segment) = segment(clip, &maps[m as usize], a, b) {
        tagged.push(Tagged {
            map: m,
            kind,
            segment,
        });
    }
}

/// Pushes segment `a → b` mapped by `m` and clipped, if anything of it is left.
pub(super) fn push_segment(
    segments: &mut Vec<Segment>,
    clip: &Clip,
    m: &Affine,
    a: DVec2,
    b: DVec2,
) {
    segments.extend(segment(clip, m, a, b));
}

/// Segment `a → b` mapped by `m` and clipped, if anything of it is left.
fn segment(clip: &Clip, m: &Affine, a: DVec2, b: DVec2) -> Option<Segment> {
    let (a, b) = clip.segment(m.map(a), m.map(b))?;
    let s = [a.x as f32, a.y as f32, b.x as f32, b.y as f32];
    s.iter().all(|v| v.is_finite()).then_some(s)
}
