//! Drawing a fracture's state with `tiny-skia` (SPEC §6): the main body green and the
//! fragments yellow (the paper's colours), thin cell borders, the outline, dark cracks —
//! whole cracked edges and partial ones from a node to its tip — and the tips as dots.
//!
//! One renderer serves the CLI (PNG files), the tests (golden images), the README's
//! figures and the browser (an RGBA buffer in wasm memory shown as `ImageData`).
//!
//! ```
//! use kiretsu::render::{render, Style, View};
//! use kiretsu::{Fracture, Options};
//!
//! let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
//! let mut f = Fracture::new(&slab, &Options::default())?;
//! f.strike([200.0, 195.0], [0.0, -1.0], None)?;
//! f.propagate(40.0)?;
//! let view = View::of(&f, 320, 180);
//! let pixmap = render(&f, &Style::default(), &view, &[]).expect("a 320×180 pixmap");
//! assert_eq!(pixmap.data().len(), 320 * 180 * 4); // RGBA, row by row, top row first
//! # Ok::<(), kiretsu::Error>(())
//! ```
//!
//! **Layers**, bottom to top: background; the fills; the cell borders; the cracks; the
//! outline; the tips. Moved bodies ([`BodyTransform`]) are drawn over the rest: where they
//! were is a hole (background, with the broken edges round it as cracks), and each moved
//! body is drawn whole — fill, borders, cracks, outline — over those before it, in the
//! order of body ids; a moved body entirely off the picture costs nothing more.
//!
//! **Cost.** A frame costs the pixels covered plus the cells and edges walked, not a draw
//! call per cell. The fills are two tiny-skia paths — the green region and the yellow one,
//! each as the closed loops of its boundary rather than cell by cell — so its scan
//! converter sees the bodies' outlines, not every cell's. Everything else — borders,
//! cracks, the outline, the tips (dots are segments of no length) — is a layer of
//! anti-aliased lines that this module rasterises straight into an 8-bit coverage mask
//! (see `Lines`; tiny-skia's own strokes pay its pipeline per tiny span, tens of
//! milliseconds for a pattern's edges), and the layers are painted two at a time in one
//! integer pass over the pixels they touch. Moved bodies are filled by an exact-area
//! scanline accumulator of this module (`Area`) and painted within their own boxes, so
//! thousands of small pieces in flight cost their pixels, not a tiny-skia span each.
//! A moved body with no crack running in it is drawn that way once, unmoved, into a small
//! premultiplied sprite, and each frame only composited under its transform (source-over,
//! bilinear, or the nearest texel for a sprite at most 24 texels across — the pieces of a
//! shattering, a few pixels wide; at a move by whole pixels either matches the direct
//! drawing within 2 levels a channel), row by row over just the samples that reach its
//! content: see `Sprites`. A one-cell piece a few pixels wide (a speck: up to 6 pixels
//! from its centre to its farthest corner, the thousands of pieces of a shattering) has
//! no sprite: it is drawn flat each frame, fill within its cracks' width of its sides and
//! crack colour there, without anti-aliasing (`Sprites::speck`) — its sprite's texels
//! cost more to fetch and blend than its few rows cost to work out.
//!
//! **Frames.** A [`Renderer`] keeps its masks between frames: the borders' (every edge in
//! place, whatever moves) and the outline's coverage is reused while they are drawn the
//! same, the cracks' (every cracked edge in place, less those between two moved cells:
//! inside a hole) grows by the edges cracked since the last frame while time only moves
//! forward and no body starts moving, and only the partial cracks, the holes' rims and the
//! moved bodies are drawn anew. Once bodies move, the picture under the cracks —
//! background, fills (the moved bodies' cells too, under their holes) and borders — is
//! kept as well, while the fills stay the same. Coverage is combined by
//! maximum, which does not depend on order, so a kept mask holds exactly the bytes a fresh
//! one would: frames are identical with or without the cache ([`render`] and
//! [`render_into`] use a fresh renderer). A renderer holds up to ten masks of the
//! picture's size (a byte a pixel each) and, once bodies move, a copy of the picture's base
//! (four bytes a pixel), two `f32` sums a pixel and
//! the sprites of the moved bodies on the picture (about four bytes a pixel they cover;
//! a sprite is remade when its body changes and dropped when the body is not drawn from
//! it, so a long session holds only what is on the picture).
//!
//! **Determinism.** tiny-skia rasterises deterministically (no threads, the same result
//! on every SIMD level), the world→pixel mapping is plain `f64` multiply and add, the line
//! coverage plain `f32` arithmetic, and the rotation of a moved fragment uses a portable
//! sine/cosine of our own, so the same state gives the same pixels natively and in wasm.
//!
//! **Pixels.** [`Pixmap::data`] is RGBA, 8 bits a channel, rows top to bottom, with
//! premultiplied alpha. With an opaque background (the default) every pixel is opaque, so
//! the bytes are also the straight RGBA that a canvas `ImageData` expects.

mod affine;
mod bodies;
mod fills;
mod outline;
mod raster;
mod segments;
mod sin_cos;
mod specks;
mod sprites;
mod style;
mod view;

use glam::DVec2;
pub use tiny_skia;
pub use tiny_skia::Pixmap;

