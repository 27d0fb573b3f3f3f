//! `setTexture`: the object's image, which `render` then draws under the cells, each piece
//! carrying its part of it, with a darker rim along the edges it broke off along.

use wasm_bindgen::prelude::*;

use super::glue::js_error;
use super::read::{rect, rgba_image};
use super::Fracture;
use crate::render::Texture;

// The two forms of `setTexture` as overloads (merged into the class's declaration).
#[wasm_bindgen(typescript_custom_section)]
const SET_TEXTURE: &'static str = r#"
export interface Fracture {
  /**
   * Draws the object with its own image: `render` then fills each piece with its part of
   * the `width × height` image `rgba` (4 bytes a pixel, straight alpha, rows from the
   * top, as `ImageData.data` holds them), carried as the piece moves and turns, with a
   * darker rim along the edges it broke off along, and no cell borders. The image covers
   * `rect` (`[minX, minY, maxX, maxY]` in world units, its top row along `maxY`; default
   * the object's bounds); beyond it a piece takes the colour of the nearest edge pixel.
   * The pixels are copied. Throws, keeping the texture it had, for bytes that are not a
   * `Uint8Array` or `Uint8ClampedArray`, sizes that are not whole numbers, a side of 0
   * or over 8192 pixels, a length other than `4 × width × height`, or a rectangle that
   * is not 4 finite numbers with `minX < maxX` and `minY < maxY`.
   */
  setTexture(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, rect?: [number, number, number, number] | Float64Array | null): void;
  /** Back to the flat colours: `render` draws the main body green, fragments yellow. */
  setTexture(texture: null): void;
}
"#;

#[wasm_bindgen]
impl Fracture {
    /// The texture `render` draws with, or `null` for the flat colours (the TypeScript
    /// overloads above say how).
    #[wasm_bindgen(js_name = setTexture, skip_typescript)]
    pub fn set_texture(
        &mut self,
        rgba: JsValue,
        width: Option<JsValue>,
        height: Option<JsValue>,
        rect: Option<JsValue>,
    ) -> Result<(), JsError> {
        if rgba.is_null() {
            self.picture.set_texture(None);
            return Ok(());
        }
        let undefined = JsValue::UNDEFINED;
        let image = rgba_image(
            &rgba,
            width.as_ref().unwrap_or(&undefined),
            height.as_ref().unwrap_or(&undefined),
        )?;
        let corners = self::rect(rect.filter(|r| !r.is_null()), "the texture rectangle")?;
        let texture = Texture::new(&image.bytes, image.width, image.height).map_err(js_error)?;
        let texture = match corners {
            Some((min, max)) => texture.with_rect(min, max).map_err(js_error)?,
            None => texture,
        };
        self.picture.set_texture(Some(texture));
        Ok(())
    }
}
