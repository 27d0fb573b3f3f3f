//! The cells as zero-copy views: their polygons (static, made once) and, each frame, the
//! body of every cell and which bodies are the main one.

use js_sys::{Float64Array, Uint32Array, Uint8Array};
use wasm_bindgen::prelude::*;

use super::views::{view_f64, view_u32, view_u8};
use super::Fracture;
use crate::fracture;

/// The buffers the cell views look into.
#[derive(Default)]
pub(super) struct CellViews {
    /// Static cell geometry, filled once.
    coords: Vec<f64>,
    offsets: Vec<u32>,
    /// The body of every cell and whether each body is the main one, as of the last fill.
    pub(super) bodies: Vec<u32>,
    main: Vec<u8>,
    /// Whether the bodies must be found afresh even if their count is the same (a strike
    /// may have started a new branch of history, a seek moved to another time).
    stale: bool,
}

impl CellViews {
    /// Fills the polygons of `fracture`'s cells, once.
    fn fill_polygons(&mut self, fracture: &fracture::Fracture) {
        if !self.offsets.is_empty() {
            return;
        }
        let p = fracture.pattern();
        let (poly, starts) = p.polygons();
        let points = p.points();
        self.coords = poly
            .iter()
            .flat_map(|&k| [points[k as usize].x, points[k as usize].y])
            .collect();
        self.offsets = starts.to_vec();
    }

    /// The bodies may have changed in a way their count does not show.
    pub fn forget(&mut self) {
        self.stale = true;
    }

    /// Fills everything for `fracture` now; returns whether any cell's body changed.
    /// Bodies are numbered in creation order and the bodies at a time are a prefix of
    /// them, so while their count stays the same (and no strike or seek rewrote
    /// history) every cell keeps its body.
    pub fn fill(&mut self, fracture: &fracture::Fracture) -> bool {
        self.fill_polygons(fracture);
        let bodies = fracture.body_count();
        let cells = fracture.pattern().cells().len() as u32;
        if !self.stale && self.main.len() == bodies && self.bodies.len() == cells as usize {
            return false;
        }
        self.stale = false;
        self.bodies.clear();
        self.bodies
            .extend((0..cells).map(|c| fracture.cell_body(c)));
        self.main.clear();
        self.main
            .extend((0..bodies as u32).map(|b| u8::from(fracture.is_main(b))));
        true
    }
}

#[wasm_bindgen]
impl Fracture {
    /// Every cell polygon (counter-clockwise), concatenated as flat x,y. Static; a
    /// zero-copy view, valid for the frame (see the class docs).
    #[wasm_bindgen(js_name = cellCoords)]
    pub fn cell_coords(&mut self) -> Float64Array {
        self.prepare_frame();
        view_f64(&self.cells.coords)
    }

    /// `cellCount + 1` offsets into `cellCoords`, counted in points (x,y pairs): cell `c`
    /// is points `offsets[c]..offsets[c+1]`. A zero-copy view like `cellCoords`.
    #[wasm_bindgen(js_name = cellOffsets)]
    pub fn cell_offsets(&mut self) -> Uint32Array {
        self.prepare_frame();
        view_u32(&self.cells.offsets)
    }

    /// The body id of every cell now. A zero-copy view, valid for the frame.
    #[wasm_bindgen(js_name = cellBodies)]
    pub fn cell_bodies(&mut self) -> Uint32Array {
        self.prepare_frame();
        view_u32(&self.cells.bodies)
    }

    /// Per body: 1 if it is the main body now, else 0. A zero-copy view, valid for the
    /// frame.
    #[wasm_bindgen(js_name = bodyMain)]
    pub fn body_main(&mut self) -> Uint8Array {
        self.prepare_frame();
        view_u8(&self.cells.main)
    }
}
