//! The colours and line widths of a picture.

/// Colours (RGBA, 8 bits a channel, straight alpha) and line widths (in pixels) of a
/// picture. A width or radius ≤ 0 leaves that layer out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// What is behind the object.
    pub background: [u8; 4],
    /// Fill of the main body (the paper's green "original object").
    pub main_fill: [u8; 4],
    /// Fill of the fragments (the paper's yellow, fully separated pieces).
    pub fragment_fill: [u8; 4],
    /// Colour of the borders between cells (the fracture pattern).
    pub cell_border: [u8; 4],
    /// Width of the cell borders (below 1 pixel a line is drawn one pixel wide, fainter).
    pub cell_border_width: f32,
    /// Colour of the object's outline.
    pub outline: [u8; 4],
    /// Width of the outline.
    pub outline_width: f32,
    /// Colour of the cracks.
    pub crack: [u8; 4],
    /// Width of the cracks.
    pub crack_width: f32,
    /// Colour of the crack tips.
    pub tip: [u8; 4],
    /// Radius of the crack tips' dots.
    pub tip_radius: f32,
    /// Colour of the rim drawn inside a piece along each edge where it broke off (not
    /// along the object's outline): its cross-section, over the fill (a translucent dark
    /// one shades the texture under it).
    pub rim: [u8; 4],
    /// Width of the rims, inward from the broken edge.
    pub rim_width: f32,
}

impl Default for Style {
    /// The paper's colours on a light paper-white background: a green main body, yellow
    /// fragments, faint dark cell borders, near-black cracks and red tips; no rims.
    fn default() -> Style {
        Style {
            background: [246, 244, 238, 255],
            main_fill: [92, 178, 84, 255],
            fragment_fill: [244, 204, 52, 255],
            cell_border: [20, 40, 20, 70],
            cell_border_width: 0.8,
            outline: [34, 52, 34, 255],
            outline_width: 1.5,
            crack: [24, 20, 18, 255],
            crack_width: 1.8,
            tip: [214, 38, 38, 255],
            tip_radius: 2.4,
            rim: [16, 10, 6, 120],
            rim_width: 0.0,
        }
    }
}

impl Style {
    /// A style for a texture ([`Renderer::set_texture`](super::Renderer::set_texture)):
    /// the default's, without the cell borders (the pattern is not seen until it cracks)
    /// and with rims 3 pixels wide along the broken edges.
    pub fn textured() -> Style {
        Style {
            cell_border_width: 0.0,
            rim_width: 3.0,
            ..Style::default()
        }
    }
}
