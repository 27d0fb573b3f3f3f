//! Body geometry for JavaScript: `bodyOutline`, `convexParts`, `massProperties` and `mesh`
//! on the `Fracture` class, over the core's [`Geometry`] `body_` methods.
//!
//! Unlike the per-frame views, these return **fresh typed arrays** (copied out of wasm
//! memory by the JS below): a game keeps a fragment's colliders and mesh for as long as the fragment lives,
//! so they must never be detached by a later call nor change under it.
//!
//! The working memory (a [`Geometry`] and the output buffers) is one per module instance,
//! shared by every `Fracture`: wasm runs one call at a time, the `Geometry` re-checks which
//! pattern and which state it is given on every call, and what it remembers of one
//! object's cells is only a cost, never a wrong answer, for another. It keeps the size of
//! the largest object used.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use super::glue::{bad, js_error};
use super::js::{is_array, kiretsu_copy_f64};
use super::read::{describe, expect_number, id, length, read, reason, rect};
use super::Fracture;
use crate::error::Num;
use crate::{BodiesGeometry, Frame, Geometry, Mesh, Polygons, DEFAULT_MAX_VERTICES};

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/**
 * Polygons in flat arrays: polygon `i` is the points `offsets[i] .. offsets[i + 1]`, i.e.
 * `coords[2 * offsets[i] .. 2 * offsets[i + 1]]` as `x0, y0, x1, y1, …`. `offsets` has one
 * entry more than there are polygons, the first 0 (as `cellOffsets`). A polygon's last
 * point joins its first; none is repeated. Fresh copies, made for each call: they never
 * detach and share no memory with wasm or with other results.
 */
export interface Polygons {
  coords: Float64Array;
  offsets: Uint32Array;
}

/** A body's mass properties at unit density (scale `area` and `inertia` by a density). */
export interface MassProperties {
  /** The area: the mass at unit density. */
  area: number;
  /** The centroid, the centre of mass (world coordinates). */
  centroid: [number, number];
  /**
   * The polar second moment of area about the centroid (Ixx + Iyy): the moment of inertia
   * about an axis through the centroid, what a 2D physics engine calls angular inertia.
   */
  inertia: number;
}

/**
 * Triangles of one or more bodies, for WebGL, a PixiJS `Mesh` or a three.js
 * `BufferGeometry`. Vertex `k` is at `positions[2k], positions[2k + 1]` (world
 * coordinates) with texture coordinates `uvs[2k], uvs[2k + 1]`; `indices` holds three
 * vertex indices per triangle, counter-clockwise (y up), counted from the start of the
 * whole mesh. Body `bodies[i]` owns the indices `ranges[2i] .. ranges[2i] + ranges[2i + 1]`
 * (first index, index count) and vertices of its own (none is shared between bodies, so
 * each can move on its own). UVs map the rectangle asked for onto [0, 1]²: `u` grows with
 * x, `v` is 0 at the rectangle's top (largest y) and 1 at its bottom, so an image (top row
 * first) appears upright. Fresh copies, made for each call: they never detach and share
 * no memory with wasm or with other results.
 */
export interface BodyMesh {
  positions: Float64Array;
  uvs: Float32Array;
  indices: Uint32Array;
  /** Per body, in the order of `bodies`: its first index and its index count. */
  ranges: Uint32Array;
  /** The body ids, in mesh order. */
  bodies: Uint32Array;
}

/**
 * What a physics engine takes of many bodies, from one call: body `bodies[i]` has area
 * `area[i]`, centroid `centroids[2i], centroids[2i + 1]` and polar moment of area
 * `inertia[i]` (as `massProperties`), its convex parts are polygons `partStarts[i] ..
 * partStarts[i + 1]` of `parts` (as `convexParts`) and its outline rings polygons
 * `ringStarts[i] .. ringStarts[i + 1]` of `outlines` (as `bodyOutline`). Fresh copies.
 */
export interface BodiesGeometry {
  bodies: Uint32Array;
  area: Float64Array;
  centroids: Float64Array;
  inertia: Float64Array;
  parts: Polygons;
  partStarts: Uint32Array;
  outlines: Polygons;
  ringStarts: Uint32Array;
}
"#;

