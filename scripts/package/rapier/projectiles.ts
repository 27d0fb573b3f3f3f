// Balls a game throws, and the contacts they make: each new contact with a collider
// reported with its point, the ball's direction and the impulse it brings (its mass
// times its speed into the surface just before the step in which it touched).

import type { Collider, EventQueue, Rapier, RigidBody, World } from './rapier-api.js';

export interface Ball {
  readonly rigid: RigidBody;
  readonly collider: Collider;
  readonly radius: number;
}

/** A ball's new contact with another collider (world coordinates). */
export interface Contact {
  ball: Ball;
  /** The collider touched. */
  other: number;
  /** Where: on the ball's surface, towards the other collider. */
  x: number;
  y: number;
  /** The ball's direction of travel before the contact (unit length). */
  dx: number;
  dy: number;
  /** Mass times speed into the surface before the contact. */
  impulse: number;
}

export class Projectiles {
  private readonly balls = new Map<number, Ball>();
  /** Per ball (by collider handle): its velocity before the step under way. */
  private readonly before = new Map<number, [number, number]>();
  readonly queue: EventQueue;

  constructor(private readonly rapier: Rapier, private readonly world: World) {
    this.queue = new rapier.EventQueue(true);
  }

  get list(): IterableIterator<Ball> {
    return this.balls.values();
  }

  /** A ball of `radius` and `density` at (x, y), moving at (vx, vy), with continuous collision detection. */
  throw(x: number, y: number, vx: number, vy: number, radius: number, density: number, restitution: number): Ball {
    const R = this.rapier;
    const rigid = this.world.createRigidBody(R.RigidBodyDesc.dynamic().setTranslation(x, y).setLinvel(vx, vy).setCcdEnabled(true));
    const desc = R.ColliderDesc.ball(radius).setDensity(density).setRestitution(restitution).setActiveEvents(R.ActiveEvents.COLLISION_EVENTS);
    const ball: Ball = { rigid, collider: this.world.createCollider(desc, rigid), radius };
    this.balls.set(ball.collider.handle, ball);
    return ball;
  }

  remove(ball: Ball): void {
    if (!this.balls.delete(ball.collider.handle)) return;
    this.before.delete(ball.collider.handle);
    this.world.removeRigidBody(ball.rigid);
  }

  /** Remembers every ball's velocity: call just before `world.step(queue)`. */
  beforeStep(): void {
    for (const [h, b] of this.balls) {
      const v = b.rigid.linvel();
      this.before.set(h, [v.x, v.y]);
    }
  }

  /** The contacts that began in the step just taken. */
  contacts(): Contact[] {
    const out: Contact[] = [];
    this.queue.drainCollisionEvents((h1, h2, started) => {
      if (!started) return;
      const ball = this.balls.get(h1) ?? this.balls.get(h2);
      if (!ball) return;
      const other = ball.collider.handle === h1 ? h2 : h1;
      const otherCollider = this.world.getCollider(other);
      const [vx, vy] = this.before.get(ball.collider.handle) ?? [0, 0];
      const speed = Math.hypot(vx, vy);
      if (!otherCollider || !(speed > 0)) return;
      // The normal from the ball to what it touched (the manifold's runs from its first collider).
      let nx = vx / speed, ny = vy / speed;
      this.world.contactPair(ball.collider, otherCollider, (m, flipped) => {
        if (m.numContacts() === 0) return;
        const n = m.normal(), sign = flipped ? -1 : 1;
        nx = sign * n.x;
        ny = sign * n.y;
      });
      const c = ball.rigid.translation();
      out.push({
        ball,
        other,
        x: c.x + ball.radius * nx,
        y: c.y + ball.radius * ny,
        dx: vx / speed,
        dy: vy / speed,
        impulse: ball.rigid.mass() * Math.max(0, vx * nx + vy * ny),
      });
    });
    return out;
  }

  free(): void {
    for (const b of [...this.balls.values()]) this.remove(b);
    this.queue.free();
  }
}