use crate::fracture::Fracture;
use affine::Affine;
pub use bodies::BodyTransform;
use bodies::{body_maps, distinct, mix, BodyShapes, Placement};
use fills::{color, fill_groups, fill_loops, push_loops};
use outline::outline_segments;
use raster::{
    ceil, ceil_div, composite, div255_lanes, floor, floor_i64, gather, over, paint_run,
    premultiplied, spread, Area, Clip, Lines, Segment,
};
use segments::{push_segment, push_tagged, LineKind, Tagged};
use specks::Specks;
use sprites::Sprites;
pub use style::Style;
pub use view::View;

/// Renders the fracture's state at its current time into a new `view.width ×
/// view.height` pixmap; `transforms` move bodies (a body without one stays in place; of
/// several for one body the last counts; unknown bodies are ignored). `None` when the
/// size is zero or too large for a pixmap.
pub fn render(
    fracture: &Fracture,
    style: &Style,
    view: &View,
    transforms: &[BodyTransform],
) -> Option<Pixmap> {
    let mut pixmap = Pixmap::new(view.width, view.height)?;
    Renderer::new().render_into(&mut pixmap, fracture, style, view, transforms);
    Some(pixmap)
}

/// Renders like [`render`] into an existing pixmap, reusing its memory. The whole pixmap
/// is redrawn; the view is used as given, whatever the pixmap's size. For a sequence of
/// frames, [`Renderer::render_into`] also reuses what did not change.
pub fn render_into(
    pixmap: &mut Pixmap,
    fracture: &Fracture,
    style: &Style,
    view: &View,
    transforms: &[BodyTransform],
) {
    Renderer::new().render_into(pixmap, fracture, style, view, transforms);
}

/// A renderer for a sequence of frames: it keeps its coverage masks and what they hold,
/// so a frame redraws only what changed (see the module's notes). Its pictures are
/// identical to [`render`]'s. The browser keeps one next to a pixmap in wasm memory and
/// hands [`Pixmap::data`] to a canvas each frame.
#[derive(Debug, Default)]
pub struct Renderer {
    /// Every edge's border in place (kept while the view and the style hold).
    borders: Lines,
    /// The picture's size, the view, the border width and the pattern's identity that
    /// `borders` holds every edge for (so its segments are not gathered again each frame).
    borders_of: Option<LayerKey>,
    /// Whole cracks in place, in the order they cracked (kept and grown while time moves
    /// forward), moved bodies' too: the holes they leave are painted over.
    cracks: Lines,
    /// At rest: the picture's size, the view, the crack width and the pattern's identity
    /// `cracks` was drawn for, and the cracked edges it holds, in order.
    cracks_of: (Option<LayerKey>, Vec<u32>),
    /// `cracks` plus this frame's partial cracks in place.
    cracks_now: Lines,
    /// The outline's pieces of the cells in place (kept while unchanged).
    outline: Lines,
    /// The rims of the holes: cracks between a cell in place and a moved one.
    rims: Lines,
    /// A band along the holes' pieces of the outline, painted background.
    wipe: Lines,
    /// Moved bodies' borders (of uncracked edges), cracks and outline, where they are now.
    moving_borders: Lines,
    moving_cracks: Lines,
    moving_outline: Lines,
    /// The tips' dots (kept while the tips stand still).
    tips: Lines,
    /// The moved bodies' fills: the main body's, the fragments'.
    areas: [Area; 2],
    /// Scratch for the moved bodies: their lines as `(map, kind, segment)`, their fills'
    /// loops as `(group, start, end)` in `ring_points`.
    tagged: Vec<Tagged>,
    rings: Vec<(u32, usize, usize)>,
    ring_points: Vec<DVec2>,
    /// Scratch: lists of segments, the boundary of a fill, which edges have cracked.
    segments: [Vec<Segment>; 2],
    boundary: Vec<(u32, u32, u32)>,
    cracked: Vec<bool>,
    /// Scratch: the edges cracked by now, in the order they cracked.
    cracked_edges: Vec<u32>,
    /// Moved bodies drawn once, unmoved, and composited where they are now.
    sprites: Sprites,
    /// Moved bodies a few pixels wide, drawn flat.
    specks: Specks,
    /// Once bodies move: the picture of the background, the fills and the borders.
    base: Base,
    /// The pieces of the outline (`outline_segments`) of the pattern with this identity.
    outline_of: (Option<u64>, Vec<[u32; 3]>),
    /// The transformed bodies' centres and reaches.
    shapes: BodyShapes,
}

/// What a kept layer of lines was drawn for: the picture's size, the view, the lines'
/// width and the pattern's identity.
type LayerKey = (u32, u32, View, f32, u64);

/// The bottom of a picture with moved bodies (background, fills in place with the moved
/// bodies' cells green, every cell border), kept while the fills and what they are drawn
/// for stay the same.
#[derive(Debug, Default)]
struct Base {
    /// The picture's size, the style, the view and the pattern's identity.
    key: Option<(u32, u32, Style, View, u64)>,
    /// Each cell's fill group.
    groups: Vec<Option<u32>>,
    pixels: Vec<u8>,
}

impl Renderer {
    /// A renderer with nothing kept yet.
    pub fn new() -> Renderer {
        Renderer::default()
    }