// The outputs are handed over as one object each, built by JS, which copies each array out
// of wasm memory into a new typed array (given as its byte address and length). Reading
// through views of the memory kept between calls and filling arrays of the exact size
// takes about half the time of `slice()` on a fresh view, which makes two arrays each.
#[wasm_bindgen(inline_js = r#"
let views = null;
function memoryViews(memory) {
  if (views === null || views.buffer !== memory.buffer) {
    const buffer = memory.buffer;
    views = { buffer, f64: new Float64Array(buffer), f32: new Float32Array(buffer), u32: new Uint32Array(buffer) };
  }
  return views;
}
function copyF64(from, at, n) {
  const out = new Float64Array(n);
  if (n > 32) out.set(from.subarray(at, at + n)); else for (let i = 0; i < n; i++) out[i] = from[at + i];
  return out;
}
function copyF32(from, at, n) {
  const out = new Float32Array(n);
  if (n > 32) out.set(from.subarray(at, at + n)); else for (let i = 0; i < n; i++) out[i] = from[at + i];
  return out;
}
function copyU32(from, at, n) {
  const out = new Uint32Array(n);
  if (n > 32) out.set(from.subarray(at, at + n)); else for (let i = 0; i < n; i++) out[i] = from[at + i];
  return out;
}
export function kiretsu_polygons(memory, coords, coordCount, offsets, offsetCount) {
  const v = memoryViews(memory);
  return { coords: copyF64(v.f64, coords >>> 3, coordCount), offsets: copyU32(v.u32, offsets >>> 2, offsetCount) };
}
export function kiretsu_bodies_geometry(memory, at) {
  const v = memoryViews(memory);
  const d = v.u32.subarray(at >>> 2, (at >>> 2) + 20);
  const polygons = (k) => ({ coords: copyF64(v.f64, d[k] >>> 3, d[k + 1]), offsets: copyU32(v.u32, d[k + 2] >>> 2, d[k + 3]) });
  return {
    bodies: copyU32(v.u32, d[0] >>> 2, d[1]), area: copyF64(v.f64, d[2] >>> 3, d[3]),
    centroids: copyF64(v.f64, d[4] >>> 3, d[5]), inertia: copyF64(v.f64, d[6] >>> 3, d[7]),
    parts: polygons(8), partStarts: copyU32(v.u32, d[12] >>> 2, d[13]),
    outlines: polygons(14), ringStarts: copyU32(v.u32, d[18] >>> 2, d[19]),
  };
}
export function kiretsu_mass(area, x, y, inertia) {
  return { area, centroid: [x, y], inertia };
}
export function kiretsu_mesh(memory, positions, positionCount, uvs, uvCount, indices, indexCount, ranges, rangeCount,
  bodies, bodyCount) {
  const v = memoryViews(memory);
  return {
    positions: copyF64(v.f64, positions >>> 3, positionCount), uvs: copyF32(v.f32, uvs >>> 2, uvCount),
    indices: copyU32(v.u32, indices >>> 2, indexCount), ranges: copyU32(v.u32, ranges >>> 2, rangeCount),
    bodies: copyU32(v.u32, bodies >>> 2, bodyCount),
  };
}
"#)]
extern "C" {
    /// A `Polygons` object holding copies of the `f64` coordinates and `u32` offsets at
    /// the given byte addresses of `memory`.
    fn kiretsu_polygons(
        memory: &JsValue,
        coords: u32,
        coord_count: u32,
        offsets: u32,
        offset_count: u32,
    ) -> JsValue;
    /// A `BodiesGeometry` object holding copies of the arrays whose byte addresses and
    /// lengths are the 20 `u32`s at byte `at` of `memory` (see `Scratch::batch_to_js`).
    fn kiretsu_bodies_geometry(memory: &JsValue, at: u32) -> JsValue;
    /// A `MassProperties` object.
    fn kiretsu_mass(area: f64, x: f64, y: f64, inertia: f64) -> JsValue;
    /// A `BodyMesh` object holding copies of the arrays at the given byte addresses of
    /// `memory` (positions `f64`, UVs `f32`, the rest `u32`).
    #[allow(clippy::too_many_arguments)]
    fn kiretsu_mesh(
        memory: &JsValue,
        positions: u32,
        position_count: u32,
        uvs: u32,
        uv_count: u32,
        indices: u32,
        index_count: u32,
        ranges: u32,
        range_count: u32,
        bodies: u32,
        body_count: u32,
    ) -> JsValue;
}

