import { describe, it, expect } from 'vitest';
import { render, mono, sum, allFinite, outputBound, outputPeak } from './helpers/kit.js';

// A listener exactly on a source has no direction to encode: the path must fall back to W alone
// with eq. (6) at r = 0 (g0) and eq. (5)'s omni part (γ). For the omni default both are 1, so the
// ear signal is the W decoder filter itself, delayed by nothing.
describe('listener exactly on a source', () => {
  it('plays the W filter at unit gain in each ear, and says so', async () => {
    const P = { x: 5, y: 5, z: 1.6 };
    const at = 480;
    const out = await render({
      objects: [mono({ position: P })], settings: { type: '3D', order: 2 },
      poses: [{ t: 0, ...P, yaw: 90 }], duration: 0.05, signal: (n) => { const x = new Float32Array(n); x[at] = 1; return x; },
    });
    expect(allFinite(out.left) && allFinite(out.right)).toBe(true);
    const hL = out.decoder.left[0], hR = out.decoder.right[0];
    for (let k = 0; k < hL.length; k++) {
      expect(out.left[at + k]).toBeCloseTo(hL[k], 5);
      expect(out.right[at + k]).toBeCloseTo(hR[k], 5);
    }
    expect(out.notes.some((n) => /listener is on obj1/.test(n) && /W only/.test(n))).toBe(true);
  });

  it('stays finite while walking straight through the source (γ = 0: the figure of eight has no omni part)', async () => {
    const objects = [mono({ position: { x: 5, y: 5, z: 1.6 }, orientation: { azim: 90, elev: 0 }, directivity: 0 })];
    const out = await render({
      objects, settings: { type: '3D', order: 3 }, signal: (n) => Float32Array.from({ length: n }, (_, i) => Math.sin(i / 7)),
      poses: [{ t: 0, x: 5, y: 4, z: 1.6, yaw: 90 }, { t: 0.2, x: 5, y: 6, z: 1.6, yaw: 90 }], duration: 0.2,
    });
    const p = outputPeak(out);
    expect(p).toBeGreaterThan(0);
    expect(p).toBeLessThanOrEqual(outputBound(out.plan, out.decoder));
  });
});

// A source on a rigid wall coincides with its own image: the pressure doubles, +6.02 dB. Room
// 20 × 20 × 8, source on x = 0, listener 1 m in front: the floor image is 3.35 m away (delayed by
// 2.35 m = 330 samples) and every other image further, so a window around the direct arrival
// holds the direct sound and the coincident image only. The reflection low-pass has unit DC gain,
// so the window's sample sum (the DC level) is what doubles.
describe('source on a wall', () => {
  it('is +20·log10(2) dB at low frequency with the coincident image, and the plan says why', async () => {
    const room = { width: 20, length: 20, height: 8, listenerStart: { x: 1, y: 10, z: 1.6 } };
    const objects = [mono({ position: { x: 0, y: 10, z: 1.6 } })];
    const render1 = (imageOrder) => render({
      objects, room, settings: { type: '3D', order: 1, imageOrder },
      poses: [{ t: 0, x: 1, y: 10, z: 1.6, yaw: 180 }], duration: 0.05,
    });
    const direct = await render1(0);
    const withImages = await render1(1);
    const arrival = Math.round((1 / 343) * 48000);
    const window = (x) => x.slice(arrival - 5, arrival + 250);
    for (const ear of ['left', 'right']) {
      const db = 20 * Math.log10(sum(window(withImages[ear])) / sum(window(direct[ear])));
      expect(Math.abs(db - 20 * Math.log10(2))).toBeLessThan(0.05);
    }
    expect(withImages.plan.notes.some((n) => /on wall x0/.test(n) && /\+6 dB/.test(n))).toBe(true);
    expect(direct.plan.notes).toEqual([]);
  });
});
