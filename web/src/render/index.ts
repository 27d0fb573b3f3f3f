// The playground's two renderers and what they draw from. Canvas 2D draws from the
// engine's query buffers and moves falling fragments itself; tiny-skia is the engine's own
// picture, `render(w, h, transforms)`, falling fragments and all, put into the canvas as
// ImageData. Render reads the physics (the pieces and their motion rows); the physics
// never reads render.
//
// - `style`: the paper's colours and the crack line widths.
// - `geometry`: the object's cells, copied out of wasm memory once, and what is found from them.
// - `body-index`: the cells grouped by body.
// - `frame`: what a renderer is given each frame, and the stage timing both use.
// - `layers`: canvases the size of the stage kept between frames.
// - `marks`: the paint layer of whole cracks and fragments, in log order.
// - `front`: the partial cracks and their tips.
// - `spans`, `piece-raster`: the hand rasteriser of the small pieces in the air.
// - `small-pieces`: its layer, put onto the canvas tile by tile.
// - `piece-paths`: each piece's paths, kept by body id.
// - `texture`: the object's image, how it lies on the pieces, each cell's colour under it.
// - `airborne`: the pieces in the air, small ones by hand, large ones as paths.
// - `canvas2d`: the Canvas 2D renderer.
// - `skia`: the tiny-skia renderer.

export { Airborne2D } from './airborne';
export { BodyIndex } from './body-index';
export { Canvas2DRenderer } from './canvas2d';
export { countBefore } from './frame';
export type { CrackLog, FragmentRecord, Frame, Mark, Renderer } from './frame';
export { Geometry } from './geometry';
export { PiecePaths } from './piece-paths';
export { SkiaRenderer } from './skia';
export { COLORS, widthsFor } from './style';
export { spriteTexture } from './texture';
export type { SpriteTexture } from './texture';
