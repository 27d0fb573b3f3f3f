//! Errors handed to JavaScript. A call into the bindings returns `Result<_, JsError>`:
//! its `Err` becomes a thrown JS `Error` with the message, after the call has changed
//! nothing. Panics are kept out rather than caught (a panic in wasm aborts the instance,
//! and every later call on the object fails with "recursive use of an object detected"):
//! every JS value is checked before it reaches the core, and the core returns errors for
//! bad input instead of panicking.

use wasm_bindgen::prelude::*;

use crate::error::Error;

/// A core error as a JS `Error` with its words.
pub(super) fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// A JS `Error` with `message`.
pub(super) fn bad(message: String) -> JsError {
    JsError::new(&message)
}
