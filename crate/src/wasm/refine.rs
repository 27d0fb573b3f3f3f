//! `refine`, `refineStruck`, `refineDebris` and `depth`: a body made a `Fracture` of its
//! own with finer cells (the core's `Fracture::refine` and its helpers), and the `refine`
//! option read from JS.

use wasm_bindgen::prelude::*;

use super::fracture::{reach, strike_numbers};
use super::glue::{bad, js_error};
use super::read::{expect_number, id, object_of, read};
use super::Fracture;
use crate::error::Num;
use crate::fracture::Refine;

/// The fields of `RefineOptions`, every one required.
const REFINE_FIELDS: [&str; 3] = ["factor", "minCellSize", "maxDepth"];

/// Reads the `refine` option: `{ factor, minCellSize, maxDepth }` (the core checks the
/// values), or `null` for none.
pub(super) fn refine_option(v: &JsValue) -> Result<Option<Refine>, JsError> {
    if v.is_null() {
        return Ok(None);
    }
    object_of(
        v,
        "option refine",
        "an object { factor, minCellSize, maxDepth } or null",
        &REFINE_FIELDS,
        |key| format!("unknown field {key} of option refine"),
    )?;
    let number = |name: &str| -> Result<f64, JsError> {
        let what = || format!("option refine's {name}");
        let value = read(v, &JsValue::from_str(name), what)?;
        expect_number(&value, what)
    };
    let max_depth = number("maxDepth")?;
    if !(max_depth.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&max_depth)) {
        return Err(bad(format!(
            "option refine's maxDepth must be a whole number from 0, got {}",
            Num(max_depth)
        )));
    }
    Ok(Some(Refine {
        factor: number("factor")?,
        min_cell_size: number("minCellSize")?,
        max_depth: max_depth as u32,
    }))
}

#[wasm_bindgen]
impl Fracture {
    /// Body `body` as it is now, as a new `Fracture` with finer cells: its outline is the
    /// body's boundary, its cell size this object's times `refine.factor`, its `depth`
    /// one more; material, model, step size and the `refine` option are this object's, it
    /// has no anchors and no strikes, and its time is 0. The same history gives the same
    /// object, in Node, in a browser and natively. This object is not changed (a game
    /// swaps the piece for the new object); free the new one when done. Throws for an
    /// object made without the `refine` option, one at `refine.maxDepth` already, cells
    /// that would fall below `refine.minCellSize`, a body that does not exist now, or a
    /// body whose boundary pinches at a point.
    #[wasm_bindgen(js_name = refine)]
    pub fn js_refine(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] body: JsValue,
    ) -> Result<Fracture, JsError> {
        let body = id(&body, "the body id")?;
        self.inner
            .refine(body)
            .map(Fracture::wrap)
            .map_err(js_error)
    }

    /// `refine(body)`, then the new object struck where a blow at `(x, y)` lands on it —
    /// the point itself inside the body, else the nearest point of its boundary — with
    /// direction `(dx, dy)` and the reach, as `strike` takes them. A piece the game has
    /// moved is struck on the new object with `strikeMoved` instead (its body 0 is the
    /// whole piece, with the same centroid). Throws for what `refine` or `strike` refuses.
    #[wasm_bindgen(js_name = refineStruck)]
    #[allow(clippy::too_many_arguments)]
    pub fn js_refine_struck(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] body: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dy: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number | null")] reach: Option<JsValue>,
    ) -> Result<Fracture, JsError> {
        let body = id(&body, "the body id")?;
        let reach = self::reach(reach)?;
        let [x, y, dx, dy] = strike_numbers(&x, &y, &dx, &dy)?;
        self.inner
            .refine_struck(body, [x, y], [dx, dy], reach)
            .map(Fracture::wrap)
            .map_err(js_error)
    }

    /// The rule for pieces of many sizes, for a `fragment_detached` event's `body` and
    /// `strike`: if the fragment's nearest point to the strike's point lies within half
    /// the strike's reach (any distance for an unlimited reach), it is refined and the new
    /// object struck there in the strike's direction with the reach less that distance;
    /// its own fragments take the rule in turn. `undefined` for the main body, a fragment
    /// beyond the radius or whose boundary pinches at a point, or an object whose next
    /// level would pass `maxDepth` or go below `minCellSize` (the piece stays whole). Throws for an object made without the
    /// `refine` option, or a body or strike it does not have.
    #[wasm_bindgen(js_name = refineDebris)]
    pub fn js_refine_debris(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] body: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] strike: JsValue,
    ) -> Result<Option<Fracture>, JsError> {
        let body = id(&body, "the body id")?;
        let strike = id(&strike, "the strike id")?;
        self.inner
            .refine_debris(body, strike)
            .map(|child| child.map(Fracture::wrap))
            .map_err(js_error)
    }

    /// Its refinement depth: 0 for an object made with `new Fracture`, one more than its
    /// parent's for one made by `refine`.
    #[wasm_bindgen(getter)]
    pub fn depth(&self) -> u32 {
        self.inner.depth()
    }
}
