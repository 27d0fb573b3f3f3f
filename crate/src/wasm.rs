//! The JavaScript bindings: the only module that names `wasm_bindgen`.
//!
//! It converts and does nothing else. JS values are checked here, before anything reaches
//! the core, so a bad input becomes a JS `Error` whose message names it and the object is
//! left unchanged; no call can panic (a panic in wasm aborts the instance, and the object
//! would be dead: "recursive use of an object detected").
//!
//! **Reading a caller's value never throws into wasm.** Every read that can run the
//! caller's code or fail (a getter, a Proxy trap, a revoked Proxy, `Array.isArray`,
//! `Object.keys`) goes through an import marked `catch` and becomes an error naming what
//! was read. A JS exception unwinding through wasm would skip the Rust code that releases
//! what the call holds (externref slots, the shadow stack), and enough of them kill the
//! module. Number arguments arrive as `JsValue`s and must be numbers (`typeof` is free of
//! the caller's code): JS would turn `null` into 0 and `"5"` into 5 silently. The typed
//! Rust methods (`strike`, `seek`, …) are what those JS entry points (`js_strike`,
//! `js_seek`, …) call after the check; Rust callers use them directly.
//!
//! **Zero-copy views.** The per-frame queries (`cellBodies`, `bodyMain`, `crackSegments`,
//! `tips`, `render`) and the static geometry (`cellCoords`, `cellOffsets`) return typed
//! arrays that look straight into buffers kept inside the wrapper. A view is valid until
//! the next call that can allocate — any method of any `Fracture`, or anything else that
//! grows wasm memory — because then the buffer may be refilled or moved, and growing the
//! memory detaches every view of it. Fetch them again every frame; copy (`.slice()`) what
//! must live longer.

use js_sys::{
    Array, ArrayBuffer, Float64Array, Reflect, Uint32Array, Uint8Array, Uint8ClampedArray,
};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::error::{Error, Num};
use crate::events::EventKind;
use crate::fracture::{self, Material, Model, Options};
use crate::render::{BodyTransform, Pixmap, Renderer, Style, View};
mod geometry;

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** How a `Fracture` is made; every field is optional. Unknown fields are an error. */
export interface FractureOptions {
  /** Poisson-disk minimum distance between sites (world units), default 20. */
  cellSize?: number;
  /** Seed of the site sampler: an integer from 0 to 2^53, default 0. */
  seed?: number;
  /** Weight factor along the force, default 1. */
  alpha?: number;
  /** Weight factor across the force, default 1. */
  beta?: number;
  /** Weight factor against the force, default 1. */
  gamma?: number;
  /** Model A (`'nodes'`, node separation) or model B (`'breakpoints'`, the default). */
  model?: 'nodes' | 'breakpoints';
  /** Δd: the weighted distance one `step()` advances, default 4. */
  step?: number;
  /** Cells containing these points are anchored (flat x,y pairs or `[x, y]` pairs). */
  anchors?: Float64Array | [number, number][];
}

/** Something that happened, at world time `time`. */
export type KiretsuEvent =
  | { kind: 'node_reached'; time: number; node: number; strike: number; pos: [number, number] }
  | { kind: 'edge_cracked'; time: number; edge: number; point: [number, number] }
  | { kind: 'fragment_detached'; time: number; body: number; cells: Uint32Array; area: number; centroid: [number, number] };

/** A body of cells joined across uncracked edges. */
export interface BodyInfo {
  /** Its cells, in increasing order. */
  cells: Uint32Array;
  area: number;
  centroid: [number, number];
  /** Whether it is the main body (the paper's green object). */
  main: boolean;
  /** When it broke away; `null` while it is the main body. */
  detachedAt: number | null;
}
"#;

