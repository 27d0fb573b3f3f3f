//! `crackSegments` and `tips`: the cracks now as segments and the tips as points. Whole
//! cracks only accumulate while time moves forward, so their segments are kept between
//! frames and only the new ones appended; the partial ones are drawn anew each frame.

use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use super::views::view_f64;
use super::Fracture;
use crate::events::EventKind;
use crate::fracture;

/// The buffers the crack views look into.
#[derive(Default)]
pub(super) struct Cracks {
    /// The whole cracked edges (the first `whole_len` numbers, from the first
    /// `whole_events` events of the log, kept between frames), then the partial ones.
    segments: Vec<f64>,
    whole_len: usize,
    whole_events: usize,
    tips: Vec<f64>,
}

impl Cracks {
    /// Drops the kept whole-crack segments (after a strike or a seek, either of which may
    /// rewrite the history they came from).
    pub fn forget(&mut self) {
        self.whole_len = 0;
        self.whole_events = 0;
    }

    /// The segments of `fracture`'s cracks now.
    fn segments(&mut self, fracture: &fracture::Fracture) -> &[f64] {
        if fracture.events().len() < self.whole_events {
            self.forget();
        }
        let p = fracture.pattern();
        let events = fracture.events();
        self.segments.truncate(self.whole_len);
        for ev in events.since(self.whole_events) {
            if let EventKind::EdgeCracked { edge, .. } = ev.kind {
                let [a, b] = p.edges()[edge as usize].nodes.map(|n| p.node(n));
                self.segments.extend([a.x, a.y, b.x, b.y]);
            }
        }
        self.whole_events = events.len();
        self.whole_len = self.segments.len();
        for (e, front) in fracture.partial_edges() {
            let nodes = p.edges()[e as usize].nodes;
            for i in 0..2 {
                if front[i] > 0.0 {
                    let a = p.node(nodes[i]);
                    let b = a + (p.node(nodes[1 - i]) - a) * front[i];
                    self.segments.extend([a.x, a.y, b.x, b.y]);
                }
            }
        }
        &self.segments
    }

    /// The tips of `fracture`'s cracks now.
    fn tips(&mut self, fracture: &fracture::Fracture) -> &[f64] {
        self.tips.clear();
        for t in fracture.tips() {
            self.tips
                .extend([t.pos.x, t.pos.y, if t.moving { 1.0 } else { 0.0 }]);
        }
        &self.tips
    }
}

#[wasm_bindgen]
impl Fracture {
    /// The cracks now, `x0, y0, x1, y1` per segment: whole cracked edges first, then the
    /// partial ones from a node to its tip. Zero-copy view, valid until the next call that
    /// can allocate.
    #[wasm_bindgen(js_name = crackSegments)]
    pub fn crack_segments(&mut self) -> Float64Array {
        view_f64(self.cracks.segments(&self.inner))
    }

    /// The crack tips now, `x, y, moving` (1 or 0) per tip. Zero-copy view, valid until
    /// the next call that can allocate.
    pub fn tips(&mut self) -> Float64Array {
        view_f64(self.cracks.tips(&self.inner))
    }
}
