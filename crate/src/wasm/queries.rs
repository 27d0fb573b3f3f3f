//! The numbers and copies: counts of the pattern and of the state now, the outline, the
//! state as JSON.

use js_sys::{Array, Float64Array};
use wasm_bindgen::prelude::*;

use super::read::expect_number;
use super::Fracture;

/// A point `(x, y)` of numbers.
fn point(x: &JsValue, y: &JsValue) -> Result<[f64; 2], JsError> {
    Ok([
        expect_number(x, || "x".into())?,
        expect_number(y, || "y".into())?,
    ])
}

#[wasm_bindgen]
impl Fracture {
    /// The number of cells.
    #[wasm_bindgen(getter, js_name = cellCount)]
    pub fn cell_count(&self) -> u32 {
        self.inner.pattern().cells().len() as u32
    }

    /// The number of graph nodes.
    #[wasm_bindgen(getter, js_name = nodeCount)]
    pub fn node_count(&self) -> u32 {
        self.inner.pattern().node_count() as u32
    }

    /// The number of graph edges.
    #[wasm_bindgen(getter, js_name = edgeCount)]
    pub fn edge_count(&self) -> u32 {
        self.inner.pattern().edges().len() as u32
    }

    /// The number of bodies now (ids `0..bodyCount`).
    #[wasm_bindgen(getter, js_name = bodyCount)]
    pub fn body_count(&self) -> u32 {
        self.inner.body_count() as u32
    }

    /// The number of crack tips now.
    #[wasm_bindgen(getter, js_name = tipCount)]
    pub fn tip_count(&self) -> u32 {
        self.inner.unordered_tips().count() as u32
    }

    /// The number of crack tips still moving now.
    #[wasm_bindgen(getter, js_name = activeTipCount)]
    pub fn active_tip_count(&self) -> u32 {
        self.inner.unordered_tips().filter(|t| t.moving).count() as u32
    }

    /// The cell a strike at `(x, y)` would hit now: the cell containing the point, or,
    /// for a point on the outline or at most half a cell size outside it, the cell at the
    /// nearest surface point; `null` farther out (or for NaN). Throws for a coordinate
    /// that is not a number.
    #[wasm_bindgen(js_name = cellAt, unchecked_return_type = "number | null")]
    pub fn cell_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
    ) -> Result<JsValue, JsError> {
        let p = point(&x, &y)?;
        Ok(self.inner.cell_at(p).map_or(JsValue::NULL, JsValue::from))
    }

    /// The body of `cellAt(x, y)`'s cell now (the body a strike there hits), or `null`.
    #[wasm_bindgen(js_name = bodyAt, unchecked_return_type = "number | null")]
    pub fn body_at(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: JsValue,
    ) -> Result<JsValue, JsError> {
        let p = point(&x, &y)?;
        Ok(self.inner.body_at(p).map_or(JsValue::NULL, JsValue::from))
    }

    /// `[minX, minY, maxX, maxY]` of the outline (a copy).
    pub fn bounds(&self) -> Float64Array {
        let (min, max) = self.inner.pattern().outline().bounds();
        Float64Array::from(&[min.x, min.y, max.x, max.y][..])
    }

    /// The outline's outer ring, flat x,y, counter-clockwise (a copy); its holes are in
    /// [`outlineRings`](Self::outline_rings).
    pub fn outline(&self) -> Float64Array {
        flat(self.inner.pattern().outline().points())
    }

    /// Every ring of the outline, flat x,y (copies): the outer ring counter-clockwise
    /// first, then the holes clockwise — a form `new Fracture` takes.
    #[wasm_bindgen(js_name = outlineRings, unchecked_return_type = "Float64Array[]")]
    pub fn outline_rings(&self) -> Array {
        self.inner.pattern().outline().rings().map(flat).collect()
    }

    /// The state as JSON, byte for byte what `kiretsu simulate` writes.
    #[wasm_bindgen(js_name = stateJson)]
    pub fn state_json(&self) -> String {
        crate::scenario::state_json(&self.inner)
    }
}

/// Points as a `Float64Array` of flat x,y pairs (a copy).
// Made in JS, number by number: no wasm memory is asked for, so no view is detached.
pub(super) fn flat(points: &[glam::DVec2]) -> Float64Array {
    let flat = Float64Array::new_with_length(2 * points.len() as u32);
    for (i, p) in points.iter().enumerate() {
        flat.set_index(2 * i as u32, p.x);
        flat.set_index(2 * i as u32 + 1, p.y);
    }
    flat
}
