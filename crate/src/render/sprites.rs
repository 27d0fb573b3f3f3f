//! Moved bodies drawn once into sprites and composited under their transforms.

use glam::DVec2;
use tiny_skia::Pixmap;

use super::segments::LineKind;
use super::specks::SPECK_RADIUS;
use super::{
    ceil_div, composite, distinct, div255_lanes, floor_i64, gather, mix, over, push_loops,
    push_segment, spread, Affine, Area, BodyShapes, Clip, Lines, Placement, Segment, Style, View,
};
use crate::Fracture;

/// The most sprites made in one frame: a shattering detaches thousands of pieces at once,
/// and those beyond it are drawn directly until a later frame makes theirs.
const SPRITES_PER_FRAME: usize = 384;

/// A body whose box on the picture is larger than this (pixels) is drawn directly.
const SPRITE_PIXELS: usize = 192 * 192;

/// A sprite whose content box is at most this many texels wide and high is sampled at the
/// nearest texel, a larger one bilinearly.
pub(super) const NEAREST_TEXELS: i32 = 24;

/// Moved bodies drawn once, unmoved, into small transparent pixmaps (sprites) and
/// composited where they are now, frame after frame: a moving piece then costs the
/// pixels it covers, not its fill and line masks each frame. A body with a crack running
/// in it (a partial edge or a tip) is drawn directly; a sprite is redrawn when its body's
/// cells, cracks or main/fragment role change (a hash of them), and dropped when its body
/// is not drawn from it in a frame (at rest, moved off the picture, gone after a seek),
/// so the sprites held are those of the pieces on the picture. All are dropped when the
/// style, the view or the pattern changes.
#[derive(Debug, Default)]
pub(super) struct Sprites {
    /// The style, the view and the identity of the pattern the sprites were drawn for.
    key: Option<(Style, View, u64)>,
    /// Body id → its sprite.
    pub(super) by_body: Vec<Option<Sprite>>,
    /// Whether each body's sprite was drawn from this frame.
    used: Vec<bool>,
    /// This frame's moved bodies by map, and which of them are drawn from sprites.
    pub(super) body_of_map: Vec<u32>,
    cached: Vec<bool>,
    /// This frame's specks by map: the cell of a moved one-cell body a few pixels wide,
    /// drawn flat (`Specks::draw`) instead of from a sprite.
    pub(super) specks: Vec<Option<u32>>,
    /// Draw every moved body directly (for tests comparing the two ways).
    pub(super) off: bool,
    /// Draw specks from sprites too (for tests of the nearest-texel sampler).
    pub(super) sampled_specks: bool,
    /// Scratch for drawing a sprite: its fill, its lines, the cells of the bodies to draw.
    areas: [Area; 2],
    lines: [Lines; 3],
    segments: [Vec<Segment>; 3],
    boundary: Vec<(u32, u32, u32)>,
    cells: Vec<u32>,
}

/// One body drawn unmoved.
#[derive(Debug)]
pub(super) struct Sprite {
    /// A hash of the body's cells, the cracked edges along and inside them, and its role.
    signature: u64,
    /// World → the sprite's pixels: the view, moved by whole pixels.
    at: Affine,
    /// Its size in pixels.
    size: (u32, u32),
    /// The box of its pixels that are not clear, `x0..x1 × y0..y1` (empty when all are).
    pub(super) content: [i32; 4],
    /// Its premultiplied RGBA pixels, a little-endian `u32` each, row by row: all of them,
    /// or for a sprite sampled at the nearest texel only its content box (the sampler
    /// reads nothing else; the clear margin round it was a third of a small sprite's
    /// bytes, read from memory again every frame). (Each sprite owns its texels: one
    /// buffer for all of them, in drawing order, read a few per cent faster but grew the
    /// page's wasm memory by megabytes over a long session.)
    texels: Vec<u32>,
    /// Where `texels` start in the sprite and how long their rows are.
    origin: (i32, i32),
    stride: usize,
}

