//! Reading the caller's JS values so that no throw unwinds through wasm (see the module
//! docs): reads that can run the caller's code go through `Reflect` or an import marked
//! `catch`, and numbers must be numbers.

use glam::DVec2;
use js_sys::{ArrayBuffer, Float64Array, Reflect, Uint8Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::glue::bad;
use super::js::{is_array, kiretsu_copy_f64, kiretsu_copy_u8, object_keys};
use crate::error::Num;

/// The most points an outline or the anchors may have from JS: far beyond any real
/// outline, and it keeps a `length` of 2³² − 1 (a sparse array, a Proxy) from asking for
/// more memory than wasm has.
const MAX_POINTS: u32 = 1 << 24;

/// A short description of a JS value for error messages. It runs none of the caller's
/// code (no getters, no Proxy traps), so it cannot throw.
pub(super) fn describe(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        quoted(&s)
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

/// `s` in double quotes, escaped as JSON escapes it: with serde_json's escaper, which the
/// state JSON needs anyway (Rust's `{:?}` would bring its own and Unicode's tables of
/// printable characters, about 3.5 KB of the gzipped wasm).
pub(super) fn quoted(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| unreachable!("a string always serialises"))
}

/// Why reading a value failed: the thrown `Error`'s message, or the thrown value.
pub(super) fn reason(thrown: &JsValue) -> String {
    Reflect::get(thrown, &JsValue::from_str("message"))
        .ok()
        .and_then(|m| m.as_string())
        .unwrap_or_else(|| describe(thrown))
}

/// `v[key]`, or an error "cannot read WHAT: REASON" if that throws.
pub(super) fn read(
    v: &JsValue,
    key: &JsValue,
    what: impl FnOnce() -> String,
) -> Result<JsValue, JsError> {
    Reflect::get(v, key).map_err(|e| bad(format!("cannot read {}: {}", what(), reason(&e))))
}

/// `v.length` of a value known to be an array (a Proxy's trap may throw or lie).
pub(super) fn length(v: &JsValue, what: impl FnOnce() -> String) -> Result<u32, JsError> {
    let n = read(v, &JsValue::from_str("length"), what)?;
    Ok(n.as_f64().map_or(0, |n| n as u32))
}

/// A number argument: anything else (a string, `null`, `undefined`, an object) is an error
/// naming `what`, where JS would have converted it silently.
pub(super) fn expect_number(v: &JsValue, what: impl FnOnce() -> String) -> Result<f64, JsError> {
    v.as_f64()
        .ok_or_else(|| bad(format!("{} must be a number, got {}", what(), describe(v))))
}

/// Checks that `v` is an object, not an array, whose keys are all `fields`. `what` names
/// it in the messages (`cannot read {what}: …`, `{what} must be {expected}, got …`);
/// `unknown` says what a key outside `fields` is (`unknown option "x"`).
pub(super) fn object_of(
    v: &JsValue,
    what: &str,
    expected: &str,
    fields: &[&str],
    unknown: impl Fn(&str) -> String,
) -> Result<(), JsError> {
    let unreadable = |e: JsValue| bad(format!("cannot read {what}: {}", reason(&e)));
    if !v.is_object() || is_array(v).map_err(unreadable)? {
        return Err(bad(format!(
            "{what} must be {expected}, got {}",
            describe(v)
        )));
    }
    for key in object_keys(v).map_err(unreadable)?.iter() {
        let key = key.as_string().unwrap_or_default();
        if !fields.contains(&key.as_str()) {
            return Err(bad(format!(
                "{} (known: {})",
                unknown(&quoted(&key)),
                fields.join(", ")
            )));
        }
    }
    Ok(())
}

/// An id (a body's, a strike's): a JS number that is an integer `u32`; `what` names it
/// ("the body id"). Whether the object has it is the core's to say.
pub(super) fn id(v: &JsValue, what: &str) -> Result<u32, JsError> {
    let x = expect_number(v, || what.into())?;
    if !(x.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&x)) {
        return Err(bad(format!(
            "{what} must be an integer from 0 to 2^32 − 1, got {}",
            Num(x)
        )));
    }
    Ok(x as u32)
}

/// Refuses more than [`MAX_POINTS`] points; `what` names the whole, with its article.
pub(super) fn too_many(what: &str, n: u32) -> Result<(), JsError> {
    if n > MAX_POINTS {
        return Err(bad(format!(
            "{what} must have at most {MAX_POINTS} points, got {n}"
        )));
    }
    Ok(())
}

