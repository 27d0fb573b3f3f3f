//! `crackSegments`, `crackEdges`, `crackBodies` and `tips`: the cracks now as segments,
//! with the edge each lies on and the bodies on its two sides, and the tips as points.
//! Whole cracks only accumulate while time moves forward, so their segments are kept
//! between frames and only the new ones appended; the partial ones are made anew each
//! frame.

use js_sys::{Float64Array, Uint32Array};
use wasm_bindgen::prelude::*;

use super::views::{view_f64, view_u32};
use super::Fracture;
use crate::events::EventKind;
use crate::fracture;

/// The buffers the crack views look into.
#[derive(Default)]
pub(super) struct Cracks {
    /// `x0, y0, x1, y1` per segment: the whole cracked edges (the first `whole` segments,
    /// from the first `whole_events` events of the log, kept between frames), then the
    /// partial ones.
    segments: Vec<f64>,
    /// The edge of each segment.
    edges: Vec<u32>,
    /// The bodies of each segment's edge's two cells (left, right), the first
    /// `bodies_kept` segments' kept while no cell changes body.
    bodies: Vec<u32>,
    whole: usize,
    whole_events: usize,
    bodies_kept: usize,
    /// `x, y, moving` per tip.
    tips: Vec<f64>,
}

impl Cracks {
    /// Drops the kept whole-crack segments (after a strike or a seek, either of which may
    /// rewrite the history they came from).
    pub fn forget(&mut self) {
        self.whole = 0;
        self.whole_events = 0;
        self.bodies_kept = 0;
    }

    /// Makes the segments, their edges and bodies, and the tips of `fracture` now, given
    /// the body of every cell now and whether any changed since the last call.
    pub fn fill(&mut self, fracture: &fracture::Fracture, cell_bodies: &[u32], moved: bool) {
        if fracture.events().len() < self.whole_events {
            self.forget();
        }
        let p = fracture.pattern();
        let events = fracture.events();
        self.segments.truncate(4 * self.whole);
        self.edges.truncate(self.whole);
        for ev in events.since(self.whole_events) {
            if let EventKind::EdgeCracked { edge, .. } = ev.kind {
                let [a, b] = p.edges()[edge as usize].nodes.map(|n| p.node(n));
                self.segments.extend([a.x, a.y, b.x, b.y]);
                self.edges.push(edge);
            }
        }
        self.whole_events = events.len();
        self.whole = self.edges.len();
        for (e, front) in fracture.partial_edges() {
            let nodes = p.edges()[e as usize].nodes;
            for i in 0..2 {
                if front[i] > 0.0 {
                    let a = p.node(nodes[i]);
                    let b = a + (p.node(nodes[1 - i]) - a) * front[i];
                    self.segments.extend([a.x, a.y, b.x, b.y]);
                    self.edges.push(e);
                }
            }
        }
        if moved {
            self.bodies_kept = 0;
        }
        self.bodies.truncate(2 * self.bodies_kept);
        for &e in &self.edges[self.bodies_kept..] {
            let cells = p.edges()[e as usize].cells;
            self.bodies.extend(cells.map(|c| cell_bodies[c as usize]));
        }
        self.bodies_kept = self.whole;
        self.tips.clear();
        for t in fracture.tips() {
            let moving = if t.moving { 1.0 } else { 0.0 };
            self.tips.extend([t.pos.x, t.pos.y, moving]);
        }
    }
}

#[wasm_bindgen]
impl Fracture {
    /// The cracks now, `x0, y0, x1, y1` per segment: whole cracked edges first, then the
    /// partial ones from a node to its tip. A zero-copy view, valid for the frame (see
    /// the class docs).
    #[wasm_bindgen(js_name = crackSegments)]
    pub fn crack_segments(&mut self) -> Float64Array {
        self.prepare_frame();
        view_f64(&self.cracks.segments)
    }

    /// The edge each crack segment lies on, one per segment of `crackSegments`, in its
    /// order (an edge with partial cracks from both ends appears twice). Edge ids are those
    /// of the `edge_cracked` events. A zero-copy view, valid for the frame.
    #[wasm_bindgen(js_name = crackEdges)]
    pub fn crack_edges(&mut self) -> Uint32Array {
        self.prepare_frame();
        view_u32(&self.cracks.edges)
    }

    /// The bodies on the two sides of each crack segment now, two per segment of
    /// `crackSegments` (its edge's left cell's body, then its right cell's): a renderer
    /// moving pieces draws a segment under the transform of each of its bodies — once
    /// when both are one body (a crack inside a piece), twice when it runs between two
    /// (it is on both rims). A zero-copy view, valid for the frame.
    #[wasm_bindgen(js_name = crackBodies)]
    pub fn crack_bodies(&mut self) -> Uint32Array {
        self.prepare_frame();
        view_u32(&self.cracks.bodies)
    }

    /// The crack tips now, `x, y, moving` (1 or 0) per tip. A zero-copy view, valid for
    /// the frame.
    pub fn tips(&mut self) -> Float64Array {
        self.prepare_frame();
        view_f64(&self.cracks.tips)
    }
}
