// The body geometry of every body of an object through the JS API, in the shape
// crate/examples/geometry_peer.rs prints natively, and the bytes both stand for. No Node
// imports: the same file runs in Node and in the browser.

/** The convex parts asked of every body: [maxVertices, frame] (as geometry_peer.rs). */
export const PARTS = [[3, 'world'], [8, 'world'], [8, 'centroid'], [5, 'centroid']];
/** The UV rectangle of the last mesh (as geometry_peer.rs). */
export const UV_RECT = [-50, -20, 900, 700];

/** Outline, parts, mass and mesh of every body of `f`, then the mesh of every body twice. */
export function dump(f) {
  const bodies = [];
  for (let b = 0; b < f.bodyCount; b++) {
    const outline = f.bodyOutline(b);
    const parts = PARTS.map(([max, frame]) => f.convexParts(b, max, frame));
    const m = f.massProperties(b);
    bodies.push({ outline, parts, mass: [m.area, m.centroid[0], m.centroid[1], m.inertia], mesh: f.mesh(b) });
  }
  return { bodies, meshAll: f.mesh(), meshRect: f.mesh(undefined, UV_RECT) };
}

// The element type of each field, for a dump of plain arrays (from JSON).
const TYPES = {
  coords: Float64Array, positions: Float64Array, mass: Float64Array, uvs: Float32Array,
  offsets: Uint32Array, indices: Uint32Array, ranges: Uint32Array, bodies: Uint32Array,
};

/** Every number of a dump (typed arrays, or plain arrays as JSON has them), as typed arrays in order. */
export function arrays(d) {
  const out = [];
  const polygons = (p) => out.push(Float64Array.from(p.coords), Uint32Array.from(p.offsets));
  const mesh = (m) => {
    for (const key of ['positions', 'uvs', 'indices', 'ranges', 'bodies']) out.push(TYPES[key].from(m[key]));
  };
  for (const b of d.bodies) {
    polygons(b.outline);
    b.parts.forEach(polygons);
    out.push(Float64Array.from(b.mass));
    mesh(b.mesh);
  }
  mesh(d.meshAll);
  mesh(d.meshRect);
  return out;
}

/** Hex SHA-256 of the bytes of `arrays(d)`, one after another. */
export async function hash(d) {
  const parts = arrays(d).map((a) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength));
  const bytes = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    bytes.set(p, at);
    at += p.length;
  }
  const digest = await crypto.subtle.digest('SHA-256', bytes);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}
