import { describe, it, expect } from 'vitest';
import { mono } from './helpers/scenes.js';
import { renderScene, RATE, sum, energy, onset } from './helpers/offlineKit.js';

const L = { x: 5, y: 5, z: 1.6 };

describe('offline rendering: direction (node-web-audio-api, real decoder design)', () => {
  // Facing +y (yaw 90): the head's left (+90 deg head azimuth) is world -x.
  const left = mono({ position: { x: 3, y: 5, z: 1.6 } });
  const right = mono({ position: { x: 7, y: 5, z: 1.6 } });
  const front = mono({ position: { x: 5, y: 7, z: 1.6 } });

  for (const [type, order] of [['3D', 3], ['2D', 4], ['mixed', 2]]) {
    it(`${type} order ${order}: +90 deg is louder left, -90 deg louder right, a 180 deg head turn swaps them`, async () => {
      const render = async (obj, yaw) => renderScene({ objects: [obj], settings: { type, order }, poses: [{ t: 0, ...L, yaw }], duration: 0.05 });
      const l = await render(left, 90);
      const r = await render(right, 90);
      const lTurned = await render(left, 270);
      expect(energy(l.left)).toBeGreaterThan(4 * energy(l.right));
      expect(energy(r.right)).toBeGreaterThan(4 * energy(r.left));
      expect(energy(lTurned.right)).toBeGreaterThan(4 * energy(lTurned.left));
      // Mirror symmetry of the test head: left source facing front = right source, ears swapped.
      expect(energy(r.right) / energy(l.left)).toBeCloseTo(1, 2);
    });
  }

  it('turning the head 90 deg to the left puts a frontal source on the right', async () => {
    const out = await renderScene({ objects: [front], settings: { type: '3D', order: 2 }, poses: [{ t: 0, ...L, yaw: 180 }], duration: 0.05 });
    expect(energy(out.right)).toBeGreaterThan(4 * energy(out.left));
  });
});

describe('offline rendering: image sources', () => {
  // Room 10 x 14 x 4; source (3, 5, 1.2), listener (6, 8, 1.6): the six first-order images arrive
  // at least 1.6 m (220 samples) apart and after the direct sound.
  const room = { width: 10, length: 14, height: 4, listenerStart: { x: 6, y: 8, z: 1.6 } };
  const S = { x: 3, y: 5, z: 1.2 };
  const P = { x: 6, y: 8, z: 1.6 };
  const images = [
    { x: -S.x, y: S.y, z: S.z }, { x: 20 - S.x, y: S.y, z: S.z },
    { x: S.x, y: -S.y, z: S.z }, { x: S.x, y: 28 - S.y, z: S.z },
    { x: S.x, y: S.y, z: -S.z }, { x: S.x, y: S.y, z: 8 - S.z },
  ];
  const dist = (q) => Math.hypot(q.x - P.x, q.y - P.y, q.z - P.z);

  it('adds one arrival per wall at the mirrored distance / 343 s, with eq. (6) gain', async () => {
    const render = (imageOrder) => renderScene({
      objects: [mono({ position: S })], room, settings: { type: '3D', order: 2, imageOrder }, poses: [{ t: 0, ...P, yaw: 90 }], duration: 0.08,
    });
    const direct = await render(0);
    const all = await render(1);
    const both = (o) => o.left.map((v, i) => v + o.right[i]);
    const d = both(direct);
    const refl = both(all).map((v, i) => v - d[i]);
    const rd = dist(S);
    const latency = onset(d.map(Math.abs)) - Math.round((rd / 343) * RATE);
    expect(latency).toBeGreaterThanOrEqual(0);
    const directSum = sum(d);
    const arrivals = images.map((q) => ({ r: dist(q), n: Math.round((dist(q) / 343) * RATE) + latency })).sort((a, b) => a.n - b.n);
    // Nothing before the first reflection.
    const early = refl.slice(0, arrivals[0].n - 3);
    expect(Math.max(...early.map(Math.abs))).toBeLessThan(1e-6);
    for (const { r, n } of arrivals) {
      // The window holds this arrival's whole response (decoder filters are 64 taps, the low-pass
      // rings a little longer) and no other. Its DC sum is its gain (low-pass DC gain is 1).
      const win = refl.slice(n - 3, n + 200);
      expect(sum(win) / directSum).toBeCloseTo((r / rd) ** -1.4, 2);
      expect(Math.abs(refl[n - 4])).toBeLessThan(1e-3 * Math.max(...win.map(Math.abs)) + 1e-7);
    }
  });
});

describe('offline rendering: Ambisonics stream out (AmbiX)', () => {
  it('writes ACN/SN3D: a source on the left gives Y = W, X = 0, and the degree-2 SN3D values', async () => {
    const out = await renderScene({
      objects: [mono({ position: { x: 3, y: 5, z: 1.6 } })], settings: { type: '3D', order: 2 },
      poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.05, hoa: true,
    });
    expect(out.hoa.length).toBe(9);
    const s = out.hoa.map(sum);
    // SN3D at azimuth 90 deg, elevation 0: W 1, Y sin(az) = 1, Z 0, X cos(az) = 0,
    // V (sqrt3/2) sin(2az) = 0, U (sqrt3/2) cos(2az) = -sqrt3/2.
    const expected = [1, 1, 0, 0, 0, 0, -0.5, 0, -Math.sqrt(3) / 2];
    // R (ACN 6) = (3 sin^2 el - 1)/2 = -1/2.
    s.forEach((v, c) => expect(v / s[0]).toBeCloseTo(expected[c], 6));
  });

  it('refuses 2D and mixed streams for AmbiX', async () => {
    await expect(renderScene({
      objects: [mono({ position: { x: 3, y: 5, z: 1.6 } })], settings: { type: '2D', order: 2 },
      poses: [{ t: 0, ...L, yaw: 90 }], duration: 0.05, hoa: true,
    })).rejects.toThrow(/needs 3D/);
  });
});
