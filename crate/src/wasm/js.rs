//! The JavaScript the bindings call: small helpers of their own (inline JS) and standard
//! functions that may throw, imported with `catch` so a throw comes back as an `Err`
//! instead of unwinding through wasm.

use js_sys::{Array, Float64Array, Uint8Array};
use wasm_bindgen::prelude::*;

// Events and bodies are built into JS objects by JS itself, from flat numbers the wrapper
// writes (one call instead of a property set per field): 10 numbers per event, 8 per body.
#[wasm_bindgen(inline_js = r#"
export function kiretsu_events(num, cells) {
  const out = new Array(num.length / 10);
  for (let i = 0, k = 0; k < num.length; i++, k += 10) {
    const time = num[k + 1];
    if (num[k] === 0) {
      out[i] = { kind: 'node_reached', time, node: num[k + 2], strike: num[k + 3], pos: [num[k + 4], num[k + 5]] };
    } else if (num[k] === 1) {
      out[i] = { kind: 'edge_cracked', time, edge: num[k + 2], point: [num[k + 4], num[k + 5]] };
    } else {
      out[i] = { kind: 'fragment_detached', time, body: num[k + 2], parent: num[k + 8], strike: num[k + 9],
        cells: cells.slice(num[k + 6], num[k + 7]), area: num[k + 3], centroid: [num[k + 4], num[k + 5]] };
    }
  }
  return out;
}
export function kiretsu_copy_f64(v) {
  return new Float64Array(v);
}
export function kiretsu_copy_u8(v) {
  return new Uint8Array(v);
}
export function kiretsu_view_u8(v) {
  return new Uint8Array(v.buffer, v.byteOffset, v.byteLength);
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
    pub(super) fn kiretsu_copy_f64(v: &JsValue) -> Result<Float64Array, JsValue>;
    /// `new Uint8Array(v)`: a plain copy of a byte array (`Uint8Array` or
    /// `Uint8ClampedArray`), as [`kiretsu_copy_f64`] copies numbers.
    #[wasm_bindgen(catch)]
    pub(super) fn kiretsu_copy_u8(v: &JsValue) -> Result<Uint8Array, JsValue>;
    /// A `Uint8Array` of our own over the bytes `Uint8Array` `v` views, so copying them
    /// runs nothing of the caller's (`v`'s getters may be a subclass's: a throw is caught).
    #[wasm_bindgen(catch)]
    pub(super) fn kiretsu_view_u8(v: &JsValue) -> Result<Uint8Array, JsValue>;
    /// Whether typed array `v` views `len` numbers at byte `ptr` of `memory` (its getters
    /// may be a Proxy's or a subclass's: a throw is caught).
    #[wasm_bindgen(catch)]
    pub(super) fn kiretsu_views(
        v: &JsValue,
        memory: &JsValue,
        ptr: u32,
        len: u32,
    ) -> Result<bool, JsValue>;
    /// `KiretsuEvent`s from 10 numbers each (kind 0/1/2, time, id, strike or area, x, y,
    /// start and end in `cells`, parent, strike); `cells` are the fragments' cells.
    pub(super) fn kiretsu_events(num: &[f64], cells: &[u32]) -> Array;
    /// `BodyInfo`s from 8 numbers each (area, centroid x, y, main 1/0, detached time, -,
    /// start and end in `cells`).
    pub(super) fn kiretsu_bodies(num: &[f64], cells: &[u32]) -> Array;
}

// Standard functions that throw for some values (a revoked Proxy, a trap that throws),
// imported with `catch` (see the module docs).
#[wasm_bindgen]
extern "C" {
    /// `Array.isArray(v)`.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    pub(super) fn is_array(v: &JsValue) -> Result<bool, JsValue>;
    /// `Object.keys(v)`.
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    pub(super) fn object_keys(v: &JsValue) -> Result<Array, JsValue>;
}
