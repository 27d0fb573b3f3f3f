//! The one error type of the crate: every bad input is named in words.

use std::fmt;

/// Everything that can go wrong in kiretsu. Every variant names the offending input; a
/// call that returns an error has changed nothing.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// An input number is NaN or infinite. `what` names it ("outline point 3", "alpha", ...).
    NotFinite {
        /// The input that is not finite.
        what: String,
    },
    /// The outline has fewer than three points.
    TooFewPoints {
        /// How many points it has.
        count: usize,
    },
    /// Two outline points are the same.
    RepeatedPoint {
        /// The first index of the repeated point.
        first: usize,
        /// The second index of the repeated point.
        second: usize,
    },
    /// The outline encloses no area (collinear or degenerate points).
    ZeroArea,
    /// An outline coordinate is beyond what the triangulation's exact predicates take
    /// ([`spade::MAX_ALLOWED_VALUE`], 2²⁰¹ ≈ 3.2e60).
    CoordinateTooLarge {
        /// The coordinate ("outline point 2 x").
        what: String,
        /// Its value.
        value: f64,
    },
    /// The outline is too small for the triangulation's exact predicates: its sites'
    /// coordinates would fall below [`spade::MIN_ALLOWED_VALUE`] (2⁻¹⁴² ≈ 1.8e-43).
    OutlineTooSmall {
        /// Its larger side (of the bounding box).
        extent: f64,
        /// The smallest extent taken.
        min: f64,
    },
    /// Two outline edges cross or overlap.
    SelfIntersecting {
        /// The first edge (from point `first` to `first + 1`).
        first: usize,
        /// The second edge.
        second: usize,
    },
    /// A hole of the outline is not a valid ring: `error` says why, as it would for the
    /// outer ring ([`TooFewPoints`](Error::TooFewPoints),
    /// [`RepeatedPoint`](Error::RepeatedPoint), [`ZeroArea`](Error::ZeroArea),
    /// [`SelfIntersecting`](Error::SelfIntersecting), with point and edge numbers within
    /// the hole).
    BadHole {
        /// The hole's ring number (1 for the first hole; ring 0 is the outer ring).
        hole: usize,
        /// What is wrong with it.
        error: Box<Error>,
    },
    /// Two rings of the outline cross or touch (holes must lie strictly inside the outer
    /// ring, apart from it and from each other).
    RingsTouch {
        /// The first ring (0 for the outer ring).
        first: usize,
        /// The second ring, a hole, after `first`.
        second: usize,
    },
    /// A hole of the outline is not inside the outer ring.
    HoleOutside {
        /// The hole's ring number.
        hole: usize,
    },
    /// A hole of the outline lies inside another hole.
    HoleInHole {
        /// The hole's ring number.
        hole: usize,
        /// The hole around it.
        other: usize,
    },
    /// The cell size is not a positive number.
    BadCellSize {
        /// The value given.
        value: f64,
    },
    /// The pattern would have more cells than [`MAX_CELLS`](crate::MAX_CELLS).
    TooManyCells {
        /// About how many cells the outline and cell size would make.
        estimated: u64,
        /// The limit.
        limit: u64,
    },
    /// The outline fills so little of its bounding box that the sampler's grid over the
    /// box would exceed [`MAX_GRID`](crate::MAX_GRID) squares, though the pattern
    /// itself would be within the cell limit.
    GridTooLarge {
        /// About how many squares the grid would have.
        squares: u64,
        /// The limit.
        limit: u64,
        /// About how many cells the pattern would have.
        cells: u64,
    },
    /// A material parameter (alpha, beta or gamma) is not a positive number.
    BadMaterial {
        /// "alpha", "beta" or "gamma".
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The step size Δd is not a positive number.
    BadStepSize {
        /// The value given.
        value: f64,
    },
    /// A strike direction of zero length (or not finite).
    ZeroDirection,
    /// A strike reach that is NaN or not positive.
    BadReach {
        /// The value given.
        value: f64,
    },
    /// Propagating by `distance` from `time` would pass the largest finite time.
    TimeOverflow {
        /// The time now.
        time: f64,
        /// The distance asked for.
        distance: f64,
    },
    /// A propagation distance or seek time that is negative or NaN.
    BadTime {
        /// What it was for ("seek time", "propagation distance").
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A point (strike or anchor) lies outside the object: farther than
    /// [`SURFACE_TOLERANCE`](crate::SURFACE_TOLERANCE) cell sizes outside its outer ring,
    /// or inside a hole off its rim.
    Outside {
        /// What the point was for ("strike", "anchor 2").
        what: String,
        /// Its x coordinate.
        x: f64,
        /// Its y coordinate.
        y: f64,
    },
    /// A strike on a moved body whose point, mapped back through the body's transform,
    /// lies neither on the body nor within the surface tolerance of it.
    NotOnBody {
        /// The body.
        body: u32,
        /// The point's x coordinate as given (world).
        x: f64,
        /// Its y coordinate.
        y: f64,
    },
    /// An anchor polyline with fewer than two points.
    ShortAnchor {
        /// Which anchor.
        index: usize,
        /// How many points it has.
        count: usize,
    },
    /// An anchor polyline that touches no cell of the object.
    AnchorMisses {
        /// Which anchor.
        index: usize,
    },
    /// The pattern could not be built consistently (a numerically degenerate site set).
    Pattern {
        /// What went wrong.
        message: String,
    },
    /// A scenario file could not be read or parsed.
    Scenario {
        /// What is wrong, with the position in the file where known.
        message: String,
    },
    /// An image to trace has no pixel, or more than the limit
    /// ([`MAX_TRACE_PIXELS`](crate::MAX_TRACE_PIXELS)).
    ImageSize {
        /// Its width in pixels.
        width: u32,
        /// Its height in pixels.
        height: u32,
        /// The most pixels taken.
        limit: u64,
    },
    /// An RGBA buffer whose length is not 4 bytes per pixel of its image.
    RgbaLength {
        /// The buffer's length in bytes.
        len: usize,
        /// The image's width in pixels.
        width: u32,
        /// The image's height in pixels.
        height: u32,
    },
    /// A simplification tolerance that is NaN or negative.
    BadTolerance {
        /// The value given.
        value: f64,
    },
    /// No pixel of the image is solid (alpha at or above the threshold): nothing to trace.
    NoSolidPixel {
        /// The alpha threshold.
        threshold: u8,
    },
    /// The image's solid pixels form only specks, which tracing drops
    /// ([`MIN_TRACE_AREA`](crate::MIN_TRACE_AREA)): nothing to trace.
    OnlySpecks {
        /// The alpha threshold.
        threshold: u8,
        /// The smallest area an island keeps, in pixels².
        min_area: f64,
    },
    /// Memory for tracing an image could not be had.
    OutOfMemory {
        /// What it was for ("the image's contours").
        what: &'static str,
        /// How many bytes were asked for.
        bytes: u64,
    },
    /// A convex-part vertex limit below 3 (no polygon has fewer corners).
    BadMaxVertices {
        /// The value given.
        value: usize,
    },
    /// A body's cell list is empty.
    EmptyBody,
    /// A cell id that the pattern does not have.
    NoSuchCell {
        /// The id given.
        cell: u32,
        /// How many cells the pattern has (ids `0..count`).
        count: usize,
    },
    /// A body's cell list names a cell twice.
    RepeatedCell {
        /// The cell.
        cell: u32,
    },
    /// A body id that the object does not have now.
    NoSuchBody {
        /// The id given.
        body: u32,
        /// How many bodies there are now (ids `0..count`).
        count: usize,
    },
    /// A UV rectangle that is not finite or has no area.
    BadUvRect {
        /// Its lower corner (x, y) as given.
        min: [f64; 2],
        /// Its upper corner.
        max: [f64; 2],
    },
    /// A texture's image with a side of no pixel, or longer than the limit
    /// ([`MAX_TEXTURE_SIDE`](crate::render::MAX_TEXTURE_SIDE)).
    TextureSize {
        /// Its width in pixels.
        width: u32,
        /// Its height in pixels.
        height: u32,
        /// The longest side taken.
        limit: u32,
    },
    /// A texture rectangle that is not finite or has no area.
    BadTextureRect {
        /// Its lower corner (x, y) as given.
        min: [f64; 2],
        /// Its upper corner.
        max: [f64; 2],
    },
    /// Bytes that are not a baked pattern [`Pattern::from_bytes`](crate::Pattern::from_bytes)
    /// can load: not the format, another version, cut short, or a pattern that breaks one
    /// of its rules.
    BadPatternBytes {
        /// Where in the bytes it went wrong.
        offset: usize,
        /// What is wrong there.
        reason: String,
    },
    /// A strike id the object does not have.
    NoSuchStrike {
        /// The id given.
        strike: u32,
        /// How many strikes are recorded (ids `0..count`).
        count: usize,
    },
    /// A refinement factor outside (0, 1).
    BadRefineFactor {
        /// The value given.
        value: f64,
    },
    /// A refinement floor (the smallest cell size) that is not a positive number.
    BadRefineFloor {
        /// The value given.
        value: f64,
    },
    /// A refinement depth beyond [`MAX_REFINE_DEPTH`](crate::MAX_REFINE_DEPTH).
    RefineDepthLimit {
        /// The depth asked for.
        value: u32,
        /// The deepest taken.
        limit: u32,
    },
    /// A refinement asked of an object made without the `refine` option.
    RefineOff,
    /// A refinement of an object already at its options' deepest level.
    RefineTooDeep {
        /// The object's depth.
        depth: u32,
        /// The deepest its options allow.
        max_depth: u32,
    },
    /// A refinement whose cell size would fall below the options' floor.
    RefineBelowFloor {
        /// The cell size it would have.
        cell_size: f64,
        /// The smallest the options allow.
        min_cell_size: f64,
    },
    /// A body whose outline is no valid object outline (its boundary pinches at a point,
    /// so its rings touch): `error` says how.
    Unrefinable {
        /// The body.
        body: u32,
        /// What the outline's checks found.
        error: Box<Error>,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The messages in four parts, by what was given.
        outline(self, f)
            .or_else(|| object(self, f))
            .or_else(|| image(self, f))
            .or_else(|| body(self, f))
            .or_else(|| refine(self, f))
            .unwrap_or_else(|| unreachable!("every error has a message"))
    }
}

/// The message of an error about an outline and its rings; `None` for the others.
fn outline(e: &Error, f: &mut fmt::Formatter<'_>) -> Option<fmt::Result> {
    Some(match e {
        Error::NotFinite { what } => write!(f, "{what} is not a finite number"),
        Error::TooFewPoints { count } => {
            write!(f, "the outline needs at least 3 points, it has {count}")
        }
        Error::RepeatedPoint { first, second } => {
            write!(f, "outline points {first} and {second} are the same point")
        }
        Error::ZeroArea => write!(f, "the outline encloses no area"),
        Error::CoordinateTooLarge { what, value } => write!(
            f,
            "{what} is {}, beyond ±3.2e60 (2^201), the largest the triangulation can take",
            Num(*value)
        ),
        Error::OutlineTooSmall { extent, min } => write!(
            f,
            "the outline is too small to triangulate: it spans {}, at least {} is needed",
            Num(*extent),
            Num(*min)
        ),
        Error::SelfIntersecting { first, second } => write!(
            f,
            "the outline intersects itself: edge {first} crosses edge {second}"
        ),
        Error::BadHole { hole, error } => match **error {
            Error::TooFewPoints { count } => {
                write!(f, "hole {hole} needs at least 3 points, it has {count}")
            }
            Error::RepeatedPoint { first, second } => write!(
                f,
                "points {first} and {second} of hole {hole} are the same point"
            ),
            Error::ZeroArea => write!(f, "hole {hole} encloses no area"),
            Error::SelfIntersecting { first, second } => write!(
                f,
                "hole {hole} intersects itself: edge {first} crosses edge {second}"
            ),
            ref other => write!(f, "hole {hole}: {other}"),
        },
        Error::RingsTouch { first: 0, second } => {
            write!(f, "hole {second} crosses or touches the outer ring")
        }
        Error::RingsTouch { first, second } => {
            write!(f, "holes {first} and {second} cross or touch")
        }
        Error::HoleOutside { hole } => {
            write!(f, "hole {hole} is not inside the outer ring")
        }
        Error::HoleInHole { hole, other } => write!(f, "hole {hole} lies inside hole {other}"),
        _ => return None,
    })
}

/// The message of an error about an object: its pattern (built or baked), material, strikes, times, anchors; a scenario; `None` for the others.
fn object(e: &Error, f: &mut fmt::Formatter<'_>) -> Option<fmt::Result> {
    Some(match e {
        Error::BadCellSize { value } => {
            write!(
                f,
                "the cell size must be a positive number, got {}",
                Num(*value)
            )
        }
        Error::TooManyCells { estimated, limit } => {
            let about = if *estimated == u64::MAX {
                "more than 1.8e19".to_string() // the estimate saturated
            } else {
                format!("about {estimated}")
            };
            write!(
                f,
                "the cell size is too small: the pattern would have {about} cells, \
                 more than the limit of {limit}"
            )
        }
        Error::GridTooLarge {
            squares,
            limit,
            cells,
        } => write!(
            f,
            "the outline's bounding box is too large for the cell size: the sampler's grid \
             over it would have about {squares} squares, more than the limit of {limit} \
             (the pattern itself would have about {cells} cells)"
        ),
        Error::BadMaterial { name, value } => {
            write!(f, "{name} must be a positive number, got {}", Num(*value))
        }
        Error::BadStepSize { value } => {
            write!(
                f,
                "the step size Δd must be a positive number, got {}",
                Num(*value)
            )
        }
        Error::ZeroDirection => {
            write!(f, "the strike direction must be a non-zero, finite vector")
        }
        Error::BadReach { value } => {
            write!(
                f,
                "the reach must be a positive number (or none), got {}",
                Num(*value)
            )
        }
        Error::TimeOverflow { time, distance } => write!(
            f,
            "propagating {} from time {} would pass the largest time, {}",
            Num(*distance),
            Num(*time),
            Num(f64::MAX)
        ),
        Error::BadTime { what, value } => {
            write!(
                f,
                "the {what} must be a finite number ≥ 0, got {}",
                Num(*value)
            )
        }
        Error::Outside { what, x, y } => write!(
            f,
            "the {what} point ({}, {}) is outside the object",
            Num(*x),
            Num(*y)
        ),
        Error::NotOnBody { body, x, y } => write!(
            f,
            "the strike point ({}, {}) is not on body {body} where its transform puts it",
            Num(*x),
            Num(*y)
        ),
        Error::ShortAnchor { index, count } => write!(
            f,
            "anchor {index} must be a point or a polyline of at least 2 points, got {count} point{}",
            if *count == 1 { "" } else { "s" }
        ),
        Error::AnchorMisses { index } => {
            write!(f, "anchor {index} touches no cell of the object")
        }
        Error::Pattern { message } => write!(f, "could not build the pattern: {message}"),
        Error::Scenario { message } => write!(f, "bad scenario: {message}"),
        Error::BadPatternBytes { offset, reason } => {
            write!(f, "not a baked pattern this build can load: at byte {offset}, {reason}")
        }
        _ => return None,
    })
}

/// The message of an error about an image to trace, and memory; `None` for the others.
fn image(e: &Error, f: &mut fmt::Formatter<'_>) -> Option<fmt::Result> {
    Some(match e {
        Error::ImageSize {
            width,
            height,
            limit,
        } => {
            if *width == 0 || *height == 0 {
                write!(f, "the image is {width}×{height} pixels: it has no pixel")
            } else {
                write!(
                    f,
                    "the image is {width}×{height} = {} pixels, more than the limit of {limit}",
                    u64::from(*width) * u64::from(*height)
                )
            }
        }
        Error::RgbaLength { len, width, height } => write!(
            f,
            "the RGBA buffer has {len} bytes, a {width}×{height} image needs 4 × {width} × \
             {height} = {}",
            4 * u64::from(*width) * u64::from(*height)
        ),
        Error::BadTolerance { value } => write!(
            f,
            "the tolerance must be a number of pixels ≥ 0, got {}",
            Num(*value)
        ),
        Error::NoSolidPixel { threshold } => write!(
            f,
            "no pixel of the image has alpha ≥ {threshold}: there is nothing to trace"
        ),
        Error::OnlySpecks {
            threshold,
            min_area,
        } => write!(
            f,
            "the pixels with alpha ≥ {threshold} form only specks of under {} pixels², \
             which tracing drops: there is nothing to trace",
            Num(*min_area)
        ),
        Error::OutOfMemory { what, bytes } => {
            write!(
                f,
                "not enough memory for {what}: {bytes} bytes were asked for"
            )
        }
        _ => return None,
    })
}

/// The message of an error about a body's geometry, and a texture; `None` for the others.
fn body(e: &Error, f: &mut fmt::Formatter<'_>) -> Option<fmt::Result> {
    Some(match e {
        Error::BadMaxVertices { value } => {
            write!(f, "max_vertices must be at least 3, got {value}")
        }
        Error::EmptyBody => write!(f, "the body has no cells"),
        Error::NoSuchCell { cell, count } => write!(
            f,
            "cell {cell} does not exist: the pattern has {count} cells (ids 0 to {})",
            count.saturating_sub(1)
        ),
        Error::RepeatedCell { cell } => {
            write!(f, "cell {cell} is listed twice in the body's cells")
        }
        Error::NoSuchBody { body, count } => match count {
            1 => write!(f, "body {body} does not exist: there is 1 body now (id 0)"),
            _ => write!(
                f,
                "body {body} does not exist: there are {count} bodies now (ids 0 to {})",
                count.saturating_sub(1)
            ),
        },
        Error::BadUvRect { min, max } => write!(
            f,
            "the UV rectangle must be finite with a positive width and height, got ({}, {}) to ({}, {})",
            Num(min[0]),
            Num(min[1]),
            Num(max[0]),
            Num(max[1])
        ),
        Error::TextureSize {
            width,
            height,
            limit,
        } => write!(
            f,
            "the texture's image is {width}×{height} pixels: each side must be 1 to {limit} pixels"
        ),
        Error::BadTextureRect { min, max } => {
            let [x0, y0, x1, y1] = [min[0], min[1], max[0], max[1]].map(Num);
            write!(
                f,
                "the texture rectangle must be finite with a positive width and height, \
                 got ({x0}, {y0}) to ({x1}, {y1})"
            )
        }
        _ => return None,
    })
}

/// The message of an error about refining an object; `None` for the others.
fn refine(e: &Error, f: &mut fmt::Formatter<'_>) -> Option<fmt::Result> {
    Some(match e {
        Error::BadRefineFactor { value } => write!(
            f,
            "the refinement factor must be a number between 0 and 1 (both excluded), got {}",
            Num(*value)
        ),
        Error::BadRefineFloor { value } => write!(
            f,
            "the refinement's smallest cell size must be a positive number, got {}",
            Num(*value)
        ),
        Error::RefineDepthLimit { value, limit } => write!(
            f,
            "the refinement's depth must be at most {limit}, got {value}"
        ),
        Error::NoSuchStrike { strike, count } => match count {
            0 => write!(f, "strike {strike} does not exist: there are no strikes"),
            1 => write!(
                f,
                "strike {strike} does not exist: there is 1 strike (id 0)"
            ),
            _ => write!(
                f,
                "strike {strike} does not exist: there are {count} strikes (ids 0 to {})",
                count - 1
            ),
        },
        Error::RefineOff => write!(
            f,
            "this object cannot be refined: it was made without the refine option"
        ),
        Error::RefineTooDeep { depth, max_depth } => write!(
            f,
            "this object is at refinement depth {depth}, the deepest its options allow \
             (max depth {max_depth})"
        ),
        Error::RefineBelowFloor {
            cell_size,
            min_cell_size,
        } => write!(
            f,
            "refining would make cells of size {}, below the smallest allowed ({})",
            Num(*cell_size),
            Num(*min_cell_size)
        ),
        Error::Unrefinable { body, error } => {
            write!(
                f,
                "body {body} cannot be refined: its outline is invalid ({error})"
            )
        }
        _ => return None,
    })
}

impl std::error::Error for Error {}

/// A number as a message shows it: plain when of everyday size, in exponent form when huge
/// or tiny (`1e300`, not 301 digits), infinity as `∞` (not Rust's `inf` or JS's `Infinity`).
pub(crate) struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == f64::INFINITY {
            // Rust writes `inf`, JavaScript `Infinity`: the sign reads the same in both.
            f.write_str(if self.0 > 0.0 { "∞" } else { "-∞" })
        } else if a.is_finite() && a != 0.0 && !(1e-6..1e16).contains(&a) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// Checks that `value` is finite, naming it in the error.
pub(crate) fn finite(value: f64, what: impl FnOnce() -> String) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NotFinite { what: what() })
    }
}
