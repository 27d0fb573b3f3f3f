//! The scenario and state JSON formats shared by the CLI, the tests and the wasm JSON dump.
//!
//! A scenario is an outline, a pattern, a material and a list of actions; the state is
//! everything the engine knows after them. Ids in the state are array indices and times
//! are world time in weighted distance. Numbers are written by `serde_json` (shortest
//! round-trip form), so the same state gives the same bytes on every platform.
//!
//! Each of the state's `bodies` (indexed by body id) is what a physics engine needs to
//! take the body over, in world coordinates (the outline's, y up):
//!
//! - `cells`: its cells, in increasing order;
//! - `area`, `centroid` (`[x, y]`) and `inertia`: its mass properties at unit density —
//!   `inertia` is the polar second moment of area about the centroid (Ixx + Iyy), what a
//!   2D engine calls angular inertia; scale it by the density, as the area;
//! - `main` (whether it is the main body) and `detached_at` (when it broke away, `null`
//!   for the main body);
//! - `outline`: its boundary rings, the outer ring counter-clockwise first, then any rings
//!   around holes, clockwise (their signed areas sum to `area`);
//! - `parts`: convex polygons covering it exactly without overlap, counter-clockwise, at
//!   most [`DEFAULT_MAX_VERTICES`] corners each.
//!
//! A ring or part is a list of `[x, y]` points whose last point joins the first (none is
//! repeated). They are [`Geometry`]'s outline, convex parts (in
//! [`Frame::World`]) and mass properties of the body's cells.

use std::fmt;

use serde::de::{self, Deserializer, IgnoredAny, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::events::EventKind;
use crate::fracture::{Anchor, BodyInfo, Fracture, Material, Model, Options, Refine};
use crate::geometry::{Frame, Geometry, Polygons, DEFAULT_MAX_VERTICES};
use crate::outline::{Outline, ToOutline};
use crate::sampling::Sampler;

/// A scenario file: how to build an object and what to do with it.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The outline: one ring of points, or rings (the outer one first, then the holes).
    pub outline: OutlineSpec,
    /// Poisson-disk minimum distance between sites.
    pub cell_size: f64,
    /// Seed of the site sampler.
    #[serde(default)]
    pub seed: u64,
    /// "darts" (the default) or "bridson" (the paper's sampler).
    #[serde(default, skip_serializing_if = "is_default_sampler")]
    pub sampler: Sampler,
    /// α, β, γ (default 1, 1, 1).
    #[serde(default)]
    pub material: MaterialSpec,
    /// "nodes" (model A) or "breakpoints" (model B, the default).
    #[serde(default)]
    pub model: ModelName,
    /// Δd, the step size: the distance one step advances (default 4). Also read under
    /// its deprecated name `step`.
    #[serde(default = "default_step_size", alias = "step")]
    pub step_size: f64,
    /// The cells these anchors touch are anchored (points and polylines).
    #[serde(default)]
    pub anchors: Vec<AnchorSpec>,
    /// How bodies may be refined into objects of their own (`{"factor": 0.4,
    /// "min_cell_size": 2, "max_depth": 3}`); none by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<RefineSpec>,
    /// What to do, in order.
    #[serde(default)]
    pub actions: Vec<Action>,
}

fn default_step_size() -> f64 {
    4.0
}

fn is_default_sampler(sampler: &Sampler) -> bool {
    *sampler == Sampler::default()
}

/// An anchor as written in a scenario: a point `[x, y]`, or a polyline
/// `[[x, y], [x, y], …]` (two points for a segment) — see [`Anchor`].
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(
    untagged,
    expecting = "an anchor: a point [x, y] or a polyline [[x, y], [x, y], ...]"
)]
pub enum AnchorSpec {
    /// The cell at this point.
    Point([f64; 2]),
    /// Every cell its segments touch.
    Polyline(Vec<[f64; 2]>),
}

impl From<&AnchorSpec> for Anchor {
    fn from(spec: &AnchorSpec) -> Anchor {
        match spec {
            AnchorSpec::Point(p) => Anchor::Point(*p),
            AnchorSpec::Polyline(points) => Anchor::Polyline(points.clone()),
        }
    }
}

