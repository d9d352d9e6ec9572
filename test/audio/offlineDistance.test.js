import { describe, it, expect } from 'vitest';
import { mono } from './helpers/scenes.js';
import { renderScene, RATE, sum, onset } from './helpers/offlineKit.js';

// Listener at (5, 5, 1.6) facing +y; sources straight ahead along +y at ear height.
const L = { x: 5, y: 5, z: 1.6 };
const at = (r, extra = {}) => mono({ position: { x: 5, y: 5 + r, z: 1.6 }, ...extra });
const still = [{ t: 0, ...L, yaw: 90 }];

// Paper eq. (6), written out here.
const gDist = (r, a, g0) => (r <= 1 ? g0 + (1 - g0) * r : r ** -a);
// Paper eq. (5).
const gDir = (gamma, phi) => gamma + (1 - gamma) * Math.cos(phi);

describe('offline rendering: distance cues (node-web-audio-api)', () => {
  it('delays a click by r / 343 s (eq. 7)', async () => {
    const onsets = [];
    for (const n of [480, 960, 1440]) {
      const r = (343 * n) / RATE; // an exact number of samples
      const { left, right } = await renderScene({ objects: [at(r)], poses: still, duration: 0.1, settings: { type: '3D', order: 2 } });
      const both = left.map((v, i) => Math.abs(v) + Math.abs(right[i]));
      onsets.push(onset(both));
    }
    // The decoder's own latency is common to all three; the differences are pure propagation.
    expect(onsets[1] - onsets[0]).toBe(480);
    expect(onsets[2] - onsets[1]).toBe(480);
    // and the decoder filters (64 taps) cannot add more than their length
    expect(onsets[0]).toBeGreaterThanOrEqual(480);
    expect(onsets[0]).toBeLessThan(480 + 64);
  });

  it('scales the sound by eq. (6) across r = 1 (alpha 1.7, g0 0.3)', async () => {
    const a = 1.7, g0 = 0.3;
    const sums = new Map();
    for (const r of [0.6, 0.8, 1, 1.5, 2.5, 4]) {
      const { left, right } = await renderScene({
        objects: [at(r, { distGain: { a, g0 } })], poses: still, duration: 0.05, settings: { type: '3D', order: 1 },
      });
      // The sum of a click response is its DC gain: fractional delays (interpolation) keep it.
      sums.set(r, sum(left) + sum(right));
    }
    for (const [r, s] of sums) expect(s / sums.get(1)).toBeCloseTo(gDist(r, a, g0) / gDist(1, a, g0), 4);
  });

  it('weights the sound by the directivity of eq. (5), sign included (gamma 0.3)', async () => {
    const gamma = 0.3;
    const sums = new Map();
    // Source 2 m ahead; the vector source -> listener points to world azimuth -90 deg.
    for (const phiDeg of [0, 60, 90, 120, 180]) {
      const { left, right } = await renderScene({
        objects: [at(2, { directivity: gamma, orientation: { azim: -90 + phiDeg, elev: 0 } })],
        poses: still, duration: 0.05, settings: { type: '3D', order: 1 },
      });
      sums.set(phiDeg, sum(left) + sum(right));
    }
    for (const [phiDeg, s] of sums) {
      expect(s / sums.get(0)).toBeCloseTo(gDir(gamma, (phiDeg * Math.PI) / 180) / gDir(gamma, 0), 4);
    }
    expect(sums.get(180)).toBeLessThan(0);
  });
});
