//! Moved bodies drawn once into sprites and composited under their transforms, frame after
//! frame: which bodies are, and the sprites kept for them.
//!
//! - `sprite`: one body's texels, composited under a transform;
//! - `body`: drawing a body unmoved into a sprite's pixmap.

mod body;
mod sprite;

use tiny_skia::Pixmap;

use super::affine::Affine;
use super::frame::{DrawnFor, Frame, Look};
use super::specks::SPECK_RADIUS;
use body::BodyPainter;
#[cfg(test)]
pub(super) use sprite::NEAREST_TEXELS;
pub(super) use sprite::{span, Sprite};

/// The most sprites made in one frame: a shattering detaches thousands of pieces at once,
/// and those beyond it are drawn directly until a later frame makes theirs.
const SPRITES_PER_FRAME: usize = 384;

/// The quicker ways a frame may draw a moved body in instead of line by line: from its
/// sprite, or (with sprites) flat as a speck. A renderer takes both; tests turn them off
/// to compare with the drawing line by line.
#[derive(Clone, Copy, Debug)]
pub(super) struct Shortcuts {
    pub(super) sprites: bool,
    pub(super) specks: bool,
}

impl Shortcuts {
    /// Every shortcut.
    pub(super) const ALL: Shortcuts = Shortcuts {
        sprites: true,
        specks: true,
    };
}

/// Moved bodies drawn once, unmoved, into small transparent pixmaps (sprites) and
/// composited where they are now, frame after frame: a moving piece then costs the
/// pixels it covers, not its fill and line masks each frame. A body with a crack running
/// in it (a partial edge or a tip) is drawn directly; a sprite is redrawn when its body's
/// cells, cracks or main/fragment role changed since the frame before, and dropped when
/// its body is not drawn from it in a frame (at rest, moved off the picture, gone after a seek),
/// so the sprites held are those of the pieces on the picture. All are dropped when the
/// picture's size, the style, the texture, the view or the pattern changes.
#[derive(Debug, Default)]
pub(super) struct Sprites {
    /// What the sprites were drawn for.
    key: Option<DrawnFor<Look>>,
    /// Body id → its sprite.
    pub(super) by_body: Vec<Option<Sprite>>,
    /// Whether each body's sprite was drawn from this frame.
    used: Vec<bool>,
    /// This frame's moved bodies by map, and which of them are drawn from sprites.
    pub(super) body_of_map: Vec<u32>,
    cached: Vec<bool>,
    /// This frame's specks by map: the cell of a moved one-cell body a few pixels wide,
    /// drawn flat (`Specks::draw`) instead of from a sprite.
    pub(super) specks: Vec<Option<u32>>,
    /// Draws the sprites.
    painter: BodyPainter,
    /// The cells of the bodies whose sprites are made this frame, by map.
    cells: Vec<u32>,
    /// What the sprites held show: the frame before's bodies of the cells, cracked edges
    /// and main bodies.
    seen: Seen,
}

/// A frame's bodies of the cells, cracked edges and main bodies.
#[derive(Debug, Default)]
struct Seen {
    cell_body: Vec<u32>,
    cracked: Vec<bool>,
    main: Vec<bool>,
}

impl Sprites {
    /// Which maps (moved bodies on the picture) are drawn from sprites or as specks this
    /// frame, making the sprites missing or out of date (up to `SPRITES_PER_FRAME`).
    /// `cracked` says which edges have cracked.
    #[inline(never)]
    pub(super) fn prepare(
        &mut self,
        frame: &Frame,
        cracked: &[bool],
        shortcuts: Shortcuts,
    ) -> &[bool] {
        let key = Some(frame.drawn_for(frame.look()));
        if self.key != key {
            self.by_body.clear();
            self.key = key;
        }
        self.drop_changed(frame, cracked);
        let bodies = frame.placement.len();
        self.by_body.truncate(bodies);
        self.by_body.resize_with(bodies, || None);
        self.used.clear();
        self.used.resize(bodies, false);
        self.body_of_map.clear();
        self.body_of_map.resize(frame.maps.len(), 0);
        for (b, p) in frame.placement.iter().enumerate() {
            if let Some(m) = p.moved() {
                self.body_of_map[m as usize] = b as u32;
            }
        }
        let build = self.choose(frame, shortcuts);
        if !build.is_empty() {
            let start = self.group_cells(frame, &build);
            for &m in &build {
                let b = self.body_of_map[m];
                let mine = &self.cells[start[m] as usize..start[m + 1] as usize];
                let in_body = |c: u32| frame.cell_body[c as usize] == b;
                let fragment = !frame.main[b as usize];
                let sprite = self.painter.draw(frame, mine, in_body, cracked, fragment);
                self.cached[m] = sprite.is_some();
                self.by_body[b as usize] = sprite.map(|(at, pixmap)| Sprite::new(at, &pixmap));
            }
        }
        for (m, &cached) in self.cached.iter().enumerate() {
            if cached && self.specks[m].is_none() {
                self.used[self.body_of_map[m] as usize] = true;
            }
        }
        &self.cached
    }

