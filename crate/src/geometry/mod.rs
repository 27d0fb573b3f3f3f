//! Body geometry for physics engines and renderers (SPEC §6): for any set of cells of a
//! pattern — a body, as `Fracture::bodies` or `Fracture::cell_body` give them — its
//! outline rings, convex parts, mass properties and triangle mesh, in flat arrays.
//!
//! Everything is a pure function of the pattern and the cells; a [`Geometry`] only holds
//! working memory between calls, and the outputs ([`Polygons`], [`Mesh`]) are refilled in
//! place, so a caller that keeps them allocates nothing once they have grown.
//!
//! ```
//! use kiretsu::{Fracture, Frame, Geometry, Options, Polygons, DEFAULT_MAX_VERTICES};
//!
//! let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
//! let mut f = Fracture::new(&slab, &Options::default())?;
//! f.strike([200.0, 195.0], [0.0, -1.0], None)?;
//! f.propagate(400.0)?;
//! let (mut geometry, mut parts) = (Geometry::new(), Polygons::new());
//! for body in f.bodies().iter().filter(|b| !b.main) {
//!     let mass = geometry.mass_properties(f.pattern(), &body.cells)?;
//!     let max = DEFAULT_MAX_VERTICES;
//!     geometry.convex_parts(f.pattern(), &body.cells, max, Frame::Centroid, &mut parts)?;
//!     // A rigid body at `mass.centroid` with one convex collider per part ...
//!     assert!(mass.area > 0.0 && !parts.is_empty());
//! }
//! # Ok::<(), kiretsu::Error>(())
//! ```

mod batch;
mod bodies;
mod mass;
mod mesh;
mod parts;
mod polygons;
mod rings;
mod shapes;
mod stamps;
mod triangulate;
mod turn;

use glam::DVec2;

pub use batch::BodiesGeometry;
pub use mass::MassProperties;
pub use mesh::Mesh;
pub use polygons::Polygons;

use crate::{Error, Pattern};
use stamps::StampMap;
use turn::Points;

/// The default vertex limit of a convex part: what Box2D and planck.js accept
/// (`b2_maxPolygonVertices`), and more than Rapier or matter.js need.
pub const DEFAULT_MAX_VERTICES: usize = 8;

/// Where the coordinates of convex parts are measured from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Frame {
    /// The object's own (world) coordinates, as the pattern's points.
    #[default]
    World,
    /// Relative to the body's centroid ([`MassProperties::centroid`]): a rigid body placed
    /// at the centroid takes the parts as they are.
    Centroid,
}

/// Working memory for body geometry, kept between calls (for the same or different
/// patterns). Every method validates its input first: on an error nothing is written.
///
/// The cells of a body may come in any order; each may appear only once. They need not
/// be connected (a set that falls apart gives one outer ring per piece). The `body_`
/// methods take a body of a [`Fracture`](crate::Fracture) by id instead, and find its
/// cells.
///
/// It remembers a few facts about each cell of the last pattern it worked on (which cells
/// are convex, their moments), so one `Geometry` per pattern is cheapest; switching
/// patterns starts those afresh.
#[derive(Clone, Debug, Default)]
pub struct Geometry {
    /// The cells of the body being worked on, each mapped to its position in the list
    /// (bodies of several cells only).
    body: StampMap,
    bodies: bodies::BodyFinder,
    shapes: shapes::CellShapes,
    rings: rings::RingScratch,
    parts: parts::PartScratch,
    mesh: mesh::MeshScratch,
}

impl Geometry {
    /// An empty workspace (it grows on first use).
    pub fn new() -> Geometry {
        Geometry::default()
    }

    /// The area, centroid and polar second moment of area of the body made of `cells`
    /// (unit density). Area and centroid are summed over the cells in the order given:
    /// in increasing order (as `Fracture::bodies` lists them) they are bit for bit the
    /// body's `area` and `centroid` there.
    pub fn mass_properties(
        &mut self,
        pattern: &Pattern,
        cells: &[u32],
    ) -> Result<MassProperties, Error> {
        self.check_body(pattern, cells)?;
        self.shapes.for_pattern(pattern); // what it remembers must be of this pattern
        Ok(mass::mass_properties(&mut self.shapes, pattern, cells))
    }

    /// The boundary of the body made of `cells`, as rings in world coordinates: the outer
    /// ring counter-clockwise first, then any inner rings (around holes), clockwise, so
    /// their signed areas sum to the body's area. Every ring is a simple polygon without
    /// flat vertices; rings may touch at a point where the boundary pinches.
    pub fn outline(
        &mut self,
        pattern: &Pattern,
        cells: &[u32],
        out: &mut Polygons,
    ) -> Result<(), Error> {
        self.check_body(pattern, cells)?;
        let points = self.shapes.for_pattern(pattern);
        if self.convex_cell(pattern, points, cells, usize::MAX, DVec2::ZERO, out) {
            return Ok(());
        }
        let body = Body {
            pattern,
            cells,
            members: &self.body,
            points,
        };
        rings::outline_rings(&mut self.rings, &body, out);
        Ok(())
    }

