// Each piece drawn moved as paths in the engine's frame, kept between frames by body id:
// drawn moved by the Canvas 2D renderer, and hit-tested by the page's clicks.

import type { Piece } from 'kiretsu/rapier';
import type { Geometry } from './geometry';

/** A path, and the cell count it was made for. */
interface Kept {
  path: Path2D;
  cells: number;
}

/** One body's paths, for the piece they were made for. */
interface Entry {
  piece: Piece;
  polygons: Kept | null;
  rim: Kept | null;
  broken: Kept | null;
}

/** `kept` if it was made for `cells` cells, else a new path from `make`. */
function keptFor(kept: Kept | null, cells: number, make: () => Path2D): Kept {
  return kept && kept.cells === cells ? kept : { path: make(), cells };
}

/**
 * The paths of the pieces drawn moved, by body. An entry holds for the piece it was made
 * for (a body put back by a seek, or broken off again in a new branch of history, is
 * another piece) and the cell count it had (a piece only loses cells, to pieces splitting
 * off it); each path is rebuilt when that changes, and the whole store is emptied with the
 * object it is of.
 */
export class PiecePaths {
  private readonly byBody = new Map<number, Entry>();

  /** Forgets every path (the object was rebuilt). */
  clear(): void {
    this.byBody.clear();
  }

  /** The polygons of `cells`, the cells `piece`'s body has now. */
  cells(geometry: Geometry, piece: Piece, cells: Uint32Array): Path2D {
    const e = this.entry(piece);
    return (e.polygons = keptFor(e.polygons, cells.length, () => geometry.cellsPath(cells))).path;
  }

  /** The boundary of `cells`, the cells `piece`'s body has now (see `Geometry.boundaryPath`). */
  rim(geometry: Geometry, piece: Piece, cells: Uint32Array): Path2D {
    const e = this.entry(piece);
    return (e.rim = keptFor(e.rim, cells.length, () => geometry.boundaryPath(cells))).path;
  }

  /** The sides `cells` (the cells `piece`'s body has now) broke off along (see `Geometry.brokenPath`). */
  broken(geometry: Geometry, piece: Piece, cells: Uint32Array): Path2D {
    const e = this.entry(piece);
    return (e.broken = keptFor(e.broken, cells.length, () => geometry.brokenPath(cells))).path;
  }

  private entry(piece: Piece): Entry {
    let e = this.byBody.get(piece.body);
    if (!e || e.piece !== piece) {
      e = { piece, polygons: null, rim: null, broken: null };
      this.byBody.set(piece.body, e);
    }
    return e;
  }
}
