// Each piece in the air as paths in the engine's frame, kept between frames by body id:
// drawn moved by the Canvas 2D renderer, and hit-tested by the page's clicks.

import type { Flight } from '../physics';
import type { Geometry } from './geometry';

/** One body's paths, for the flight and the cell counts they were made for. */
interface Entry {
  flight: Flight;
  cells: Path2D | undefined;
  cellsFor: number;
  rim: Path2D | undefined;
  rimFor: number;
}

/**
 * The paths of the pieces in the air, by body. An entry holds for the flight it was made
 * for (a body launched again in a new branch of history is another flight) and the cell
 * count it had (a piece only loses cells, to pieces splitting off it); each path is
 * rebuilt when that changes, and the whole store is emptied with the object it is of.
 */
export class PiecePaths {
  private readonly byBody = new Map<number, Entry>();

  /** Forgets every path (the object was rebuilt). */
  clear(): void {
    this.byBody.clear();
  }

  /** The polygons of `cells`, the cells `flight`'s body has now. */
  cells(geometry: Geometry, flight: Flight, cells: Uint32Array): Path2D {
    const e = this.entry(flight);
    if (!e.cells || e.cellsFor !== cells.length) {
      e.cells = geometry.cellsPath(cells);
      e.cellsFor = cells.length;
    }
    return e.cells;
  }

  /** The boundary of `cells`, the cells `flight`'s body has now (see `Geometry.boundaryPath`). */
  rim(geometry: Geometry, flight: Flight, cells: Uint32Array): Path2D {
    const e = this.entry(flight);
    if (!e.rim || e.rimFor !== cells.length) {
      e.rim = geometry.boundaryPath(cells);
      e.rimFor = cells.length;
    }
    return e.rim;
  }

  private entry(flight: Flight): Entry {
    let e = this.byBody.get(flight.body);
    if (!e || e.flight !== flight) {
      e = { flight, cells: undefined, cellsFor: -1, rim: undefined, rimFor: -1 };
      this.byBody.set(flight.body, e);
    }
    return e;
  }
}