/// An outline as a scenario writes it: a list of `[x, y]` points (one ring, a simple
/// polygon), or a list of such rings — the outer one first, then its holes. Each ring in
/// either orientation. The first item of the list says which form it is.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum OutlineSpec {
    /// One ring: an outline without holes.
    Ring(Vec<[f64; 2]>),
    /// The outer ring, then the holes.
    Rings(Vec<Vec<[f64; 2]>>),
}

impl ToOutline for OutlineSpec {
    fn to_outline(&self) -> Result<Outline, Error> {
        match self {
            OutlineSpec::Ring(points) => Outline::new(points),
            OutlineSpec::Rings(rings) => Outline::from_rings(rings),
        }
    }
}

impl<'de> Deserialize<'de> for OutlineSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<OutlineSpec, D::Error> {
        struct List;
        impl<'de> Visitor<'de> for List {
            type Value = OutlineSpec;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a list of [x, y] points or a list of rings of them")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<OutlineSpec, A::Error> {
                // The first item says which form the list is; the rest must follow it.
                match seq.next_element::<Item>()? {
                    None => Ok(OutlineSpec::Ring(Vec::new())),
                    Some(Item::Point(p)) => {
                        let mut ring = vec![p];
                        while let Some(Point(p)) = seq.next_element::<Point>()? {
                            ring.push(p);
                        }
                        Ok(OutlineSpec::Ring(ring))
                    }
                    Some(Item::Ring(first)) => {
                        let mut rings = vec![first];
                        while let Some(ring) = seq.next_element::<Vec<Point>>()? {
                            rings.push(ring.into_iter().map(|Point(p)| p).collect());
                        }
                        Ok(OutlineSpec::Rings(rings))
                    }
                }
            }
        }
        d.deserialize_seq(List)
    }
}

/// One item of an outline's list: a point of its one ring, or a ring.
enum Item {
    Point([f64; 2]),
    Ring(Vec<[f64; 2]>),
}

impl<'de> Deserialize<'de> for Item {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Item, D::Error> {
        struct ItemVisitor;
        impl<'de> Visitor<'de> for ItemVisitor {
            type Value = Item;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a point [x, y] or a ring of points")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Item, A::Error> {
                // A number first makes a point; a point first, a ring.
                match seq.next_element::<Coordinate>()? {
                    None => Ok(Item::Ring(Vec::new())),
                    Some(Coordinate::Number(x)) => Ok(Item::Point([x, rest_of_point(seq)?])),
                    Some(Coordinate::Point(p)) => {
                        let mut ring = vec![p];
                        while let Some(Point(p)) = seq.next_element::<Point>()? {
                            ring.push(p);
                        }
                        Ok(Item::Ring(ring))
                    }
                }
            }
        }
        d.deserialize_seq(ItemVisitor)
    }
}

/// A point of a ring, `[x, y]`: exactly two numbers.
struct Point([f64; 2]);

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Point, D::Error> {
        struct PointVisitor;
        impl<'de> Visitor<'de> for PointVisitor {
            type Value = Point;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a point [x, y]")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Point, A::Error> {
                point(seq).map(Point)
            }
        }
        d.deserialize_seq(PointVisitor)
    }
}

/// The two numbers of a point `[x, y]`, and its end.
fn point<'de, A: SeqAccess<'de>>(mut seq: A) -> Result<[f64; 2], A::Error> {
    let x = seq
        .next_element::<f64>()?
        .ok_or_else(|| de::Error::invalid_length(0, &"a point [x, y]"))?;
    Ok([x, rest_of_point(seq)?])
}

/// The `y` of a point whose `x` has been read, and the point's end.
fn rest_of_point<'de, A: SeqAccess<'de>>(mut seq: A) -> Result<f64, A::Error> {
    let y = seq
        .next_element::<f64>()?
        .ok_or_else(|| de::Error::invalid_length(1, &"a point [x, y]"))?;
    if seq.next_element::<IgnoredAny>()?.is_some() {
        return Err(de::Error::invalid_length(3, &"a point [x, y]"));
    }
    Ok(y)
}

/// The first thing inside an outline's item: a coordinate (the item is a point) or a
/// point (the item is a ring).
enum Coordinate {
    Number(f64),
    Point([f64; 2]),
}