    /// Renders the fracture's state at its current time into `pixmap` (the whole pixmap
    /// is redrawn; the view is used as given). See [`render`] for `transforms`.
    ///
    /// Bodies in place are drawn first, then the holes moved bodies leave (background,
    /// with the broken edges round them as cracks), then the moved bodies over everything,
    /// then the tips.
    pub fn render_into(
        &mut self,
        pixmap: &mut Pixmap,
        fracture: &Fracture,
        style: &Style,
        view: &View,
        transforms: &[BodyTransform],
    ) {
        let (width, height) = (pixmap.width(), pixmap.height());
        let pattern = fracture.pattern();
        let points = pattern.points();
        let edges = pattern.edges();
        let cell_body = fracture.cell_bodies();
        let main: Vec<bool> = (0..fracture.body_count() as u32)
            .map(|b| fracture.is_main(b))
            .collect();
        let reach = style
            .cell_border_width
            .max(style.crack_width)
            .max(style.outline_width)
            .max(2.0 * style.tip_radius) as f64;
        let pattern_key = fracture.pattern().id();
        let (maps, placement) = body_maps(
            &mut self.shapes,
            fracture,
            pattern_key,
            &cell_body,
            view,
            transforms,
            (width, height),
            reach,
        );
        let place_of_cell = |c: u32| placement[cell_body[c as usize] as usize];
        let fragment = |c: u32| u32::from(!main[cell_body[c as usize] as usize]);
        let moving = placement.iter().any(|&p| p != Placement::InPlace);
        if self.outline_of.0 != Some(pattern_key) {
            self.outline_of = (Some(pattern_key), outline_segments(fracture));
        }
        let outline = std::mem::take(&mut self.outline_of.1);
        let clip = Clip::new(width, height);
        let [mut fixed, mut rims] = std::mem::take(&mut self.segments);
        let mut boundary = std::mem::take(&mut self.boundary);

        // Fills of the cells in place: each colour's region as the closed loops of its
        // boundary, all green loops in one path and all yellow ones in another. Once
        // bodies move, their cells are filled green too (the holes are painted over them
        // below), and this base — background, fills, borders — is kept between frames
        // while the fills are the same.
        let in_place = |c: u32| match place_of_cell(c) {
            Placement::InPlace => Some(fragment(c)),
            _ if moving => Some(0),
            _ => None,
        };
        let base_key = (width, height, *style, *view, pattern_key);
        let kept = moving && {
            let same = self.base.key == Some(base_key)
                && self.base.groups.len() == cell_body.len()
                && (0..cell_body.len() as u32).all(|c| self.base.groups[c as usize] == in_place(c));
            if !same {
                self.base.key = None;
            }
            same
        };
        if kept {
            pixmap.data_mut().copy_from_slice(&self.base.pixels);
        } else {
            pixmap.fill(color(style.background));
            fill_groups(&mut boundary, fracture, &outline, in_place);
            fill_loops(pixmap, &mut boundary, &maps, points, &clip, style);
        }

        // Cell borders: every edge in place (under a crack where it cracked); whole cracks
        // in the order they cracked, then this frame's partial ones from each end node to
        // its front. In one pass over the pixels they touch.
        fixed.clear();
        let borders_key = (width, height, *view, style.cell_border_width, pattern_key);
        if style.cell_border_width > 0.0 && !kept && self.borders_of != Some(borders_key) {
            for edge in edges {
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                push_segment(&mut fixed, &clip, &maps[0], a, b);
            }
            self.borders
                .keep(width, height, style.cell_border_width / 2.0, &fixed);
            self.borders_of = Some(borders_key);
        }
        fixed.clear();
        rims.clear();
        self.tagged.clear();
        let mut cracked_edges = std::mem::take(&mut self.cracked_edges);
        cracked_edges.clear();
        if style.crack_width > 0.0 {
            fracture.extend_cracked_edges(&mut cracked_edges);
        }
        let partial = fracture.partial_edges();
        // The moved bodies drawn from sprites (made now if missing or out of date); the
        // lines of the others are gathered below, tagged with their maps.
        let mut sprites = std::mem::take(&mut self.sprites);
        let cached = if moving {
            self.cracked.clear();
            self.cracked.resize(edges.len(), false);
            for &e in &cracked_edges {
                self.cracked[e as usize] = true;
            }
            sprites
                .prepare(
                    fracture,
                    style,
                    view,
                    &cell_body,
                    &placement,
                    maps.len(),
                    &self.cracked,
                    &main,
                    &outline,
                    &partial,
                    &self.shapes,
                    pattern_key,
                )
                .to_vec()
        } else {
            Vec::new()
        };
        // The map of a moved body drawn here, line by line (not from its sprite).
        let direct_map = |m: u32| cached.get(m as usize) != Some(&true);
        let direct = |p: Placement| p.moved().filter(|&m| direct_map(m));
        let direct_of_cell = |c: u32| direct(place_of_cell(c));
        if style.crack_width > 0.0 {
            // At rest the layer holds every cracked edge in order: when those it holds
            // begin the list now (time only moved forward), only the rest are gathered.
            let cracks_key = (width, height, *view, style.crack_width, pattern_key);
            let held = &self.cracks_of;
            let from = match held.0 {
                Some(key) if !moving && key == cracks_key && cracked_edges.starts_with(&held.1) => {
                    held.1.len()
                }
                _ => 0,
            };
            for &e in &cracked_edges[from..] {
                let edge = &edges[e as usize];
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                if !moving {
                    push_segment(&mut fixed, &clip, &maps[0], a, b);
                } else {
                    let [p0, p1] = edge.cells.map(place_of_cell);
                    let [in0, in1] = [p0, p1].map(|p| p == Placement::InPlace);
                    // A crack between two moved cells is inside a hole: left out.
                    if in0 || in1 {
                        push_segment(&mut fixed, &clip, &maps[0], a, b);
                    }
                    if in0 != in1 {
                        push_segment(&mut rims, &clip, &maps[0], a, b);
                    }
                    for m in distinct(direct(p0), direct(p1)) {
                        push_tagged(&mut self.tagged, m, LineKind::Crack, &clip, &maps, a, b);
                    }
                }
            }
            let half = style.crack_width / 2.0;
            if from > 0 {
                self.cracks.add(&fixed);
            } else {
                self.cracks.keep(width, height, half, &fixed);
            }
            self.cracks_of.0 = (!moving).then_some(cracks_key);
            self.cracks_of.1.truncate(from);
            if !moving {
                self.cracks_of.1.extend_from_slice(&cracked_edges[from..]);
            }
            self.cracks_now.copy_from(&self.cracks);
            fixed.clear();
            for &(e, front) in &partial {
                let edge = &edges[e as usize];
                // In place (none), or the map of a moved body drawn here.
                let moved = match place_of_cell(edge.cells[0]) {
                    Placement::InPlace => None,
                    p => match direct(p) {
                        Some(m) => Some(m),
                        None => continue,
                    },
                };
                let [a, b] = edge.nodes.map(|n| points[n as usize]);
                for (from, to, t) in [(a, b, front[0]), (b, a, front[1])] {
                    if t > 0.0 {
                        let to = from + (to - from) * t;
                        if let Some(m) = moved {
                            push_tagged(
                                &mut self.tagged,
                                m,
                                LineKind::Crack,
                                &clip,
                                &maps,
                                from,
                                to,
                            );
                        } else {
                            push_segment(&mut fixed, &clip, &maps[0], from, to);
                        }
                    }
                }
            }
            self.cracks_now.add(&fixed);
        }
        let borders = (style.cell_border_width > 0.0).then_some((&self.borders, style.cell_border));
        let cracks = (style.crack_width > 0.0).then_some((&self.cracks_now, style.crack));
        let fills = [style.main_fill, style.fragment_fill];
        if moving {
            if !kept {
                composite(pixmap, [borders, None], fills);
                self.base.pixels.clear();
                self.base.pixels.extend_from_slice(pixmap.data());
                self.base.groups.clear();
                self.base
                    .groups
                    .extend((0..cell_body.len() as u32).map(in_place));
                self.base.key = Some(base_key);
            }
            composite(pixmap, [cracks, None], fills);
        } else {
            composite(pixmap, [borders, cracks], fills);
        }

        // The outline: each cell's pieces of the object's outline, so they move with it.
        fixed.clear();
        if style.outline_width > 0.0 {
            for &[c, a, b] in &outline {
                let [a, b] = [a, b].map(|n| points[n as usize]);
                match place_of_cell(c) {
                    Placement::InPlace => push_segment(&mut fixed, &clip, &maps[0], a, b),
                    p => {
                        if let Some(m) = direct(p) {
                            push_tagged(&mut self.tagged, m, LineKind::Outline, &clip, &maps, a, b);
                        }
                    }
                }
            }
            self.outline
                .keep(width, height, style.outline_width / 2.0, &fixed);
        }
        // The tips, as dots (segments of no length).
        fixed.clear();
        if style.tip_radius > 0.0 {
            for tip in fracture.tips() {
                if let Some(m) = place_of_cell(edges[tip.edge as usize].cells[0]).map() {
                    push_segment(&mut fixed, &clip, &maps[m as usize], tip.pos, tip.pos);
                }
            }
            self.tips.keep(width, height, style.tip_radius, &fixed);
        }
        let outline_layer = (style.outline_width > 0.0).then_some((&self.outline, style.outline));
        let tips_layer = (style.tip_radius > 0.0).then_some((&self.tips, style.tip));
        if !moving {
            composite(
                pixmap,
                [outline_layer, tips_layer],
                [style.main_fill, style.background],
            );
            sprites.finish();
            self.sprites = sprites;
            self.segments = [fixed, rims];
            self.boundary = boundary;
            self.outline_of.1 = outline;
            self.cracked_edges = cracked_edges;
            return;
        }

        // The holes moved bodies leave, with the broken edges round them as cracks.
        fill_groups(&mut boundary, fracture, &outline, |c| {
            (place_of_cell(c) != Placement::InPlace).then_some(0)
        });
        let hole_fill = Style {
            main_fill: style.background,
            ..*style
        };
        fill_loops(pixmap, &mut boundary, &maps[..1], points, &clip, &hole_fill);
        // The lines in place end in round caps that poke out past the outline: where the
        // holes meet the outline, wipe a band wide enough to take them.
        fixed.clear();
        for &[c, a, b] in &outline {
            if place_of_cell(c) != Placement::InPlace {
                let [a, b] = [a, b].map(|n| points[n as usize]);
                push_segment(&mut fixed, &clip, &maps[0], a, b);
            }
        }
        let caps = style.crack_width.max(style.cell_border_width) / 2.0 + 1.0;
        self.wipe.keep(width, height, caps, &fixed);
        let half = style.crack_width / 2.0;
        self.rims.keep(width, height, half, &rims);
        composite(
            pixmap,
            [
                Some((&self.wipe, style.background)),
                (style.crack_width > 0.0).then_some((&self.rims, style.crack)),
            ],
            [style.background, style.main_fill],
        );
        composite(
            pixmap,
            [outline_layer, None],
            [style.main_fill, style.fragment_fill],
        );

        // The moved bodies where they are now, one after another in the order of their ids
        // (later over earlier): fill, borders of the edges that have not cracked, cracks,
        // outline. Then the tips. A body with no crack running in it is drawn from its
        // sprite (made now if it has none or it changed); the others are drawn here.
        let any_direct = (1..maps.len() as u32).any(direct_map);
        boundary.clear();
        if any_direct {
            fill_groups(&mut boundary, fracture, &outline, |c| {
                direct_of_cell(c).map(|m| 2 * m + fragment(c))
            });
        }
        let (mut rings, mut ring_points) = (
            std::mem::take(&mut self.rings),
            std::mem::take(&mut self.ring_points),
        );
        rings.clear();
        ring_points.clear();
        push_loops(&mut boundary, &maps, points, &clip, |g, ring| {
            let start = ring_points.len();
            ring_points.extend_from_slice(ring);
            rings.push((g, start, ring_points.len()));
        });
        if style.cell_border_width > 0.0 && any_direct {
            for (e, edge) in edges.iter().enumerate() {
                if !self.cracked[e] {
                    let [m0, m1] = edge.cells.map(direct_of_cell);
                    let [a, b] = edge.nodes.map(|n| points[n as usize]);
                    for m in distinct(m0, m1) {
                        push_tagged(&mut self.tagged, m, LineKind::Border, &clip, &maps, a, b);
                    }
                }
            }
        }
        self.tagged.sort_by_key(|t| t.map);
        for area in &mut self.areas {
            area.size(width, height);
        }
        let halves = [
            style.cell_border_width / 2.0,
            style.crack_width / 2.0,
            style.outline_width / 2.0,
        ];
        let (mut r, mut t) = (0, 0);
        let speck_half = f64::from(style.crack_width.max(0.0)) / 2.0;
        let speck_colours = [style.main_fill, style.fragment_fill]
            .map(|fill| [fill, style.crack].map(premultiplied));
        for m in 1..maps.len() as u32 {
            if cached[m as usize] {
                if let Some(cell) = sprites.specks[m as usize] {
                    let role = usize::from(!main[sprites.body_of_map[m as usize] as usize]);
                    self.specks.draw(
                        pixmap,
                        cell,
                        &maps[m as usize],
                        pattern,
                        speck_half,
                        speck_colours[role],
                    );
                } else {
                    sprites.draw(pixmap, m, &maps[m as usize]);
                }
                continue;
            }
            while let Some(&(g, start, end)) = rings.get(r).filter(|x| x.0 / 2 == m) {
                self.areas[(g % 2) as usize].add(&ring_points[start..end]);
                r += 1;
            }
            let [main_area, fragment_area] = &mut self.areas;
            main_area.paint(pixmap, style.main_fill);
            fragment_area.paint(pixmap, style.fragment_fill);
            let layers = [
                &mut self.moving_borders,
                &mut self.moving_cracks,
                &mut self.moving_outline,
            ];
            for (layer, half) in layers.into_iter().zip(halves) {
                layer.reset(width, height, half);
            }
            let first = t;
            while self.tagged.get(t).is_some_and(|x| x.map == m) {
                t += 1;
            }
            for kind in LineKind::ALL {
                fixed.clear();
                fixed.extend(
                    self.tagged[first..t]
                        .iter()
                        .filter(|x| x.kind == kind)
                        .map(|x| x.segment),
                );
                [
                    &mut self.moving_borders,
                    &mut self.moving_cracks,
                    &mut self.moving_outline,
                ][kind as usize]
                    .add(&fixed);
            }
            composite(
                pixmap,
                [
                    (style.cell_border_width > 0.0)
                        .then_some((&self.moving_borders, style.cell_border)),
                    (style.crack_width > 0.0).then_some((&self.moving_cracks, style.crack)),
                ],
                [[0; 4]; 2],
            );
            composite(
                pixmap,
                [
                    (style.outline_width > 0.0).then_some((&self.moving_outline, style.outline)),
                    None,
                ],
                [[0; 4]; 2],
            );
        }
        composite(pixmap, [tips_layer, None], [[0; 4]; 2]);
        sprites.finish();
        self.sprites = sprites;
        (self.rings, self.ring_points) = (rings, ring_points);
        self.segments = [fixed, rims];
        self.boundary = boundary;
        self.outline_of.1 = outline;
        self.cracked_edges = cracked_edges;
    }
}