/// The byte address in wasm memory and the length of `items`, for the JS that copies them.
fn place<T>(items: &[T]) -> (u32, u32) {
    (items.as_ptr() as usize as u32, items.len() as u32)
}

/// The working memory of every geometry call.
#[derive(Default)]
struct Scratch {
    /// The module's memory, as JS sees it (taken on first use).
    memory: Option<JsValue>,
    geometry: Geometry,
    polygons: Polygons,
    mesh: Mesh,
    /// The mesh's UVs as `f32`, its ranges and its body ids, as `BodyMesh` has them.
    uvs: Vec<f32>,
    ranges: Vec<u32>,
    ids: Vec<u32>,
    batch: BodiesGeometry,
    /// The batch's mass properties as `BodiesGeometry` has them, and where each array is.
    area: Vec<f64>,
    centroids: Vec<f64>,
    inertia: Vec<f64>,
    descriptor: Vec<u32>,
}

impl Scratch {
    /// A `Polygons` object holding copies of `self.polygons`.
    fn polygons_to_js(&mut self) -> JsValue {
        let memory = self.memory.get_or_insert_with(wasm_bindgen::memory);
        let (coords, coord_count) = place(self.polygons.coords());
        let (offsets, offset_count) = place(&self.polygons.offsets);
        kiretsu_polygons(memory, coords, coord_count, offsets, offset_count)
    }

    /// A `BodiesGeometry` object holding copies of `self.batch`.
    fn batch_to_js(&mut self) -> JsValue {
        let b = &self.batch;
        self.area.clear();
        self.centroids.clear();
        self.inertia.clear();
        for m in &b.mass {
            self.area.push(m.area);
            self.centroids.extend([m.centroid.x, m.centroid.y]);
            self.inertia.push(m.inertia);
        }
        let places = [
            place(&b.bodies),
            place(&self.area),
            place(&self.centroids),
            place(&self.inertia),
            place(b.parts.coords()),
            place(&b.parts.offsets),
            place(&b.part_starts),
            place(b.outlines.coords()),
            place(&b.outlines.offsets),
            place(&b.ring_starts),
        ];
        self.descriptor.clear();
        self.descriptor
            .extend(places.iter().flat_map(|&(at, n)| [at, n]));
        let memory = self.memory.get_or_insert_with(wasm_bindgen::memory);
        kiretsu_bodies_geometry(memory, place(&self.descriptor).0)
    }
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::default();
}

/// Runs `op` with the working memory.
fn with_scratch<R>(op: impl FnOnce(&mut Scratch) -> Result<R, JsError>) -> Result<R, JsError> {
    SCRATCH.with(|s| match s.try_borrow_mut() {
        Ok(mut s) => op(&mut s),
        // A geometry call cannot run inside another (nothing in one calls back into JS).
        Err(_) => Err(bad("the body geometry is already being computed".into())),
    })
}

/// A body id: a JS number that is an integer `u32`.
fn body_id(v: &JsValue) -> Result<u32, JsError> {
    id(v, "the body id")
}

/// Body ids: a `Uint32Array`, or an array whose items are each a body id.
fn body_ids(v: &JsValue) -> Result<Vec<u32>, JsError> {
    let cannot = |e: JsValue| bad(format!("cannot read the bodies: {}", reason(&e)));
    let ids: Vec<u32> = if v.is_instance_of::<js_sys::Uint32Array>() {
        let copy = kiretsu_copy_f64(v).map_err(cannot)?;
        copy.to_vec().into_iter().map(|x| x as u32).collect()
    } else if is_array(v).map_err(cannot)? {
        let n = length(v, || "the bodies".into())?;
        if n > MAX_BODY_IDS {
            return Err(bad(format!(
                "the bodies must be at most {MAX_BODY_IDS} ids, got {n}"
            )));
        }
        (0..n)
            .map(|i| body_id(&read(v, &i.into(), || format!("body {i} of the list"))?))
            .collect::<Result<_, _>>()?
    } else {
        return Err(bad(format!(
            "the bodies must be a Uint32Array or an array of body ids, got {}",
            describe(v)
        )));
    };
    Ok(ids)
}