// Events and bodies are built into JS objects by JS itself, from flat numbers the wrapper
// writes (one call instead of a property set per field): 8 numbers per item.
#[wasm_bindgen(inline_js = r#"
export function kiretsu_events(num, cells) {
  const out = new Array(num.length >>> 3);
  for (let i = 0, k = 0; k < num.length; i++, k += 8) {
    const time = num[k + 1];
    if (num[k] === 0) {
      out[i] = { kind: 'node_reached', time, node: num[k + 2], strike: num[k + 3], pos: [num[k + 4], num[k + 5]] };
    } else if (num[k] === 1) {
      out[i] = { kind: 'edge_cracked', time, edge: num[k + 2], point: [num[k + 4], num[k + 5]] };
    } else {
      out[i] = { kind: 'fragment_detached', time, body: num[k + 2], cells: cells.slice(num[k + 6], num[k + 7]),
        area: num[k + 3], centroid: [num[k + 4], num[k + 5]] };
    }
  }
  return out;
}
export function kiretsu_copy_f64(v) {
  return new Float64Array(v);
}
export function kiretsu_views(v, memory, ptr, len) {
  return v.buffer === memory.buffer && v.byteOffset === ptr && v.length === len;
}
export function kiretsu_bodies(num, cells) {
  const out = new Array(num.length >>> 3);
  for (let i = 0, k = 0; k < num.length; i++, k += 8) {
    out[i] = { cells: cells.slice(num[k + 6], num[k + 7]), area: num[k], centroid: [num[k + 1], num[k + 2]],
      main: num[k + 3] === 1, detachedAt: num[k + 3] === 1 ? null : num[k + 4] };
  }
  return out;
}
"#)]
extern "C" {
    /// `new Float64Array(v)`: a plain copy of a typed array, so reading it runs nothing of
    /// the caller's (a Proxy of one or a subclass with its own getters fails here, caught).
    #[wasm_bindgen(catch)]
    fn kiretsu_copy_f64(v: &JsValue) -> Result<Float64Array, JsValue>;
    /// Whether typed array `v` views `len` numbers at byte `ptr` of `memory` (its getters
    /// may be a Proxy's or a subclass's: a throw is caught).
    #[wasm_bindgen(catch)]
    fn kiretsu_views(v: &JsValue, memory: &JsValue, ptr: u32, len: u32) -> Result<bool, JsValue>;
    /// `KiretsuEvent`s from 8 numbers each (kind 0/1/2, time, id, strike or area, x, y,
    /// start and end in `cells`); `cells` are the fragments' cells.
    fn kiretsu_events(num: &[f64], cells: &[u32]) -> Array;
    /// `BodyInfo`s from 8 numbers each (area, centroid x, y, main 1/0, detached time, -,
    /// start and end in `cells`).
    fn kiretsu_bodies(num: &[f64], cells: &[u32]) -> Array;
}

// Standard functions that throw for some values (a revoked Proxy, a trap that throws),
// imported with `catch` (see the module docs).
#[wasm_bindgen]
extern "C" {
    /// `Array.isArray(v)`.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    fn is_array(v: &JsValue) -> Result<bool, JsValue>;
    /// `Object.keys(v)`.
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    fn object_keys(v: &JsValue) -> Result<Array, JsValue>;
}

/// The largest picture [`Fracture::render`] makes, in pixels (an 8K screen's worth).
const MAX_PIXELS: u64 = 1 << 25;

/// The most points an outline or the anchors may have from JS: far beyond any real
/// outline, and it keeps a `length` of 2³² − 1 (a sparse array, a Proxy) from asking for
/// more memory than wasm has.
const MAX_POINTS: u32 = 1 << 24;

/// The largest seed a JS number holds exactly.
const MAX_SEED: f64 = 9_007_199_254_740_992.0;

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
    inner: fracture::Fracture,
    /// Static cell geometry, filled on first use.
    cell_coords: Vec<f64>,
    cell_offsets: Vec<u32>,
    /// Per-frame buffers, refilled by each call.
    cell_bodies: Vec<u32>,
    body_main: Vec<u8>,
    /// Crack segments: the whole cracked edges (the first `whole_len` numbers, from the
    /// first `whole_events` events of the log, kept between frames), then the partial ones.
    segments: Vec<f64>,
    whole_len: usize,
    whole_events: usize,
    tips: Vec<f64>,
    /// Scratch for events and bodies handed to JS as flat numbers.
    items: Vec<f64>,
    item_cells: Vec<u32>,
    /// The picture `render` draws into, and the renderer that keeps its masks between
    /// frames (both made anew when the size changes).
    pixmap: Option<Pixmap>,
    renderer: Renderer,
    /// `render`'s transforms: the rows as JS gives them (`transformBuffer` views them),
    /// and as the renderer takes them.
    transform_rows: Vec<f64>,
    transforms: Vec<BodyTransform>,
    /// Rows given in any other array, copied here.
    copied_rows: Vec<f64>,
}

fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

fn bad(message: String) -> JsError {
    JsError::new(&message)
}

/// A short description of a JS value for error messages. It runs none of the caller's
/// code (no getters, no Proxy traps), so it cannot throw.
fn describe(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        format!("{s:?}")
    } else if let Some(x) = v.as_f64() {
        Num(x).to_string()
    } else if let Some(b) = v.as_bool() {
        b.to_string()
    } else if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if is_array(v).unwrap_or(false) {
        "an array".into()
    } else if ArrayBuffer::is_view(v) {
        "a typed array".into()
    } else {
        match v.js_typeof().as_string().as_deref() {
            Some("bigint") => "a bigint".into(),
            Some("symbol") => "a symbol".into(),
            Some("function") => "a function".into(),
            _ => "an object".into(),
        }
    }
}

/// Why reading a value failed: the thrown `Error`'s message, or the thrown value.
fn reason(thrown: &JsValue) -> String {
    Reflect::get(thrown, &JsValue::from_str("message"))
        .ok()
        .and_then(|m| m.as_string())
        .unwrap_or_else(|| describe(thrown))
}

/// `v[key]`, or an error "cannot read WHAT: REASON" if that throws.
fn read(v: &JsValue, key: &JsValue, what: impl FnOnce() -> String) -> Result<JsValue, JsError> {
    Reflect::get(v, key).map_err(|e| bad(format!("cannot read {}: {}", what(), reason(&e))))
}

/// `v.length` of a value known to be an array (a Proxy's trap may throw or lie).
fn length(v: &JsValue, what: impl FnOnce() -> String) -> Result<u32, JsError> {
    let n = read(v, &JsValue::from_str("length"), what)?;
    Ok(n.as_f64().map_or(0, |n| n as u32))
}

/// A number argument: anything else (a string, `null`, `undefined`, an object) is an error
/// naming `what`, where JS would have converted it silently.
fn expect_number(v: &JsValue, what: impl FnOnce() -> String) -> Result<f64, JsError> {
    v.as_f64()
        .ok_or_else(|| bad(format!("{} must be a number, got {}", what(), describe(v))))
}

/// Refuses more than [`MAX_POINTS`] points.
fn too_many(what: &str, n: u32) -> Result<(), JsError> {
    if n > MAX_POINTS {
        return Err(bad(format!(
            "the {what} must have at most {MAX_POINTS} points, got {n}"
        )));
    }
    Ok(())
}

/// Points from a `Float64Array` of flat x,y pairs or an array of `[x, y]` pairs. `what`
/// names the whole ("outline"), `item` one point ("outline point", "anchor").
fn points(v: &JsValue, what: &str, item: &str) -> Result<Vec<[f64; 2]>, JsError> {
    if v.is_instance_of::<Float64Array>() {
        let copy = kiretsu_copy_f64(v)
            .map_err(|e| bad(format!("cannot read the {what}: {}", reason(&e))))?;
        too_many(what, copy.length() / 2)?;
        let flat = copy.to_vec();
        if flat.len() % 2 != 0 {
            return Err(bad(format!(
                "the {what} must hold x,y pairs, but its Float64Array has an odd length {}",
                flat.len()
            )));
        }
        return Ok(flat.chunks_exact(2).map(|p| [p[0], p[1]]).collect());
    }
    let array = is_array(v).map_err(|e| bad(format!("cannot read the {what}: {}", reason(&e))))?;
    if !array {
        return Err(bad(format!(
            "the {what} must be a Float64Array or an array of [x, y] pairs, got {}",
            describe(v)
        )));
    }
    let n = length(v, || format!("the {what}"))?;
    too_many(what, n)?;
    let mut out = Vec::new();
    for i in 0..n {
        let p = read(v, &i.into(), || format!("{item} {i}"))?;
        let pair = is_array(&p).unwrap_or(false);
        let len = if pair {
            length(&p, || format!("{item} {i}"))?
        } else {
            0
        };
        if len != 2 {
            let got = if pair {
                format!("an array of {len}")
            } else {
                describe(&p)
            };
            return Err(bad(format!(
                "{item} {i} must be an [x, y] pair of numbers, got {got}"
            )));
        }
        let x = read(&p, &0.into(), || format!("{item} {i}"))?;
        let y = read(&p, &1.into(), || format!("{item} {i}"))?;
        out.push([
            expect_number(&x, || format!("{item} {i} x"))?,
            expect_number(&y, || format!("{item} {i} y"))?,
        ]);
    }
    Ok(out)
}

