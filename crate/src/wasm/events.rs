//! `drainEvents` and `bodies`: each item is written as 8 numbers (and the cells it lists
//! appended to one list), and JS builds the objects from them (`js.rs`) in one call
//! instead of a property set per field.

use js_sys::Array;
use wasm_bindgen::prelude::*;

use super::js::{kiretsu_bodies, kiretsu_events};
use super::Fracture;
use crate::events::EventKind;

/// The numbers of the items on their way to JS, 8 an item, and the cells they list.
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
        let items = &mut self.items;
        items.clear();
        for b in self.inner.bodies() {
            let (start, end) = items.list(&b.cells);
            let main = if b.main { 1.0 } else { 0.0 };
            let detached = b.detached_at.unwrap_or(f64::NAN);
            items.numbers.extend([
                b.area,
                b.centroid.x,
                b.centroid.y,
                main,
                detached,
                0.0,
                start,
                end,
            ]);
        }
        kiretsu_bodies(&items.numbers, &items.cells)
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
                ],
                EventKind::FragmentDetached {
                    body,
                    cells,
                    area,
                    centroid,
                } => {
                    let (start, end) = items.list(cells);
                    let id = (*body).into();
                    [2.0, ev.time, id, *area, centroid.x, centroid.y, start, end]
                }
            };
            items.numbers.extend(item);
        }
        kiretsu_events(&items.numbers, &items.cells)
    }
}