/// Points from a `Float64Array` of flat x,y pairs or an array of `[x, y]` pairs. `what`
/// names the whole with its article ("the outline", "hole 2"), `item` one point
/// ("outline point", "anchor").
pub(super) fn points(v: &JsValue, what: &str, item: &str) -> Result<Vec<[f64; 2]>, JsError> {
    if v.is_instance_of::<Float64Array>() {
        let copy =
            kiretsu_copy_f64(v).map_err(|e| bad(format!("cannot read {what}: {}", reason(&e))))?;
        too_many(what, copy.length() / 2)?;
        let flat = copy.to_vec();
        if flat.len() % 2 != 0 {
            return Err(bad(format!(
                "{what} must hold x,y pairs, but its Float64Array has an odd length {}",
                flat.len()
            )));
        }
        return Ok(flat.chunks_exact(2).map(|p| [p[0], p[1]]).collect());
    }
    let array = is_array(v).map_err(|e| bad(format!("cannot read {what}: {}", reason(&e))))?;
    if !array {
        return Err(bad(format!(
            "{what} must be a Float64Array or an array of [x, y] pairs, got {}",
            describe(v)
        )));
    }
    let n = length(v, || what.to_string())?;
    too_many(what, n)?;
    let mut out = Vec::new();
    for i in 0..n {
        let p = read(v, &i.into(), || format!("{item} {i}"))?;
        out.push(pair(&p, &format!("{item} {i}"))?);
    }
    Ok(out)
}

/// An `[x, y]` pair of numbers; `what` names it ("outline point 3").
pub(super) fn pair(p: &JsValue, what: &str) -> Result<[f64; 2], JsError> {
    let is_pair = is_array(p).unwrap_or(false);
    let len = if is_pair {
        length(p, || what.into())?
    } else {
        0
    };
    if len != 2 {
        let got = if is_pair {
            format!("an array of {len}")
        } else {
            describe(p)
        };
        return Err(bad(format!(
            "{what} must be an [x, y] pair of numbers, got {got}"
        )));
    }
    let x = read(p, &0.into(), || what.into())?;
    let y = read(p, &1.into(), || what.into())?;
    Ok([
        expect_number(&x, || format!("{what} x"))?,
        expect_number(&y, || format!("{what} y"))?,
    ])
}

/// A transform row `body, dx, dy, angle` from a `Float64Array` or an array of 4 numbers;
/// `what` names it ("the transform").
pub(super) fn row(v: &JsValue, what: &str) -> Result<[f64; 4], JsError> {
    const NAMES: [&str; 4] = ["body", "dx", "dy", "angle"];
    let numbers: Vec<f64> = if v.is_instance_of::<Float64Array>() {
        let copy =
            kiretsu_copy_f64(v).map_err(|e| bad(format!("cannot read {what}: {}", reason(&e))))?;
        if copy.length() != 4 {
            return Err(bad(format!(
                "{what} must be 4 numbers (body, dx, dy, angle), got a Float64Array of {}",
                copy.length()
            )));
        }
        copy.to_vec()
    } else if is_array(v).map_err(|e| bad(format!("cannot read {what}: {}", reason(&e))))? {
        let n = length(v, || what.into())?;
        if n != 4 {
            return Err(bad(format!(
                "{what} must be 4 numbers (body, dx, dy, angle), got an array of {n}"
            )));
        }
        let mut numbers = Vec::with_capacity(4);
        for (i, name) in NAMES.iter().enumerate() {
            let x = read(v, &(i as u32).into(), || what.into())?;
            numbers.push(expect_number(&x, || format!("{what}'s {name}"))?);
        }
        numbers
    } else {
        return Err(bad(format!(
            "{what} must be a Float64Array or an array of 4 numbers (body, dx, dy, angle), got {}",
            describe(v)
        )));
    };
    Ok([numbers[0], numbers[1], numbers[2], numbers[3]])
}

/// An outline from JS: one ring (a `Float64Array` of flat x,y pairs or an array of
/// `[x, y]` pairs), or an array of rings, each of those forms — the outer ring first,
/// then the holes. An array whose first item is a `Float64Array`, or an array whose own
/// first item is an array, is a list of rings.
pub(super) fn outline(v: &JsValue) -> Result<Vec<Vec<[f64; 2]>>, JsError> {
    if !v.is_instance_of::<Float64Array>() {
        let array =
            is_array(v).map_err(|e| bad(format!("cannot read the outline: {}", reason(&e))))?;
        if !array {
            return Err(bad(format!(
                "the outline must be a Float64Array, an array of [x, y] pairs or an array of \
                 rings, got {}",
                describe(v)
            )));
        }
        if is_list_of_rings(v)? {
            return rings(v);
        }
    }
    Ok(vec![points(v, "the outline", "outline point")?])
}

