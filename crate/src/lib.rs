//! kiretsu (亀裂, "crack"): progressive 2D fracture.
//!
//! An outline becomes a Voronoi fracture [`Pattern`]; a [`Fracture`] object over it takes
//! strikes, and cracks advance along the pattern's edges over time — steered by the
//! strike's direction through the material's α, β, γ — until pieces break off.
//!
//! ```
//! use kiretsu::{Fracture, Options, Model};
//!
//! let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
//! let mut f = Fracture::new(&slab, &Options { cell_size: 20.0, seed: 7,
//!     model: Model::BreakPoints, step_size: 4.0, ..Options::default() })?;
//! f.strike([200.0, 195.0], [0.0, -1.0], None)?;   // at the top, downward (y up)
//! for _ in 0..20 {
//!     f.step();                                   // one frame: advance by Δd
//!     for event in f.drain_events() { /* play a sound, spawn dust ... */ let _ = event; }
//! }
//! assert!(!f.cracked_edges().is_empty());
//! # Ok::<(), kiretsu::Error>(())
//! ```
#![deny(unsafe_code)]
#![deny(rustdoc::broken_intra_doc_links)]
#![warn(missing_docs)]

mod error;
mod events;
mod fracture;
mod geometry;
mod grid;
mod nonmax;
mod outline;
mod pattern;
mod refine;
#[cfg(feature = "render")]
pub mod render;
mod rng;
mod sampling;
pub mod scenario;
mod sin_cos;
mod sort;
mod trace;
mod union_find;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::Error;
pub use events::{Event, EventKind};
pub use fracture::{
    Anchor, BodyInfo, EventIter, Events, Fracture, Material, Model, Options, Refine, StrikeInfo,
    Tip, MAX_REFINE_DEPTH, SURFACE_TOLERANCE,
};
pub use geometry::{
    BodiesGeometry, Frame, Geometry, MassProperties, Mesh, Polygons, DEFAULT_MAX_VERTICES,
};
pub use outline::{Outline, ToOutline, MIN_EXTENT};
pub use pattern::{Cell, Edge, Pattern, MAX_CELLS, MAX_GRID};
pub use refine::DEBRIS_RADIUS_PER_REACH;
pub use rng::Rng;
pub use sampling::Sampler;
pub use trace::{islands_from_alpha, outline_from_alpha, Rings, MAX_TRACE_PIXELS, MIN_TRACE_AREA};

/// The README's Rust example is compiled and run as a doctest, so it stays true (it draws
/// with the renderer).
#[cfg(all(doctest, feature = "render"))]
#[doc = include_str!("../../README.md")]
struct ReadmeDoctests;
