//! Errors handed to JavaScript: a call returns `Result<_, JsError>`, and its `Err` becomes
//! a thrown JS `Error` with the message. Panics are kept out rather than caught (a panic
//! aborts the instance): JS values are checked before they reach the core, and the core
//! returns errors for bad input instead of panicking.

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
