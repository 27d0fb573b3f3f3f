//! The physics geometry of many bodies in one call: what a physics engine takes of each
//! fragment (mass properties, convex parts, outline rings) for a whole shattering at once,
//! in a few flat arrays.
//!
//! It answers what the `body_` methods answer body by body, bit for bit, but finds the
//! bodies' cells in one pass over the object and, through the wasm bindings, crosses into
//! JavaScript once instead of three times a body.

use super::{check_max_vertices, Frame, Geometry, MassProperties, Polygons};
use crate::{Error, Fracture};

/// The mass properties, convex parts and outline rings of several bodies, body after body
/// in the order asked for. Refilled in place by [`Geometry::bodies_geometry`], so one kept
/// across calls allocates nothing once it has grown.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BodiesGeometry {
    /// The body ids, in the order asked for.
    pub bodies: Vec<u32>,
    /// Per body, [`Geometry::body_mass_properties`].
    pub mass: Vec<MassProperties>,
    /// Every body's [`Geometry::body_convex_parts`], one body's after another's.
    pub parts: Polygons,
    /// Body `i`'s parts are polygons `part_starts[i]..part_starts[i + 1]` of `parts`
    /// (one entry more than there are bodies, the first 0).
    pub part_starts: Vec<u32>,
    /// Every body's [`Geometry::body_outline`] rings, one body's after another's.
    pub outlines: Polygons,
    /// Body `i`'s rings are polygons `ring_starts[i]..ring_starts[i + 1]` of `outlines`.
    pub ring_starts: Vec<u32>,
}

impl BodiesGeometry {
    /// Nothing yet.
    pub fn new() -> BodiesGeometry {
        BodiesGeometry::default()
    }

    /// The number of bodies.
    pub fn len(&self) -> usize {
        self.bodies.len()
    }

    /// Whether it holds no body.
    pub fn is_empty(&self) -> bool {
        self.bodies.is_empty()
    }

    fn clear(&mut self) {
        self.bodies.clear();
        self.mass.clear();
        self.parts.clear();
        self.outlines.clear();
        self.part_starts.clear();
        self.part_starts.push(0);
        self.ring_starts.clear();
        self.ring_starts.push(0);
    }
}

impl Geometry {
    /// The mass properties, convex parts (at most `max_vertices` corners, in `frame`) and
    /// outline rings of each of `bodies` of `fracture` now (`None`: every body, in id
    /// order), into `out` — each exactly what
    /// [`body_mass_properties`](Self::body_mass_properties),
    /// [`body_convex_parts`](Self::body_convex_parts) and
    /// [`body_outline`](Self::body_outline) give for it. An id the object does not have is
    /// [`Error::NoSuchBody`], and a bad `max_vertices` an error, before anything is written.
    pub fn bodies_geometry(
        &mut self,
        fracture: &Fracture,
        bodies: Option<&[u32]>,
        max_vertices: usize,
        frame: Frame,
        out: &mut BodiesGeometry,
    ) -> Result<(), Error> {
        check_max_vertices(max_vertices)?;
        let count = fracture.body_count();
        if let Some(&body) = bodies.and_then(|b| b.iter().find(|&&b| b as usize >= count)) {
            return Err(Error::NoSuchBody { body, count });
        }
        out.clear();
        match bodies {
            Some(ids) => out.bodies.extend_from_slice(ids),
            None => out.bodies.extend(0..count as u32),
        }
        let pattern = fracture.pattern();
        let (grouped, starts) = self.bodies.take_groups(fracture);
        let (mut parts, mut rings) = (Polygons::new(), Polygons::new());
        let mut result = Ok(());
        for &b in &out.bodies {
            let cells = &grouped[starts[b as usize] as usize..starts[b as usize + 1] as usize];
            let one = self.mass_properties(pattern, cells).and_then(|m| {
                self.convex_parts(pattern, cells, max_vertices, frame, &mut parts)?;
                self.outline(pattern, cells, &mut rings)?;
                Ok(m)
            });
            match one {
                Ok(m) => out.mass.push(m),
                Err(e) => {
                    result = Err(e);
                    break;
                }
            }
            out.parts.append(&parts);
            out.part_starts.push(out.parts.len() as u32);
            out.outlines.append(&rings);
            out.ring_starts.push(out.outlines.len() as u32);
        }
        self.bodies.put_groups(grouped, starts);
        if result.is_err() {
            out.clear();
        }
        result
    }
}