#[cfg(test)]
mod tests {
    use super::sprites::NEAREST_TEXELS;
    use super::*;

    #[test]
    fn kept_body_centres_follow_splits_seeks_and_new_branches() {
        // Bodies moved every frame while the cracks keep splitting them, then a seek back
        // and a strike there (a new branch: body ids come back with other cells): a kept
        // renderer, which keeps each body's centre while its cells stay the same, draws
        // what a fresh one draws.
        let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
        let options = crate::Options {
            cell_size: 9.0,
            ..crate::Options::default()
        };
        let mut f = Fracture::new(&slab, &options).unwrap();
        f.strike([200.0, 195.0], [0.0, -1.0], None).unwrap();
        let (style, view) = (Style::default(), View::of(&f, 200, 100));
        let mut kept = Renderer::new();
        let mut pixmap = Pixmap::new(200, 100).unwrap();
        let mut check = |f: &Fracture, k: f64, what: &str| {
            // Every body moved, the main one too (it loses cells at every split).
            let moved: Vec<BodyTransform> = (0..f.body_count() as u32)
                .map(|b| {
                    BodyTransform::new(b, [0.3 * k, -0.2 * k], 0.01 * k * f64::from(1 + b % 5))
                })
                .collect();
            kept.render_into(&mut pixmap, f, &style, &view, &moved);
            let fresh = render(f, &style, &view, &moved).unwrap();
            assert!(pixmap.data() == fresh.data(), "{what} at t = {}", f.time());
            moved.len()
        };
        let mut most = 0;
        for k in 0..14 {
            f.step();
            most = most.max(check(&f, k as f64, "stepping"));
        }
        assert!(most > 10, "{most} fragments");
        f.seek(f.time() / 2.0).unwrap();
        check(&f, 3.0, "seeking back");
        f.strike([20.0, 100.0], [1.0, 0.0], None).unwrap();
        for k in 0..8 {
            f.step();
            check(&f, k as f64, "a new branch");
        }
    }

