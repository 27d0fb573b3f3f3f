//! `render`: the state drawn into a picture kept between frames, with moved bodies given
//! as rows of transforms — read in place from the buffer `transformBuffer` hands out, or
//! copied once from any other array.

use js_sys::{Float64Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::glue::bad;
use super::js::{kiretsu_copy_f64, kiretsu_views};
use super::read::{describe, reason};
use super::views::{view_clamped, view_f64};
use super::Fracture;
use crate::error::Num;
use crate::fracture;
use crate::render::{BodyTransform, Pixmap, Renderer, Style, Texture, View};

/// The largest picture [`Fracture::render`] makes, in pixels (an 8K screen's worth).
const MAX_PIXELS: u64 = 1 << 25;

/// The most rows `transformBuffer` makes (a body per cell of the largest pattern).
const MAX_TRANSFORMS: usize = crate::MAX_CELLS as usize;

/// The picture `render` draws into, and what it draws with.
pub(super) struct Picture {
    /// The picture, and the renderer that keeps its masks between frames (both made anew
    /// when the size changes).
    pixmap: Option<Pixmap>,
    renderer: Renderer,
    /// The transforms: the rows as JS gives them (`transformBuffer` views them), and as
    /// the renderer takes them.
    transform_rows: Vec<f64>,
    transforms: Vec<BodyTransform>,
    /// Rows given in any other array, copied here.
    copied_rows: Vec<f64>,
}

impl Picture {
    /// No picture yet: the first `render` makes one of its size.
    pub fn new() -> Picture {
        Picture {
            pixmap: None,
            renderer: Renderer::new(),
            transform_rows: Vec::new(),
            transforms: Vec::new(),
            copied_rows: Vec::new(),
        }
    }

    /// Draws with `texture` from now on (`None`: the flat colours).
    pub fn set_texture(&mut self, texture: Option<Texture>) {
        self.renderer.set_texture(texture);
    }

    /// Whether `v` is a view of exactly `transform_rows` (made by `transformBuffer` and
    /// still attached: a view detached by grown memory has no buffer of wasm memory).
    fn views_transform_buffer(&self, v: &JsValue) -> Result<bool, JsValue> {
        let rows = &self.transform_rows;
        let (ptr, len) = (rows.as_ptr() as usize as u32, rows.len() as u32);
        kiretsu_views(v, &wasm_bindgen::memory(), ptr, len)
    }

    /// [`Fracture::render`] of `fracture`.
    fn draw(
        &mut self,
        fracture: &fracture::Fracture,
        width: u32,
        height: u32,
        transforms: Option<JsValue>,
    ) -> Result<Uint8ClampedArray, JsError> {
        if width == 0 || height == 0 || u64::from(width) * u64::from(height) > MAX_PIXELS {
            return Err(bad(format!(
                "the picture must be 1 to {MAX_PIXELS} pixels, got {width}×{height}"
            )));
        }
        let cannot = |e: JsValue| bad(format!("cannot read the transforms: {}", reason(&e)));
        let rows: &[f64] = match transforms.filter(|v| !v.is_undefined() && !v.is_null()) {
            None => &[],
            Some(v) if !v.is_instance_of::<Float64Array>() => {
                return Err(bad(format!(
                    "the transforms must be a Float64Array of rows (body, dx, dy, angle), got {}",
                    describe(&v)
                )))
            }
            Some(v) if self.views_transform_buffer(&v).map_err(cannot)? => &self.transform_rows,
            Some(v) => {
                let copy = kiretsu_copy_f64(&v).map_err(cannot)?;
                self.copied_rows.resize(copy.length() as usize, 0.0);
                copy.copy_to(&mut self.copied_rows);
                &self.copied_rows
            }
        };
        body_transforms(rows, fracture.body_count(), &mut self.transforms)?;
        let reuse = matches!(&self.pixmap, Some(p) if p.width() == width && p.height() == height);
        if !reuse {
            self.pixmap = None; // free the old picture before making the new one
            self.pixmap = Pixmap::new(width, height);
            let texture = self.renderer.texture().cloned();
            self.renderer = Renderer::new();
            self.renderer.set_texture(texture);
        }
        let Some(pixmap) = self.pixmap.as_mut() else {
            return Err(bad(format!("cannot make a {width}×{height} picture")));
        };
        let view = View::of(fracture, width, height);
        let style = match self.renderer.texture() {
            Some(_) => Style::textured(),
            None => Style::default(),
        };
        self.renderer
            .render_into(pixmap, fracture, &style, &view, &self.transforms);
        Ok(view_clamped(pixmap.data()))
    }
}

#[wasm_bindgen]
impl Fracture {
    /// Draws the current state (green main body, yellow fragments, dark cracks, tips as
    /// dots; with a texture from `setTexture`, each piece its part of the image with a
    /// darker rim along its broken edges), the outline fitted into `width × height`
    /// pixels, y flipped. `transforms` moves bodies: rows of `body, dx, dy, angle`
    /// (turned by `angle` radians counter-clockwise about the body's centroid, then moved
    /// by `(dx, dy)`, world units); a body without a row stays in place. A `Float64Array`
    /// from `transformBuffer` is read in place; any other is copied once into that buffer
    /// (no allocation per frame). Returns RGBA bytes (opaque, so straight alpha as
    /// `ImageData` wants) as a zero-copy view, valid until the next call that can
    /// allocate. Throws, drawing nothing, for a bad size or a bad row.
    pub fn render(
        &mut self,
        width: u32,
        height: u32,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array | null")] transforms: Option<
            JsValue,
        >,
    ) -> Result<Uint8ClampedArray, JsError> {
        self.picture.draw(&self.inner, width, height, transforms)
    }

    /// A buffer for `rows` rows of `body, dx, dy, angle` (zeroed when it grows; rows kept
    /// otherwise) to fill and hand to `render`, which then reads it in place. A zero-copy
    /// view, valid until the next call that can allocate.
    #[wasm_bindgen(js_name = transformBuffer)]
    pub fn transform_buffer(&mut self, rows: u32) -> Result<Float64Array, JsError> {
        if rows as usize > MAX_TRANSFORMS {
            return Err(bad(format!(
                "a transform buffer holds at most {MAX_TRANSFORMS} rows, asked for {rows}"
            )));
        }
        self.picture.transform_rows.resize(4 * rows as usize, 0.0);
        Ok(view_f64(&self.picture.transform_rows))
    }
}

/// Reads `body, dx, dy, angle` rows into `out`, or says which row is bad (leaving `out`
/// to be refilled by the next call).
fn body_transforms(
    rows: &[f64],
    body_count: usize,
    out: &mut Vec<BodyTransform>,
) -> Result<(), JsError> {
    out.clear();
    if !rows.len().is_multiple_of(4) {
        return Err(bad(format!(
            "transforms must be rows of 4 numbers (body, dx, dy, angle), but the array has {} numbers",
            rows.len()
        )));
    }
    for (i, row) in rows.chunks_exact(4).enumerate() {
        let [body, dx, dy, angle] = [row[0], row[1], row[2], row[3]];
        if !(body.fract() == 0.0 && body >= 0.0 && body < body_count as f64) {
            out.clear();
            return Err(bad(format!(
                "transform {i}: body must be a body id from 0 to {}, got {body}",
                body_count.saturating_sub(1)
            )));
        }
        for (name, v) in [("dx", dx), ("dy", dy), ("angle", angle)] {
            if !v.is_finite() {
                out.clear();
                return Err(bad(format!(
                    "transform {i} (body {body}): {name} must be a finite number, got {}",
                    Num(v)
                )));
            }
        }
        out.push(BodyTransform::new(body as u32, [dx, dy], angle));
    }
    Ok(())
}
