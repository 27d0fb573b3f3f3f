//! The renderer's own raster code: anti-aliased line masks, an exact-area filler and the
//! compositing of colours through them, for the many small shapes of a fracture picture.

mod clip;
mod round;

pub(crate) use clip::Clip;
pub(crate) use round::{ceil, ceil_div, floor, floor_i64};
