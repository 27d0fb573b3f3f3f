//! The bodies of a [`Fracture`] by id: the geometry methods of [`Geometry`] for a body as
//! the fracture object has it now, found from its id.
//!
//! A body is joined across uncracked edges, so its cells are the cells reached from any
//! one of them through neighbours in the same body: a body costs what it holds, not a pass
//! over the whole object. One cell per body (a seed) is remembered; a seed is used only
//! after checking that it is still in its body (`Fracture::cell_body`), and all seeds are
//! taken afresh from the whole object when one is not — after the object moved on, was
//! sought back, or is another object. So no state of the object can make a stale answer.

use glam::DVec2;

use super::stamps::StampMap;
use super::{check_max_vertices, Frame, Geometry, MassProperties, Mesh, Polygons};
use crate::{Error, Fracture};

/// What finding bodies keeps between calls.
#[derive(Clone, Debug, Default)]
pub(super) struct BodyFinder {
    /// Per body id, a cell that was in it when the seeds were last taken.
    seeds: Vec<u32>,
    /// The cells of the body reached by the current search.
    seen: StampMap,
    /// The cells of the body found last, in increasing order.
    cells: Vec<u32>,
    /// Every cell grouped by body (in increasing order within each), and where each
    /// body's group starts, with one more entry at the end.
    grouped: Vec<u32>,
    group_starts: Vec<u32>,
}

impl BodyFinder {
    /// Fills `cells` with the cells of `body` of `f` now, in increasing order.
    fn find(&mut self, f: &Fracture, body: u32) -> Result<(), Error> {
        // A cell in the body proves the body exists; only without one is the count read.
        let seed = match self.seeds.get(body as usize) {
            Some(&c) if is_cell_of(f, c, body) => c,
            _ => {
                let count = f.body_count();
                if body as usize >= count {
                    return Err(Error::NoSuchBody { body, count });
                }
                self.take_seeds(f);
                self.seeds[body as usize]
            }
        };
        self.cells.clear();
        if !is_cell_of(f, seed, body) {
            // Every body keeps at least one cell; this only names it if that ever fails.
            return Err(Error::EmptyBody);
        }
        self.cells.push(seed);
        let p = f.pattern();
        let in_body = |c: u32, e: u32| {
            let [a, b] = p.edges()[e as usize].cells;
            let other = if a == c { b } else { a };
            (f.cell_body(other) == body).then_some(other)
        };
        // Most fragments are one cell: no neighbour in the body, no search.
        if p.cell_edges(seed)
            .iter()
            .all(|&e| in_body(seed, e).is_none())
        {
            return Ok(());
        }
        self.seen.reset(p.cells().len());
        self.seen.insert(seed, 0);
        let mut next = 0;
        while let Some(&c) = self.cells.get(next) {
            next += 1;
            for &e in p.cell_edges(c) {
                if let Some(other) = in_body(c, e) {
                    if !self.seen.contains(other) {
                        self.seen.insert(other, 0);
                        self.cells.push(other);
                    }
                }
            }
        }
        self.cells.sort_unstable();
        Ok(())
    }

    /// One cell of every body of `f` now (every body has at least one).
    fn take_seeds(&mut self, f: &Fracture) {
        self.seeds.clear();
        self.seeds.resize(f.body_count(), 0);
        for c in (0..f.pattern().cells().len() as u32).rev() {
            self.seeds[f.cell_body(c) as usize] = c;
        }
    }

    /// Groups every cell of `f` by its body now (a counting sort, so each group is in
    /// increasing order).
    fn group_all(&mut self, f: &Fracture) {
        let bodies = f.cell_bodies();
        let count = f.body_count();
        self.group_starts.clear();
        self.group_starts.resize(count + 1, 0);
        for &b in &bodies {
            self.group_starts[b as usize + 1] += 1;
        }
        for b in 0..count {
            self.group_starts[b + 1] += self.group_starts[b];
        }
        self.grouped.clear();
        self.grouped.resize(bodies.len(), 0);
        let mut fill = self.group_starts[..count].to_vec();
        for (c, &b) in bodies.iter().enumerate() {
            self.grouped[fill[b as usize] as usize] = c as u32;
            fill[b as usize] += 1;
        }
    }

