//! The picture's segments: pieces of the world mapped to pixels and clipped, a moved body's
//! tagged with its map and their kind.

use glam::DVec2;

use super::{Affine, Clip, Segment};

/// Kinds of a moved body's lines.
pub(super) const BORDER: u8 = 0;
pub(super) const CRACK: u8 = 1;
pub(super) const OUTLINE: u8 = 2;

/// Pushes segment `a → b` of a moved body, drawn by `maps[m]`, as `(m, kind, segment)`.
pub(super) fn push_tagged(
    tagged: &mut Vec<(u32, u8, Segment)>,
    m: u32,
    kind: u8,
    clip: &Clip,
    maps: &[Affine],
    a: DVec2,
    b: DVec2,
) {
    if let Some(s) = segment(clip, &maps[m as usize], a, b) {
        tagged.push((m, kind, s));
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
