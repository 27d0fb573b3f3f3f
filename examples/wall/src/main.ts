// A wall on a floor. Drag from empty space and let go to throw a ball; where it hits, the
// wall cracks, and the pieces that break off are Rapier rigid bodies that fall, tumble
// and come to rest on the floor. kiretsu/rapier is the glue between the two.

import RAPIER from '@dimforge/rapier2d-compat';
import init, { Fracture } from 'kiretsu';
import { FractureBodies } from 'kiretsu/rapier';

await Promise.all([init(), RAPIER.init()]);

const canvas = document.querySelector('canvas')!;
const ctx = canvas.getContext('2d')!;
const W = canvas.width, H = canvas.height;

// The wall, in world units with y up, standing on the floor (y = 0), held along its foot.
const WIDTH = 240, HEIGHT = 260;
const foot = Array.from({ length: 24 }, (_, i): [number, number] => [5 + 10 * i, 0.5]);
const wall = new Fracture([[0, 0], [WIDTH, 0], [WIDTH, HEIGHT], [0, HEIGHT]], { cellSize: 9, seed: 5, anchors: foot });

// render() fits the wall into the picture with a margin of 4 % of its smaller side; the
// same fit places the floor and the balls, and turns the mouse into world points.
const m = Math.max(0.04 * Math.min(W, H), 2);
const scale = Math.min((W - 2 * m) / WIDTH, (H - 2 * m) / HEIGHT);
const ox = (W - scale * WIDTH) / 2, oy = (H + scale * HEIGHT) / 2;
const toScreen = (x: number, y: number): [number, number] => [ox + scale * x, oy - scale * y];
const toWorld = (px: number, py: number): [number, number] => [(px - ox) / scale, (oy - py) / scale];

// The world: gravity, the floor, and a wall at each side of the picture.
const world = new RAPIER.World({ x: 0, y: -700 });
world.lengthUnit = 50;
const ground = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
const [left] = toWorld(0, 0), [right] = toWorld(W, 0), span = right - left;
world.createCollider(RAPIER.ColliderDesc.cuboid(span, 50).setTranslation(WIDTH / 2, -50), ground);
for (const x of [left - 50, right + 50]) {
  world.createCollider(RAPIER.ColliderDesc.cuboid(50, 4 * HEIGHT).setTranslation(x, 2 * HEIGHT), ground);
}

// The glue: the wall fixed where it stands, every piece that breaks off a rigid body,
// at most 250 of them colliding (smaller ones beyond that fall away as debris).
const bodies = new FractureBodies(RAPIER, world, wall, { maxPieces: 250 });

// Throwing: from where the drag starts, at 6 world units per second per unit dragged.
function canvasPoint(e: PointerEvent): [number, number] {
  const r = canvas.getBoundingClientRect();
  return [((e.clientX - r.left) * W) / r.width, ((e.clientY - r.top) * H) / r.height];
}
let press: [number, number] | null = null;
canvas.addEventListener('pointerdown', (e) => {
  const [x, y] = toWorld(...canvasPoint(e));
  press = bodies.locate(x, y) ? null : [x, y]; // a press on the wall or a piece throws nothing
});
canvas.addEventListener('pointerup', (e) => {
  if (!press) return;
  const [x1, y1] = toWorld(...canvasPoint(e)), [x0, y0] = press;
  if (Math.hypot(x1 - x0, y1 - y0) > 2) bodies.throwBall(x0, y0, 6 * (x1 - x0), 6 * (y1 - y0), 7);
  press = null;
});

function draw(): void {
  const rgba = wall.render(W, H, bodies.renderTransforms());
  ctx.putImageData(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, W, H), 0, 0);
  ctx.fillStyle = '#8c8273';
  ctx.fillRect(0, oy, W, H - oy);
  ctx.fillStyle = '#d9582b';
  for (const ball of bodies.balls) {
    const t = ball.rigid.translation();
    ctx.beginPath();
    ctx.arc(...toScreen(t.x, t.y), ball.radius * scale, 0, 2 * Math.PI);
    ctx.fill();
  }
}

// One frame: the cracks advance a step, the pieces that broke off join the world, the
// world steps, and a ball's contact with the wall or a piece strikes it there.
let frames = 0;
function frame(): void {
  frames++;
  wall.step();
  bodies.update(wall.drainEvents());
  for (const hit of bodies.step()) bodies.strike(hit.x, hit.y, hit.dx, hit.dy, hit.reach);
  draw();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

// For the console (and the example's test): the objects, the view and the frames played.
Object.assign(window, { game: { wall, bodies, world, toScreen, frames: () => frames } });
