// The Canvas 2D renderer: draws from the engine's query buffers and moves the falling
// fragments itself.

import { Airborne2D } from './airborne';
import { fillAroundStage, stage } from './frame';
import type { Frame, Renderer } from './frame';
import { drawFront, Points } from './front';
import { Marks } from './marks';
import type { PiecePaths } from './piece-paths';

export class Canvas2DRenderer implements Renderer {
  readonly name = 'Canvas 2D';
  private readonly marks = new Marks();
  private readonly airborne: Airborne2D;
  private readonly tips = new Points();

  /** `paths`: the pieces' paths in the engine's frame, kept between frames. */
  constructor(paths: PiecePaths) {
    this.airborne = new Airborne2D(paths);
  }

  invalidate(): void {
    this.marks.invalidate();
    this.airborne.invalidate();
  }

  draw(fr: Frame): void {
    stage(fr, '');
    // Around the stage (the marks sheet, opaque, covers the stage itself).
    fillAroundStage(fr);
    this.marks.update(fr);
    stage(fr, 'marks: update');
    this.marks.compose(fr);
    stage(fr, 'marks: compose');
    // With many pieces in the air the tips are drawn by hand with the small ones (300 small
    // discs as paths cost Chromium's software rasteriser ~0.5 ms).
    const tips = Airborne2D.byHand(fr) ? this.tips : null;
    drawFront(fr, fr.falling, tips);
    stage(fr, 'front');
    this.airborne.draw(fr, tips);
    stage(fr, 'airborne');
  }
}

