//! The cells as zero-copy views: their polygons (static, made on first use) and, each
//! frame, the body of every cell and which bodies are the main one.

use js_sys::{Float64Array, Uint32Array, Uint8Array};
use wasm_bindgen::prelude::*;

use super::views::{view_f64, view_u32, view_u8};
use super::Fracture;
use crate::fracture;

/// The buffers the cell views look into.
#[derive(Default)]
pub(super) struct CellViews {
    /// Static cell geometry, filled on first use.
    coords: Vec<f64>,
    offsets: Vec<u32>,
    /// Per-frame buffers, refilled by each call.
    bodies: Vec<u32>,
    main: Vec<u8>,
}

impl CellViews {
    /// Fills the polygons of `fracture`'s cells, once.
    fn fill(&mut self, fracture: &fracture::Fracture) {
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
}

#[wasm_bindgen]
impl Fracture {
    /// Every cell polygon (counter-clockwise), concatenated as flat x,y. Static, but a
    /// zero-copy view: valid until the next call that can allocate.
    #[wasm_bindgen(js_name = cellCoords)]
    pub fn cell_coords(&mut self) -> Float64Array {
        self.cells.fill(&self.inner);
        view_f64(&self.cells.coords)
    }

    /// `cellCount + 1` offsets into `cellCoords`, counted in points (x,y pairs): cell `c`
    /// is points `offsets[c]..offsets[c+1]`. A zero-copy view like `cellCoords`.
    #[wasm_bindgen(js_name = cellOffsets)]
    pub fn cell_offsets(&mut self) -> Uint32Array {
        self.cells.fill(&self.inner);
        view_u32(&self.cells.offsets)
    }

    /// The body id of every cell now. Zero-copy view, valid until the next call that can
    /// allocate.
    #[wasm_bindgen(js_name = cellBodies)]
    pub fn cell_bodies(&mut self) -> Uint32Array {
        let n = self.inner.pattern().cells().len() as u32;
        self.cells.bodies.clear();
        self.cells
            .bodies
            .extend((0..n).map(|c| self.inner.cell_body(c)));
        view_u32(&self.cells.bodies)
    }

    /// Per body: 1 if it is the main body now, else 0. Zero-copy view, valid until the
    /// next call that can allocate.
    #[wasm_bindgen(js_name = bodyMain)]
    pub fn body_main(&mut self) -> Uint8Array {
        let n = self.inner.body_count() as u32;
        self.cells.main.clear();
        self.cells
            .main
            .extend((0..n).map(|b| u8::from(self.inner.is_main(b))));
        view_u8(&self.cells.main)
    }
}
