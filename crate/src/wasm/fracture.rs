//! The exported `Fracture` class: made from an outline and options read from JS values,
//! struck, and moved in time. Its queries, events and pictures are in the files named
//! after them.

use wasm_bindgen::prelude::*;

use super::cells::CellViews;
use super::cracks::Cracks;
use super::events::Items;
use super::glue::{bad, js_error};
use super::options::options;
use super::read::{describe, expect_number, outline as read_outline, row};
#[cfg(feature = "render")]
use super::render::Picture;
use crate::error::{Error, Num};
use crate::fracture::{self, Material};

/// A strike's point and direction as JS gives them: four numbers.
pub(super) fn strike_numbers(
    x: &JsValue,
    y: &JsValue,
    dx: &JsValue,
    dy: &JsValue,
) -> Result<[f64; 4], JsError> {
    Ok([
        expect_number(x, || "strike x".into())?,
        expect_number(y, || "strike y".into())?,
        expect_number(dx, || "strike dx".into())?,
        expect_number(dy, || "strike dy".into())?,
    ])
}

/// A strike's reach as JS gives it: a number, or `undefined` or `null` for none.
pub(super) fn reach(reach: Option<JsValue>) -> Result<Option<f64>, JsError> {
    reach
        .map(|r| {
            r.as_f64().ok_or_else(|| {
                bad(format!(
                    "the reach must be a number, or undefined or null for none, got {}",
                    describe(&r)
                ))
            })
        })
        .transpose()
}

/// A fracture object: an outline cut into a Voronoi pattern, struck, cracking over time.
///
/// Coordinates are world units with y up. Every bad input throws an `Error` that names it,
/// and the object is unchanged afterwards. Free the object with `free()` or `using`
/// (`Symbol.dispose`).
///
/// **Views for a frame.** `cellCoords`, `cellOffsets`, `cellBodies`, `bodyMain`,
/// `crackSegments`, `crackEdges`, `crackBodies` and `tips` return zero-copy typed arrays
/// into wasm memory. Fetched in any order, they all stay valid — through the counts,
/// `time`, `cellAt` and `bodyAt` too — until the next call that changes the object
/// (`strike`, `strikeMoved`, `step`, `propagate`, `seek`, setting `stepSize`,
/// `setMaterial`, `free`) or a call that makes something new and may grow wasm memory,
/// detaching every view (a detached view reads as empty): `render`, `transformBuffer`,
/// `bodies`, `body`, `drainEvents`, `stateJson`, the body geometry, or any call on another
/// `Fracture`. So each frame: change the object, take the copies you want, then fetch
/// the views and draw; `.slice()` what must live longer.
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
    #[cfg(feature = "render")]
    pub(super) picture: Picture,
    /// Whether the view buffers hold the state now (see `frame.rs`).
    pub(super) frame_ready: bool,
}