impl<'de> Deserialize<'de> for Coordinate {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Coordinate, D::Error> {
        struct CoordinateVisitor;
        impl<'de> Visitor<'de> for CoordinateVisitor {
            type Value = Coordinate;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or a point [x, y]")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Coordinate, E> {
                Ok(Coordinate::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Coordinate, E> {
                Ok(Coordinate::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Coordinate, E> {
                Ok(Coordinate::Number(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Coordinate, A::Error> {
                point(seq).map(Coordinate::Point)
            }
        }
        d.deserialize_any(CoordinateVisitor)
    }
}

/// Material parameters as written in a scenario.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Factor along the force.
    pub alpha: f64,
    /// Factor across the force.
    pub beta: f64,
    /// Factor against the force.
    pub gamma: f64,
}

impl Default for MaterialSpec {
    fn default() -> MaterialSpec {
        MaterialSpec {
            alpha: 1.0,
            beta: 1.0,
            gamma: 1.0,
        }
    }
}

/// The propagation model's name in a scenario.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelName {
    /// Model A, node separation.
    Nodes,
    /// Model B, break points.
    #[default]
    Breakpoints,
}

/// One action of a scenario.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum Action {
    /// Strike the object.
    Strike(StrikeSpec),
    /// Take this many steps of Δd.
    Steps(u64),
    /// Advance by this distance.
    Propagate(f64),
    /// Move world time to this time (either way).
    Seek(f64),
    /// Replace the object by a body's refinement (`Fracture::refine`), struck where the
    /// blow lands if a strike is given (`Fracture::refine_struck`); later actions act on
    /// the new object.
    Refine(RefineAction),
}

/// A `refine` action: `{"body": 3}`, or `{"body": 3, "strike": {...}}`.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RefineAction {
    /// The body refined.
    pub body: u32,
    /// The blow carried on into the new object, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strike: Option<StrikeSpec>,
}

/// The `refine` option as a scenario writes it (see [`Refine`]).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RefineSpec {
    /// The refined object's cell size over its parent's, in (0, 1).
    pub factor: f64,
    /// The smallest cell size a refinement may make.
    pub min_cell_size: f64,
    /// How many times over an object may be refined.
    pub max_depth: u32,
}

/// A strike as written in a scenario.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StrikeSpec {
    /// Where.
    pub point: [f64; 2],
    /// The force direction (any non-zero length).
    pub direction: [f64; 2],
    /// The largest propagation distance; `null` or absent for unlimited.
    #[serde(default)]
    pub reach: Option<f64>,
}

impl Scenario {
    /// Parses a scenario from JSON text.
    pub fn from_json(text: &str) -> Result<Scenario, Error> {
        serde_json::from_str(text).map_err(|e| Error::Scenario {
            message: e.to_string(),
        })
    }

    /// The build options this scenario describes.
    pub fn options(&self) -> Options {
        Options {
            cell_size: self.cell_size,
            seed: self.seed,
            sampler: self.sampler,
            material: Material {
                alpha: self.material.alpha,
                beta: self.material.beta,
                gamma: self.material.gamma,
            },
            model: match self.model {
                ModelName::Nodes => Model::Nodes,
                ModelName::Breakpoints => Model::BreakPoints,
            },
            step_size: self.step_size,
            anchors: self.anchors.iter().map(Anchor::from).collect(),
            refine: self.refine.map(|r| Refine {
                factor: r.factor,
                min_cell_size: r.min_cell_size,
                max_depth: r.max_depth,
            }),
        }
    }

    /// Builds the object (no actions applied).
    pub fn build(&self) -> Result<Fracture, Error> {
        Fracture::new(&self.outline, &self.options())
    }

    /// Builds the object and applies every action.
    pub fn run(&self) -> Result<Fracture, Error> {
        let mut f = self.build()?;
        for i in 0..self.actions.len() {
            self.apply(&mut f, i)?;
        }
        Ok(f)
    }

    /// Applies action `i` to `f` (a `refine` action puts the new object in its place); an
    /// error names the action and leaves `f` as it was.
    pub fn apply(&self, f: &mut Fracture, i: usize) -> Result<(), Error> {
        let result = match &self.actions[i] {
            Action::Strike(s) => f.strike(s.point, s.direction, s.reach).map(|_| ()),
            Action::Steps(n) => {
                f.steps(*n);
                Ok(())
            }
            Action::Propagate(d) => f.propagate(*d),
            Action::Seek(t) => f.seek(*t),
            Action::Refine(RefineAction { body, strike }) => match strike {
                None => f.refine(*body),
                Some(s) => f.refine_struck(*body, s.point, s.direction, s.reach),
            }
            .map(|child| *f = child),
        };
        result.map_err(|e| Error::Scenario {
            message: format!("action {i}: {e}"),
        })
    }
}

