//! Reading `FractureOptions` from a JS object, every field checked before the core sees
//! it (its TypeScript type is in `types.rs`).

use wasm_bindgen::prelude::*;

use super::glue::bad;
use super::js::{is_array, object_keys};
use super::read::{describe, expect_number, points, read, reason};
use crate::fracture::{Model, Options};

/// The largest seed a JS number holds exactly.
const MAX_SEED: f64 = 9_007_199_254_740_992.0;

/// The known fields of `FractureOptions`.
const OPTION_FIELDS: [&str; 8] = [
    "cellSize", "seed", "alpha", "beta", "gamma", "model", "step", "anchors",
];

/// Reads a `FractureOptions` object (`undefined` or `null` for all defaults).
pub(super) fn options(v: &JsValue) -> Result<Options, JsError> {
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
        o.anchors = points(&a, "the anchors", "anchor")?;
    }
    Ok(o)
}
