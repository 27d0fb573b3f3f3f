//! `drainEvents`, `bodies` and `body`: each item is written as a few numbers (10 an event,
//! 8 a body) and the cells it lists appended to one list, and JS builds the objects from
//! them (`js.rs`) in one call instead of a property set per field.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::glue::bad;
use super::js::{kiretsu_bodies, kiretsu_events};
use super::read::expect_number;
use super::Fracture;
use crate::error::Num;
use crate::events::EventKind;
use crate::fracture::BodyInfo;

/// The numbers of the items on their way to JS and the cells they list.
#[derive(Default)]
pub(super) struct Items {
    numbers: Vec<f64>,
    cells: Vec<u32>,
}

impl Items {
    fn clear(&mut self) {
        self.numbers.clear();
        self.cells.clear();
    }

    /// Appends body `b`'s 8 numbers and its cells.
    fn body(&mut self, b: &BodyInfo) {
        let (start, end) = self.list(&b.cells);
        let main = if b.main { 1.0 } else { 0.0 };
        let detached = b.detached_at.unwrap_or(f64::NAN);
        let (x, y) = (b.centroid.x, b.centroid.y);
        self.numbers
            .extend([b.area, x, y, main, detached, 0.0, start, end]);
    }

    /// Appends `cells` to the list; returns where they start and end in it.
    fn list(&mut self, cells: &[u32]) -> (f64, f64) {
        let start = self.cells.len() as f64;
        self.cells.extend_from_slice(cells);
        (start, self.cells.len() as f64)
    }
}

#[wasm_bindgen]
impl Fracture {
    /// Every body now, by id (copies).
    #[wasm_bindgen(unchecked_return_type = "BodyInfo[]")]
    pub fn bodies(&mut self) -> Array {
        self.items.clear();
        for b in self.inner.bodies() {
            self.items.body(&b);
        }
        kiretsu_bodies(&self.items.numbers, &self.items.cells)
    }

    /// Body `id` now, as `bodies()` lists it (a copy), or `null` if there is no such body
    /// now: after a `fragment_detached` event, `body(event.parent)` is the parent's new
    /// area and centroid. Throws for an id that is not a whole number from 0.
    #[wasm_bindgen(unchecked_return_type = "BodyInfo | null")]
    pub fn body(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] id: JsValue,
    ) -> Result<JsValue, JsError> {
        let b = expect_number(&id, || "the body id".into())?;
        if !(b.fract() == 0.0 && b >= 0.0) {
            return Err(bad(format!(
                "the body id must be a whole number from 0, got {}",
                Num(b)
            )));
        }
        let Some(info) = (b <= f64::from(u32::MAX))
            .then(|| self.inner.body(b as u32))
            .flatten()
        else {
            return Ok(JsValue::NULL);
        };
        self.items.clear();
        self.items.body(&info);
        Ok(kiretsu_bodies(&self.items.numbers, &self.items.cells).get(0))
    }

    /// The events since the last call, in time order (after seeking back they replay as
    /// time passes them again).
    #[wasm_bindgen(js_name = drainEvents, unchecked_return_type = "KiretsuEvent[]")]
    pub fn drain_events(&mut self) -> Array {
        let items = &mut self.items;
        items.clear();
        for ev in self.inner.drain_events() {
            let item = match &ev.kind {
                EventKind::NodeReached { node, strike, pos } => [
                    0.0,
                    ev.time,
                    (*node).into(),
                    (*strike).into(),
                    pos.x,
                    pos.y,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                ],
                EventKind::EdgeCracked { edge, point } => [
                    1.0,
                    ev.time,
                    (*edge).into(),
                    0.0,
                    point.x,
                    point.y,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                ],
                EventKind::FragmentDetached {
                    body,
                    parent,
                    strike,
                    cells,
                    area,
                    centroid,
                } => {
                    let (start, end) = items.list(cells);
                    let (id, x, y) = ((*body).into(), centroid.x, centroid.y);
                    let (parent, strike) = ((*parent).into(), (*strike).into());
                    [2.0, ev.time, id, *area, x, y, start, end, parent, strike]
                }
            };
            items.numbers.extend(item);
        }
        kiretsu_events(&items.numbers, &items.cells)
    }
}