    /// A 400 × 200 slab of `cell_size` cells struck once with unlimited reach and
    /// propagated by `distance`, and its fragments.
    fn shattered(cell_size: f64, distance: f64) -> (Fracture, Vec<u32>) {
        let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
        let options = crate::Options {
            cell_size,
            ..crate::Options::default()
        };
        let mut f = Fracture::new(&slab, &options).unwrap();
        f.strike([200.0, 195.0], [0.0, -1.0], None).unwrap();
        f.propagate(distance).unwrap();
        let fragments: Vec<u32> = (0..f.body_count() as u32)
            .filter(|&b| !f.is_main(b))
            .collect();
        assert!(fragments.len() > 20, "{} fragments", fragments.len());
        (f, fragments)
    }

    /// The shattered slab seen mid-shattering (t = 60) at 640 × 360, a renderer to keep
    /// over frames and its pixmap.
    fn mid_shattering() -> (Fracture, View, Renderer, Pixmap) {
        let (mut f, _) = shattered(9.0, 120.0);
        f.seek(60.0).unwrap();
        let view = View::of(&f, 640, 360);
        (f, view, Renderer::new(), Pixmap::new(640, 360).unwrap())
    }

    /// The largest difference of a channel between two pictures, and how many pixels differ
    /// by more than `by`.
    fn differ(a: &Pixmap, b: &Pixmap, by: u8) -> (u8, usize) {
        let mut worst = 0u8;
        let mut pixels = 0;
        for (p, q) in a.data().chunks_exact(4).zip(b.data().chunks_exact(4)) {
            let d = p
                .iter()
                .zip(q)
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap_or(0);
            worst = worst.max(d);
            pixels += usize::from(d > by);
        }
        (worst, pixels)
    }

