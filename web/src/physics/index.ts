// The playground's physics: Rapier, through kiretsu/rapier. Physics never reads render.
//
// - `world`: the Rapier world (floor, walls, the fracture object's bodies, balls) and how
//   physics time follows world time.
// - `refined-bodies`: a shattered piece's object, its bodies as pieces of their own.
// - `motion`: a frame's motion table, a row of numbers per piece drawn moved.

export { M_ALPHA, M_ANGLE, M_BODY, M_COS, M_CX, M_CY, M_RADIUS, M_SIN, M_TX, M_TY, MOTION, rigidOfMotion } from './motion';
export type { Airborne } from './motion';
export { RefinedBodies } from './refined-bodies';
export type { Blow } from './refined-bodies';
export { Physics, warmRapier } from './world';
export type { RapierModule } from './world';
