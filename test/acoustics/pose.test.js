import { describe, it, expect } from 'vitest';
import { headRotation, toHead, headDirection } from '../../src/acoustics/pose.js';

const D = Math.PI / 180;
const pose = (over = {}) => ({ x: 0, y: 0, z: 0, yaw: 0, pitch: 0, roll: 0, ...over });

// Elementary rotations written out independently of the module's expanded product.
const Rz = (a) => [[Math.cos(a), -Math.sin(a), 0], [Math.sin(a), Math.cos(a), 0], [0, 0, 1]];
const Ry = (a) => [[Math.cos(a), 0, Math.sin(a)], [0, 1, 0], [-Math.sin(a), 0, Math.cos(a)]];
const Rx = (a) => [[1, 0, 0], [0, Math.cos(a), -Math.sin(a)], [0, Math.sin(a), Math.cos(a)]];
const mul = (A, B) => A.map((row, i) => B[0].map((_, j) => row.reduce((s, _v, k) => s + A[i][k] * B[k][j], 0)));

describe('headRotation', () => {
  const cases = [[0, 0, 0], [90, 0, 0], [30, 20, -45], [-170, 89, 60], [45, -90, 10], [200, 35, 179]];

  it.each(cases)('equals Rz(yaw)·Ry(pitch)·Rx(roll) for (%d°, %d°, %d°)', (y, p, r) => {
    const R = headRotation(pose({ yaw: y * D, pitch: p * D, roll: r * D }));
    const M = mul(mul(Rz(y * D), Ry(p * D)), Rx(r * D));
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) expect(R[3 * i + j]).toBeCloseTo(M[i][j], 14);
  });

  it.each(cases)('is orthonormal with determinant +1 for (%d°, %d°, %d°)', (y, p, r) => {
    const R = headRotation(pose({ yaw: y * D, pitch: p * D, roll: r * D }));
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        let s = 0;
        for (let k = 0; k < 3; k++) s += R[3 * i + k] * R[3 * j + k];
        expect(s).toBeCloseTo(i === j ? 1 : 0, 14);
      }
    }
    const det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) + R[2] * (R[3] * R[7] - R[4] * R[6]);
    expect(det).toBeCloseTo(1, 14);
  });

  it('writes into the array it is given', () => {
    const out = new Float64Array(9);
    expect(headRotation(pose({ yaw: 1 }), out)).toBe(out);
  });
});

describe('head-relative directions', () => {
  it('yaw 90° puts a source at +y straight ahead', () => {
    const d = headDirection(pose({ x: 2, y: 2, yaw: 90 * D }), { x: 2, y: 7, z: 0 });
    expect(d.azimuth).toBeCloseTo(0, 12);
    expect(d.elevation).toBeCloseTo(0, 12);
  });

  it('facing +y, a source at −x (the left hand) is at azimuth +90°', () => {
    const d = headDirection(pose({ yaw: 90 * D }), { x: -3, y: 0, z: 0 });
    expect(d.azimuth).toBeCloseTo(90 * D, 12);
  });

  it('facing +x, a source at −y (the right hand) is at azimuth −90°', () => {
    expect(headDirection(pose(), { x: 0, y: -1, z: 0 }).azimuth).toBeCloseTo(-90 * D, 12);
  });

  it('positive pitch is nose down: the nose points below the horizon', () => {
    const R = headRotation(pose({ pitch: 20 * D }));
    // Column 0 of R is the head's front axis in world coordinates.
    expect(R[6]).toBeCloseTo(-Math.sin(20 * D), 14);
  });

  it('pitching nose down by θ lifts a source on the horizon straight ahead to elevation +θ', () => {
    // Nose down by θ: a point at eye level ahead is θ above the (tilted) head-frame horizon.
    const d = headDirection(pose({ yaw: 90 * D, pitch: 25 * D }), { x: 0, y: 5, z: 0 });
    expect(d.elevation).toBeCloseTo(25 * D, 12);
    expect(d.azimuth).toBeCloseTo(0, 12);
  });

  it('positive roll lifts the left ear: a source on the left appears below by the roll angle', () => {
    // Rx(θ) turns the left axis +y towards +z, so the head tilts right and the world-left point
    // seen from the head lies θ below the interaural axis.
    const d = headDirection(pose({ roll: 30 * D }), { x: 0, y: 4, z: 0 });
    expect(d.elevation).toBeCloseTo(-30 * D, 12);
    expect(d.azimuth).toBeCloseTo(90 * D, 12);
  });

  it('with only yaw, head azimuth = world azimuth − yaw (wrapped)', () => {
    const yaw = 123 * D;
    const p = { x: 3, y: -2, z: 0.5 };
    const d = headDirection(pose({ yaw }), p);
    const world = Math.atan2(p.y, p.x);
    const wrapped = Math.atan2(Math.sin(world - yaw), Math.cos(world - yaw));
    expect(d.azimuth).toBeCloseTo(wrapped, 12);
    expect(d.elevation).toBeCloseTo(Math.atan2(0.5, Math.hypot(3, 2)), 12);
  });

  it('toHead keeps distances (a rotation after a translation)', () => {
    const ps = pose({ x: 1, y: 2, z: 1.6, yaw: 0.7, pitch: -0.4, roll: 1.1 });
    const v = { x: 4, y: -1, z: 3 };
    const h = toHead(ps, v);
    expect(Math.hypot(h.x, h.y, h.z)).toBeCloseTo(Math.hypot(3, -3, 1.4), 12);
  });

  it('a point at the listener reports straight ahead, not NaN', () => {
    const d = headDirection(pose({ x: 1, y: 1, z: 1, yaw: 2 }), { x: 1, y: 1, z: 1 });
    expect(d).toEqual({ azimuth: 0, elevation: 0 });
  });
});
