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
//! `crackEdges`, `crackBodies`, `tips`, `render`) and the static geometry (`cellCoords`,
//! `cellOffsets`) return typed arrays that look straight into buffers kept inside the
//! wrapper. Growing wasm memory detaches every view of it, and a refilled buffer no longer
//! holds what an older view showed. So the first of those views asked for after a change
//! fills them all (`frame.rs`), and they stay valid together until the next change or a
//! call that makes something new (`render`, copies, another object): the class docs say
//! which. Copy (`.slice()`) what must live longer.

mod baked; // baked patterns: bytes from a pattern, an object from bytes
mod cells; // the cells' polygons and bodies as zero-copy views
mod cracks; // `crackSegments` and `tips`: the crack front, whole cracks kept between frames
mod events; // `drainEvents` and `bodies`: items handed to JS as flat numbers
mod fracture; // the exported `Fracture` class: made from JS values, struck, moved in time
mod frame; // one frame's views made together, so no query of the frame detaches another's
mod geometry; // `bodyOutline`, `convexParts`, `massProperties`, `mesh`: body geometry as fresh arrays
mod glue; // core errors and bad JS values as thrown JS `Error`s; why no panic reaches JS
mod js; // the JS functions imported: inline helpers, and standard ones that may throw
mod options; // `FractureOptions` read from a JS object
mod queries; // counts, the outline, the state JSON: numbers and copies
mod read; // the caller's values read without a throw reaching wasm: numbers, points, ids
mod refine; // `refine`, `refineStruck`, `refineDebris`, `depth`: a body as a finer object of its own
#[cfg(feature = "render")]
mod render; // `render` and `transformBuffer`: the kept picture and the moved bodies
#[cfg(feature = "render")]
mod texture; // `setTexture`: the object's image drawn under the cells
mod trace; // `outlineFromAlpha` and `islandsFromAlpha`: rings traced from a sprite
mod types; // the TypeScript types of the JS objects taken and returned
mod views; // zero-copy typed-array views into wasm memory

pub use fracture::Fracture;
pub use trace::{islands_from_alpha, outline_from_alpha};