/// Whether the array `v` holds rings rather than points (see [`outline`]).
fn is_list_of_rings(v: &JsValue) -> Result<bool, JsError> {
    let first = read(v, &0.into(), || "outline point 0".into())?;
    if first.is_instance_of::<Float64Array>() {
        return Ok(true);
    }
    if !is_array(&first).unwrap_or(false) {
        return Ok(false);
    }
    let inner = read(&first, &0.into(), || "outline point 0".into())?;
    Ok(inner.is_instance_of::<Float64Array>() || is_array(&inner).unwrap_or(false))
}

/// The rings of the array `v`: the outer one, then the holes.
fn rings(v: &JsValue) -> Result<Vec<Vec<[f64; 2]>>, JsError> {
    let n = length(v, || "the outline".into())?;
    if n > MAX_POINTS {
        return Err(bad(format!(
            "the outline must have at most {MAX_POINTS} rings, got {n}"
        )));
    }
    let mut out = Vec::new();
    let mut total = 0u32;
    for r in 0..n {
        let ring = read(v, &r.into(), || format!("ring {r} of the outline"))?;
        let points = match r {
            0 => points(&ring, "the outer ring", "outline point")?,
            _ => points(&ring, &format!("hole {r}"), &format!("hole {r} point"))?,
        };
        total = total.saturating_add(points.len() as u32);
        too_many("the outline", total)?;
        out.push(points);
    }
    Ok(out)
}

/// A rectangle `[minX, minY, maxX, maxY]` (an array or a `Float64Array`, as `bounds()`
/// gives it) as its lower and upper corners; `None` when absent.
/// `what` names it with its article ("the UV rectangle"). Whether it is finite and has an
/// area is the core's to say.
pub(super) fn rect(v: Option<JsValue>, what: &str) -> Result<Option<(DVec2, DVec2)>, JsError> {
    let Some(v) = v else {
        return Ok(None);
    };
    let not_a_rect = |got: &str| {
        bad(format!(
            "{what} must be [minX, minY, maxX, maxY], got {got}"
        ))
    };
    let cannot = |e: JsValue| bad(format!("cannot read {what}: {}", reason(&e)));
    let numbers: Vec<f64> = if v.is_instance_of::<Float64Array>() {
        kiretsu_copy_f64(&v).map_err(cannot)?.to_vec()
    } else if is_array(&v).map_err(cannot)? {
        let n = length(&v, || what.into())?;
        if n != 4 {
            return Err(not_a_rect(&format!("an array of {n}")));
        }
        let mut out = Vec::with_capacity(4);
        for (i, name) in ["minX", "minY", "maxX", "maxY"].into_iter().enumerate() {
            let x = read(&v, &(i as u32).into(), || format!("{what}'s {name}"))?;
            out.push(expect_number(&x, || format!("{what}'s {name}"))?);
        }
        out
    } else {
        return Err(not_a_rect(&describe(&v)));
    };
    let &[min_x, min_y, max_x, max_y] = numbers.as_slice() else {
        return Err(not_a_rect(&format!("a Float64Array of {}", numbers.len())));
    };
    Ok(Some((DVec2::new(min_x, min_y), DVec2::new(max_x, max_y))))
}

/// An image as JS gives it: RGBA bytes (4 a pixel, rows from the top, as `ImageData.data`
/// holds them) and its sizes, read as far as JS types go (the sizes against the bytes are
/// the core's check).
pub(super) struct RgbaImage {
    pub bytes: Vec<u8>,
    pub width: u32,
    pub height: u32,
}

/// Reads an [`RgbaImage`]: the bytes a `Uint8Array` or `Uint8ClampedArray` (copied, so
/// nothing of the caller's runs), the sizes whole numbers of pixels.
pub(super) fn rgba_image(
    rgba: &JsValue,
    width: &JsValue,
    height: &JsValue,
) -> Result<RgbaImage, JsError> {
    if !(rgba.is_instance_of::<Uint8Array>() || rgba.is_instance_of::<Uint8ClampedArray>()) {
        return Err(bad(format!(
            "the RGBA pixels must be a Uint8Array or a Uint8ClampedArray (4 bytes a pixel), \
             got {}",
            describe(rgba)
        )));
    }
    let copy = kiretsu_copy_u8(rgba)
        .map_err(|e| bad(format!("cannot read the RGBA pixels: {}", reason(&e))))?;
    let size = |v: &JsValue, what: &str| -> Result<u32, JsError> {
        let x = expect_number(v, || format!("the {what}"))?;
        if x.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&x) {
            Ok(x as u32)
        } else {
            Err(bad(format!(
                "the {what} must be a whole number of pixels from 0 to {}, got {}",
                u32::MAX,
                describe(v)
            )))
        }
    };
    Ok(RgbaImage {
        width: size(width, "width")?,
        height: size(height, "height")?,
        bytes: copy.to_vec(),
    })
}