    /// Fragment `body`, the `i`th, moved by a few whole pixels (its own, from `i`) and
    /// turned by `angle`.
    fn scattered(view: &View, body: u32, i: usize, angle: f64) -> BodyTransform {
        let px = [(i % 9) as f64 * 3.0 - 12.0, (i % 4) as f64 * 7.0 + 2.0];
        BodyTransform::new(body, [px[0] / view.scale, -px[1] / view.scale], angle)
    }

    /// The means of each channel over the picture's blocks of 4 × 4 pixels.
    fn block_means(p: &Pixmap) -> Vec<[u32; 4]> {
        let (w, h) = (p.width() as usize / 4, p.height() as usize / 4);
        let mut sums = vec![[0u32; 4]; w * h];
        for (y, row) in p
            .data()
            .chunks_exact(4 * p.width() as usize)
            .take(4 * h)
            .enumerate()
        {
            for (x, px) in row.chunks_exact(4).take(4 * w).enumerate() {
                for (sum, &c) in sums[(y / 4) * w + x / 4].iter_mut().zip(px) {
                    *sum += u32::from(c);
                }
            }
        }
        sums.into_iter().map(|s| s.map(|c| c / 16)).collect()
    }

    /// How dark a picture is: the sum over its pixels of how far each is from white.
    fn ink(p: &Pixmap) -> u64 {
        p.data()
            .chunks_exact(4)
            .map(|c| u64::from(765 - u32::from(c[0]) - u32::from(c[1]) - u32::from(c[2])))
            .sum()
    }

    fn difference(a: &Pixmap, b: &Pixmap) -> (u8, usize) {
        differ(a, b, 0)
    }

    /// A renderer that draws moved bodies from sprites and one that draws them directly,
    /// with a `width × height` pixmap each.
    fn both_ways(width: u32, height: u32) -> (Renderer, Renderer, Pixmap, Pixmap) {
        let mut direct = Renderer::new();
        direct.sprites.off = true;
        let pixmap = || Pixmap::new(width, height).unwrap();
        (Renderer::new(), direct, pixmap(), pixmap())
    }

    /// Draws `moved` both ways: how many pixels differ between them by more than a quarter
    /// of the range, and how many the move changed (the direct drawing against the picture
    /// at rest).
    fn turned_differences(
        (sprites, direct, a, b): &mut (Renderer, Renderer, Pixmap, Pixmap),
        f: &Fracture,
        view: &View,
        moved: &[BodyTransform],
    ) -> (usize, usize) {
        let style = Style::default();
        sprites.render_into(a, f, &style, view, moved);
        direct.render_into(b, f, &style, view, moved);
        let still = render(f, &style, view, &[]).unwrap();
        (differ(a, b, 64).1, differ(&still, b, 64).1)
    }