    /// The body made of `cells` as convex polygons of at most `max_vertices` corners
    /// (at least 3; [`DEFAULT_MAX_VERTICES`] suits every common engine), counter-clockwise
    /// and strictly convex (no flat vertices), covering the body exactly without overlap,
    /// in the `frame` asked for. Ready for Rapier's `ColliderDesc.convexPolyline` (with
    /// `ColliderDesc.compound` and internal-edge fixing), Box2D/planck.js polygons or
    /// matter.js `Bodies.fromVertices`, without a hull or decomposition step.
    pub fn convex_parts(
        &mut self,
        pattern: &Pattern,
        cells: &[u32],
        max_vertices: usize,
        frame: Frame,
        out: &mut Polygons,
    ) -> Result<(), Error> {
        check_max_vertices(max_vertices)?;
        self.check_body(pattern, cells)?;
        let origin = match frame {
            Frame::World => DVec2::ZERO,
            Frame::Centroid => mass::area_centroid(pattern, cells).1,
        };
        let points = self.shapes.for_pattern(pattern);
        if self.convex_cell(pattern, points, cells, max_vertices, origin, out) {
            return Ok(());
        }
        let body = Body {
            pattern,
            cells,
            members: &self.body,
            points,
        };
        parts::convex_parts(
            &mut self.parts,
            &body,
            &mut self.shapes,
            max_vertices,
            origin,
            out,
        );
        Ok(())
    }

    /// The triangles of each body in `bodies` (each a list of cells), in world
    /// coordinates, with UVs mapping `uv_rect` (its lower and upper corners; `None`: the
    /// object's bounds) onto [0, 1]² — see [`Mesh`] for the layout and which way `v` runs.
    pub fn mesh(
        &mut self,
        pattern: &Pattern,
        bodies: &[&[u32]],
        uv_rect: Option<(DVec2, DVec2)>,
        out: &mut Mesh,
    ) -> Result<(), Error> {
        let rect = uv_rect.unwrap_or_else(|| pattern.outline().bounds());
        let (min, max) = rect;
        if !(min.is_finite() && max.is_finite() && min.x < max.x && min.y < max.y) {
            return Err(Error::BadUvRect {
                min: min.to_array(),
                max: max.to_array(),
            });
        }
        for body in bodies {
            self.check_body(pattern, body)?;
        }
        let points = self.shapes.for_pattern(pattern);
        mesh::mesh(
            &mut self.mesh,
            pattern,
            points,
            &mut self.shapes,
            bodies,
            rect,
            out,
        );
        Ok(())
    }

    /// A one-cell body whose cell is strictly convex with at most `max` corners is that
    /// cell as it is, its only ring and only part: then `out` holds it (relative to
    /// `origin`) and the answer is true.
    fn convex_cell(
        &mut self,
        pattern: &Pattern,
        points: Points,
        cells: &[u32],
        max: usize,
        origin: DVec2,
        out: &mut Polygons,
    ) -> bool {
        let &[c] = cells else {
            return false;
        };
        let convex = self
            .shapes
            .convex_corners(pattern, points, c)
            .is_some_and(|n| n <= max);
        if convex {
            out.clear();
            out.push(points.at, pattern.polygon(c), origin);
        }
        convex
    }

    /// Checks that `cells` is a non-empty list of distinct cells of `pattern`, and marks
    /// them in `self.body`.
    fn check_body(&mut self, pattern: &Pattern, cells: &[u32]) -> Result<(), Error> {
        let count = pattern.cells().len();
        match *cells {
            [] => return Err(Error::EmptyBody),
            [c] if c as usize >= count => return Err(Error::NoSuchCell { cell: c, count }),
            [_] => return Ok(()), // nothing to mark: nothing reads a one-cell body's marks
            _ => {}
        }
        self.body.reset(count);
        for (i, &c) in cells.iter().enumerate() {
            if c as usize >= count {
                return Err(Error::NoSuchCell { cell: c, count });
            }
            if self.body.contains(c) {
                return Err(Error::RepeatedCell { cell: c });
            }
            self.body.insert(c, i as u32);
        }
        Ok(())
    }
}

/// Refuses a convex-part vertex limit below 3.
fn check_max_vertices(max_vertices: usize) -> Result<(), Error> {
    if max_vertices < 3 {
        return Err(Error::BadMaxVertices {
            value: max_vertices,
        });
    }
    Ok(())
}

/// A body whose cells have been checked, with what the algorithms read of it.
struct Body<'a> {
    pattern: &'a Pattern,
    cells: &'a [u32],
    /// Every cell of the body, mapped to its position in `cells` (set for bodies of more
    /// than one cell only).
    members: &'a StampMap,
    points: Points<'a>,
}
