import { describe, it, expect } from 'vitest';
import { imagePaths, mirrorAcrossWall } from '../../src/acoustics/imageSources.js';
import { room as makeRoom } from './sceneFixtures.js';

const room = makeRoom({ width: 6.3, length: 4.7, height: 2.9 });
const dims = { x: room.width, y: room.length, z: room.height };
const speaker = { position: { x: 1.3, y: 3.1, z: 0.7 }, facing: { x: 0.6, y: -0.8, z: 0 } };
const listener = { x: 4.4, y: 1.2, z: 1.9 };

// Independent geometry: a wall is the plane {axis = 0} or {axis = extent}.
const plane = (w) => ({ axis: w[0], at: w[1] === '0' ? 0 : dims[w[0]] });
const mirror = (p, w) => {
  const { axis, at } = plane(w);
  return { ...p, [axis]: 2 * at - p[axis] };
};
const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
const TOL = 1e-9;

/**
 * Unfolds the path backwards from the listener: the last reflection lies where the straight line
 * listener → final image crosses the last wall, the one before where the line from that point to
 * the previous image crosses its wall, and so on. Returns the points, or null if one misses its
 * wall face (outside the room rectangle or not between the two ends).
 */
function reflectionPoints(source, walls, to) {
  const images = [source];
  for (const w of walls) images.push(mirror(images[images.length - 1], w));
  const points = [];
  let from = to;
  for (let j = walls.length; j >= 1; j--) {
    const img = images[j];
    const { axis, at } = plane(walls[j - 1]);
    const t = (at - from[axis]) / (img[axis] - from[axis]);
    if (!(t >= -TOL && t <= 1 + TOL)) return null;
    const P = { x: from.x + t * (img.x - from.x), y: from.y + t * (img.y - from.y), z: from.z + t * (img.z - from.z) };
    for (const a of ['x', 'y', 'z']) if (P[a] < -TOL || P[a] > dims[a] + TOL) return null;
    points.unshift(P);
    from = P;
  }
  return points;
}

describe('imagePaths: counts and structure', () => {
  it.each([[0, 1], [1, 7], [2, 25]])('image order %d gives %d paths', (order, n) => {
    expect(imagePaths(speaker, room, order)).toHaveLength(n);
  });

  it('order 0 is the speaker itself', () => {
    const [p] = imagePaths(speaker, room, 0);
    expect(p).toEqual({ order: 0, walls: [], position: speaker.position, facing: speaker.facing });
  });

  it('first order hits each of the six walls once; second order never repeats a wall in a row', () => {
    const ps = imagePaths(speaker, room, 2);
    expect(ps.filter((p) => p.order === 1).map((p) => p.walls[0]).sort()).toEqual(['x0', 'x1', 'y0', 'y1', 'z0', 'z1']);
    const second = ps.filter((p) => p.order === 2);
    expect(second).toHaveLength(18);
    for (const p of second) expect(p.walls[0]).not.toBe(p.walls[1]);
    const keys = second.map((p) => p.walls.join('>'));
    for (const k of ['x0>x1', 'x1>x0', 'y0>y1', 'y1>y0', 'z0>z1', 'z1>z0']) expect(keys).toContain(k);
    expect(new Set(keys).size).toBe(18);
  });

  it('a generic source gives 25 distinct image positions', () => {
    const keys = imagePaths(speaker, room, 2).map((p) => [p.position.x, p.position.y, p.position.z].map((v) => v.toFixed(9)).join());
    expect(new Set(keys).size).toBe(25);
  });
});