    #[test]
    fn moved_bodies_drawn_from_sprites_match_the_direct_drawing_at_whole_pixels() {
        let (f, fragments) = shattered(9.0, 120.0);
        let style = Style::default();
        let view = View::of(&f, 640, 360);
        // Every fragment moved by whole pixels (some far, over the main body and each other).
        let transforms: Vec<BodyTransform> = fragments
            .iter()
            .enumerate()
            .map(|(i, &b)| {
                let px = [(i % 7) as f64 * 5.0 - 15.0, (i % 5) as f64 * 9.0 + 3.0];
                BodyTransform::new(b, [px[0] / view.scale, -px[1] / view.scale], 0.0)
            })
            .collect();
        let mut ways = both_ways(640, 360);
        let (sprites, direct, a, b) = &mut ways;
        for _ in 0..2 {
            // The first frame makes the sprites, the second only composites them.
            sprites.render_into(a, &f, &style, &view, &transforms);
            direct.render_into(b, &f, &style, &view, &transforms);
            let (worst, pixels) = difference(a, b);
            assert!(
                worst <= 2,
                "a channel differs by {worst} ({pixels} pixels differ)"
            );
        }
        let held = sprites.sprites.by_body.iter().flatten().count();
        assert_eq!(held, fragments.len(), "a sprite per moved fragment");
        // Turned, they land where the direct drawing puts them: resampled, a pixel differs
        // by more than a quarter of the range only at a few lines' edges.
        let turned: Vec<BodyTransform> = transforms
            .iter()
            .map(|t| BodyTransform { angle: 0.4, ..*t })
            .collect();
        let (pixels, moved) = turned_differences(&mut ways, &f, &view, &turned);
        assert!(
            pixels < moved / 10,
            "{pixels} pixels differ of {moved} the turn changed"
        );
        // Back at rest, the sprites are dropped.
        let (sprites, _, a, _) = &mut ways;
        sprites.render_into(a, &f, &style, &view, &[]);
        assert_eq!(sprites.sprites.by_body.iter().flatten().count(), 0);
        let still = render(&f, &style, &view, &[]).unwrap();
        assert_eq!(difference(a, &still).1, 0);
    }

    #[test]
    fn small_sprites_sampled_at_the_nearest_texel_match_the_direct_drawing() {
        // The playground's scene: a slab of small cells shattered, thousands of pieces a
        // few pixels wide, every one of them moved (and the main body left in place).
        let (f, fragments) = shattered(2.2, 150.0);
        let style = Style::default();
        let view = View::of(&f, 980, 690);
        let shift = |i: usize, angle: f64| scattered(&view, fragments[i], i, angle);
        let moved: Vec<BodyTransform> = (0..fragments.len()).map(|i| shift(i, 0.0)).collect();
        let mut ways = both_ways(980, 690);
        let (sprites, direct, a, b) = &mut ways;
        sprites.sprites.sampled_specks = true; // (or most would be drawn flat, as specks)
        for _ in 0..3 {
            sprites.render_into(a, &f, &style, &view, &moved);
        }
        direct.render_into(b, &f, &style, &view, &moved);
        let small = sprites.sprites.by_body.iter().flatten().filter(|s| {
            let [x0, y0, x1, y1] = s.content;
            (x1 - x0).max(y1 - y0) <= NEAREST_TEXELS
        });
        assert!(small.count() > 1000, "most pieces have small sprites");
        // By whole pixels every pixel is the sprite's own, nearest or bilinear.
        let (worst, pixels) = difference(a, b);
        assert!(worst <= 2, "a channel differs by {worst} ({pixels} pixels)");
        // Turned, a pixel takes its nearest texel: they differ from the direct drawing by
        // more than a quarter of the range only along the pieces' edges.
        let turned: Vec<BodyTransform> = (0..fragments.len())
            .map(|i| shift(i, 0.3 + 0.1 * (i % 7) as f64))
            .collect();
        let (pixels, moved) = turned_differences(&mut ways, &f, &view, &turned);
        assert!(
            pixels < moved / 8,
            "{pixels} pixels differ of {moved} the move changed"
        );
    }

