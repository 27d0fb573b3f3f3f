//! One frame's facts: the fracture's state, the style and the view it is drawn in, where
//! each body goes, and what kept drawings must match to be reused.

use super::affine::Affine;
use super::bodies::{body_maps, BodyShapes, BodyTransform, Placement};
use super::outline::OutlinePieces;
use super::raster::Clip;
use super::texture::{Laid, Texture, TextureKey};
use super::{Style, View};
use crate::{Fracture, Pattern};

/// What a kept drawing was made for: the picture's size, the view, the pattern (its
/// identity) and the part of the style it depends on, `S`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct DrawnFor<S> {
    width: u32,
    height: u32,
    view: View,
    pattern: u64,
    style: S,
}

/// What a kept layer of lines was drawn for: the lines' width.
pub(super) type LayerKey = DrawnFor<f32>;

/// What a kept picture of the pieces depends on besides the geometry: the style, and the
/// texture laid on them, if any.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Look {
    style: Style,
    texture: Option<TextureKey>,
}

/// What one frame draws.
pub(super) struct Frame<'a> {
    pub(super) fracture: &'a Fracture,
    pub(super) pattern: &'a Pattern,
    pub(super) style: &'a Style,
    pub(super) view: &'a View,
    /// The picture's size.
    pub(super) width: u32,
    pub(super) height: u32,
    /// The picture's area, widened: what is drawn is clipped to it.
    pub(super) clip: Clip,
    /// Each cell's body, and whether each body is the main one.
    pub(super) cell_body: Vec<u32>,
    pub(super) main: Vec<bool>,
    /// The maps to draw with (the plain view first) and where each body is drawn.
    pub(super) maps: Vec<Affine>,
    pub(super) placement: Vec<Placement>,
    /// Whether any body is moved.
    pub(super) moving: bool,
    /// The outline's pieces of each cell (`outline_segments`).
    pub(super) outline: &'a [[u32; 3]],
    /// The edges with a crack running in them, and how far it has run from each end.
    pub(super) partial: Vec<(u32, [f64; 2])>,
    /// The moved bodies' centres and reaches.
    pub(super) shapes: &'a BodyShapes,
    /// By map: whether the moved body is drawn from its sprite or as a speck rather than
    /// line by line (empty at rest).
    pub(super) from_sprite: Vec<bool>,
    /// The texture laid on the pieces instead of the flat fills, if any.
    pub(super) laid: Option<Laid<'a>>,
}

impl<'a> Frame<'a> {
    /// The frame of `fracture` drawn into a `width × height` picture, its bodies moved by
    /// `transforms` (bringing the kept shapes and outline pieces up to date), untextured.
    pub(super) fn new(
        fracture: &'a Fracture,
        style: &'a Style,
        view: &'a View,
        transforms: &[BodyTransform],
        (width, height): (u32, u32),
        shapes: &'a mut BodyShapes,
        outline: &'a mut OutlinePieces,
    ) -> Frame<'a> {
        let pattern = fracture.pattern();
        let cell_body = fracture.cell_bodies();
        let main: Vec<bool> = (0..fracture.body_count() as u32)
            .map(|b| fracture.is_main(b))
            .collect();
        let reach = style
            .cell_border_width
            .max(style.crack_width)
            .max(style.outline_width)
            .max(style.rim_width)
            .max(2.0 * style.tip_radius) as f64;
        let (maps, placement) = body_maps(
            shapes,
            fracture,
            pattern.id(),
            &cell_body,
            view,
            transforms,
            (width, height),
            reach,
        );
        let moving = placement.iter().any(|&p| p != Placement::InPlace);
        Frame {
            fracture,
            pattern,
            style,
            view,
            width,
            height,
            clip: Clip::new(width, height),
            cell_body,
            main,
            maps,
            placement,
            moving,
            outline: outline.of(fracture),
            partial: fracture.partial_edges(),
            shapes,
            from_sprite: Vec::new(),
            laid: None,
        }
    }

    /// The frame with `texture` laid on the pieces (on the object's bounds unless it has a
    /// rectangle of its own).
    pub(super) fn textured(self, texture: Option<&'a Texture>) -> Frame<'a> {
        let bounds = self.pattern.outline().bounds();
        Frame {
            laid: texture.map(|t| Laid::new(t, bounds)),
            ..self
        }
    }

    /// Where the body of cell `c` is drawn.
    pub(super) fn place(&self, c: u32) -> Placement {
        self.placement[self.cell_body[c as usize] as usize]
    }

    /// 1 for a cell of a fragment, 0 for one of the main body.
    pub(super) fn fragment(&self, c: u32) -> u32 {
        u32::from(!self.main[self.cell_body[c as usize] as usize])
    }

    /// Whether moved map `m` is drawn here line by line (not from a sprite or as a speck).
    pub(super) fn direct_map(&self, m: u32) -> bool {
        self.from_sprite.get(m as usize) != Some(&true)
    }

    /// The map of a body at `p` that is moved and drawn line by line.
    pub(super) fn direct(&self, p: Placement) -> Option<u32> {
        p.moved().filter(|&m| self.direct_map(m))
    }

    /// What the pieces look like in this frame besides their geometry.
    pub(super) fn look(&self) -> Look {
        Look {
            style: *self.style,
            texture: self.laid.map(|laid| laid.key),
        }
    }

    /// What a drawing that depends on `style` is made for in this frame.
    pub(super) fn drawn_for<S>(&self, style: S) -> DrawnFor<S> {
        DrawnFor {
            width: self.width,
            height: self.height,
            view: *self.view,
            pattern: self.pattern.id(),
            style,
        }
    }
}
