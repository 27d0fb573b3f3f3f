//! Reading `FractureOptions` from a JS object, every field checked before the core sees
//! it (its TypeScript type is in `types.rs`).

use wasm_bindgen::prelude::*;

use js_sys::Float64Array;
use wasm_bindgen::JsCast;

use super::glue::bad;
use super::js::is_array;
use super::read::{
    describe, expect_number, length, object_of, pair, points, read, reason, too_many,
};
use super::refine::refine_option;
use crate::fracture::{Anchor, Model, Options};
use crate::sampling::Sampler;

/// The largest seed a JS number holds exactly.
const MAX_SEED: f64 = 9_007_199_254_740_992.0;

/// The known fields of `FractureOptions` (`step` is the deprecated name of `stepSize`).
const OPTION_FIELDS: [&str; 11] = [
    "cellSize", "seed", "sampler", "alpha", "beta", "gamma", "model", "stepSize", "step",
    "anchors", "refine",
];

/// Reads a `FractureOptions` object (`undefined` or `null` for all defaults).
pub(super) fn options(v: &JsValue) -> Result<Options, JsError> {
    let mut o = Options::default();
    if v.is_undefined() || v.is_null() {
        return Ok(o);
    }
    object_of(v, "the options", "an object", &OPTION_FIELDS, |key| {
        format!("unknown option {key}")
    })?;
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
    match (number("stepSize")?, number("step")?) {
        (Some(_), Some(_)) => {
            return Err(bad(
                "give option stepSize or its old name step, not both".into()
            ))
        }
        (Some(x), None) | (None, Some(x)) => o.step_size = x,
        (None, None) => {}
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
    if let Some(s) = field("sampler")? {
        o.sampler = s
            .as_string()
            .and_then(|name| Sampler::from_name(&name))
            .ok_or_else(|| {
                let names: Vec<String> = Sampler::ALL
                    .iter()
                    .map(|s| format!("'{}'", s.name()))
                    .collect();
                bad(format!(
                    "option sampler must be {}, got {}",
                    names.join(" or "),
                    describe(&s)
                ))
            })?;
    }
    if let Some(a) = field("anchors")? {
        o.anchors = anchors(&a)?;
    }
    if let Some(r) = field("refine")? {
        o.refine = refine_option(&r)?;
    }
    Ok(o)
}

/// The `anchors` option: a `Float64Array` of flat x,y points, or an array whose items are
/// each a point `[x, y]` or a polyline (an array of `[x, y]` points, or a `Float64Array` of
/// flat x,y). An item is a point when its first element is a number.
fn anchors(v: &JsValue) -> Result<Vec<Anchor>, JsError> {
    if v.is_instance_of::<Float64Array>() {
        let points = points(v, "the anchors", "anchor")?;
        return Ok(points.into_iter().map(Anchor::Point).collect());
    }
    let unreadable = |e: JsValue| bad(format!("cannot read the anchors: {}", reason(&e)));
    if !is_array(v).map_err(unreadable)? {
        return Err(bad(format!(
            "the anchors must be a Float64Array or an array of points [x, y] and polylines, got {}",
            describe(v)
        )));
    }
    let n = length(v, || "the anchors".into())?;
    too_many("the anchors", n)?;
    let mut out = Vec::new();
    let mut total = 0u32;
    for i in 0..n {
        let what = format!("anchor {i}");
        let a = read(v, &i.into(), || what.clone())?;
        let polyline = |a: &JsValue| -> Result<Anchor, JsError> {
            Ok(Anchor::Polyline(points(
                a,
                &what,
                &format!("{what} point"),
            )?))
        };
        let anchor = if a.is_instance_of::<Float64Array>() {
            polyline(&a)?
        } else if is_array(&a).unwrap_or(false) {
            let first = match length(&a, || what.clone())? {
                0 => JsValue::UNDEFINED,
                _ => read(&a, &0.into(), || what.clone())?,
            };
            if first.as_f64().is_some() {
                Anchor::Point(pair(&a, &what)?)
            } else {
                polyline(&a)?
            }
        } else {
            return Err(bad(format!(
                "{what} must be a point [x, y] or a polyline (an array of [x, y] points or a Float64Array), got {}",
                describe(&a)
            )));
        };
        total = total.saturating_add(match &anchor {
            Anchor::Point(_) => 1,
            Anchor::Polyline(points) => points.len() as u32,
        });
        too_many("the anchors", total)?;
        out.push(anchor);
    }
    Ok(out)
}
