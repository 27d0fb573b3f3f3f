//! The renderer: a frame drawn in stages, bottom to top, each keeping between frames
//! what it can reuse.
//!
//! - `base`: the background and the fills in place (kept once bodies move);
//! - `in_place`: the lines in place (borders, cracks, outline) and the tips;
//! - `holes`: where the moved bodies were;
//! - `moved`: the moved bodies where they are now;
//! - `scratch`: the lists the stages work in.

mod base;
mod holes;
mod in_place;
mod moved;
mod scratch;
#[cfg(test)]
mod tests;

use tiny_skia::Pixmap;

use super::bodies::{BodyShapes, BodyTransform};
use super::frame::Frame;
use super::outline::OutlinePieces;
use super::raster::composite;
use super::specks::Specks;
use super::sprites::{Shortcuts, Sprites};
use super::texture::Texture;
use super::{Style, View};
use crate::Fracture;
use base::Base;
use holes::Holes;
use in_place::InPlace;
use moved::Moved;
use scratch::Scratch;

/// Renders the fracture's state at its current time into a new `view.width ×
/// view.height` pixmap, with the flat fills; `transforms` move bodies (a body without one stays in place; of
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
/// identical to [`render`]'s, or with a texture ([`set_texture`](Self::set_texture)) to a
/// fresh renderer's with the same texture. The browser keeps one next to a pixmap in wasm
/// memory and hands [`Pixmap::data`] to a canvas each frame.
#[derive(Debug, Default)]
pub struct Renderer {
    /// The object's image, drawn instead of the flat fills.
    texture: Option<Texture>,
    /// Once bodies move: the picture of the background, the fills and the borders.
    base: Base,
    /// The lines in place and the tips.
    in_place: InPlace,
    /// The cracks round the holes and the band along their outline.
    holes: Holes,
    /// The moved bodies drawn line by line.
    moved: Moved,
    /// Moved bodies drawn once, unmoved, and composited where they are now.
    sprites: Sprites,
    /// Moved bodies a few pixels wide, drawn flat.
    specks: Specks,
    /// The outline's pieces of each cell, for the pattern drawn.
    outline: OutlinePieces,
    /// The moved bodies' centres and reaches.
    shapes: BodyShapes,
    scratch: Scratch,
}

impl Renderer {
    /// A renderer with nothing kept yet.
    pub fn new() -> Renderer {
        Renderer::default()
    }

    /// Draws the pieces with `texture`'s image instead of the style's flat fills, or with
    /// the fills again (`None`). Each piece shows its part of the image and carries it as
    /// it moves and turns; a piece a few pixels wide is drawn in the image's mean colour
    /// under it.
    ///
    /// ```
    /// use kiretsu::render::{Renderer, Style, Texture, View};
    /// use kiretsu::{Fracture, Options};
    ///
    /// let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    /// let f = Fracture::new(&slab, &Options::default())?;
    /// // A 2 × 1 image, straight RGBA: red on the left half, blue on the right.
    /// let image = [255, 0, 0, 255, 0, 0, 255, 255];
    /// let mut renderer = Renderer::new();
    /// renderer.set_texture(Some(Texture::new(&image, 2, 1)?));
    /// let view = View::of(&f, 320, 180);
    /// let mut pixmap = kiretsu::render::Pixmap::new(320, 180).unwrap();
    /// renderer.render_into(&mut pixmap, &f, &Style::textured(), &view, &[]);
    /// let left = pixmap.pixel(40, 90).unwrap();
    /// assert_eq!((left.red(), left.blue()), (255, 0));
    /// # Ok::<(), kiretsu::Error>(())
    /// ```
    pub fn set_texture(&mut self, texture: Option<Texture>) {
        self.texture = texture;
    }

    /// The texture drawn, if any.
    pub fn texture(&self) -> Option<&Texture> {
        self.texture.as_ref()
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
        self.draw(pixmap, fracture, style, view, transforms, Shortcuts::ALL);
    }

    /// Renders as `render_into`, taking only the given shortcuts for moved bodies.
    fn draw(
        &mut self,
        pixmap: &mut Pixmap,
        fracture: &Fracture,
        style: &Style,
        view: &View,
        transforms: &[BodyTransform],
        shortcuts: Shortcuts,
    ) {
        let size = (pixmap.width(), pixmap.height());
        let (shapes, outline) = (&mut self.shapes, &mut self.outline);
        let mut frame = Frame::new(fracture, style, view, transforms, size, shapes, outline)
            .textured(self.texture.as_ref());
        let scratch = &mut self.scratch;
        scratch.start(&frame);
        if frame.moving {
            let from_sprite = self.sprites.prepare(&frame, &scratch.cracked, shortcuts);
            frame.from_sprite = from_sprite.to_vec();
        }
        let kept = self.base.fill(pixmap, &frame, scratch);
        let lines = &mut self.in_place;
        lines.gather_borders(&frame, kept, scratch);
        lines.gather_rims(&frame, scratch);
        lines.gather_cracks(&frame, scratch);
        lines.gather_outline(&frame, scratch);
        lines.gather_tips(&frame, scratch);
        let fills = [style.main_fill, style.fragment_fill];
        if frame.moving {
            if !kept {
                composite(pixmap, [lines.borders(style), None], fills);
                self.base.keep(pixmap, &frame);
            }
            composite(pixmap, [lines.rims(style), lines.cracks(style)], fills);
            self.holes.draw(pixmap, &frame, scratch);
            composite(pixmap, [lines.outline(style), None], fills);
            let (sprites, specks) = (&self.sprites, &mut self.specks);
            self.moved.draw(pixmap, &frame, scratch, sprites, specks);
            composite(pixmap, [lines.tips(style), None], [[0; 4]; 2]);
        } else {
            if let Some(rims) = lines.rims(style) {
                composite(pixmap, [Some(rims), None], fills);
            }
            composite(pixmap, [lines.borders(style), lines.cracks(style)], fills);
            let flat = [style.main_fill, style.background];
            composite(pixmap, [lines.outline(style), lines.tips(style)], flat);
        }
        self.sprites.finish();
    }
}