/// Everything the engine knows at the current time, in the state format.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct State {
    /// World time.
    pub time: f64,
    /// The cells.
    pub cells: Vec<CellState>,
    /// The graph nodes.
    pub nodes: Vec<NodeState>,
    /// The graph edges.
    pub edges: Vec<EdgeState>,
    /// The crack tips (break-point model).
    pub tips: Vec<TipState>,
    /// The bodies (main body and fragments) by id.
    pub bodies: Vec<BodyState>,
    /// The strikes recorded.
    pub strikes: Vec<StrikeState>,
    /// Every event so far, in time order.
    pub events: Vec<EventState>,
}

/// A cell in the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CellState {
    /// Its site.
    pub site: [f64; 2],
    /// Its polygon, counter-clockwise.
    pub polygon: Vec<[f64; 2]>,
    /// Its area.
    pub area: f64,
    /// The body it belongs to now.
    pub body: u32,
}

/// A node in the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NodeState {
    /// Position.
    pub pos: [f64; 2],
    /// Whether it lies on the outline.
    pub surface: bool,
    /// When it was first reached (separated), if it has been.
    pub reached_at: Option<f64>,
}

/// An edge in the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EdgeState {
    /// End nodes.
    pub nodes: [u32; 2],
    /// Left and right cells of `nodes[0] → nodes[1]`.
    pub cells: [u32; 2],
    /// Euclidean length.
    pub length: f64,
    /// When it cracked, if it has.
    pub cracked_at: Option<f64>,
    /// Cracked fraction from each end.
    pub front: [f64; 2],
}

/// A crack tip in the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TipState {
    /// The edge it is on.
    pub edge: u32,
    /// The node it started from.
    pub from: u32,
    /// Its position.
    pub pos: [f64; 2],
}

/// A body in the state (the fields are described in the [module docs](self)).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BodyState {
    /// Its cells, in increasing order.
    pub cells: Vec<u32>,
    /// Its area.
    pub area: f64,
    /// Its centroid.
    pub centroid: [f64; 2],
    /// Its polar second moment of area about the centroid (unit density).
    pub inertia: f64,
    /// Whether it is the main body.
    pub main: bool,
    /// When it detached, for fragments.
    pub detached_at: Option<f64>,
    /// Its boundary rings: the outer ring counter-clockwise first, then holes, clockwise.
    pub outline: Vec<Vec<[f64; 2]>>,
    /// Convex polygons covering it, counter-clockwise, at most
    /// [`DEFAULT_MAX_VERTICES`] corners each.
    pub parts: Vec<Vec<[f64; 2]>>,
}

/// A strike in the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StrikeState {
    /// Where it landed.
    pub point: [f64; 2],
    /// Normalised force direction.
    pub direction: [f64; 2],
    /// Reach, `null` for unlimited.
    pub reach: Option<f64>,
    /// Root node, `null` if the struck body has no inner edges.
    pub root: Option<u32>,
    /// World time it landed.
    pub time: f64,
}

/// An event in the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum EventState {
    /// A node was first reached.
    NodeReached {
        /// When.
        time: f64,
        /// Which node.
        node: u32,
        /// By which strike.
        strike: u32,
        /// Where.
        pos: [f64; 2],
    },
    /// An edge cracked.
    EdgeCracked {
        /// When.
        time: f64,
        /// Which edge.
        edge: u32,
        /// Where its crack closed.
        point: [f64; 2],
    },
    /// A fragment detached.
    FragmentDetached {
        /// When.
        time: f64,
        /// The body.
        body: u32,
        /// The body it broke away from.
        parent: u32,
        /// The strike whose crack split it off.
        strike: u32,
        /// Its cells.
        cells: Vec<u32>,
        /// Its area.
        area: f64,
        /// Its centroid.
        centroid: [f64; 2],
    },
}