/// The known fields of `FractureOptions`.
const OPTION_FIELDS: [&str; 8] = [
    "cellSize", "seed", "alpha", "beta", "gamma", "model", "step", "anchors",
];

/// Reads a `FractureOptions` object (`undefined` or `null` for all defaults).
fn options(v: &JsValue) -> Result<Options, JsError> {
    let mut o = Options::default();
    if v.is_undefined() || v.is_null() {
        return Ok(o);
    }
    let unreadable = |e: JsValue| bad(format!("cannot read the options: {}", reason(&e)));
    if !v.is_object() || is_array(v).map_err(unreadable)? {
        return Err(bad(format!(
            "the options must be an object, got {}",
            describe(v)
        )));
    }
    for key in object_keys(v).map_err(unreadable)?.iter() {
        let key = key.as_string().unwrap_or_default();
        if !OPTION_FIELDS.contains(&key.as_str()) {
            return Err(bad(format!(
                "unknown option {key:?} (known: {})",
                OPTION_FIELDS.join(", ")
            )));
        }
    }
    let field = |name: &str| -> Result<Option<JsValue>, JsError> {
        let value = read(v, &JsValue::from_str(name), || format!("option {name}"))?;
        Ok((!value.is_undefined()).then_some(value))
    };
    let number = |name: &str| -> Result<Option<f64>, JsError> {
        field(name)?
            .map(|value| expect_number(&value, || format!("option {name}")))
            .transpose()
    };
    if let Some(x) = number("cellSize")? {
        o.cell_size = x;
    }
    if let Some(x) = number("seed")? {
        if !(x.fract() == 0.0 && (0.0..=MAX_SEED).contains(&x)) {
            return Err(bad(format!(
                "option seed must be an integer from 0 to 2^53, got {x}"
            )));
        }
        o.seed = x as u64;
    }
    if let Some(x) = number("alpha")? {
        o.material.alpha = x;
    }
    if let Some(x) = number("beta")? {
        o.material.beta = x;
    }
    if let Some(x) = number("gamma")? {
        o.material.gamma = x;
    }
    if let Some(x) = number("step")? {
        o.step = x;
    }
    if let Some(m) = field("model")? {
        o.model = match m.as_string().as_deref() {
            Some("nodes") => Model::Nodes,
            Some("breakpoints") => Model::BreakPoints,
            _ => {
                return Err(bad(format!(
                    "option model must be 'nodes' or 'breakpoints', got {}",
                    describe(&m)
                )))
            }
        };
    }
    if let Some(a) = field("anchors")? {
        o.anchors = points(&a, "anchors", "anchor")?;
    }
    Ok(o)
}

/// A typed-array view of `buf` in wasm memory.
///
/// SAFETY (for every `view` call in this module): the view aliases `buf` without a borrow
/// the compiler can see, so the invariant is ours to keep and the caller's to respect:
/// **a view is valid until the next call that can allocate.** Every `buf` viewed is a
/// buffer owned by a [`Fracture`] (or its pixmap) and is written, moved or freed only by
/// a later call into wasm: a method that refills it, `free()`, or any allocation that
/// grows the memory (which detaches the view: it reads as empty, never as freed memory).
/// JS is single-threaded and cannot run while wasm runs, so between two calls the view
/// sees exactly the bytes the last call left. The module docs and the `.d.ts` tell JS to
/// fetch views again after any call and copy what must live longer.
#[allow(unsafe_code)]
fn view_f64(buf: &[f64]) -> Float64Array {
    // SAFETY: see above — valid until the next call that can allocate.
    unsafe { Float64Array::view(buf) }
}

/// Like [`view_f64`], for `u32`.
#[allow(unsafe_code)]
fn view_u32(buf: &[u32]) -> Uint32Array {
    // SAFETY: see `view_f64` — valid until the next call that can allocate.
    unsafe { Uint32Array::view(buf) }
}