    #[test]
    fn specks_are_drawn_flat_where_the_direct_drawing_puts_them() {
        // The playground's scene again: most pieces are one cell a few pixels wide, specks.
        let (f, fragments) = shattered(2.2, 150.0);
        let view = View::of(&f, 980, 690);
        let shift = |i: usize, angle: f64| scattered(&view, fragments[i], i, angle);
        // Opaque colours (stored), and translucent ones (blended).
        let see_through = Style {
            fragment_fill: [244, 204, 52, 160],
            crack: [24, 20, 18, 200],
            ..Style::default()
        };
        for style in [Style::default(), see_through] {
            let mut ways = both_ways(980, 690);
            for angle in [0.0, 0.35] {
                let moved: Vec<BodyTransform> = (0..fragments.len())
                    .map(|i| shift(i, angle * (i % 3) as f64))
                    .collect();
                let (sprites, direct, a, b) = &mut ways;
                sprites.render_into(a, &f, &style, &view, &moved);
                direct.render_into(b, &f, &style, &view, &moved);
                let specks = sprites
                    .sprites
                    .specks
                    .iter()
                    .filter(|c| c.is_some())
                    .count();
                assert!(
                    specks > fragments.len() / 2,
                    "{specks} specks of {}",
                    fragments.len()
                );
                let held = sprites.sprites.by_body.iter().flatten().count();
                assert!(
                    held + specks <= fragments.len(),
                    "{held} sprites held besides"
                );
                let still = render(&f, &style, &view, &[]).unwrap();
                // Without anti-aliasing, a quarter of the pixels the move changed differ
                // from the direct drawing by more than a quarter of the range (along every
                // edge); seen from a little farther away, as means of 4 × 4 pixels, the two
                // pictures agree, and they hold the same ink.
                let (pixels, changed) = (differ(a, b, 64).1, differ(&still, b, 64).1);
                assert!(
                    pixels < changed / 3,
                    "{pixels} pixels differ of {changed} (turned {angle})"
                );
                let (near, far) = (block_means(a), block_means(b));
                let apart: Vec<u32> = near
                    .iter()
                    .zip(&far)
                    .map(|(p, q)| (0..4).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0))
                    .collect();
                let worst = apart.iter().max().copied().unwrap_or(0);
                let over = apart.iter().filter(|&&d| d > 32).count();
                assert!(
                    worst <= 64,
                    "a block's mean differs by {worst} (turned {angle})"
                );
                assert!(
                    over < apart.len() / 400,
                    "{over} blocks differ by more than 32"
                );
                let (ink_a, ink_b) = (ink(a) as f64, ink(b) as f64);
                assert!(
                    (ink_a / ink_b - 1.0).abs() < 0.005,
                    "ink {ink_a} against {ink_b}"
                );
            }
        }
    }

    #[test]
    fn moving_fragments_away_leaves_the_rest_of_the_picture_as_it_was() {
        // Frame after frame while the cracks run, every fragment moved off the picture: a
        // kept renderer (its base and its in-place cracks kept, the cracks inside holes
        // left out) draws every pixel farther than 4 pixels from a fragment's cell exactly
        // as the picture at rest does.
        let (mut f, view, mut kept, mut pixmap) = mid_shattering();
        let style = Style::default();
        let mut compared = 0;
        for _ in 0..8 {
            let fragments: Vec<u32> = (0..f.body_count() as u32)
                .filter(|&b| !f.is_main(b))
                .collect();
            let away: Vec<BodyTransform> = fragments
                .iter()
                .map(|&b| BodyTransform::new(b, [1e5, 0.0], 0.0))
                .collect();
            kept.render_into(&mut pixmap, &f, &style, &view, &away);
            let still = render(&f, &style, &view, &[]).unwrap();
            let mut near = vec![false; 640 * 360];
            let pattern = f.pattern();
            for c in 0..pattern.cells().len() as u32 {
                if f.is_main(f.cell_body(c)) {
                    continue;
                }
                let (mut lo, mut hi) =
                    (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
                for &k in pattern.polygon(c) {
                    let p = view.to_pixel(pattern.points()[k as usize]);
                    (lo, hi) = (lo.min(p), hi.max(p));
                }
                let [x0, y0] = [lo.x, lo.y].map(|v| (v.floor() as i64 - 4).max(0) as usize);
                let [x1, y1] =
                    [(hi.x, 640), (hi.y, 360)].map(|(v, n)| (v.ceil() as i64 + 5).min(n) as usize);
                for y in y0..y1 {
                    near[y * 640 + x0..y * 640 + x1.max(x0)].fill(true);
                }
            }
            let pixels = |p: &Pixmap| {
                p.data()
                    .chunks_exact(4)
                    .map(|q| q.to_vec())
                    .collect::<Vec<_>>()
            };
            let (a, b) = (pixels(&pixmap), pixels(&still));
            let differing = (0..a.len()).filter(|&i| !near[i] && a[i] != b[i]).count();
            assert_eq!(differing, 0, "at t = {}", f.time());
            compared += near.iter().filter(|&&n| !n).count();
            f.propagate(5.0).unwrap();
        }
        assert!(compared > 8 * 640 * 360 / 4, "{compared} pixels compared");
    }

    #[test]
    fn a_sprite_is_redrawn_when_its_body_cracks_further_and_dropped_when_it_leaves() {
        let (mut f, view, mut kept, mut pixmap) = mid_shattering();
        let style = Style::default();
        // Every body (the main one too) moved by whole pixels, frame after frame while the
        // cracks run: the kept renderer's sprites must follow the bodies' changes.
        for k in 0..12 {
            let transforms: Vec<BodyTransform> = (0..f.body_count() as u32)
                .map(|b| BodyTransform::new(b, [2.0 * k as f64 / view.scale, 0.0], 0.0))
                .collect();
            kept.render_into(&mut pixmap, &f, &style, &view, &transforms);
            let mut direct = Renderer::new();
            direct.sprites.off = true;
            let mut fresh = Pixmap::new(640, 360).unwrap();
            direct.render_into(&mut fresh, &f, &style, &view, &transforms);
            let (worst, pixels) = difference(&pixmap, &fresh);
            assert!(
                worst <= 2,
                "frame {k}: a channel differs by {worst} ({pixels} pixels)"
            );
            f.propagate(5.0).unwrap();
        }
        // Moved off the picture: nothing held.
        let away: Vec<BodyTransform> = (0..f.body_count() as u32)
            .map(|b| BodyTransform::new(b, [1e5, 0.0], 0.0))
            .collect();
        kept.render_into(&mut pixmap, &f, &style, &view, &away);
        assert_eq!(kept.sprites.by_body.iter().flatten().count(), 0);
    }
}
