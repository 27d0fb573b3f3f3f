//! The renderer's own raster code: layers of anti-aliased lines in 8-bit coverage masks
//! (`lines`), an exact-area filler of closed loops (`area`), colours painted through the
//! layers eight pixels at a time (`composite`) in integer pixel arithmetic (`pixel`), and
//! clipping to the picture (`clip`) with libm-free floors and ceilings (`round`).
//!
//! Why not tiny-skia's own strokes and fills: a fracture picture is tens of thousands of
//! tiny shapes, and tiny-skia pays its pipeline per path and per span. For the same work,
//! counted in instructions (callgrind; release build, AMD EPYC): the 28,245 edges of the
//! render bench's 10k-cell pattern at 1280 × 720 as round-capped lines, 59 M here against
//! 179 M for tiny-skia's `stroke_path` of one path of them all at 0.8 pixels wide (its
//! hairlines), 75 M against 966 M at 1.8; the 10,268 cells of the playground's slab at
//! 980 × 690 filled one by one, as moved pieces are, 97 M against 341 M for `fill_path`.
//! The tests (`tests`) hold this code to tiny-skia's pictures of the same shapes.

mod area;
mod clip;
mod composite;
mod lines;
mod pixel;
mod round;
#[cfg(test)]
mod tests;

pub(crate) use area::Area;
pub(crate) use clip::Clip;
pub(crate) use composite::composite;
pub(crate) use lines::{Lines, Segment};
pub(crate) use pixel::{
    blend, div255, div255_lanes, gather, over, paint_run, premultiplied, scaled, spread,
};
pub(crate) use round::{ceil, ceil_div, floor, floor_i64};
