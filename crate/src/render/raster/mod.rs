//! The renderer's own raster code: anti-aliased line masks, an exact-area filler and the
//! compositing of colours through them, for the many small shapes of a fracture picture.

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
    blend, div255, div255_lanes, gather, over, paint_run, premultiplied, spread,
};
pub(crate) use round::{ceil, ceil_div, floor, floor_i64};