impl Fracture {
    /// The JS object around a core one, its buffers empty.
    pub(super) fn wrap(inner: fracture::Fracture) -> Fracture {
        Fracture {
            inner,
            cells: CellViews::default(),
            cracks: Cracks::default(),
            items: Items::default(),
            #[cfg(feature = "render")]
            picture: Picture::new(),
            frame_ready: false,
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
        let result = self.inner.strike([x, y], [dx, dy], reach);
        self.struck(result)
    }

    /// [`js_strike_moved`](Self::js_strike_moved) with typed arguments: body `body`
    /// moved by `offset` and turned by `angle`, struck at `(x, y)` with direction
    /// `(dx, dy)` in world coordinates.
    #[allow(clippy::too_many_arguments)]
    pub fn strike_moved(
        &mut self,
        body: u32,
        offset: [f64; 2],
        angle: f64,
        x: f64,
        y: f64,
        dx: f64,
        dy: f64,
        reach: Option<f64>,
    ) -> Result<u32, JsError> {
        let result = self
            .inner
            .strike_moved(body, offset, angle, [x, y], [dx, dy], reach);
        self.struck(result)
    }

    /// A strike's id, or its error for JS; after one, history may have been rewritten.
    fn struck(&mut self, result: Result<u32, Error>) -> Result<u32, JsError> {
        let id = result.map_err(js_error)?;
        self.rewritten();
        Ok(id)
    }

    /// After a strike or a seek: history may have been rewritten, so nothing kept of an
    /// earlier frame holds.
    fn rewritten(&mut self) {
        self.cracks.forget();
        self.cells.forget();
        self.changed();
    }

    /// [`js_propagate`](Self::js_propagate) with a typed argument.
    pub fn propagate(&mut self, distance: f64) -> Result<(), JsError> {
        self.inner.propagate(distance).map_err(js_error)?;
        self.changed();
        Ok(())
    }

    /// [`js_seek`](Self::js_seek) with a typed argument.
    pub fn seek(&mut self, time: f64) -> Result<(), JsError> {
        self.inner.seek(time).map_err(js_error)?;
        self.rewritten();
        Ok(())
    }

    /// [`js_set_step_size`](Self::js_set_step_size) with a typed argument.
    pub fn set_step_size(&mut self, step: f64) -> Result<(), JsError> {
        self.inner.set_step_size(step).map_err(js_error)?;
        self.changed();
        Ok(())
    }

    /// [`js_set_material`](Self::js_set_material) with typed arguments.
    pub fn set_material(&mut self, alpha: f64, beta: f64, gamma: f64) -> Result<(), JsError> {
        self.inner
            .set_material(Material { alpha, beta, gamma })
            .map_err(js_error)?;
        self.changed();
        Ok(())
    }
}

#[wasm_bindgen]
impl Fracture {
    /// Builds a fracture object from an outline and options. The outline is one ring (a
    /// simple polygon, concave allowed, either orientation; y up) as flat x,y pairs or
    /// `[x, y]` pairs, or a list of such rings: the outer one first, then its holes (what
    /// `outlineFromAlpha` returns). Throws an `Error` naming the bad input.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "OutlineInput")] outline: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "FractureOptions")] options: Option<JsValue>,
    ) -> Result<Fracture, JsError> {
        let outline = read_outline(&outline)?;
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
        let reach = self::reach(reach)?;
        let [x, y, dx, dy] = strike_numbers(&x, &y, &dx, &dy)?;
        self.strike(x, y, dx, dy, reach)
    }

    /// Strikes body `body` where the game shows it moved: `transform` is its row as
    /// `render` takes it (`body, dx, dy, angle`: turned by `angle` radians
    /// counter-clockwise about the body's centroid, then moved by `(dx, dy)`), and
    /// `(x, y)`, `(dx, dy)` are the contact point and force direction in world
    /// coordinates, as a physics engine reports them on the moved piece. They are mapped
    /// back into the object's coordinates and the strike lands on that body only: inside
    /// it, on its rim, or within half a cell size of it. Returns the strike id. Throws
    /// for a body that does not exist now, a transform that is not 4 finite numbers, or
    /// a point off the body, and for whatever `strike` refuses.
    #[wasm_bindgen(js_name = strikeMoved)]
    pub fn js_strike_moved(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | [number, number, number, number]")]
        transform: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dx: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] dy: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number | null")] reach: Option<JsValue>,
    ) -> Result<u32, JsError> {
        let [body, tx, ty, angle] = row(&transform, "the transform")?;
        if !(body.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&body)) {
            return Err(bad(format!(
                "the transform's body must be a body id (a whole number from 0), got {}",
                Num(body)
            )));
        }
        let reach = self::reach(reach)?;
        let [x, y, dx, dy] = strike_numbers(&x, &y, &dx, &dy)?;
        self.strike_moved(body as u32, [tx, ty], angle, x, y, dx, dy, reach)
    }

    /// Advances one step of Δd (`stepSize`).
    pub fn step(&mut self) {
        self.inner.step();
        self.changed();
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

    /// Δd, the step size: the distance one `step()` advances.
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
        self.set_step_size(expect_number(&step, || "the step size Δd".into())?)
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
