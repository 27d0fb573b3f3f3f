// The part of Rapier's JavaScript API that kiretsu/rapier uses, as structural types:
// kiretsu does not depend on Rapier, and both `@dimforge/rapier2d` and
// `@dimforge/rapier2d-compat` (0.21) fit these (a game passes its own module in).
// Method syntax throughout, so Rapier's own enums and classes are accepted where these
// say `number` or `unknown`.

export interface Vector {
  x: number;
  y: number;
}

export interface RigidBody {
  readonly handle: number;
  translation(): Vector;
  rotation(): number;
  linvel(): Vector;
  angvel(): number;
  setTranslation(translation: Vector, wakeUp: boolean): void;
  setLinvel(velocity: Vector, wakeUp: boolean): void;
  setAngvel(velocity: number, wakeUp: boolean): void;
  setAdditionalMassProperties(mass: number, centerOfMass: Vector, principalAngularInertia: number, wakeUp: boolean): void;
  isSleeping(): boolean;
  wakeUp(): void;
  mass(): number;
  numColliders(): number;
  collider(i: number): Collider;
}

export interface Collider {
  readonly handle: number;
}

export interface RigidBodyDesc {
  setTranslation(x: number, y: number): RigidBodyDesc;
  setRotation(angle: number): RigidBodyDesc;
  setLinvel(x: number, y: number): RigidBodyDesc;
  setAngvel(velocity: number): RigidBodyDesc;
  setCcdEnabled(enabled: boolean): RigidBodyDesc;
}

export interface ColliderDesc {
  setDensity(density: number): ColliderDesc;
  setFriction(friction: number): ColliderDesc;
  setRestitution(restitution: number): ColliderDesc;
  setActiveEvents(events: number): ColliderDesc;
}

/** One contact manifold of a pair of colliders. */
export interface ContactManifold {
  /** World-space normal, from the pair's first collider to its second. */
  normal(): Vector;
  numContacts(): number;
}

export interface EventQueue {
  drainCollisionEvents(f: (handle1: number, handle2: number, started: boolean) => void): void;
  free(): void;
}

export interface World {
  timestep: number;
  gravity: Vector;
  createRigidBody(desc: RigidBodyDesc): RigidBody;
  createCollider(desc: ColliderDesc, parent?: RigidBody): Collider;
  removeRigidBody(body: RigidBody): void;
  removeCollider(collider: Collider, wakeUp: boolean): void;
  getCollider(handle: number): Collider | null;
  step(queue?: EventQueue): void;
  contactPair(collider1: Collider, collider2: Collider, f: (manifold: ContactManifold, flipped: boolean) => void): void;
}

/** The Rapier module (`import RAPIER from '@dimforge/rapier2d-compat'`, after `RAPIER.init()`). */
export interface Rapier {
  RigidBodyDesc: {
    dynamic(): RigidBodyDesc;
    fixed(): RigidBodyDesc;
  };
  ColliderDesc: {
    convexPolyline(vertices: Float32Array): ColliderDesc | null;
    polyline(vertices: Float32Array, indices?: Uint32Array | null, flags?: number): ColliderDesc;
    compound(shapes: unknown[], positions: Vector[], rotations: number[], flags?: number): ColliderDesc;
    ball(radius: number): ColliderDesc;
  };
  ConvexPolygon: new (vertices: Float32Array, skipConvexHullComputation: boolean) => unknown;
  PolylineFlags: { ORIENTED: number };
  ActiveEvents: { COLLISION_EVENTS: number };
  EventQueue: new (autoDrain: boolean) => EventQueue;
}
