//! The fracture object: what it is made of, how it is built, and what it was built with.

use crate::error::Error;
use crate::events::Record;
use crate::outline::ToOutline;
use crate::pattern::Pattern;

use super::anchors::anchored_cells;
use super::bodies::Body;
use super::graph::Graph;
use super::lineage::Lineage;
use super::options::{check_step_size, Anchor, Refine};
use super::strike::Strike;
use super::world::{EdgeState, Hit, NodeState, World};
use super::{Material, Model, Options};

/// A fracture object: a pattern, its material and model, and its crack history.
#[derive(Clone, Debug)]
pub struct Fracture {
    pub(super) pattern: Pattern,
    pub(super) graph: Graph,
    pub(super) material: Material,
    pub(super) model: Model,
    pub(super) step_size: f64,
    pub(super) anchors: Vec<Anchor>,
    pub(super) anchored: Vec<bool>,
    pub(super) anchored_cells: u32,
    /// How its bodies may be refined into objects of their own.
    pub(super) refine: Option<Refine>,
    /// Its place among refinements.
    pub(super) lineage: Lineage,
    /// World time shown: base + steps·Δd, so n steps land exactly on n·Δd.
    pub(super) base: f64,
    pub(super) steps: u64,
    /// Everything before this time has been computed.
    pub(super) horizon: f64,
    pub(super) strikes: Vec<Strike>,
    pub(super) world: World,
    /// Index into the event log of the first event not yet drained.
    pub(super) drained: usize,
}

impl Fracture {
    /// Builds a fracture object from an outline and options. Nothing is cracked yet; time
    /// is 0. The outline is one ring of points — a simple polygon, either orientation,
    /// concave allowed — or a list of rings, the outer one first, then its holes (see
    /// [`ToOutline`]):
    ///
    /// ```
    /// # use kiretsu::{Fracture, Options};
    /// let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
    /// let window = vec![[150.0, 60.0], [250.0, 60.0], [250.0, 140.0], [150.0, 140.0]];
    /// let plain = Fracture::new(&slab, &Options::default())?;
    /// let framed = Fracture::new(&[slab.to_vec(), window], &Options::default())?;
    /// assert_eq!(framed.pattern().outline().area(), plain.pattern().outline().area() - 8000.0);
    /// # Ok::<(), kiretsu::Error>(())
    /// ```
    pub fn new(outline: &(impl ToOutline + ?Sized), options: &Options) -> Result<Fracture, Error> {
        options.validate()?;
        let outline = outline.to_outline()?;
        let pattern =
            Pattern::with_sampler(outline, options.cell_size, options.seed, options.sampler)?;
        Fracture::from_pattern(pattern, options)
    }

    /// Builds a fracture object over an already built pattern (patterns are immutable and
    /// may be cloned to make several objects). `options.cell_size`, `seed` and `sampler`
    /// are ignored; the object is at refinement depth 0.
    pub fn from_pattern(pattern: Pattern, options: &Options) -> Result<Fracture, Error> {
        options.material.validate()?;
        check_step_size(options.step_size)?;
        if let Some(refine) = &options.refine {
            refine.validate()?;
        }
        let anchored = anchored_cells(&pattern, &options.anchors)?;
        let anchored_cells = anchored.iter().filter(|&&a| a).count() as u32;
        let world = World::new(&pattern, anchored_cells);
        Ok(Fracture {
            graph: Graph::new(&pattern),
            material: options.material,
            model: options.model,
            step_size: options.step_size,
            anchors: options.anchors.clone(),
            anchored,
            anchored_cells,
            refine: options.refine,
            lineage: Lineage::root(pattern.seed()),
            base: 0.0,
            steps: 0,
            horizon: 0.0,
            strikes: Vec::new(),
            world,
            drained: 0,
            pattern,
        })
    }

    /// The pattern.
    pub fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    /// The material.
    pub fn material(&self) -> Material {
        self.material
    }
    /// The propagation model.
    pub fn model(&self) -> Model {
        self.model
    }
    /// Δd, the step size: the distance one [`step`](Self::step) advances.
    pub fn step_size(&self) -> f64 {
        self.step_size
    }
    /// The anchors, as given.
    pub fn anchors(&self) -> &[Anchor] {
        &self.anchors
    }
    /// How its bodies may be refined (`None`: not at all).
    pub fn refine_options(&self) -> Option<Refine> {
        self.refine
    }
    /// Its refinement depth: 0 for an object built from an outline or a pattern, one more
    /// than its parent's for one made by [`refine`](Self::refine).
    pub fn depth(&self) -> u32 {
        self.lineage.depth()
    }
    /// Its place among refinements.
    pub(crate) fn lineage(&self) -> &Lineage {
        &self.lineage
    }
    /// The same object placed at `lineage` (what a refinement makes of a new object).
    pub(crate) fn with_lineage(mut self, lineage: Lineage) -> Fracture {
        self.lineage = lineage;
        self
    }
    /// Whether cell `c` is anchored.
    pub fn is_anchored(&self, c: u32) -> bool {
        self.anchored[c as usize]
    }

    /// Sets the material for strikes made from now on (earlier strikes keep theirs).
    pub fn set_material(&mut self, material: Material) -> Result<(), Error> {
        material.validate()?;
        self.material = material;
        Ok(())
    }

    /// Heap bytes held by the object, pattern included (for the memory benchmark).
    pub fn heap_bytes(&self) -> usize {
        let w = &self.world;
        let strikes: usize = self
            .strikes
            .iter()
            .map(|s| s.distances.heap_bytes() + s.heap.capacity() * 16)
            .sum::<usize>()
            + self.strikes.capacity() * std::mem::size_of::<Strike>()
            + self.world.active.capacity() * 4;
        self.pattern.heap_bytes()
            + self.graph.heap_bytes()
            + strikes
            + w.nodes.capacity() * std::mem::size_of::<NodeState>()
            + w.hits.capacity() * std::mem::size_of::<Hit>()
            + w.edges.capacity() * std::mem::size_of::<EdgeState>()
            + w.cracked.heap_bytes()
            + w.touched.heap_bytes()
            + (w.pending.capacity() + w.due.capacity()) * 16
            + w.open.capacity() * 4
            + w.joined.heap_bytes()
            + w.bodies.capacity() * std::mem::size_of::<Body>()
            + (w.cell_body.capacity() + w.stamp.capacity()) * 4
            + w.log.heap_bytes()
            + w.detached.capacity() * std::mem::size_of::<Record>()
            + self.anchored.capacity()
            + self.lineage.path().len() * 4
    }
}
