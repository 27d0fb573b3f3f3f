//! A fracture object: a pattern, a material, and the strikes that crack it over time
//! (SPEC §2–5).
//!
//! The state at world time `t` is a closed-form function of per-strike Dijkstra distances
//! (SPEC §3, "a design that fits"): a tip that left node `u` at `dist(u)` sits at fraction
//! `(t − dist(u)) / W(u→v)` along `u→v`. Dijkstra is lazy — advancing to `t` settles only
//! the nodes with `dist < t`, so the Dijkstra frontier *is* the crack front and a strike
//! costs O(1). Everything computed is stamped with its time, so looking at an earlier
//! time ([`Fracture::seek`] backwards) is a view, not a recomputation.

/// Anchors to cells: the cell at a point, the cells a polyline touches.
mod anchors;
/// A set of indices, one bit each.
mod bit_set;
/// Bodies: cracking an edge, and splitting a body when a crack closes a loop.
mod bodies;
/// Crack-time candidates, from the strikes that reached an edge's ends.
mod candidates;
/// The strikes' lazy Dijkstra.
mod dijkstra;
/// A strike's tentative distances and settled nodes.
mod distances;
/// Writing the event log in order.
mod event_log;
/// The log read as events.
mod event_view;
/// The crack graph laid out for the Dijkstra, with the links along the surface into the corners.
mod graph;
/// Distances and times as integer heap keys.
mod key;
/// An object's place among refinements: the root seed and the cell-id path.
mod lineage;
/// Where a point lands: in a cell, on the surface within a tolerance, on a given body.
mod locate;
/// Strikes on a body the app has moved, mapped back through its transform.
mod moved;
/// The fracture object: its parts, building it, what it was built with.
mod object;
/// The model, the material and the options, with their checks.
mod options;
/// Queries: the state now.
mod queries;
/// Strikes: landing one, and which edges it may crack.
mod strike;
/// The timeline: step, propagate, seek, replay.
mod timeline;
/// What the strikes have done to each node, edge and cell.
mod world;

pub use event_view::{EventIter, Events};
pub(crate) use locate::nearest_point_on_rings;
pub use locate::SURFACE_TOLERANCE;
pub use object::Fracture;
pub use options::{Anchor, Material, Model, Options, Refine, MAX_REFINE_DEPTH};
pub use queries::{BodyInfo, Tip};
pub use strike::StrikeInfo;