/// The most ids an array of bodies may list (more than any object has bodies; a
/// `Uint32Array` is as long as its memory allows).
const MAX_BODY_IDS: u32 = 1 << 24;

/// `maxVertices`: an integer ≥ 3, [`DEFAULT_MAX_VERTICES`] when absent.
fn max_vertices(v: Option<JsValue>) -> Result<usize, JsError> {
    let Some(v) = v else {
        return Ok(DEFAULT_MAX_VERTICES);
    };
    let x = expect_number(&v, || "maxVertices".into())?;
    if !(x.fract() == 0.0 && x >= 3.0) {
        return Err(bad(format!(
            "maxVertices must be an integer ≥ 3, got {}",
            Num(x)
        )));
    }
    Ok(x as usize) // beyond usize: no limit, which is what it asks for
}

/// The frame of convex parts: `'world'` (when absent) or `'centroid'`.
fn frame(v: Option<JsValue>) -> Result<Frame, JsError> {
    let Some(v) = v else {
        return Ok(Frame::World);
    };
    match v.as_string().as_deref() {
        Some("world") => Ok(Frame::World),
        Some("centroid") => Ok(Frame::Centroid),
        _ => Err(bad(format!(
            "the frame must be 'world' or 'centroid', got {}",
            describe(&v)
        ))),
    }
}

