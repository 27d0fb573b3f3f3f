//! One frame's views, made together: the first view or count asked for after the object
//! changed fills every view buffer for the new state, so the other queries of the frame
//! only hand out views and allocate nothing.
//!
//! A view dies when wasm memory grows (the buffer under it is replaced and every view of
//! it reads as empty). Filling one buffer per query could grow memory in the middle of a
//! frame and kill the views the earlier queries returned; filling them all at the first
//! query grows it only before any view of the new state exists.

use super::Fracture;

impl Fracture {
    /// Marks the views out of date: called by everything that changes the object.
    pub(super) fn changed(&mut self) {
        self.frame_ready = false;
    }

    /// Fills every view buffer for the state now, unless that was done since the last
    /// change.
    pub(super) fn prepare_frame(&mut self) {
        if self.frame_ready {
            return;
        }
        let moved = self.cells.fill(&self.inner);
        self.cracks.fill(&self.inner, &self.cells.bodies, moved);
        self.frame_ready = true;
    }
}