impl Sprite {
    /// The sprite of `pixmap`.
    fn new(signature: u64, at: Affine, pixmap: &Pixmap) -> Sprite {
        let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
        let mut texels: Vec<u32> = pixmap
            .data()
            .chunks_exact(4)
            .map(|p| u32::from_le_bytes([p[0], p[1], p[2], p[3]]))
            .collect();
        let mut content = [i32::MAX, i32::MAX, i32::MIN, i32::MIN];
        for (y, row) in texels.chunks_exact(w.max(1)).enumerate().take(h) {
            if let (Some(first), Some(last)) = (
                row.iter().position(|&t| t != 0),
                row.iter().rposition(|&t| t != 0),
            ) {
                let (first, last, y) = (first as i32, last as i32, y as i32);
                content = [
                    content[0].min(first),
                    content[1].min(y),
                    content[2].max(last + 1),
                    content[3].max(y + 1),
                ];
            }
        }
        if content[0] > content[2] {
            content = [0; 4];
        }
        let (mut origin, mut stride) = ((0, 0), w);
        if nearest(content) {
            let [x0, y0, x1, y1] = content.map(|c| c as usize);
            let cropped: Vec<u32> = (y0..y1)
                .flat_map(|y| texels[y * w + x0..y * w + x1].iter().copied())
                .collect();
            (texels, origin, stride) = (cropped, (content[0], content[1]), x1 - x0);
        }
        Sprite {
            signature,
            at,
            size: (w as u32, h as u32),
            content,
            texels,
            origin,
            stride,
        }
    }
}

/// Whether a sprite with this content box is sampled at the nearest texel.
fn nearest([cx0, cy0, cx1, cy1]: [i32; 4]) -> bool {
    (cx1 - cx0).max(cy1 - cy0) <= NEAREST_TEXELS
}