impl State {
    /// The state of `f` at its current time.
    pub fn of(f: &Fracture) -> State {
        let p = f.pattern();
        let bodies = f.cell_bodies();
        let cells = p
            .cells()
            .iter()
            .enumerate()
            .map(|(c, cell)| CellState {
                site: p.sites()[cell.site as usize].into(),
                polygon: p
                    .polygon(c as u32)
                    .iter()
                    .map(|&k| p.points()[k as usize].into())
                    .collect(),
                area: cell.area,
                body: bodies[c],
            })
            .collect();
        let nodes = (0..p.node_count() as u32)
            .map(|n| NodeState {
                pos: p.node(n).into(),
                surface: p.is_surface(n),
                reached_at: f.node_reached_at(n),
            })
            .collect();
        let edges = p
            .edges()
            .iter()
            .enumerate()
            .map(|(e, edge)| EdgeState {
                nodes: edge.nodes,
                cells: edge.cells,
                length: edge.length,
                cracked_at: f.edge_cracked_at(e as u32),
                front: f.edge_front(e as u32),
            })
            .collect();
        let tips = f
            .tips()
            .into_iter()
            .map(|t| TipState {
                edge: t.edge,
                from: t.from,
                pos: t.pos.into(),
            })
            .collect();
        let mut geometry = Geometry::new();
        let mut polygons = Polygons::new();
        let bodies = f
            .bodies()
            .into_iter()
            .map(|b| body_state(&mut geometry, &mut polygons, f, b))
            .collect();
        let strikes = f
            .strikes()
            .into_iter()
            .map(|s| StrikeState {
                point: s.point.into(),
                direction: s.direction.into(),
                reach: s.reach,
                root: s.root,
                time: s.time,
            })
            .collect();
        let events = f
            .events()
            .iter()
            .map(|ev| match &ev.kind {
                EventKind::NodeReached { node, strike, pos } => EventState::NodeReached {
                    time: ev.time,
                    node: *node,
                    strike: *strike,
                    pos: (*pos).into(),
                },
                EventKind::EdgeCracked { edge, point } => EventState::EdgeCracked {
                    time: ev.time,
                    edge: *edge,
                    point: (*point).into(),
                },
                EventKind::FragmentDetached {
                    body,
                    parent,
                    strike,
                    cells,
                    area,
                    centroid,
                } => EventState::FragmentDetached {
                    time: ev.time,
                    body: *body,
                    parent: *parent,
                    strike: *strike,
                    cells: cells.clone(),
                    area: *area,
                    centroid: (*centroid).into(),
                },
            })
            .collect();
        State {
            time: f.time(),
            cells,
            nodes,
            edges,
            tips,
            bodies,
            strikes,
            events,
        }
    }

    /// The state as compact JSON text.
    pub fn to_json(&self) -> String {
        // Not `expect`: formatting the error would pull serde_json's error messages and
        // `Debug` into the wasm for a failure that cannot happen.
        serde_json::to_string(self).unwrap_or_else(|_| unreachable!("a state always serialises"))
    }
}

/// A body of `f` in the state, with its geometry.
fn body_state(
    geometry: &mut Geometry,
    polygons: &mut Polygons,
    f: &Fracture,
    b: BodyInfo,
) -> BodyState {
    // A body's cells are never empty, out of range or repeated, which is all the geometry
    // checks.
    const VALID: &str = "a body's cells are a valid body";
    let p = f.pattern();
    let mass = geometry.mass_properties(p, &b.cells).expect(VALID);
    let lists = |polygons: &Polygons| polygons.iter().map(<[_]>::to_vec).collect();
    geometry.outline(p, &b.cells, polygons).expect(VALID);
    let outline = lists(polygons);
    let max = DEFAULT_MAX_VERTICES;
    geometry
        .convex_parts(p, &b.cells, max, Frame::World, polygons)
        .expect(VALID);
    BodyState {
        area: b.area,
        centroid: b.centroid.into(),
        inertia: mass.inertia,
        main: b.main,
        detached_at: b.detached_at,
        outline,
        parts: lists(polygons),
        cells: b.cells,
    }
}

/// The state of `f` as JSON text (what `kiretsu simulate` writes).
pub fn state_json(f: &Fracture) -> String {
    State::of(f).to_json()
}
