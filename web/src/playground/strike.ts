// A strike from the page: a canvas point turned into the engine's frame — a piece in the
// air is struck where it is drawn — and handed to the scene, with a word for a miss.

import { MOTION, rigidOfMotion } from '../physics';
import type { Airborne } from '../physics';
import type { PiecePaths } from '../render';
import { invertRigid } from '../view';
import type { Messages } from './messages';
import type { Scene } from './scene';
import type { Screen } from './screen';

export class Striker {
  /** A context of its own for hit tests against the pieces' paths. */
  private readonly hitCtx: CanvasRenderingContext2D;

  constructor(
    private readonly scene: Scene,
    private readonly screen: Screen,
    private readonly paths: PiecePaths,
    private readonly messages: Messages,
    /** Called after a strike landed. */
    private readonly struck: () => void,
  ) {
    const hit = document.createElement('canvas').getContext('2d');
    if (!hit) throw new Error('this browser has no 2D canvas');
    this.hitCtx = hit;
  }

  /** Strikes at canvas pixel (px, py) with world direction (dx, dy). */
  strikeAt(px: number, py: number, dx: number, dy: number): void {
    const scene = this.scene, view = this.screen.view;
    if (!scene.fracture || !view) return;
    let [x, y] = view.toWorld(px, py);
    const flying = scene.air.flying;
    // A piece in the air is struck where it is drawn: back into the engine's frame.
    if (scene.settings.gravity && flying.length > 0) {
      let hit: Airborne | null = null;
      for (let i = flying.length - 1; i >= 0 && !hit; i--) {
        const a = flying[i]!;
        const [bx, by] = invertRigid(rigidOfMotion(scene.air.motion, MOTION * i, a.rigid), x, y);
        if (this.hitCtx.isPointInPath(this.pathOf(a), bx, by)) hit = a;
      }
      if (hit) {
        [x, y] = invertRigid(hit.rigid, x, y);
        const c = hit.rigid.cos, s = hit.rigid.sin;
        [dx, dy] = [c * dx + s * dy, -s * dx + c * dy];
      } else if (flying.some((a) => this.hitCtx.isPointInPath(this.pathOf(a), x, y))) {
        this.messages.show('Nothing there any more: that piece has fallen away.');
        return;
      }
    }
    const refused = scene.strike(x, y, dx, dy);
    if (refused !== null) {
      this.messages.show(refused.includes('outside the object') ? 'Missed: click on the object to strike it.' : refused, 'info', 2500);
      return;
    }
    this.messages.hide();
    this.struck();
  }

  /** A piece's body as a path in the engine's frame. */
  private pathOf(a: Airborne): Path2D {
    const geo = this.scene.geometry;
    return geo ? this.paths.cells(geo, a.flight, this.scene.bodies().cells(a.flight.body)) : new Path2D();
  }
}
