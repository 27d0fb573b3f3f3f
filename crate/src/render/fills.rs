//! Fills of groups of cells: the boundary of each group, chained into closed loops; the
//! loops of the bodies in place filled by tiny-skia.

use glam::DVec2;
use tiny_skia::{Color, FillRule, Paint, Path, PathBuilder, Pixmap, Transform};

use super::affine::Affine;
use super::raster::Clip;
use crate::Fracture;

/// The directed boundary segments `(group, from, to)` of the cells' groups (a cell of no
/// group is left out): the edges between cells of different groups, once for each side in a group, and
/// the outline's pieces of cells in a group.
#[inline(never)]
pub(super) fn fill_groups(
    boundary: &mut Vec<(u32, u32, u32)>,
    fracture: &Fracture,
    outline: &[[u32; 3]],
    group: impl Fn(u32) -> Option<u32>,
) {
    boundary.clear();
    for edge in fracture.pattern().edges() {
        let [left, right] = edge.cells.map(&group);
        if left != right {
            let [a, b] = edge.nodes;
            if let Some(left) = left {
                boundary.push((left, a, b));
            }
            if let Some(right) = right {
                boundary.push((right, b, a));
            }
        }
    }
    for &[c, a, b] in outline {
        if let Some(g) = group(c) {
            boundary.push((g, a, b));
        }
    }
}

/// Fills the groups' loops (group `2·map + fragment`): the main body's with the first
/// paint, the fragments' with the second.
#[inline(never)]
pub(super) fn fill_loops(
    pixmap: &mut Pixmap,
    boundary: &mut [(u32, u32, u32)],
    maps: &[Affine],
    points: &[DVec2],
    clip: &Clip,
    [main_paint, fragment_paint]: [&Paint; 2],
) {
    if boundary.is_empty() {
        return;
    }
    let mut paths = [PathBuilder::new(), PathBuilder::new()];
    push_loops(boundary, maps, points, clip, |g, ring| {
        let pb = &mut paths[(g % 2) as usize];
        for (k, p) in ring.iter().enumerate() {
            let (x, y) = (p.x as f32, p.y as f32);
            if k == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
        pb.close();
    });
    let [main_fill, fragment_fill] = paths;
    fill(pixmap, main_fill, main_paint);
    fill(pixmap, fragment_fill, fragment_paint);
}

/// Chains directed boundary segments `(group, from, to)` into closed loops and hands each,
/// mapped by `maps[group / 2]` and clipped, to `emit(group, ring)`. The segments of one
/// group bound a union of cells, so at every point as many leave as arrive and every walk
/// closes.
#[inline(never)]
pub(super) fn push_loops(
    segments: &mut [(u32, u32, u32)],
    maps: &[Affine],
    points: &[DVec2],
    clip: &Clip,
    mut emit: impl FnMut(u32, &[DVec2]),
) {
    segments.sort_unstable();
    let n = segments.len();
    let mut used = vec![false; n];
    let mut ring: Vec<DVec2> = Vec::new();
    for i in 0..n {
        if used[i] {
            continue;
        }
        let (g, from, _) = segments[i];
        let m = &maps[(g / 2) as usize];
        ring.clear();
        ring.push(m.map(points[from as usize]));
        let mut cur = i;
        loop {
            used[cur] = true;
            let to = segments[cur].2;
            ring.push(m.map(points[to as usize]));
            let first = segments.partition_point(|s| (s.0, s.1) < (g, to));
            let next = (first..n)
                .take_while(|&j| segments[j].0 == g && segments[j].1 == to)
                .find(|&j| !used[j]);
            match next {
                Some(j) => cur = j,
                None => break,
            }
        }
        if !ring.iter().all(|&p| clip.contains(p)) {
            clip.polygon(&mut ring);
        }
        if !ring.is_empty() {
            emit(g, &ring);
        }
    }
}

pub(super) fn color([r, g, b, a]: [u8; 4]) -> Color {
    Color::from_rgba8(r, g, b, a)
}

/// An anti-aliased paint of one colour.
pub(super) fn flat_paint(rgba: [u8; 4]) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color(color(rgba));
    paint.anti_alias = true;
    paint
}

fn fill(pixmap: &mut Pixmap, pb: PathBuilder, paint: &Paint) {
    if let Some(path) = finish(pb) {
        pixmap.fill_path(&path, paint, FillRule::Winding, Transform::identity(), None);
    }
}

fn finish(pb: PathBuilder) -> Option<Path> {
    if pb.is_empty() {
        None
    } else {
        pb.finish()
    }
}