impl Sprites {
    /// Which maps (moved bodies on the picture) are drawn from sprites this frame, making
    /// the sprites missing or out of date (up to `SPRITES_PER_FRAME`).
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub(super) fn prepare(
        &mut self,
        fracture: &Fracture,
        style: &Style,
        view: &View,
        cell_body: &[u32],
        placement: &[Placement],
        map_count: usize,
        cracked: &[bool],
        main: &[bool],
        outline: &[[u32; 3]],
        partial: &[(u32, [f64; 2])],
        shapes: &BodyShapes,
        pattern_key: u64,
    ) -> &[bool] {
        let cell_hash = &shapes.hashes;
        let pattern = fracture.pattern();
        let key = Some((*style, *view, pattern_key));
        if self.key != key {
            self.by_body.clear();
            self.key = key;
        }
        let bodies = placement.len();
        self.by_body.truncate(bodies);
        self.by_body.resize_with(bodies, || None);
        self.used.clear();
        self.used.resize(bodies, false);
        self.body_of_map.clear();
        self.body_of_map.resize(map_count, 0);
        for (b, p) in placement.iter().enumerate() {
            if let Some(m) = p.moved() {
                self.body_of_map[m as usize] = b as u32;
            }
        }
        // Each moved body's signature; those with a crack running in them are drawn directly.
        // (Its cells' part, the wrapping sum of `mix(c)`, is the hash `BodyShapes` keeps.)
        let mut signature: Vec<u64> = (0..map_count)
            .map(|m| match m {
                0 => 0,
                m => cell_hash[self.body_of_map[m] as usize],
            })
            .collect();
        let mut direct = vec![false; map_count];
        direct[0] = true;
        let moved_of_cell = |c: u32| placement[cell_body[c as usize] as usize].moved();
        let edges = pattern.edges();
        for (e, edge) in edges.iter().enumerate() {
            if cracked.get(e) == Some(&true) {
                let [m0, m1] = edge.cells.map(moved_of_cell);
                for m in distinct(m0, m1) {
                    signature[m as usize] =
                        signature[m as usize].wrapping_add(mix(e as u64 | 1 << 40));
                }
            }
        }
        for &(e, _) in partial {
            for c in edges[e as usize].cells {
                if let Some(m) = moved_of_cell(c) {
                    direct[m as usize] = true;
                }
            }
        }
        let mut build = Vec::new();
        self.cached.clear();
        self.cached.resize(map_count, false);
        self.specks.clear();
        self.specks.resize(map_count, None);
        let mut any_speck = false;
        for m in 1..map_count {
            let b = self.body_of_map[m] as usize;
            let signature = &mut signature[m];
            *signature = signature.wrapping_add(u64::from(main[b]));
            if direct[m] || self.off {
                continue;
            }
            let shape = &shapes.shapes[b];
            if shape.cells == 1
                && shape.radius2.sqrt() * view.scale <= SPECK_RADIUS
                && !self.sampled_specks
            {
                // (Its cell is found below; it needs no sprite.)
                (self.cached[m], self.specks[m], any_speck) = (true, Some(0), true);
                continue;
            }
            match &self.by_body[b] {
                Some(sprite) if sprite.signature == *signature => self.cached[m] = true,
                _ if build.len() < SPRITES_PER_FRAME => build.push(m),
                _ => {}
            }
        }
        if any_speck {
            for c in 0..cell_body.len() as u32 {
                if let Some(m) = moved_of_cell(c) {
                    if self.specks[m as usize].is_some() {
                        self.specks[m as usize] = Some(c);
                    }
                }
            }
        }
        if build.is_empty() {
            self.mark_used();
            return &self.cached;
        }
        // The cells of the bodies to draw, grouped by map (a counting sort).
        let mut start = vec![0u32; map_count + 1];
        let mut wanted = vec![false; map_count];
        for &m in &build {
            wanted[m] = true;
        }
        let wanted_of_cell = |c: u32| moved_of_cell(c).filter(|&m| wanted[m as usize]);
        for c in 0..cell_body.len() as u32 {
            if let Some(m) = wanted_of_cell(c) {
                start[m as usize + 1] += 1;
            }
        }
        for m in 0..map_count {
            start[m + 1] += start[m];
        }
        let mut at = start.clone();
        self.cells.clear();
        self.cells.resize(start[map_count] as usize, 0);
        for c in 0..cell_body.len() as u32 {
            if let Some(m) = wanted_of_cell(c) {
                self.cells[at[m as usize] as usize] = c;
                at[m as usize] += 1;
            }
        }
        let cells = std::mem::take(&mut self.cells);
        for &m in &build {
            let b = self.body_of_map[m];
            let mine = &cells[start[m] as usize..start[m + 1] as usize];
            let in_body = |c: u32| cell_body[c as usize] == b;
            let sprite = self.draw_body(
                fracture,
                style,
                view,
                mine,
                in_body,
                cracked,
                !main[b as usize],
                outline,
            );
            self.cached[m] = sprite.is_some();
            self.by_body[b as usize] =
                sprite.map(|(at, pixmap)| Sprite::new(signature[m], at, &pixmap));
        }
        self.cells = cells;
        self.mark_used();
        &self.cached
    }

    fn mark_used(&mut self) {
        for (m, &cached) in self.cached.iter().enumerate() {
            if cached && self.specks[m].is_none() {
                self.used[self.body_of_map[m] as usize] = true;
            }
        }
    }

