//! Baked patterns from JS: `Fracture.bakePattern(outline, options)` builds a pattern
//! alone and returns its bytes (what `buildPattern` runs in its worker),
//! `f.patternBytes()` bakes an object's pattern, and `Fracture.fromPattern(bytes, options)`
//! makes an object over baked bytes.

use js_sys::Uint8Array;
use wasm_bindgen::prelude::*;

use super::glue::{bad, js_error};
use super::js::kiretsu_view_u8;
use super::options::options;
use super::read::{describe, outline as read_outline, read, reason};
use super::Fracture;
use crate::error::Num;
use crate::fracture;
use crate::outline::Outline;
use crate::pattern::Pattern;

#[wasm_bindgen]
impl Fracture {
    /// Builds the pattern of `outline` with `options.cellSize`, `seed` and `sampler` and
    /// returns it baked (see `docs/baked-format.md`), without making an object over it.
    /// The other options are read as `new Fracture` reads them and do not change the
    /// bytes, so one options object serves this and `fromPattern`. Throws as `new
    /// Fracture` does for a bad outline or cell size.
    #[wasm_bindgen(js_name = bakePattern)]
    pub fn bake_pattern(
        #[wasm_bindgen(unchecked_param_type = "OutlineInput")] outline: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "FractureOptions")] options: Option<JsValue>,
    ) -> Result<Vec<u8>, JsError> {
        let outline = read_outline(&outline)?;
        let options = self::options(&options.unwrap_or(JsValue::UNDEFINED))?;
        let outline = Outline::from_rings(&outline).map_err(js_error)?;
        let pattern =
            Pattern::with_sampler(outline, options.cell_size, options.seed, options.sampler)
                .map_err(js_error)?;
        Ok(pattern.to_bytes())
    }

    /// This object's pattern, baked: `Fracture.fromPattern` makes an object over the
    /// same pattern from these bytes (a copy, free to keep).
    #[wasm_bindgen(js_name = patternBytes)]
    pub fn pattern_bytes(&self) -> Vec<u8> {
        self.inner.pattern().to_bytes()
    }

    /// Makes an object over a baked pattern (from `patternBytes`, `bakePattern`,
    /// `buildPattern` or `kiretsu bake`), as `new Fracture` would over the pattern it was
    /// baked from. The pattern fixes `cellSize`, `seed` and `sampler`: given, they must be
    /// the pattern's (so the options it was baked with can be passed again), else this
    /// throws. Throws for bytes that are not a baked pattern, naming the byte.
    #[wasm_bindgen(js_name = fromPattern)]
    pub fn from_pattern(
        #[wasm_bindgen(unchecked_param_type = "Uint8Array")] bytes: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "FractureOptions")] options: Option<JsValue>,
    ) -> Result<Fracture, JsError> {
        if !bytes.is_instance_of::<Uint8Array>() {
            return Err(bad(format!(
                "the pattern bytes must be a Uint8Array, got {}",
                describe(&bytes)
            )));
        }
        let view = kiretsu_view_u8(&bytes)
            .map_err(|e| bad(format!("cannot read the pattern bytes: {}", reason(&e))))?;
        let options = options.unwrap_or(JsValue::UNDEFINED);
        let read_options = self::options(&options)?;
        let pattern = Pattern::from_bytes(&view.to_vec()).map_err(js_error)?;
        let given = |name: &str| -> Result<bool, JsError> {
            if options.is_undefined() || options.is_null() {
                return Ok(false);
            }
            let v = read(&options, &JsValue::from_str(name), || {
                format!("option {name}")
            })?;
            Ok(!v.is_undefined())
        };
        if given("cellSize")? && read_options.cell_size != pattern.cell_size() {
            return Err(baked_with(
                "cellSize",
                Num(read_options.cell_size),
                Num(pattern.cell_size()),
            ));
        }
        if given("seed")? && read_options.seed != pattern.seed() {
            return Err(baked_with("seed", read_options.seed, pattern.seed()));
        }
        if given("sampler")? && read_options.sampler != pattern.sampler() {
            return Err(baked_with(
                "sampler",
                format!("'{}'", read_options.sampler.name()),
                format!("'{}'", pattern.sampler().name()),
            ));
        }
        let inner = fracture::Fracture::from_pattern(pattern, &read_options).map_err(js_error)?;
        Ok(Fracture::wrap(inner))
    }
}

/// Option `name` given as `value` where the pattern fixes `baked`.
fn baked_with(name: &str, value: impl std::fmt::Display, baked: impl std::fmt::Display) -> JsError {
    bad(format!(
        "option {name} is {value}, but the pattern was baked with {baked}: leave it out, or \
         give the pattern's"
    ))
}
