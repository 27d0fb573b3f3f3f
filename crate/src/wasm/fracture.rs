//! The exported `Fracture` class: made from an outline and options read from JS values,
//! struck, and moved in time. Its queries, events and pictures are in the files named
//! after them.

use wasm_bindgen::prelude::*;

use super::cells::CellViews;
use super::cracks::Cracks;
use super::events::Items;
use super::glue::{bad, js_error};
use super::options::options;
use super::read::{describe, expect_number, points};
use super::render::Picture;
use crate::fracture::{self, Material};

/// A fracture object: an outline cut into a Voronoi pattern, struck, cracking over time.
///
/// Coordinates are world units with y up. Every bad input throws an `Error` that names it,
/// and the object is unchanged afterwards. The per-frame queries return zero-copy typed
/// arrays into wasm memory: a view is valid until the next call that can allocate (any
/// method of any `Fracture`) — fetch them again every frame, `.slice()` what must live
/// longer. Free the object with `free()` or `using` (`Symbol.dispose`).
///
/// (In Rust: the core `kiretsu::Fracture` and the buffers its views look into.)
#[wasm_bindgen]
pub struct Fracture {
    pub(super) inner: fracture::Fracture,
    /// The buffers the cell views look into.
    pub(super) cells: CellViews,
    /// The buffers the crack views look into.
    pub(super) cracks: Cracks,
    /// Events and bodies on their way to JS.
    pub(super) items: Items,
    /// What `render` draws into and with.
    pub(super) picture: Picture,
}

impl Fracture {
    /// The JS object around a core one, its buffers empty.
    pub(super) fn wrap(inner: fracture::Fracture) -> Fracture {
        Fracture {
            inner,
            cells: CellViews::default(),
            cracks: Cracks::default(),
            items: Items::default(),
            picture: Picture::new(),
        }
    }

    /// [`js_strike`](Self::js_strike) with typed arguments (for Rust callers).
    pub fn strike(
        &mut self,
        x: f64,
        y: f64,
        dx: f64,
        dy: f64,
        reach: Option<f64>,
    ) -> Result<u32, JsError> {
        let id = self
            .inner
            .strike([x, y], [dx, dy], reach)
            .map_err(js_error)?;
        self.cracks.forget();
        Ok(id)
    }

    /// [`js_propagate`](Self::js_propagate) with a typed argument.
    pub fn propagate(&mut self, distance: f64) -> Result<(), JsError> {
        self.inner.propagate(distance).map_err(js_error)
    }

    /// [`js_seek`](Self::js_seek) with a typed argument.
    pub fn seek(&mut self, time: f64) -> Result<(), JsError> {
        self.inner.seek(time).map_err(js_error)?;
        self.cracks.forget();
        Ok(())
    }

    /// [`js_set_step_size`](Self::js_set_step_size) with a typed argument.
    pub fn set_step_size(&mut self, step: f64) -> Result<(), JsError> {
        self.inner.set_step(step).map_err(js_error)
    }

    /// [`js_set_material`](Self::js_set_material) with typed arguments.
    pub fn set_material(&mut self, alpha: f64, beta: f64, gamma: f64) -> Result<(), JsError> {
        self.inner
            .set_material(Material { alpha, beta, gamma })
            .map_err(js_error)
    }
}

#[wasm_bindgen]
impl Fracture {
    /// Builds a fracture object from an outline (a simple polygon, concave allowed, either
    /// orientation; y up) and options. Throws an `Error` naming the bad input.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Float64Array | [number, number][]")]
        outline: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "FractureOptions")] options: Option<JsValue>,
    ) -> Result<Fracture, JsError> {
        let outline = points(&outline, "outline", "outline point")?;
        let options = self::options(&options.unwrap_or(JsValue::UNDEFINED))?;
        let inner = fracture::Fracture::new(&outline, &options).map_err(js_error)?;
        Ok(Fracture::wrap(inner))
    }

    /// Strikes at `(x, y)` with force direction `(dx, dy)` and an optional reach (the
    /// largest propagation distance; `undefined`/`null` for unlimited). Returns the strike
    /// id. Throws for a point outside the object, a zero direction or a bad reach.
    #[wasm_bindgen(js_name = strike)]
    pub fn js_strike(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dy: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number | null")] reach: Option<JsValue>,
    ) -> Result<u32, JsError> {
        let reach = match reach {
            None => None,
            Some(r) => Some(r.as_f64().ok_or_else(|| {
                bad(format!(
                    "the reach must be a number, or undefined or null for none, got {}",
                    describe(&r)
                ))
            })?),
        };
        self.strike(
            expect_number(&x, || "strike x".into())?,
            expect_number(&y, || "strike y".into())?,
            expect_number(&dx, || "strike dx".into())?,
            expect_number(&dy, || "strike dy".into())?,
            reach,
        )
    }

    /// Advances one step of Δd (`stepSize`).
    pub fn step(&mut self) {
        self.inner.step();
    }

    /// Advances by `distance` (weighted distance, ≥ 0).
    #[wasm_bindgen(js_name = propagate)]
    pub fn js_propagate(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] distance: JsValue,
    ) -> Result<(), JsError> {
        self.propagate(expect_number(&distance, || {
            "the propagation distance".into()
        })?)
    }

    /// Moves world time to `time` (≥ 0), forwards or backwards.
    #[wasm_bindgen(js_name = seek)]
    pub fn js_seek(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] time: JsValue,
    ) -> Result<(), JsError> {
        self.seek(expect_number(&time, || "the seek time".into())?)
    }

    /// The world time (weighted distance).
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Δd, the distance one `step()` advances.
    #[wasm_bindgen(getter, js_name = stepSize)]
    pub fn step_size(&self) -> f64 {
        self.inner.step_size()
    }

    /// Sets Δd for later steps; throws unless it is a positive number.
    #[wasm_bindgen(setter, js_name = stepSize)]
    pub fn js_set_step_size(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] step: JsValue,
    ) -> Result<(), JsError> {
        self.set_step_size(expect_number(&step, || "the step Δd".into())?)
    }

    /// Sets the material (α, β, γ, all positive) for strikes made from now on.
    #[wasm_bindgen(js_name = setMaterial)]
    pub fn js_set_material(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] alpha: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] beta: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] gamma: JsValue,
    ) -> Result<(), JsError> {
        self.set_material(
            expect_number(&alpha, || "alpha".into())?,
            expect_number(&beta, || "beta".into())?,
            expect_number(&gamma, || "gamma".into())?,
        )
    }
}