    /// Draws a body's `cells` unmoved into a transparent pixmap just large enough (with a
    /// margin for its lines), exactly as the renderer draws a moved body: fill, borders
    /// of the edges that have not cracked, cracks, outline. `None` when it is too large.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn draw_body(
        &mut self,
        fracture: &Fracture,
        style: &Style,
        view: &View,
        cells: &[u32],
        in_body: impl Fn(u32) -> bool,
        cracked: &[bool],
        fragment: bool,
        outline: &[[u32; 3]],
    ) -> Option<(Affine, Pixmap)> {
        let pattern = fracture.pattern();
        let (points, edges) = (pattern.points(), pattern.edges());
        let v = Affine::view(view);
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for &c in cells {
            for &k in pattern.polygon(c) {
                let p = v.map(points[k as usize]);
                (lo, hi) = (lo.min(p), hi.max(p));
            }
        }
        let widest = style
            .cell_border_width
            .max(style.crack_width)
            .max(style.outline_width);
        // A line's coverage reaches half its width and half a pixel past it: the margin
        // leaves the outermost ring of pixels clear.
        let pad = (widest.max(0.0) / 2.0 + 1.0).floor() as f64 + 1.0;
        let (lo, hi) = ((lo - pad).floor(), (hi + pad).ceil());
        let size = hi - lo;
        if !(lo.is_finite() && hi.is_finite()) || size.x * size.y > SPRITE_PIXELS as f64 {
            return None;
        }
        let (w, h) = (size.x as u32, size.y as u32);
        let mut pixmap = Pixmap::new(w, h)?;
        let at = Affine {
            tx: v.tx - lo.x,
            ty: v.ty - lo.y,
            ..v
        };
        let clip = Clip::new(w, h);
        let mine =
            |c: u32| outline.partition_point(|s| s[0] < c)..outline.partition_point(|s| s[0] <= c);
        // The fill: the loops of the body's boundary.
        let g = u32::from(fragment);
        self.boundary.clear();
        for &c in cells {
            for &e in pattern.cell_edges(c) {
                let edge = &edges[e as usize];
                let [c0, c1] = edge.cells;
                let [a, b] = edge.nodes;
                if c0 == c && !in_body(c1) {
                    self.boundary.push((g, a, b));
                } else if c1 == c && !in_body(c0) {
                    self.boundary.push((g, b, a));
                }
            }
            for &[_, a, b] in &outline[mine(c)] {
                self.boundary.push((g, a, b));
            }
        }
        let area = &mut self.areas[g as usize];
        area.size(w, h);
        push_loops(&mut self.boundary, &[at], points, &clip, |_, ring| {
            area.add(ring)
        });
        area.paint(
            &mut pixmap,
            [style.main_fill, style.fragment_fill][g as usize],
        );
        // The lines: each edge once (from its first cell when both are the body's).
        for list in &mut self.segments {
            list.clear();
        }
        for &c in cells {
            for &e in pattern.cell_edges(c) {
                let edge = &edges[e as usize];
                let c0 = edge.cells[0];
                if c0 != c && in_body(c0) {
                    continue;
                }
                let kind = if cracked[e as usize] {
                    LineKind::Crack
                } else {
                    LineKind::Border
                };
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                push_segment(&mut self.segments[kind as usize], &clip, &at, a, b);
            }
            for &[_, a, b] in &outline[mine(c)] {
                let [a, b] = [a, b].map(|n| points[n as usize]);
                push_segment(
                    &mut self.segments[LineKind::Outline as usize],
                    &clip,
                    &at,
                    a,
                    b,
                );
            }
        }
        let halves = [
            style.cell_border_width / 2.0,
            style.crack_width / 2.0,
            style.outline_width / 2.0,
        ];
        for ((layer, half), list) in self.lines.iter_mut().zip(halves).zip(&self.segments) {
            layer.reset(w, h, half);
            layer.add(list);
        }
        let [borders, cracks, outline] = &self.lines;
        composite(
            &mut pixmap,
            [
                (style.cell_border_width > 0.0).then_some((borders, style.cell_border)),
                (style.crack_width > 0.0).then_some((cracks, style.crack)),
            ],
            [[0; 4]; 2],
        );
        composite(
            &mut pixmap,
            [
                (style.outline_width > 0.0).then_some((outline, style.outline)),
                None,
            ],
            [[0; 4]; 2],
        );
        Some((at, pixmap))
    }

    /// Composites map `m`'s sprite into `pixmap` under `to_pixel` (world → pixels of the
    /// body where it is now), source-over: bilinear (sixteenth-pixel weights), or for a
    /// small sprite the nearest texel (see `NEAREST_TEXELS`; without a branch on the
    /// texel, so the loads of a row overlap instead of waiting on each other). At a move by whole pixels
    /// every pixel is the sprite's own either way. Only the samples that can reach a texel
    /// of the sprite's content box are taken, as one run per row.
    #[inline(never)]
    pub(super) fn draw(&self, pixmap: &mut Pixmap, m: u32, to_pixel: &Affine) {
        let Some(sprite) = self.by_body[self.body_of_map[m as usize] as usize].as_ref() else {
            return;
        };
        let (Some(back), Some(from_sprite)) = (to_pixel.inverse(), sprite.at.inverse()) else {
            return;
        };
        let [cx0, cy0, cx1, cy1] = sprite.content;
        if cx0 >= cx1 || cy0 >= cy1 {
            return;
        }
        // Picture pixel → sprite pixel, and the box the content lands in.
        let t = sprite.at.after(&back);
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        let (ex0, ey0, ex1, ey1) = (
            cx0 as f64 - 0.5,
            cy0 as f64 - 0.5,
            cx1 as f64 + 0.5,
            cy1 as f64 + 0.5,
        );
        for corner in [[ex0, ey0], [ex1, ey0], [ex0, ey1], [ex1, ey1]] {
            let p = to_pixel.map(from_sprite.map(DVec2::from(corner)));
            (lo, hi) = (lo.min(p), hi.max(p));
        }
        let (w, h) = (pixmap.width() as i32, pixmap.height() as i32);
        if !(lo.is_finite() && hi.is_finite()) {
            return;
        }
        let x0 = (lo.x.floor() as i32 - 1).clamp(0, w);
        let x1 = (hi.x.ceil() as i32 + 1).clamp(0, w);
        let y0 = (lo.y.floor() as i32 - 1).clamp(0, h);
        let y1 = (hi.y.ceil() as i32 + 1).clamp(0, h);
        // Sprite coordinates in 16.16 fixed point (texel centres at whole numbers), stepped
        // along each row, and the range [lo, hi) of each that can reach the content.
        const ONE: f64 = 65536.0;
        let (sw, sh) = (sprite.size.0 as i64, sprite.size.1 as i64);
        let nearest = nearest(sprite.content);
        let (bias, [ulo, vlo, uhi, vhi]) = if nearest {
            // The nearest texel, floor(u + ½), lies in the content box.
            (0x8000, [cx0, cy0, cx1, cy1].map(|c| i64::from(c) << 16))
        } else {
            // All four texels, floor(u) and floor(u) + 1, lie in the sprite and one of them
            // in the content box; a weight rounded up to a whole texel stays inside (less a
            // 32nd at the top: all four texels of such a sample would be clear).
            let top = |c: i32, size: i64| ((i64::from(c) - 1).min(size - 2) << 16) + 0xF800;
            (
                0,
                [
                    (i64::from(cx0) - 1).max(0) << 16,
                    (i64::from(cy0) - 1).max(0) << 16,
                    top(cx1, sw),
                    top(cy1, sh),
                ],
            )
        };
        // Positions from here on are in the stored texels (moved by their origin).
        let [ox, oy] = [sprite.origin.0, sprite.origin.1].map(|o| i64::from(o) << 16);
        let [ulo, vlo, uhi, vhi] = [ulo - ox, vlo - oy, uhi - ox, vhi - oy];
        let texels = &sprite.texels[..];
        let (du, dv) = ((t.xx * ONE).round() as i64, (t.yx * ONE).round() as i64);
        let data = pixmap.data_mut();
        let stride = sprite.stride;
        for y in y0..y1 {
            let first = t.map(DVec2::new(x0 as f64 + 0.5, y as f64 + 0.5)) - 0.5;
            // (Rounded as ⌊x + ½⌋, in integers: no call into libm natively, unlike `round`.)
            let (u0, v0) = (
                floor_i64(first.x * ONE + 0.5) + bias - ox,
                floor_i64(first.y * ONE + 0.5) + bias - oy,
            );
            // The pixels of the row whose sample lands inside: lo ≤ u0 + k·du < hi.
            let (mut k0, mut k1) = (0i64, i64::from(x1 - x0));
            for (start, step, lo, hi) in [(u0, du, ulo, uhi), (v0, dv, vlo, vhi)] {
                let (first, last) = match step.signum() {
                    0 if (lo..hi).contains(&start) => continue,
                    0 => (0, -1),
                    1 => (
                        ceil_div(lo - start, step),
                        (hi - 1 - start).div_euclid(step),
                    ),
                    _ => (
                        ceil_div(start - (hi - 1), -step),
                        (start - lo).div_euclid(-step),
                    ),
                };
                k0 = k0.max(first);
                k1 = k1.min(last + 1);
            }
            if k0 >= k1 {
                continue;
            }
            let row = &mut data[4 * (y * w + x0) as usize..4 * (y * w + x1) as usize];
            let (mut u, mut v) = (u0 + k0 * du - du, v0 + k0 * dv - dv);
            if nearest {
                let (pixels, _) = row[4 * k0 as usize..4 * k1 as usize].as_chunks_mut::<4>();
                for px in pixels {
                    (u, v) = (u + du, v + dv);
                    debug_assert!(u >= ulo && v >= vlo && u < uhi && v < vhi);
                    let texel = texels[(v >> 16) as usize * stride + (u >> 16) as usize];
                    *px = over(texel, u32::from_le_bytes(*px)).to_le_bytes();
                }
                continue;
            }
            for k in k0 as usize..k1 as usize {
                (u, v) = (u + du, v + dv);
                debug_assert!(u >= ulo && v >= vlo && u < uhi && v < vhi);
                let (i, j) = ((u >> 16) as usize, (v >> 16) as usize);
                let src = {
                    // Sixteenth-pixel weights, rounded: a whole-pixel position is exact.
                    let (mut fu, mut fv) =
                        (((u & 0xFFFF) + 0x800) >> 12, ((v & 0xFFFF) + 0x800) >> 12);
                    let (mut i, mut j) = (i, j);
                    if fu == 16 {
                        (i, fu) = (i + 1, 0);
                    }
                    if fv == 16 {
                        (j, fv) = (j + 1, 0);
                    }
                    let q = j * stride + i;
                    let t00 = texels[q];
                    if fu == 0 && fv == 0 {
                        spread(t00)
                    } else {
                        let (t10, t01, t11) =
                            (texels[q + 1], texels[q + stride], texels[q + stride + 1]);
                        if t00 == t10 && t00 == t01 && t00 == t11 {
                            spread(t00)
                        } else {
                            let (fu, fv) = (fu as u64, fv as u64);
                            let sum = spread(t00) * ((16 - fu) * (16 - fv))
                                + spread(t10) * (fu * (16 - fv))
                                + spread(t01) * ((16 - fu) * fv)
                                + spread(t11) * (fu * fv);
                            const LANES: u64 = 0x00FF_00FF_00FF_00FF;
                            ((sum + 0x0080_0080_0080_0080) >> 8) & LANES
                        }
                    }
                };
                let alpha = src >> 48;
                if alpha == 0 {
                    continue;
                }
                let px: &mut [u8; 4] = (&mut row[4 * k..4 * k + 4]).try_into().unwrap();
                let out = if alpha == 255 {
                    src
                } else {
                    src + div255_lanes(spread(u32::from_le_bytes(*px)) * (255 - alpha))
                };
                *px = gather(out).to_le_bytes();
            }
        }
    }

    /// Drops the sprites not drawn from since the last `prepare`.
    pub(super) fn finish(&mut self) {
        for (sprite, used) in self.by_body.iter_mut().zip(&self.used) {
            if !used {
                *sprite = None;
            }
        }
        if self.used.len() < self.by_body.len() {
            self.by_body.truncate(self.used.len());
        }
        self.used.fill(false);
    }
}
