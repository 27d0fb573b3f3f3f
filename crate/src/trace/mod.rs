//! Outlines traced from a sprite's alpha channel: the solid pixels as bits
//! (`bitmap`), marching squares over them (`march`), the crossings followed into rings
//! with their nesting and specks dropped (`rings`), and a simplification that keeps the
//! rings valid (`simplify`). The rules a caller sees are in [`outline_from_alpha`]'s docs.

mod bitmap;
mod march;
mod rings;
mod simplify;

use glam::DVec2;

use crate::error::Error;
use crate::sort::{f64_key, sort_by_key};

/// One island's outline: the outer ring (counter-clockwise, y up) first, then its holes
/// (clockwise), each ring a list of points without the first repeated at the end.
pub type Rings = Vec<Vec<[f64; 2]>>;

/// The most pixels an image to trace may have (4096 × 4096). Tracing needs a bit a pixel,
/// 20 bytes a contour crossing and about 40 more a crossing on a ring that is kept; an
/// image has at most two crossings a pixel (a checkerboard, whose rings are all specks).
pub const MAX_TRACE_PIXELS: u64 = 1 << 24;

/// The area, in pixels², under which a traced island or hole is a speck and dropped.
pub const MIN_TRACE_AREA: f64 = 4.0;

/// The largest island traced from an RGBA image (4 bytes a pixel, rows from the top, as
/// canvas `ImageData` holds them), ready for [`Fracture::new`](crate::Fracture::new): its
/// rings, outer first. The same as the first of [`islands_from_alpha`]; "largest" is by
/// area (the outer ring's less the holes').
///
/// - A pixel is **solid** when its alpha is at least `threshold` (0 makes every pixel
///   solid). The contours run at the alpha level `threshold − ½`, interpolated linearly
///   between pixel centres, so an anti-aliased edge is found to a fraction of a pixel; an
///   edge to outside the image is met at the image's border, so a solid pixel on the
///   border reaches it.
/// - Coordinates are pixels with **y up**, the engine's convention: the origin is the
///   image's bottom-left corner, so a `W × H` image's outline lies in `[0, W] × [0, H]`
///   and the texture rectangle `(0, 0, W, H)` maps the image back onto it.
/// - An **island** is a connected solid region (pixels touching only at a corner are
///   joined when the mean alpha of the four pixels around that corner is at least the
///   level). Its rings: the outer one counter-clockwise, then its holes clockwise, in
///   the order their tops are met from the image's top. An island inside another's hole
///   is an island of its own.
/// - **Specks**: an island or hole whose ring encloses less than [`MIN_TRACE_AREA`] (4
///   pixels², so a 2×2 block goes and a 3×3 one stays) is dropped, with whatever lies
///   inside it.
/// - **Simplification**: Douglas–Peucker within `tolerance` pixels (every traced contour
///   point lies within `tolerance` of its simplified ring), refused locally wherever a
///   shortcut would make a ring cross or touch itself or another ring, or pass over one.
///   The result: every ring a simple polygon of at least three points (no repeated point,
///   no crossing or touching edges), the holes strictly inside their outer ring and apart
///   from it and from each other. A tolerance of 0 drops only points on straight lines.
///
/// Errors: `width` or `height` 0, or more than [`MAX_TRACE_PIXELS`] pixels; an `rgba`
/// length other than `4 × width × height`; a NaN or negative `tolerance`; no solid
/// pixel; only specks.
pub fn outline_from_alpha(
    rgba: &[u8],
    width: u32,
    height: u32,
    threshold: u8,
    tolerance: f64,
) -> Result<Rings, Error> {
    islands_from_alpha(rgba, width, height, threshold, tolerance)?
        .into_iter()
        .next()
        .ok_or(Error::OnlySpecks {
            threshold,
            min_area: MIN_TRACE_AREA,
        })
}

/// Every island traced from an RGBA image, largest first (by area; equal areas in the
/// order their tops are met from the image's top), each as its rings, outer first — as
/// [`outline_from_alpha`] describes. The islands are simplified together, so they stay
/// apart from each other too: one traced inside another's hole stays inside it. The
/// list is never empty. Arguments and errors as [`outline_from_alpha`].
pub fn islands_from_alpha(
    rgba: &[u8],
    width: u32,
    height: u32,
    threshold: u8,
    tolerance: f64,
) -> Result<Vec<Rings>, Error> {
    check(rgba, width, height, tolerance)?;
    let (w, h) = (width as usize, height as usize);
    let solid = bitmap::Solid::new(rgba, w, h, threshold);
    if solid.crossings() == 0 {
        return Err(Error::NoSolidPixel { threshold });
    }
    let crossings = march::march(&solid, rgba, w, h, threshold)?;
    drop(solid);
    let traced = rings::rings(crossings, MIN_TRACE_AREA);
    let islands = islands(&traced.rings);
    if islands.is_empty() {
        return Err(Error::OnlySpecks {
            threshold,
            min_area: MIN_TRACE_AREA,
        });
    }
    let ranges: Vec<_> = traced.rings.iter().map(|r| r.points.clone()).collect();
    let keep = simplify::simplify(&traced.points, &ranges, tolerance);
    let ring = |r: usize| -> Vec<[f64; 2]> {
        traced.rings[r]
            .points
            .clone()
            .filter(|&i| keep[i])
            .map(|i| DVec2::to_array(&traced.points[i]))
            .collect()
    };
    Ok(islands
        .iter()
        .map(|island| island.rings.iter().map(|&r| ring(r)).collect())
        .collect())
}

fn check(rgba: &[u8], width: u32, height: u32, tolerance: f64) -> Result<(), Error> {
    let pixels = u64::from(width) * u64::from(height);
    if pixels == 0 || pixels > MAX_TRACE_PIXELS {
        return Err(Error::ImageSize {
            width,
            height,
            limit: MAX_TRACE_PIXELS,
        });
    }
    if rgba.len() as u64 != 4 * pixels {
        return Err(Error::RgbaLength {
            len: rgba.len(),
            width,
            height,
        });
    }
    if tolerance.is_nan() || tolerance < 0.0 {
        return Err(Error::BadTolerance { value: tolerance });
    }
    Ok(())
}

/// An island: its rings (indices into the traced rings), outer first, and its area.
struct Island {
    rings: Vec<usize>,
    area: f64,
}

/// The traced rings grouped into islands, largest first (a stable sort: ties stay in
/// the order of their outer rings).
fn islands(rings: &[rings::Ring]) -> Vec<Island> {
    let mut islands: Vec<Island> = Vec::new();
    // The outer ring's number of each island, ascending as the rings are.
    let mut outer_ids: Vec<u32> = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        if ring.area > 0.0 {
            outer_ids.push(ring.id);
            islands.push(Island {
                rings: vec![r],
                area: ring.area,
            });
        } else if let Some(Ok(i)) = ring.parent.map(|p| outer_ids.binary_search(&p)) {
            // A hole's outer ring encloses more than the hole, so it is no speck.
            islands[i].rings.push(r);
            islands[i].area += ring.area;
        }
    }
    sort_by_key(&mut islands, |i| u128::from(!f64_key(i.area)));
    islands
}
