// The small pieces in the air (and the crack tips with them), rasterised by hand and put
// into a layer tile by tile.

import type { Airborne } from '../physics';
import { stage } from './frame';
import type { Frame } from './frame';
import type { Points } from './front';
import { Layer } from './layers';
import { PieceRaster, TILE } from './piece-raster';
import type { Box } from './piece-raster';

/**
 * Small pieces in the air, rasterised in JS (`PieceRaster`) into one ImageData: Chromium's
 * software canvas spends microseconds on each small path it fills, and a shattered 10k-cell
 * object has thousands of pieces in the air at once. No anti-aliasing (they are a few
 * pixels wide and moving); each piece larger than a speck gets a one-pixel dark rim. Pieces
 * are painted one after the other, rim and all, later ones over earlier ones.
 */
export class SmallPieces extends Layer {
  private image: ImageData | null = null;
  private raster: PieceRaster | null = null;

  /**
   * Rasterises the crack tips in `tips` (if any) and then the pieces in `pieces` smaller
   * than `limit` (radius, canvas px), puts the tiles written into the layer and draws it;
   * the other pieces go into `large`.
   */
  drawPieces(fr: Frame, pieces: readonly Airborne[], limit: number, large: Airborne[], tips: Points | null): void {
    const st = fr.view.stage, w = st.w, h = st.h;
    if (this.fresh(fr, '') || !this.image || !this.raster || this.image.width !== w || this.image.height !== h) {
      this.image = new ImageData(w, h);
      this.raster = new PieceRaster(new Uint32Array(this.image.data.buffer), w, h);
    }
    const raster = this.raster;
    raster.clear();
    stage(fr, 'small: clear');
    if (tips) raster.paintTips(fr.view, tips, fr.widths.tip);
    raster.paint(fr, pieces, limit, large);
    stage(fr, 'small: raster');
    // Only the tiles this frame or the last one wrote, in runs along each row of tiles.
    const now = raster.tilesNow, last = raster.tilesLast, tw = raster.tilesX;
    for (let ty = 0; ty < raster.tilesY; ty++) {
      for (let tx = 0; tx < tw; ) {
        const t = ty * tw + tx;
        if (!now[t] && !last[t]) {
          tx++;
          continue;
        }
        let end = tx + 1;
        while (end < tw && (now[ty * tw + end] || last[ty * tw + end])) end++;
        const x0 = tx * TILE, y0 = ty * TILE;
        this.ctx.putImageData(this.image, 0, 0, x0, y0, Math.min(w, end * TILE) - x0, Math.min(h, y0 + TILE) - y0);
        tx = end;
      }
    }
    // The pieces' box and the tips' (along the front, often far above the pieces), as one
    // box where they meet (a pixel drawn twice would be blended twice).
    const box = raster.box, tipBox = raster.tipBox;
    if (!box.empty() && !tipBox.empty() && box.meets(tipBox)) {
      box.add(tipBox.x0, tipBox.y0, tipBox.x1, tipBox.y1);
      this.drawBox(fr, box);
    } else {
      if (!box.empty()) this.drawBox(fr, box);
      if (!tipBox.empty()) this.drawBox(fr, tipBox);
    }
    stage(fr, 'small: put+draw');
  }

  /** Draws the layer's pixels in `box` onto the frame. */
  private drawBox(fr: Frame, box: Box): void {
    const st = fr.view.stage, { x0, y0 } = box, cw = box.x1 - x0 + 1, ch = box.y1 - y0 + 1;
    fr.ctx.drawImage(this.canvas, x0, y0, cw, ch, st.x + x0, st.y + y0, cw, ch);
  }
}