    /// Drops the sprites of the bodies that changed since the frame before: that a cell
    /// of came from or went to, that an edge along or inside cracked in or healed in (after
    /// a seek), or that became or stopped being the main body.
    fn drop_changed(&mut self, frame: &Frame, cracked: &[bool]) {
        let (seen, by_body) = (&mut self.seen, &mut self.by_body);
        if seen.cell_body.len() != frame.cell_body.len() || seen.cracked.len() != cracked.len() {
            by_body.clear();
        } else {
            let mut drop = |b: u32| {
                if let Some(sprite) = by_body.get_mut(b as usize) {
                    *sprite = None;
                }
            };
            for (&was, &now) in seen.cell_body.iter().zip(&frame.cell_body) {
                if was != now {
                    drop(was);
                    drop(now);
                }
            }
            let edges = frame.pattern.edges();
            for (e, (&was, &now)) in seen.cracked.iter().zip(cracked).enumerate() {
                if was != now {
                    for c in edges[e].cells {
                        drop(frame.cell_body[c as usize]);
                    }
                }
            }
            for (b, (&was, &now)) in seen.main.iter().zip(&frame.main).enumerate() {
                if was != now {
                    drop(b as u32);
                }
            }
        }
        seen.cell_body.clone_from(&frame.cell_body);
        seen.cracked.clear();
        seen.cracked.extend_from_slice(cracked);
        seen.main.clone_from(&frame.main);
    }

    /// Which maps have a crack running in them: those are drawn line by line (as is map 0,
    /// the view's).
    fn cracks_running(frame: &Frame) -> Vec<bool> {
        let mut running = vec![false; frame.maps.len()];
        running[0] = true;
        let edges = frame.pattern.edges();
        for &(e, _) in &frame.partial {
            for c in edges[e as usize].cells {
                if let Some(m) = frame.place(c).moved() {
                    running[m as usize] = true;
                }
            }
        }
        running
    }

    /// Marks the maps drawn as specks and from the sprites held, and returns the maps
    /// whose sprites are to be made.
    fn choose(&mut self, frame: &Frame, shortcuts: Shortcuts) -> Vec<usize> {
        let map_count = frame.maps.len();
        let running = Sprites::cracks_running(frame);
        let mut build = Vec::new();
        self.cached.clear();
        self.cached.resize(map_count, false);
        self.specks.clear();
        self.specks.resize(map_count, None);
        let mut any_speck = false;
        for (m, &running) in running.iter().enumerate().skip(1) {
            if running || !shortcuts.sprites {
                continue;
            }
            let b = self.body_of_map[m] as usize;
            let shape = &frame.shapes.shapes[b];
            if shape.cells == 1
                && shape.radius2.sqrt() * frame.view.scale <= SPECK_RADIUS
                && shortcuts.specks
            {
                // (Its cell is found below; it needs no sprite.)
                (self.cached[m], self.specks[m], any_speck) = (true, Some(0), true);
                continue;
            }
            if self.by_body[b].is_some() {
                self.cached[m] = true;
            } else if build.len() < SPRITES_PER_FRAME {
                build.push(m);
            }
        }
        if any_speck {
            for c in 0..frame.cell_body.len() as u32 {
                if let Some(m) = frame.place(c).moved() {
                    if self.specks[m as usize].is_some() {
                        self.specks[m as usize] = Some(c);
                    }
                }
            }
        }
        build
    }

    /// Puts the cells of the maps in `build` into `cells`, grouped by map (a counting
    /// sort): map `m`'s are `cells[start[m]..start[m + 1]]`, with `start` returned.
    fn group_cells(&mut self, frame: &Frame, build: &[usize]) -> Vec<u32> {
        let map_count = frame.maps.len();
        let mut start = vec![0u32; map_count + 1];
        let mut wanted = vec![false; map_count];
        for &m in build {
            wanted[m] = true;
        }
        let wanted_of_cell = |c: u32| frame.place(c).moved().filter(|&m| wanted[m as usize]);
        let cell_count = frame.cell_body.len() as u32;
        for c in 0..cell_count {
            if let Some(m) = wanted_of_cell(c) {
                start[m as usize + 1] += 1;
            }
        }
        for m in 0..map_count {
            start[m + 1] += start[m];
        }
        let mut at = start.clone();
        self.cells.clear();
        self.cells.resize(start[map_count] as usize, 0);
        for c in 0..cell_count {
            if let Some(m) = wanted_of_cell(c) {
                self.cells[at[m as usize] as usize] = c;
                at[m as usize] += 1;
            }
        }
        start
    }

    /// Composites map `m`'s sprite into `pixmap` under `to_pixel` (see `Sprite::draw`).
    pub(super) fn draw(&self, pixmap: &mut Pixmap, m: u32, to_pixel: &Affine) {
        if let Some(sprite) = &self.by_body[self.body_of_map[m as usize] as usize] {
            sprite.draw(pixmap, to_pixel);
        }
    }

    /// Drops the sprites not drawn from since the last `prepare`.
    pub(super) fn finish(&mut self) {
        for (sprite, used) in self.by_body.iter_mut().zip(&self.used) {
            if !used {
                *sprite = None;
            }
        }
        if self.used.len() < self.by_body.len() {
            self.by_body.truncate(self.used.len());
        }
        self.used.fill(false);
    }
}
