// A strike from the page: a canvas point turned into the engine's frame and handed to the
// scene, with a word for a miss. With gravity on, any piece — in the air or at rest — is
// struck where it is drawn: the click goes back through the piece's rigid motion into the
// object, onto its surface if it lands just outside. A piece of one cell, which the strike
// cannot crack, is shattered too: it becomes an object of its own with finer cells, struck
// there (see `refined`); a click on a shattered piece's piece shatters that one in turn
// (it is no strike on the object), down to the depth limit, where a click says so and
// changes nothing.

import type { Landing, Piece } from 'kiretsu/rapier';
import type { Messages } from './messages';
import type { Scene } from './scene';
import type { Screen } from './screen';

export class Striker {
  constructor(
    private readonly scene: Scene,
    private readonly screen: Screen,
    private readonly messages: Messages,
    /** Called after a strike landed. */
    private readonly struck: () => void,
  ) {}

  /** Where canvas pixel (px, py) lands on the object with gravity on (see `FractureBodies.locate`), else null. */
  landing(px: number, py: number): Landing | null {
    const scene = this.scene, view = this.screen.view, physics = scene.physics;
    if (!view || !physics || !scene.settings.gravity) return null;
    const [x, y] = view.toWorld(px, py);
    return physics.bodies.locate(x, y);
  }

  /** Whether canvas pixel (px, py) is on the object or a piece (else a drag there throws a ball). */
  onObject(px: number, py: number): boolean {
    const scene = this.scene, view = this.screen.view;
    if (!view || !scene.geometry) return false;
    if (scene.settings.gravity && scene.physics) {
      const [x, y] = view.toWorld(px, py);
      return scene.refined.locate(x, y, 0, -1) !== null || this.landing(px, py) !== null;
    }
    const [x, y] = view.toWorld(px, py);
    return scene.geometry.cellAt(x, y) >= 0;
  }

  /** Strikes at canvas pixel (px, py) with world direction (dx, dy). */
  strikeAt(px: number, py: number, dx: number, dy: number): void {
    const scene = this.scene, view = this.screen.view;
    if (!scene.fracture || !view) return;
    let [x, y] = view.toWorld(px, py);
    const physics = scene.physics;
    let piece: Piece | undefined;
    if (physics && scene.settings.gravity) {
      const shard = scene.refined.locate(x, y, dx, dy);
      if (shard) {
        this.shattered(scene.shatterShard(shard));
        return;
      }
      const at = physics.bodies.locate(x, y);
      piece = at ? physics.bodies.piece(at.body) : undefined;
      if (!at || (piece && physics.retired(piece))) {
        this.messages.show('Missed: click on the object or a piece to strike it.', 'info', 2500);
        return;
      }
      [dx, dy] = physics.bodies.directionToObject(at.body, dx, dy);
      ({ x, y } = at);
    }
    const refused = scene.strike(x, y, dx, dy);
    if (refused !== null) {
      this.messages.show(refused.includes('outside the object') ? 'Missed: click on the object to strike it.' : refused, 'info', 2500);
      return;
    }
    this.messages.hide();
    this.struck();
    // (The strike stays in the object's history and the link, as any strike on a piece.)
    if (piece && piece.cells === 1) this.shattered(scene.shatterPiece(piece, x, y, dx, dy));
  }

  /** After a shattering: a word on a refusal (at the depth limit, the floor, or the bound on shattered pieces). */
  private shattered(refused: string | null): void {
    if (refused === null) this.messages.hide();
    else this.messages.show(`This piece does not break again: ${refused}`, 'info', 3500);
  }
}
