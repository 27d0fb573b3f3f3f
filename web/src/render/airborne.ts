// The pieces drawn moved (falling, or at rest where they fell): small ones by hand, large
// ones as canvas paths with borders and rims (or, with an image, their part of it).

import { MOTION, rigidOfMotion } from '../physics';
import type { Airborne } from '../physics';
import type { Frame } from './frame';
import type { Points } from './front';
import type { PiecePaths } from './piece-paths';
import { SmallPieces } from './small-pieces';
import { COLORS, RIM_WIDTH } from './style';
import { paintImage } from './texture';

/** With many pieces in the air, one smaller than this (radius, CSS px) is rasterised by hand. */
const SMALL_PIECE = 30;
/**
 * With an image, only pieces smaller than this are rasterised by hand (in their colour
 * under the image): a larger one shows its part of the image, as the engine draws it.
 */
const SMALL_TEXTURED_PIECE = 8;
/** Beyond this many pieces in the air, the small ones are rasterised by hand. */
const MANY_PIECES = 80;

/** Pieces in the air: small ones by hand, large ones as canvas paths with borders and rims. */
export class Airborne2D {
  private readonly small = new SmallPieces();
  /** This frame's pieces drawn as paths (kept between frames). */
  private readonly largeList: Airborne[] = [];

  /** `paths`: the pieces' paths, kept between frames (shared with the page's hit tests). */
  constructor(private readonly paths: PiecePaths) {}

  invalidate(): void {
    this.small.invalidate();
  }

  /** Whether the small pieces are rasterised by hand this frame (and the crack tips with them). */
  static byHand(fr: Frame): boolean {
    return fr.flying.length > MANY_PIECES;
  }

  /**
   * Draws the pieces in the air; `tips`: the crack tips, drawn with the small pieces by
   * hand when `byHand` (see `byHand`). `paths`: the store of `fr.geometry`'s pieces, when
   * it is not the one given at construction (one renderer drawing several objects' pieces).
   */
  draw(fr: Frame, tips: Points | null, paths: PiecePaths = this.paths, byHand = Airborne2D.byHand(fr)): void {
    if (fr.flying.length === 0) return;
    const { ctx, view, geometry, dpr } = fr;
    // A few pieces: all as anti-aliased paths. Many: the small ones by hand.
    let large = fr.flying;
    if (byHand) {
      large = this.largeList;
      this.largeList.length = 0;
      const small = fr.texture ? SMALL_TEXTURED_PIECE : SMALL_PIECE;
      this.small.drawPieces(fr, fr.flying, small * dpr, this.largeList, tips);
    } else fr.flying.forEach((a, i) => rigidOfMotion(fr.motion, MOTION * i, a.rigid));
    if (large.length === 0) return;

    // Each piece's paths are kept in the engine's frame and drawn moved: rebuilt only when
    // the piece loses cells.
    const s = view.scale;
    for (const a of large) {
      const cells = fr.bodies.cells(a.piece.body);
      const rim = paths.rim(geometry, a.piece, cells);
      view.apply(ctx, a.rigid);
      // Debris fades out.
      ctx.globalAlpha = a.alpha;
      if (fr.texture) {
        // Its part of the image, and its rim along the edges it broke off along: a line
        // twice the rim's width, clipped to the piece.
        ctx.save();
        ctx.clip(rim);
        paintImage(ctx, fr.texture);
        ctx.strokeStyle = COLORS.rim;
        ctx.lineWidth = (2 * RIM_WIDTH * dpr) / s;
        ctx.lineCap = 'round';
        ctx.stroke(paths.broken(geometry, a.piece, cells));
        ctx.restore();
      } else {
        ctx.fillStyle = COLORS.fragment;
        ctx.fill(rim); // the same area as its cells' polygons, with far fewer edges
        if (cells.length > 1) {
          ctx.strokeStyle = COLORS.border;
          ctx.lineWidth = (0.8 * dpr) / s;
          ctx.stroke(paths.cells(geometry, a.piece, cells));
        }
      }
      ctx.strokeStyle = COLORS.crack;
      ctx.lineWidth = Math.min(1.5 * dpr, fr.widths.crack) / s;
      ctx.lineCap = 'square';
      ctx.stroke(rim);
    }
    ctx.globalAlpha = 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }
}
