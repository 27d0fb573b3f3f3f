//! Zero-copy typed-array views of buffers in wasm memory, and the rule that makes them
//! sound: a view is valid until the next call that can allocate.

use js_sys::{Float64Array, Uint32Array, Uint8Array};

/// A typed-array view of `buf` in wasm memory.
///
/// SAFETY (for every `view` call in this file): the view aliases `buf` without a borrow
/// the compiler can see, so the invariant is ours to keep and the caller's to respect:
/// **a view is valid until the next call that can allocate.** Every `buf` viewed is a
/// buffer owned by a [`Fracture`](super::Fracture) (or its pixmap) and is written, moved
/// or freed only by a later call into wasm: a method that refills it, `free()`, or any
/// allocation that grows the memory (which detaches the view: it reads as empty, never as
/// freed memory).
/// JS is single-threaded and cannot run while wasm runs, so between two calls the view
/// sees exactly the bytes the last call left. The module docs and the `.d.ts` tell JS to
/// fetch views again after any call and copy what must live longer.
#[allow(unsafe_code)]
pub(super) fn view_f64(buf: &[f64]) -> Float64Array {
    // SAFETY: see above — valid until the next call that can allocate.
    unsafe { Float64Array::view(buf) }
}

/// Like [`view_f64`], for `u32`.
#[allow(unsafe_code)]
pub(super) fn view_u32(buf: &[u32]) -> Uint32Array {
    // SAFETY: see `view_f64` — valid until the next call that can allocate.
    unsafe { Uint32Array::view(buf) }
}

/// Like [`view_f64`], for `u8`.
#[allow(unsafe_code)]
pub(super) fn view_u8(buf: &[u8]) -> Uint8Array {
    // SAFETY: see `view_f64` — valid until the next call that can allocate.
    unsafe { Uint8Array::view(buf) }
}

/// Like [`view_f64`], for clamped bytes (what `ImageData` takes). js-sys's own
/// `Uint8ClampedArray::view` hands back a plain `Uint8Array`, so this re-types a `u8` view
/// over the same bytes (no copy).
#[cfg(feature = "render")]
pub(super) fn view_clamped(buf: &[u8]) -> js_sys::Uint8ClampedArray {
    let bytes = view_u8(buf);
    js_sys::Uint8ClampedArray::new_with_byte_offset_and_length(
        &bytes.buffer(),
        bytes.byte_offset(),
        bytes.length(),
    )
}
