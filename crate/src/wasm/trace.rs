//! `outlineFromAlpha` and `islandsFromAlpha`: outlines traced from a sprite's alpha
//! channel, as rings of flat x,y pairs — the outer ring first, then the holes — which is
//! a form `new Fracture` takes.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::glue::{bad, js_error};
use super::queries::flat;
use super::read::{describe, expect_number, rgba_image};
use crate::trace::{self, Rings};

/// The alpha threshold when none is given: half opacity.
const DEFAULT_THRESHOLD: u8 = 128;

/// The simplification tolerance when none is given, in pixels.
const DEFAULT_TOLERANCE: f64 = 1.0;

/// The largest island traced from an RGBA image (4 bytes a pixel, rows from the top, as
/// canvas `ImageData.data` holds them), as its rings: the outer one counter-clockwise,
/// then its holes clockwise, each flat x,y in pixels with y up (the origin at the image's
/// bottom-left corner). A pixel is solid when its alpha is at least `threshold` (0–255,
/// default 128); rings are simplified within `tolerance` pixels (default 1); islands and
/// holes under 4 pixels² are dropped. Pass the result to `new Fracture`; a texture
/// rectangle of `(0, 0, width, height)` maps the image back onto it.
///
/// Throws for bytes that are not a `Uint8Array` or `Uint8ClampedArray`, sizes that are
/// not whole numbers, a length other than `4 × width × height`, an image of no pixel or
/// more than 4096 × 4096, a bad threshold or tolerance, or an image with no solid pixel
/// (or only specks).
#[wasm_bindgen(js_name = outlineFromAlpha, unchecked_return_type = "Float64Array[]")]
pub fn outline_from_alpha(
    #[wasm_bindgen(unchecked_param_type = "Uint8Array | Uint8ClampedArray")] rgba: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "number | null")] threshold: Option<JsValue>,
    #[wasm_bindgen(unchecked_optional_param_type = "number | null")] tolerance: Option<JsValue>,
) -> Result<Array, JsError> {
    let rings = Image::read(&rgba, &width, &height, threshold, tolerance)?
        .trace(trace::outline_from_alpha)?;
    Ok(to_js(&rings))
}

/// Every island traced from an RGBA image, largest first, each as `outlineFromAlpha`
/// returns one; the islands are simplified together, so they stay apart. Arguments and
/// errors as `outlineFromAlpha`.
#[wasm_bindgen(js_name = islandsFromAlpha, unchecked_return_type = "Float64Array[][]")]
pub fn islands_from_alpha(
    #[wasm_bindgen(unchecked_param_type = "Uint8Array | Uint8ClampedArray")] rgba: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] width: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] height: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "number | null")] threshold: Option<JsValue>,
    #[wasm_bindgen(unchecked_optional_param_type = "number | null")] tolerance: Option<JsValue>,
) -> Result<Array, JsError> {
    let islands = Image::read(&rgba, &width, &height, threshold, tolerance)?
        .trace(trace::islands_from_alpha)?;
    Ok(islands
        .iter()
        .map(|rings| JsValue::from(to_js(rings)))
        .collect())
}

/// Rings as an array of `Float64Array`s.
fn to_js(rings: &Rings) -> Array {
    rings
        .iter()
        .map(|ring| {
            let points: Vec<glam::DVec2> = ring.iter().copied().map(glam::DVec2::from).collect();
            JsValue::from(flat(&points))
        })
        .collect()
}

/// One of the core's tracers: RGBA bytes, width, height, threshold, tolerance.
type Tracer<T> = fn(&[u8], u32, u32, u8, f64) -> Result<T, crate::Error>;

/// The arguments of a trace, read and checked as far as JS types go (the sizes against
/// the bytes are the core's check).
struct Image {
    rgba: Vec<u8>,
    width: u32,
    height: u32,
    threshold: u8,
    tolerance: f64,
}

impl Image {
    /// `tracer` (one of the core's two) over this image.
    fn trace<T>(&self, tracer: Tracer<T>) -> Result<T, JsError> {
        tracer(
            &self.rgba,
            self.width,
            self.height,
            self.threshold,
            self.tolerance,
        )
        .map_err(js_error)
    }

    fn read(
        rgba: &JsValue,
        width: &JsValue,
        height: &JsValue,
        threshold: Option<JsValue>,
        tolerance: Option<JsValue>,
    ) -> Result<Image, JsError> {
        let image = rgba_image(rgba, width, height)?;
        let threshold = match threshold.filter(|t| !t.is_undefined()) {
            None => DEFAULT_THRESHOLD,
            Some(t) => {
                let x = expect_number(&t, || "the alpha threshold".into())?;
                if !(x.fract() == 0.0 && (0.0..=255.0).contains(&x)) {
                    return Err(bad(format!(
                        "the alpha threshold must be a whole number from 0 to 255, got {}",
                        describe(&t)
                    )));
                }
                x as u8
            }
        };
        let tolerance = match tolerance.filter(|t| !t.is_undefined()) {
            None => DEFAULT_TOLERANCE,
            Some(t) => expect_number(&t, || "the tolerance".into())?,
        };
        Ok(Image {
            rgba: image.bytes,
            width: image.width,
            height: image.height,
            threshold,
            tolerance,
        })
    }
}