    /// Every cell of `f` grouped by body now, and where each body's group starts (one
    /// entry more than there are bodies), taken out of the finder so the `Geometry` can be
    /// used while they are read; [`put_groups`](Self::put_groups) gives their memory back.
    pub(super) fn take_groups(&mut self, f: &Fracture) -> (Vec<u32>, Vec<u32>) {
        self.group_all(f);
        (
            std::mem::take(&mut self.grouped),
            std::mem::take(&mut self.group_starts),
        )
    }

    /// Gives back what [`take_groups`](Self::take_groups) took.
    pub(super) fn put_groups(&mut self, grouped: Vec<u32>, starts: Vec<u32>) {
        (self.grouped, self.group_starts) = (grouped, starts);
    }
}

/// Whether cell `c` exists and is in `body` now.
fn is_cell_of(f: &Fracture, c: u32, body: u32) -> bool {
    (c as usize) < f.pattern().cells().len() && f.cell_body(c) == body
}

/// The geometry of the bodies of a [`Fracture`], by body id (`0..body_count()`, as
/// `Fracture::bodies` and `Fracture::cell_body` number them), as the object is now. Each
/// is the method of the same name without `body_` applied to the body's cells in
/// increasing order; a body id the object does not have is [`Error::NoSuchBody`].
impl Geometry {
    /// The cells of `body` of `fracture` now, in increasing order: `fracture.bodies()[body]
    /// .cells`, found in time proportional to the body's size.
    pub fn body_cells(&mut self, fracture: &Fracture, body: u32) -> Result<&[u32], Error> {
        self.bodies.find(fracture, body)?;
        Ok(&self.bodies.cells)
    }

    /// [`mass_properties`](Self::mass_properties) of `body`: its area and centroid are
    /// bit for bit those of `fracture.bodies()`.
    pub fn body_mass_properties(
        &mut self,
        fracture: &Fracture,
        body: u32,
    ) -> Result<MassProperties, Error> {
        self.with_body(fracture, body, |g, cells| {
            g.mass_properties(fracture.pattern(), cells)
        })
    }

    /// [`outline`](Self::outline) of `body`.
    pub fn body_outline(
        &mut self,
        fracture: &Fracture,
        body: u32,
        out: &mut Polygons,
    ) -> Result<(), Error> {
        self.with_body(fracture, body, |g, cells| {
            g.outline(fracture.pattern(), cells, out)
        })
    }

    /// [`convex_parts`](Self::convex_parts) of `body`.
    pub fn body_convex_parts(
        &mut self,
        fracture: &Fracture,
        body: u32,
        max_vertices: usize,
        frame: Frame,
        out: &mut Polygons,
    ) -> Result<(), Error> {
        check_max_vertices(max_vertices)?; // before the body: as the method by cells
        self.with_body(fracture, body, |g, cells| {
            g.convex_parts(fracture.pattern(), cells, max_vertices, frame, out)
        })
    }

    /// [`mesh`](Self::mesh) of `body`, or of every body in id order for `None`.
    pub fn body_mesh(
        &mut self,
        fracture: &Fracture,
        body: Option<u32>,
        uv_rect: Option<(DVec2, DVec2)>,
        out: &mut Mesh,
    ) -> Result<(), Error> {
        let p = fracture.pattern();
        let Some(body) = body else {
            let (grouped, starts) = self.bodies.take_groups(fracture);
            let bodies: Vec<&[u32]> = starts
                .windows(2)
                .map(|w| &grouped[w[0] as usize..w[1] as usize])
                .collect();
            let result = self.mesh(p, &bodies, uv_rect, out);
            drop(bodies);
            self.bodies.put_groups(grouped, starts);
            return result;
        };
        self.with_body(fracture, body, |g, cells| g.mesh(p, &[cells], uv_rect, out))
    }

    /// Runs `op` on the cells of `body` (found first; an error from either is returned).
    fn with_body<R>(
        &mut self,
        fracture: &Fracture,
        body: u32,
        op: impl FnOnce(&mut Geometry, &[u32]) -> Result<R, Error>,
    ) -> Result<R, Error> {
        self.bodies.find(fracture, body)?;
        let cells = std::mem::take(&mut self.bodies.cells);
        let result = op(self, &cells);
        self.bodies.cells = cells;
        result
    }
}
