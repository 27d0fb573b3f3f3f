// The rows of pixels a polygon covers, as the hand rasteriser fills it.

/**
 * The rows of pixels a polygon covers, as the hand rasterisers fill it: a pixel is inside if
 * its centre lies between the leftmost and the rightmost crossing of its row's centre line
 * with the polygon's sides (exactly the inside for convex polygons, as the cells are).
 */
export class Spans {
  /** Rows `rowFrom..rowTo`; row `rowFrom + at` covers columns `left[at]..right[at]` (none if left > right). */
  rowFrom = 0;
  rowTo = -1;
  /** The columns it may cover (one to spare on each side: a crossing may round past a corner). */
  colFrom = 0;
  colTo = -1;
  left = new Int32Array(64);
  right = new Int32Array(64);

  /** Finds the spans of polygon `xs` (`n` points, x, y each, in pixels) clipped to a w×h raster; false if it covers no row. */
  of(xs: Float64Array, n: number, w: number, h: number): boolean {
    let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
    for (let k = 0; k < 2 * n; k += 2) {
      const x = xs[k]!, y = xs[k + 1]!;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
    // Pixel rows whose centre the polygon spans, clipped to the raster.
    const rowFrom = Math.max(0, Math.ceil(minY - 0.5)) | 0, rowTo = Math.min(h - 1, Math.ceil(maxY - 0.5) - 1) | 0;
    if (rowFrom > rowTo) return false;
    this.rowFrom = rowFrom;
    this.rowTo = rowTo;
    this.colFrom = Math.max(0, Math.ceil(minX - 0.5) - 1) | 0;
    this.colTo = Math.min(w - 1, Math.ceil(maxX - 0.5)) | 0;
    const rows = rowTo - rowFrom + 1;
    if (rows > this.left.length) {
      this.left = new Int32Array(2 * rows);
      this.right = new Int32Array(2 * rows);
    }
    const left = this.left, right = this.right;
    // Each side, at the centres of the rows it crosses (exactly the rows where one end is at
    // or above the centre, one below): the first column right of the crossing. Every row
    // meets at least one side going down and one going up; in a convex polygon (the cells,
    // but a few on a concave outline) exactly one each. So first the sides going down write
    // their columns straight into `left` and those going up into `right` (swapped below if
    // need be), counting the rows each way: if a row met more than one, the polygon is done
    // again keeping each row's least and greatest crossing.
    let oneEach = true;
    for (;;) {
      if (!oneEach) {
        left.fill(0x3fffffff, 0, rows);
        right.fill(-0x3fffffff, 0, rows);
      }
      let downRows = 0, upRows = 0;
      for (let k = 0; k < n; k++) {
        const kb = k + 1 < n ? k + 1 : 0;
        const pxa = xs[2 * k]!, pya = xs[2 * k + 1]!, pyb = xs[2 * kb + 1]!;
        if (pya === pyb) continue;
        const slope = (xs[2 * kb]! - pxa) / (pyb - pya), down = pya < pyb;
        const r0 = Math.max(rowFrom, Math.ceil((down ? pya : pyb) - 0.5)) | 0, r1 = Math.min(rowTo, Math.ceil((down ? pyb : pya) - 0.5) - 1) | 0;
        if (r0 > r1) continue;
        if (oneEach) {
          const to = down ? left : right;
          for (let row = r0; row <= r1; row++) to[row - rowFrom] = Math.ceil(pxa + (row + 0.5 - pya) * slope - 0.5) | 0;
          if (down) downRows += r1 - r0 + 1;
          else upRows += r1 - r0 + 1;
          continue;
        }
        for (let row = r0; row <= r1; row++) {
          const col = Math.ceil(pxa + (row + 0.5 - pya) * slope - 0.5) | 0, at = row - rowFrom;
          if (col < left[at]!) left[at] = col;
          if (col > right[at]!) right[at] = col;
        }
      }
      if (!oneEach || (downRows === rows && upRows === rows)) break;
      oneEach = false;
    }
    // Each row's span of pixels whose centre is inside, clipped.
    for (let at = 0; at < rows; at++) {
      const a = left[at]!, b = right[at]!, swap = oneEach && b < a, l = swap ? b : a, r = (swap ? a : b) - 1;
      left[at] = l > 0 ? l : 0;
      right[at] = r < w - 1 ? r : w - 1;
    }
    return true;
  }
}
