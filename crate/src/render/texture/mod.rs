//! The object's image, drawn under the cells instead of the flat fills: a texture, the
//! rectangle of the world it covers, and the map that lays it on each piece.
//!
//! - `sample`: the image sampled bilinearly under a piece's map and painted through its
//!   coverage;
//! - `mean`: the image's mean colour under a cell, for the pieces drawn flat (specks).
//!
//! The sampler is integer arithmetic of its own rather than tiny-skia's pattern shader:
//! the shader samples in tiny-skia's `f32` pipeline at about three times the instructions
//! a pixel, and a moved piece would pay a pipeline of its own and a second pass to blend
//! its samples through its coverage (the figures: docs/performance.md, "Textured
//! pieces").

mod mean;
mod sample;

use std::fmt;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use glam::DVec2;

use super::affine::Affine;
use super::raster::premultiplied;
use crate::Error;
pub(super) use mean::CellColours;
pub(super) use sample::paint_texture;

/// The widest and the tallest image a [`Texture`] takes, in pixels (a side).
pub const MAX_TEXTURE_SIDE: u32 = 8192;

/// Each texture's identity, for what is kept drawn with it.
static NEXT_ID: AtomicU64 = AtomicU64::new(1);

/// The object's image, for a [`Renderer`](super::Renderer) to draw under the cells instead
/// of the flat fills ([`Renderer::set_texture`](super::Renderer::set_texture)): each piece
/// shows its part of the image and carries it as it moves and turns.
///
/// The image covers a rectangle of the world, the texture rectangle (by default the
/// object's bounds): its row 0 along the rectangle's top edge (largest y), so a picture
/// of the object appears upright, as [`Mesh`](crate::Mesh)'s UVs lay it. Outside the
/// rectangle a piece takes the colour of the image's nearest edge pixel. The image is
/// sampled bilinearly at each pixel's centre (weights in 256ths of a texel).
///
/// A clone shares the pixels.
#[derive(Clone)]
pub struct Texture {
    /// The image's pixels, premultiplied, a little-endian `u32` each, row by row.
    texels: Arc<[u32]>,
    width: u32,
    height: u32,
    /// The texture rectangle; `None`: the bounds of the object drawn.
    rect: Option<(DVec2, DVec2)>,
    /// Its pixels' identity (shared by clones).
    id: u64,
}

impl Texture {
    /// A texture of the `width × height` image `rgba`: 8 bits a channel, straight (not
    /// premultiplied) alpha, rows top to bottom — as a canvas `ImageData` or a decoded PNG
    /// holds it. Transparent pixels leave the pieces see-through there.
    ///
    /// Errors: a side of 0 or over [`MAX_TEXTURE_SIDE`] ([`Error::TextureSize`]); `rgba`
    /// not `4 · width · height` bytes long ([`Error::RgbaLength`]).
    pub fn new(rgba: &[u8], width: u32, height: u32) -> Result<Texture, Error> {
        let sides = 1..=MAX_TEXTURE_SIDE;
        if !(sides.contains(&width) && sides.contains(&height)) {
            return Err(Error::TextureSize {
                width,
                height,
                limit: MAX_TEXTURE_SIDE,
            });
        }
        if rgba.len() as u64 != 4 * u64::from(width) * u64::from(height) {
            return Err(Error::RgbaLength {
                len: rgba.len(),
                width,
                height,
            });
        }
        let (pixels, _) = rgba.as_chunks::<4>();
        Ok(Texture {
            texels: pixels.iter().map(|&p| premultiplied(p)).collect(),
            width,
            height,
            rect: None,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        })
    }

    /// This texture (its pixels shared) laid on the rectangle `min..max` of the world (its
    /// lower and upper corners) instead of the object's bounds. Error: a corner not
    /// finite, or no width or no height ([`Error::BadTextureRect`]).
    pub fn with_rect(
        &self,
        min: impl Into<DVec2>,
        max: impl Into<DVec2>,
    ) -> Result<Texture, Error> {
        let (min, max) = (min.into(), max.into());
        if !(min.is_finite() && max.is_finite() && min.x < max.x && min.y < max.y) {
            return Err(Error::BadTextureRect {
                min: min.to_array(),
                max: max.to_array(),
            });
        }
        Ok(Texture {
            rect: Some((min, max)),
            ..self.clone()
        })
    }

    /// The image's width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// The image's height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The texture rectangle given to [`with_rect`](Self::with_rect) (`None`: the object's
    /// bounds).
    pub fn rect(&self) -> Option<(DVec2, DVec2)> {
        self.rect
    }
}

impl fmt::Debug for Texture {
    /// The image's size and rectangle (not its pixels).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Texture")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("rect", &self.rect)
            .finish_non_exhaustive()
    }
}

/// What a drawing made with a texture depends on: its pixels and where it lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct TextureKey {
    id: u64,
    min: DVec2,
    max: DVec2,
}

/// A texture laid on an object: its texels and the map from the image's pixels to the
/// world.
#[derive(Clone, Copy)]
pub(super) struct Laid<'a> {
    texels: &'a [u32],
    width: u32,
    height: u32,
    pub(super) key: TextureKey,
    /// Image pixels (row 0 at the top, pixel `(i, j)` covering `[i, i+1] × [j, j+1]`) →
    /// world (y up).
    to_world: Affine,
}

impl<'a> Laid<'a> {
    /// `texture` laid on its rectangle, or on `bounds` (the object's) if it has none.
    pub(super) fn new(texture: &'a Texture, bounds: (DVec2, DVec2)) -> Laid<'a> {
        let (min, max) = texture.rect.unwrap_or(bounds);
        let (w, h) = (f64::from(texture.width), f64::from(texture.height));
        Laid {
            texels: &texture.texels,
            width: texture.width,
            height: texture.height,
            key: TextureKey {
                id: texture.id,
                min,
                max,
            },
            to_world: Affine {
                xx: (max.x - min.x) / w,
                xy: 0.0,
                yx: 0.0,
                yy: -(max.y - min.y) / h,
                tx: min.x,
                ty: max.y,
            },
        }
    }

    /// The texel at column `i`, row `j`, each clamped into the image (its edge pixels
    /// stand for what lies beyond them).
    #[inline]
    fn texel(&self, i: i64, j: i64) -> u32 {
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        self.texels[(j.clamp(0, h - 1) * w + i.clamp(0, w - 1)) as usize]
    }
}
