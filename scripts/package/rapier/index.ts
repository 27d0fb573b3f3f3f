// kiretsu/rapier: a fracture object's bodies as Rapier rigid bodies. It takes the game's
// Rapier module as an argument, so kiretsu does not depend on Rapier.
//
// - `bodies`: `FractureBodies`, the main body as a fixed outline and every fragment as a
//   dynamic body, kept in step with the fracture object's events.
// - `kick`: how a strike kicks the pieces it breaks off, and how a projectile's impulse
//   becomes a strike's reach.
// - `projectiles`: balls and the contacts they make.
// - `motion`: a piece's motion as numbers, carried to another of its points, a world point
//   or direction in the object's frame, and a fall under gravity.
// - `cells`: the object's cells, and the point of a body nearest a given point.
// - `rapier-api`: the part of Rapier's API used, as structural types.

export { FractureBodies } from './bodies.js';
export type { FractureBodiesOptions, Hit, Landing, OtherHit, Piece, Place } from './bodies.js';
export { carried, fallen, objectDirection, objectPoint } from './motion.js';
export type { Motion } from './motion.js';
export type { Ball } from './projectiles.js';
export type { Collider, Rapier, RigidBody, Vector, World } from './rapier-api.js';
