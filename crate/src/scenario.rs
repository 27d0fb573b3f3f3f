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

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::events::EventKind;
use crate::fracture::{BodyInfo, Fracture, Material, Model, Options};
use crate::geometry::{Frame, Geometry, Polygons, DEFAULT_MAX_VERTICES};

/// A scenario file: how to build an object and what to do with it.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The outline, a simple polygon.
    pub outline: Vec<[f64; 2]>,
    /// Poisson-disk minimum distance between sites.
    pub cell_size: f64,
    /// Seed of the site sampler.
    #[serde(default)]
    pub seed: u64,
    /// α, β, γ (default 1, 1, 1).
    #[serde(default)]
    pub material: MaterialSpec,
    /// "nodes" (model A) or "breakpoints" (model B, the default).
    #[serde(default)]
    pub model: ModelName,
    /// Δd per step (default 4).
    #[serde(default = "default_step")]
    pub step: f64,
    /// Cells containing these points are anchored.
    #[serde(default)]
    pub anchors: Vec<[f64; 2]>,
    /// What to do, in order.
    #[serde(default)]
    pub actions: Vec<Action>,
}

fn default_step() -> f64 {
    4.0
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
            material: Material {
                alpha: self.material.alpha,
                beta: self.material.beta,
                gamma: self.material.gamma,
            },
            model: match self.model {
                ModelName::Nodes => Model::Nodes,
                ModelName::Breakpoints => Model::BreakPoints,
            },
            step: self.step,
            anchors: self.anchors.clone(),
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

    /// Applies action `i` to `f`; an error names the action.
    pub fn apply(&self, f: &mut Fracture, i: usize) -> Result<(), Error> {
        let result = match &self.actions[i] {
            Action::Strike(s) => f.strike(s.point, s.direction, s.reach).map(|_| ()),
            Action::Steps(n) => {
                f.steps(*n);
                Ok(())
            }
            Action::Propagate(d) => f.propagate(*d),
            Action::Seek(t) => f.seek(*t),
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
                    cells,
                    area,
                    centroid,
                } => EventState::FragmentDetached {
                    time: ev.time,
                    body: *body,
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
        serde_json::to_string(self).expect("a state always serialises")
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
