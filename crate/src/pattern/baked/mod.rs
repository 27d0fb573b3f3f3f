//! Baked patterns: a [`Pattern`] as bytes and back. A pattern takes a few hundred
//! milliseconds to build at 100k cells; baked (on the CLI, or in a worker) it loads in a
//! few milliseconds, and behaves exactly as the pattern it was baked from.
//!
//! # The format, version 2
//!
//! Little-endian throughout; every array's length comes before it. Only what cannot be
//! recomputed cheaply is stored: each cell's area and centroid and each edge's length
//! are recomputed from the points (by the same arithmetic as the builder's, so bit for
//! bit); the adjacency lists and grids are rebuilt; the rims (the surface nodes along
//! each ring, and the cells between) are walked from the polygons' sides that are no
//! edge, which also tells which nodes lie on the outline.
//!
//! | bytes | field |
//! | --- | --- |
//! | 4 | magic: `KPAT` |
//! | 4 | `u32` format version: 2 |
//! | 8 | `f64` cell size |
//! | 8 | `u64` seed |
//! | 4 | `u32` the sampler that drew the sites: 0 Bridson's, 1 darts |
//! | 4 | `u32` ring count `R` (the outer ring, then the holes) |
//! | 4 `R` | `u32` points per ring |
//! | 16 per point | the rings' points, `f64` x then y, ring after ring, as the outline stores them (the outer ring counter-clockwise, holes clockwise) |
//! | 4 | `u32` site count `S` |
//! | 16 `S` | the sites, `f64` x then y |
//! | 4 | `u32` node count `N` |
//! | 16 `N` | the nodes, `f64` x then y |
//! | 4 | `u32` cell count `C` |
//! | 4 `C` | `u32` each cell's site (non-decreasing) |
//! | 4 `C` | `u32` each cell's polygon length (≥ 3) |
//! | 4 per corner | `u32` the polygons' points, cell after cell, counter-clockwise: `0..N` a node, `N + k` the outline's corner `k` (rings in order) |
//! | 4 | `u32` edge count `E` |
//! | 16 `E` | per edge `u32`s: its two nodes, the cell on the left of the first → second, the cell on its right |
//!
//! Nothing follows the last edge. Version 1 is version 2 without the sampler's field
//! (its patterns were all drawn by Bridson's sampler); it still loads.
//!
//! # Loading untrusted bytes
//!
//! [`Pattern::from_bytes`] refuses bytes that break a rule of the format or of a pattern
//! with [`Error::BadPatternBytes`] (the byte where it went wrong, and why), never a panic:
//! every count is checked against the bytes that remain before anything is allocated (so
//! memory stays within a small multiple of the input's size, besides the grids the
//! outline and cell size call for, as large as building them would make: at most
//! [`MAX_GRID`](crate::MAX_GRID) squares), and against the limits of building (the cell
//! size as [`Pattern::new`] checks it, at most one site per square of the sampler's grid). What is loaded satisfies [`Pattern::check_invariants`], checked
//! in time linear in the input: the outline is valid and stored as the outline keeps it;
//! every number is finite, the sites within the outline's bounding box and the nodes near
//! it; every index is in range; no polygon repeats a point; every cell has positive area
//! and together they cover the outline's; every edge joins two distinct nodes at a
//! positive length, lies between two distinct cells, and runs along both their polygons
//! (forwards for the left one); every other side of a polygon is a piece of the outline,
//! and the pieces run round each ring once, through its corners in order. That suffices
//! for every query, strike and step to run as on a built pattern.

mod check; // what needs the whole pattern: edges along polygons, the rims, the areas
mod load; // reading the sections in order, each value checked as it is read
mod read; // the cursor: little-endian numbers, counts checked against what remains
mod write; // `Pattern::to_bytes`

use super::Pattern;
use crate::error::Error;
use crate::sampling::Sampler;

/// The first four bytes of a baked pattern.
const MAGIC: [u8; 4] = *b"KPAT";

/// The format version this build writes (it reads [`VERSION_1`] too).
const VERSION: u32 = 2;

/// The first version: no sampler field, every pattern drawn by Bridson's sampler.
const VERSION_1: u32 = 1;

/// The sampler field's codes: 0 Bridson's, 1 darts.
fn sampler_code(sampler: Sampler) -> u32 {
    match sampler {
        Sampler::Bridson => 0,
        Sampler::Darts => 1,
    }
}

impl Pattern {
    /// Loads a pattern from bytes [`Pattern::to_bytes`] wrote. The pattern behaves exactly
    /// as the one baked: the same cells, nodes and edges bit for bit, so the same strikes
    /// give the same states. Any other bytes give [`Error::BadPatternBytes`]; see
    /// `docs/baked-format.md` for the format and what is checked.
    pub fn from_bytes(bytes: &[u8]) -> Result<Pattern, Error> {
        let (mut pattern, layout) = load::load(bytes)?;
        check::check(&mut pattern, &layout)?;
        Ok(pattern)
    }
}