describe('imagePaths: geometry', () => {
  const paths = imagePaths(speaker, room, 2);

  it('each image is the source mirrored across its walls in order', () => {
    for (const p of paths) {
      let q = speaker.position;
      for (const w of p.walls) q = mirror(q, w);
      expect(dist(q, p.position)).toBeLessThan(1e-12);
    }
  });

  const listeners = [listener, { x: 0.2, y: 0.3, z: 2.5 }, { x: 6.0, y: 4.5, z: 0.1 }, { x: 3.1, y: 2.2, z: 1.4 }];

  it.each(listeners)('every path reflects off its walls inside the room and is as long as the unfolded line (listener %o)', (L) => {
    for (const p of paths) {
      // Perpendicular walls commute, so the image is the same whichever the ray meets first; the
      // real order depends on the listener. Accept the listed order or its reverse for those.
      const orders = p.order === 2 && p.walls[0][0] !== p.walls[1][0] ? [p.walls, [...p.walls].reverse()] : [p.walls];
      const pts = orders.map((ws) => reflectionPoints(speaker.position, ws, L)).find(Boolean);
      expect(pts, `path ${p.walls.join('-')}`).toBeDefined();
      expect(pts).toHaveLength(p.order);
      let length = 0;
      let prev = speaker.position;
      for (const P of [...pts, L]) { length += dist(prev, P); prev = P; }
      expect(length).toBeCloseTo(dist(p.position, L), 10);
    }
  });

  it('same-axis paths x0→x1 and x1→x0 are the images at 2W + x and x − 2W', () => {
    const x01 = paths.find((p) => p.walls.join() === 'x0,x1');
    const x10 = paths.find((p) => p.walls.join() === 'x1,x0');
    expect(x01.position.x).toBeCloseTo(2 * room.width + speaker.position.x, 12);
    expect(x10.position.x).toBeCloseTo(speaker.position.x - 2 * room.width, 12);
  });

  it('facing: the component normal to each wall flips once per reflection', () => {
    for (const p of paths) {
      const flips = { x: 1, y: 1, z: 1 };
      for (const w of p.walls) flips[w[0]] *= -1;
      expect(p.facing.x).toBeCloseTo(flips.x * speaker.facing.x, 14);
      expect(p.facing.y).toBeCloseTo(flips.y * speaker.facing.y, 14);
      expect(p.facing.z).toBeCloseTo(flips.z * speaker.facing.z, 14);
    }
  });

  it('mirror symmetry: mirroring source and listener about x = W/2 maps the path set to itself', () => {
    const m = (p) => ({ ...p, x: room.width - p.x });
    const mirrored = imagePaths({ position: m(speaker.position), facing: { ...speaker.facing, x: -speaker.facing.x } }, room, 2);
    const swap = { x0: 'x1', x1: 'x0' };
    for (const p of paths) {
      const walls = p.walls.map((w) => swap[w] ?? w);
      const q = mirrored.find((c) => c.walls.join() === walls.join());
      expect(q, walls.join()).toBeDefined();
      expect(dist(q.position, m(p.position))).toBeLessThan(1e-12);
      expect(dist(q.position, m(listener))).toBeCloseTo(dist(p.position, listener), 12);
    }
  });

  it('mirroring twice across the same wall is the identity', () => {
    for (const w of ['x0', 'x1', 'y0', 'y1', 'z0', 'z1']) {
      const once = mirrorAcrossWall(w, room, speaker.position, speaker.facing);
      const twice = mirrorAcrossWall(w, room, once.position, once.facing);
      expect(dist(twice.position, speaker.position)).toBeLessThan(1e-12);
      expect(dist(twice.facing, speaker.facing)).toBeLessThan(1e-15);
    }
  });

  it('a source exactly on a wall coincides with its image there (the expected +6 dB)', () => {
    const onWall = { position: { x: 0, y: 2, z: 1 }, facing: { x: 1, y: 0, z: 0 } };
    const ps = imagePaths(onWall, room, 1);
    const x0 = ps.find((p) => p.walls[0] === 'x0');
    expect(dist(x0.position, onWall.position)).toBe(0);
  });
});

describe('imagePaths: bad input', () => {
  it('rejects an image order other than 0, 1, 2', () => {
    expect(() => imagePaths(speaker, room, 3)).toThrow(/maxOrder must be 0, 1 or 2/);
    expect(() => imagePaths(speaker, room, 1.5)).toThrow(/maxOrder/);
  });
  it('rejects a room without a positive size', () => {
    expect(() => imagePaths(speaker, { ...room, height: 0 }, 1)).toThrow(/room.height must be a positive/);
    expect(() => imagePaths(speaker, { ...room, width: NaN }, 1)).toThrow(/room.width/);
  });
});