/// Like [`view_f64`], for `u8`.
#[allow(unsafe_code)]
fn view_u8(buf: &[u8]) -> Uint8Array {
    // SAFETY: see `view_f64` — valid until the next call that can allocate.
    unsafe { Uint8Array::view(buf) }
}

/// Like [`view_f64`], for clamped bytes (what `ImageData` takes). js-sys's own
/// `Uint8ClampedArray::view` hands back a plain `Uint8Array`, so this re-types a `u8` view
/// over the same bytes (no copy).
fn view_clamped(buf: &[u8]) -> Uint8ClampedArray {
    let bytes = view_u8(buf);
    Uint8ClampedArray::new_with_byte_offset_and_length(
        &bytes.buffer(),
        bytes.byte_offset(),
        bytes.length(),
    )
}

impl Fracture {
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
        self.forget_cracks();
        Ok(id)
    }

    /// [`js_propagate`](Self::js_propagate) with a typed argument.
    pub fn propagate(&mut self, distance: f64) -> Result<(), JsError> {
        self.inner.propagate(distance).map_err(js_error)
    }

    /// [`js_seek`](Self::js_seek) with a typed argument.
    pub fn seek(&mut self, time: f64) -> Result<(), JsError> {
        self.inner.seek(time).map_err(js_error)?;
        self.forget_cracks();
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

    /// Drops the kept whole-crack segments (after a strike or a seek, either of which may
    /// rewrite the history they came from).
    fn forget_cracks(&mut self) {
        self.whole_len = 0;
        self.whole_events = 0;
    }

    /// Whether `v` is a view of exactly `transform_rows` (made by `transformBuffer` and
    /// still attached: a view detached by grown memory has no buffer of wasm memory).
    fn views_transform_buffer(&self, v: &JsValue) -> Result<bool, JsValue> {
        let rows = &self.transform_rows;
        let (ptr, len) = (rows.as_ptr() as usize as u32, rows.len() as u32);
        kiretsu_views(v, &wasm_bindgen::memory(), ptr, len)
    }

    fn fill_cells(&mut self) {
        if !self.cell_offsets.is_empty() {
            return;
        }
        let p = self.inner.pattern();
        let (poly, starts) = p.polygons();
        let points = p.points();
        self.cell_coords = poly
            .iter()
            .flat_map(|&k| [points[k as usize].x, points[k as usize].y])
            .collect();
        self.cell_offsets = starts.to_vec();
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
        Ok(Fracture {
            inner,
            cell_coords: Vec::new(),
            cell_offsets: Vec::new(),
            cell_bodies: Vec::new(),
            body_main: Vec::new(),
            segments: Vec::new(),
            whole_len: 0,
            whole_events: 0,
            tips: Vec::new(),
            items: Vec::new(),
            item_cells: Vec::new(),
            pixmap: None,
            renderer: Renderer::new(),
            transform_rows: Vec::new(),
            transforms: Vec::new(),
            copied_rows: Vec::new(),
        })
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

    /// The number of cells.
    #[wasm_bindgen(getter, js_name = cellCount)]
    pub fn cell_count(&self) -> u32 {
        self.inner.pattern().cells().len() as u32
    }

    /// The number of graph nodes.
    #[wasm_bindgen(getter, js_name = nodeCount)]
    pub fn node_count(&self) -> u32 {
        self.inner.pattern().node_count() as u32
    }

    /// The number of graph edges.
    #[wasm_bindgen(getter, js_name = edgeCount)]
    pub fn edge_count(&self) -> u32 {
        self.inner.pattern().edges().len() as u32
    }

    /// The number of bodies now (ids `0..bodyCount`).
    #[wasm_bindgen(getter, js_name = bodyCount)]
    pub fn body_count(&self) -> u32 {
        self.inner.body_count() as u32
    }

    /// The number of crack tips now.
    #[wasm_bindgen(getter, js_name = tipCount)]
    pub fn tip_count(&self) -> u32 {
        self.inner.tips().len() as u32
    }

    /// The number of crack tips still moving now.
    #[wasm_bindgen(getter, js_name = activeTipCount)]
    pub fn active_tip_count(&self) -> u32 {
        self.inner.tips().iter().filter(|t| t.moving).count() as u32
    }

    /// `[minX, minY, maxX, maxY]` of the outline (a copy).
    pub fn bounds(&self) -> Float64Array {
        let (min, max) = self.inner.pattern().outline().bounds();
        Float64Array::from(&[min.x, min.y, max.x, max.y][..])
    }

    /// The outline's points, flat x,y, counter-clockwise (a copy).
    pub fn outline(&self) -> Float64Array {
        let flat: Vec<f64> = self
            .inner
            .pattern()
            .outline()
            .points()
            .iter()
            .flat_map(|p| [p.x, p.y])
            .collect();
        Float64Array::from(&flat[..])
    }

    /// Every cell polygon (counter-clockwise), concatenated as flat x,y. Static, but a
    /// zero-copy view: valid until the next call that can allocate.
    #[wasm_bindgen(js_name = cellCoords)]
    pub fn cell_coords(&mut self) -> Float64Array {
        self.fill_cells();
        view_f64(&self.cell_coords)
    }

    /// `cellCount + 1` offsets into `cellCoords`, counted in points (x,y pairs): cell `c`
    /// is points `offsets[c]..offsets[c+1]`. A zero-copy view like `cellCoords`.
    #[wasm_bindgen(js_name = cellOffsets)]
    pub fn cell_offsets(&mut self) -> Uint32Array {
        self.fill_cells();
        view_u32(&self.cell_offsets)
    }

    /// The body id of every cell now. Zero-copy view, valid until the next call that can
    /// allocate.
    #[wasm_bindgen(js_name = cellBodies)]
    pub fn cell_bodies(&mut self) -> Uint32Array {
        let n = self.inner.pattern().cells().len() as u32;
        self.cell_bodies.clear();
        self.cell_bodies
            .extend((0..n).map(|c| self.inner.cell_body(c)));
        view_u32(&self.cell_bodies)
    }

    /// Per body: 1 if it is the main body now, else 0. Zero-copy view, valid until the
    /// next call that can allocate.
    #[wasm_bindgen(js_name = bodyMain)]
    pub fn body_main(&mut self) -> Uint8Array {
        let n = self.inner.body_count() as u32;
        self.body_main.clear();
        self.body_main
            .extend((0..n).map(|b| u8::from(self.inner.is_main(b))));
        view_u8(&self.body_main)
    }

    /// The cracks now, `x0, y0, x1, y1` per segment: whole cracked edges first, then the
    /// partial ones from a node to its tip. Zero-copy view, valid until the next call that
    /// can allocate.
    #[wasm_bindgen(js_name = crackSegments)]
    pub fn crack_segments(&mut self) -> Float64Array {
        if self.inner.events().len() < self.whole_events {
            self.forget_cracks();
        }
        let p = self.inner.pattern();
        let events = self.inner.events();
        // Whole cracks only accumulate while time moves forward: append the new ones.
        self.segments.truncate(self.whole_len);
        for ev in events.since(self.whole_events) {
            if let EventKind::EdgeCracked { edge, .. } = ev.kind {
                let [a, b] = p.edges()[edge as usize].nodes.map(|n| p.node(n));
                self.segments.extend([a.x, a.y, b.x, b.y]);
            }
        }
        self.whole_events = events.len();
        self.whole_len = self.segments.len();
        for (e, front) in self.inner.partial_edges() {
            let nodes = p.edges()[e as usize].nodes;
            for i in 0..2 {
                if front[i] > 0.0 {
                    let a = p.node(nodes[i]);
                    let b = a + (p.node(nodes[1 - i]) - a) * front[i];
                    self.segments.extend([a.x, a.y, b.x, b.y]);
                }
            }
        }
        view_f64(&self.segments)
    }

    /// The crack tips now, `x, y, moving` (1 or 0) per tip. Zero-copy view, valid until
    /// the next call that can allocate.
    pub fn tips(&mut self) -> Float64Array {
        self.tips.clear();
        for t in self.inner.tips() {
            self.tips
                .extend([t.pos.x, t.pos.y, if t.moving { 1.0 } else { 0.0 }]);
        }
        view_f64(&self.tips)
    }

    /// Every body now, by id (copies).
    #[wasm_bindgen(unchecked_return_type = "BodyInfo[]")]
    pub fn bodies(&mut self) -> Array {
        self.items.clear();
        self.item_cells.clear();
        for b in self.inner.bodies() {
            let start = self.item_cells.len() as f64;
            self.item_cells.extend_from_slice(&b.cells);
            let end = self.item_cells.len() as f64;
            let main = if b.main { 1.0 } else { 0.0 };
            let detached = b.detached_at.unwrap_or(f64::NAN);
            self.items.extend([
                b.area,
                b.centroid.x,
                b.centroid.y,
                main,
                detached,
                0.0,
                start,
                end,
            ]);
        }
        kiretsu_bodies(&self.items, &self.item_cells)
    }

    /// The events since the last call, in time order (after seeking back they replay as
    /// time passes them again).
    #[wasm_bindgen(js_name = drainEvents, unchecked_return_type = "KiretsuEvent[]")]
    pub fn drain_events(&mut self) -> Array {
        self.items.clear();
        self.item_cells.clear();
        for ev in self.inner.drain_events() {
            let item = match &ev.kind {
                EventKind::NodeReached { node, strike, pos } => [
                    0.0,
                    ev.time,
                    (*node).into(),
                    (*strike).into(),
                    pos.x,
                    pos.y,
                    0.0,
                    0.0,
                ],
                EventKind::EdgeCracked { edge, point } => [
                    1.0,
                    ev.time,
                    (*edge).into(),
                    0.0,
                    point.x,
                    point.y,
                    0.0,
                    0.0,
                ],
                EventKind::FragmentDetached {
                    body,
                    cells,
                    area,
                    centroid,
                } => {
                    let start = self.item_cells.len() as f64;
                    self.item_cells.extend_from_slice(cells);
                    let end = self.item_cells.len() as f64;
                    let id = (*body).into();
                    [2.0, ev.time, id, *area, centroid.x, centroid.y, start, end]
                }
            };
            self.items.extend(item);
        }
        kiretsu_events(&self.items, &self.item_cells)
    }

    /// The state as JSON, byte for byte what `kiretsu simulate` writes.
    #[wasm_bindgen(js_name = stateJson)]
    pub fn state_json(&self) -> String {
        crate::scenario::state_json(&self.inner)
    }

    /// Draws the current state (green main body, yellow fragments, dark cracks, tips as
    /// dots), the outline fitted into `width × height` pixels, y flipped. `transforms`
    /// moves bodies: rows of `body, dx, dy, angle` (turned by `angle` radians
    /// counter-clockwise about the body's centroid, then moved by `(dx, dy)`, world units);
    /// a body without a row stays in place. A `Float64Array` from `transformBuffer` is read
    /// in place; any other is copied once into that buffer (no allocation per frame).
    /// Returns RGBA bytes (opaque, so straight alpha as `ImageData` wants) as a zero-copy
    /// view, valid until the next call that can allocate. Throws, drawing nothing, for a
    /// bad size or a bad row.
    pub fn render(
        &mut self,
        width: u32,
        height: u32,
        #[wasm_bindgen(unchecked_optional_param_type = "Float64Array | null")] transforms: Option<
            JsValue,
        >,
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
        body_transforms(rows, self.inner.body_count(), &mut self.transforms)?;
        let reuse = matches!(&self.pixmap, Some(p) if p.width() == width && p.height() == height);
        if !reuse {
            self.pixmap = None; // free the old picture before making the new one
            self.pixmap = Pixmap::new(width, height);
            self.renderer = Renderer::new();
        }
        let Some(pixmap) = self.pixmap.as_mut() else {
            return Err(bad(format!("cannot make a {width}×{height} picture")));
        };
        let view = View::of(&self.inner, width, height);
        self.renderer.render_into(
            pixmap,
            &self.inner,
            &Style::default(),
            &view,
            &self.transforms,
        );
        Ok(view_clamped(pixmap.data()))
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
        self.transform_rows.resize(4 * rows as usize, 0.0);
        Ok(view_f64(&self.transform_rows))
    }
}

/// The most rows `transformBuffer` makes (a body per cell of the largest pattern).
const MAX_TRANSFORMS: usize = crate::MAX_CELLS as usize;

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