#[wasm_bindgen]
impl Fracture {
    /// The boundary of body `body` (an id of `cellBodies()` / `bodies()`) now, as rings in
    /// world coordinates: the outer ring counter-clockwise first, then any rings around
    /// holes, clockwise, so their signed areas sum to the body's area. Each ring is a
    /// simple polygon without flat vertices (rings may touch where the boundary pinches).
    /// Fresh copies. Throws for a body id the object does not have.
    #[wasm_bindgen(js_name = bodyOutline, unchecked_return_type = "Polygons")]
    pub fn js_body_outline(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] body: JsValue,
    ) -> Result<JsValue, JsError> {
        let body = body_id(&body)?;
        with_scratch(|s| {
            s.geometry
                .body_outline(&self.inner, body, &mut s.polygons)
                .map_err(js_error)?;
            Ok(s.polygons_to_js())
        })
    }

    /// Body `body` now as convex polygons of at most `maxVertices` corners (an integer ≥ 3,
    /// default 8: what Box2D and planck.js take), counter-clockwise and strictly convex,
    /// covering the body exactly without overlap: neighbouring cells merged while the
    /// union stays convex and within the limit, non-convex cells split. In world
    /// coordinates (`frame` `'world'`, the default) or relative to the body's centroid
    /// (`'centroid'`: a rigid body placed at `massProperties(body).centroid` takes them as
    /// they are). For Rapier's `ColliderDesc.convexPolyline` (one collider per part) or
    /// matter.js `Bodies.fromVertices`, with no hull or decomposition step. Fresh copies.
    /// Throws for a bad `maxVertices` or `frame`, or a body id the object does not have.
    #[wasm_bindgen(js_name = convexParts, unchecked_return_type = "Polygons")]
    pub fn js_convex_parts(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] body: JsValue,
        #[wasm_bindgen(js_name = maxVertices, unchecked_optional_param_type = "number")]
        max_vertices: Option<JsValue>,
        #[wasm_bindgen(unchecked_optional_param_type = "'world' | 'centroid'")] frame: Option<
            JsValue,
        >,
    ) -> Result<JsValue, JsError> {
        let body = body_id(&body)?;
        let max = self::max_vertices(max_vertices)?;
        let frame = self::frame(frame)?;
        with_scratch(|s| {
            s.geometry
                .body_convex_parts(&self.inner, body, max, frame, &mut s.polygons)
                .map_err(js_error)?;
            Ok(s.polygons_to_js())
        })
    }

    /// The area, centroid and polar second moment of area of body `body` now, at unit
    /// density; `area` and `centroid` are exactly those of `bodies()`. Throws for a body id
    /// the object does not have.
    #[wasm_bindgen(js_name = massProperties, unchecked_return_type = "MassProperties")]
    pub fn js_mass_properties(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] body: JsValue,
    ) -> Result<JsValue, JsError> {
        let body = body_id(&body)?;
        with_scratch(|s| {
            let m = s
                .geometry
                .body_mass_properties(&self.inner, body)
                .map_err(js_error)?;
            Ok(kiretsu_mass(m.area, m.centroid.x, m.centroid.y, m.inertia))
        })
    }

    /// The mass properties, convex parts and outline rings of each of `bodies` now (a
    /// `Uint32Array` or an array of body ids; every body in id order when omitted or
    /// `null`) in one call, as `massProperties`, `convexParts(body, maxVertices, frame)`
    /// and `bodyOutline` give them one body at a time: what a physics engine takes of the
    /// fragments a frame or a whole shattering breaks off. Fresh copies. Throws for bad
    /// ids, `maxVertices` or `frame`, or an id the object does not have.
    #[wasm_bindgen(js_name = bodiesGeometry, unchecked_return_type = "BodiesGeometry")]
    pub fn js_bodies_geometry(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "Uint32Array | number[] | null")]
        bodies: Option<JsValue>,
        #[wasm_bindgen(js_name = maxVertices, unchecked_optional_param_type = "number")]
        max_vertices: Option<JsValue>,
        #[wasm_bindgen(unchecked_optional_param_type = "'world' | 'centroid'")] frame: Option<
            JsValue,
        >,
    ) -> Result<JsValue, JsError> {
        let bodies = bodies
            .filter(|v| !v.is_undefined() && !v.is_null())
            .map(|v| body_ids(&v))
            .transpose()?;
        let max = self::max_vertices(max_vertices)?;
        let frame = self::frame(frame)?;
        with_scratch(|s| {
            s.geometry
                .bodies_geometry(&self.inner, bodies.as_deref(), max, frame, &mut s.batch)
                .map_err(js_error)?;
            Ok(s.batch_to_js())
        })
    }

    /// The triangles of body `body` now, or of every body (in id order) when it is omitted,
    /// with UVs mapping `uvRect` (`[minX, minY, maxX, maxY]`, as `bounds()` gives it;
    /// default: the object's bounds) onto [0, 1]². Fresh copies. Throws for a body id the
    /// object does not have, or a UV rectangle that is not 4 finite numbers with
    /// `minX < maxX` and `minY < maxY`.
    #[wasm_bindgen(js_name = mesh, unchecked_return_type = "BodyMesh")]
    pub fn js_mesh(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] body: Option<JsValue>,
        #[wasm_bindgen(
            js_name = uvRect,
            unchecked_optional_param_type = "[number, number, number, number] | Float64Array"
        )]
        uv_rect: Option<JsValue>,
    ) -> Result<JsValue, JsError> {
        let body = body.as_ref().map(body_id).transpose()?;
        let rect = rect(uv_rect, "the UV rectangle")?;
        with_scratch(|s| {
            s.geometry
                .body_mesh(&self.inner, body, rect, &mut s.mesh)
                .map_err(js_error)?;
            let m = &s.mesh;
            s.uvs.clear();
            s.uvs.extend(m.uvs.as_flattened().iter().map(|&x| x as f32));
            s.ranges.clear();
            s.ranges
                .extend(m.index_offsets.windows(2).flat_map(|w| [w[0], w[1] - w[0]]));
            s.ids.clear();
            match body {
                Some(b) => s.ids.push(b),
                None => s.ids.extend(0..m.body_count() as u32),
            }
            let memory = s.memory.get_or_insert_with(wasm_bindgen::memory);
            let (positions, position_count) = place(m.positions.as_flattened());
            let (uvs, uv_count) = place(&s.uvs);
            let (indices, index_count) = place(&m.indices);
            let (ranges, range_count) = place(&s.ranges);
            let (ids, id_count) = place(&s.ids);
            Ok(kiretsu_mesh(
                memory,
                positions,
                position_count,
                uvs,
                uv_count,
                indices,
                index_count,
                ranges,
                range_count,
                ids,
                id_count,
            ))
        })
    }
}
