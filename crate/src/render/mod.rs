//! Drawing a fracture's state with `tiny-skia` (SPEC §6): the main body green and the
//! fragments yellow (the paper's colours) or the object's own image, thin cell borders,
//! the outline, dark cracks — whole cracked edges and partial ones from a node to its tip
//! — and the tips as dots.
//!
//! One renderer serves the CLI (PNG files), the tests (golden images), the README's
//! figures and the browser (an RGBA buffer in wasm memory shown as `ImageData`).
//!
//! ```
//! use kiretsu::render::{render, Style, View};
//! use kiretsu::{Fracture, Options};
//!
//! let slab = [[0.0, 0.0], [400.0, 0.0], [400.0, 200.0], [0.0, 200.0]];
//! let mut f = Fracture::new(&slab, &Options::default())?;
//! f.strike([200.0, 195.0], [0.0, -1.0], None)?;
//! f.propagate(40.0)?;
//! let view = View::of(&f, 320, 180);
//! let pixmap = render(&f, &Style::default(), &view, &[]).expect("a 320×180 pixmap");
//! assert_eq!(pixmap.data().len(), 320 * 180 * 4); // RGBA, row by row, top row first
//! # Ok::<(), kiretsu::Error>(())
//! ```
//!
//! **Layers**, bottom to top: background; the fills; the rims; the cell borders; the
//! cracks; the outline; the tips. Moved bodies ([`BodyTransform`]) are drawn over the
//! rest: where they were is a hole (background, with the broken edges round it as cracks),
//! and each moved body is drawn whole — fill, rims, borders, cracks, outline — over those
//! before it, in the order of body ids; a moved body entirely off the picture costs
//! nothing more. A rim ([`Style::rim_width`], none by default) is a line along an edge
//! where a piece broke off (between two bodies, not along the outline), offset into the
//! piece by half its width: each piece's cross-section, on its own side.
//!
//! **Textures.** With a [`Texture`] ([`Renderer::set_texture`]), the object's image is
//! drawn instead of the two fills, laid on its rectangle (the object's bounds by
//! default; row 0 at the top) and sampled bilinearly at each pixel's centre, through the
//! exact-area coverage of what it fills: in place the whole outline (kept between frames,
//! as the image does not depend on the bodies); a moved piece through its own map after
//! the texture's, so it carries its part of the image as it moves and turns. Its sprite
//! holds its part of the image too. A speck is drawn flat in the image's mean colour
//! under its cell (the texels whose centres lie in it, worked out once per cell and kept
//! by `Pattern::id`): a few pixels across, sampling it per pixel would cost more than it
//! shows. Specks have no rim. The sampler is integer arithmetic of its own (16.16 fixed
//! point, weights in 256ths), not tiny-skia's pattern shader: see `texture`.
//!
//! **Cost.** A frame costs the pixels covered plus the cells and edges walked, not a draw
//! call per cell. The fills are two tiny-skia paths — the green region and the yellow one,
//! each as the closed loops of its boundary rather than cell by cell — so its scan
//! converter sees the bodies' outlines, not every cell's. Everything else — borders,
//! cracks, the outline, the tips (dots are segments of no length) — is a layer of
//! anti-aliased lines that this module rasterises straight into an 8-bit coverage mask,
//! and the layers are painted two at a time in one integer pass over the pixels they
//! touch. Moved bodies are filled by an exact-area scanline accumulator and painted within
//! their own boxes, so thousands of small pieces in flight cost their pixels. (That raster
//! code, and why it is not tiny-skia's strokes and fills, is `raster`.)
//! A moved body with no crack running in it is drawn that way once, unmoved, into a small
//! premultiplied sprite, and each frame only composited under its transform (source-over,
//! bilinear, or the nearest texel for a sprite at most 24 texels across — the pieces of a
//! shattering, a few pixels wide; at a move by whole pixels either matches the direct
//! drawing within 2 levels a channel), row by row over just the samples that reach its
//! content: see `Sprites`. A one-cell piece a few pixels wide (a speck: up to 6 pixels
//! from its centre to its farthest corner, the thousands of pieces of a shattering) has
//! no sprite: it is drawn flat each frame, fill within its cracks' width of its sides and
//! crack colour there, without anti-aliasing (`Specks::draw`) — its sprite's texels
//! cost more to fetch and blend than its few rows cost to work out.
//!
//! **Frames.** A [`Renderer`] keeps its masks between frames: the borders' (every edge in
//! place, whatever moves) and the outline's coverage is reused while they are drawn the
//! same, the cracks' (every cracked edge in place, less those between two moved cells:
//! inside a hole) grows by the edges cracked since the last frame while time only moves
//! forward and no body starts moving, and only the partial cracks, the cracks round the
//! holes and the moved bodies are drawn anew; the rims' grows by the edges broken since
//! while those it holds stay broken and in place. Once bodies move, the picture under the
//! cracks — background, fills (the moved bodies' cells too, under their holes) and
//! borders — is kept as well, while the fills stay the same; with a texture, the picture
//! of the background and the image is kept at rest too (it does not depend on the
//! bodies). Coverage is combined by maximum, which does not depend on order, so a kept
//! mask holds exactly the bytes a fresh one would: frames are identical with or without
//! the cache ([`render`] and [`render_into`] use a fresh renderer). A renderer holds up to
//! twelve masks of the picture's size (a byte a pixel each; ten without rims) and, once
//! bodies move or with a texture, a copy of the picture's base (four bytes a pixel), two
//! `f32` sums a pixel (three with a texture) and the sprites of the moved bodies on the
//! picture (about four bytes a pixel they cover; a sprite is remade when its body changes
//! and dropped when the body is not drawn from it, so a renderer kept for hours holds only
//! what is on the picture); with a texture, also a speck colour a cell (eight bytes). A
//! [`Texture`] holds its image, four bytes a pixel, shared by its clones.
//!
//! **Determinism.** tiny-skia rasterises and samples textures deterministically (no
//! threads, the same result on every SIMD level), the world→pixel mapping is plain `f64`
//! multiply and add, the line coverage plain `f32` arithmetic, a speck's mean colour
//! integer sums, and the rotation of a moved fragment uses a portable sine/cosine of our
//! own, so the same state gives the same pixels natively and in wasm.
//!
//! **Pixels.** [`Pixmap::data`] is RGBA, 8 bits a channel, rows top to bottom, with
//! premultiplied alpha. With an opaque background (the default) every pixel is opaque, so
//! the bytes are also the straight RGBA that a canvas `ImageData` expects.

mod affine; // the world → pixel maps: the view's, a moved body's
mod bodies; // moved bodies: their transforms, kept shapes and placements
mod fills; // groups of cells filled: boundaries, loops, tiny-skia's fill of them
mod frame; // one frame's facts, and what kept drawings are keyed on
mod lines; // the kinds of lines, and a body's lines by kind
mod outline; // the outline cut into each cell's pieces
mod raster; // the raster code: line masks, the area filler, compositing
mod renderer; // the renderer and its frame's stages
mod segments; // world segments mapped to pixels and clipped
mod specks; // moved one-cell bodies a few pixels wide, drawn flat
mod sprites; // moved bodies drawn once and composited under their transforms
mod style; // colours and line widths
mod texture; // the object's image laid on the pieces
mod view; // the mapping from the world to a picture

pub use tiny_skia;
pub use tiny_skia::Pixmap;

pub use bodies::BodyTransform;
pub use renderer::{render, render_into, Renderer};
pub use style::Style;
pub use texture::{Texture, MAX_TEXTURE_SIDE};
pub use view::View;
